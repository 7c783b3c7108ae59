"""The knob, as a scene: turn theta until ``R(theta)^T M`` is symmetric.

Three panels: the F under M (filled, with M's two columns as arrows that can be
dragged) and under ``R(theta)`` (outline); the residual
``r(theta) = (R^T M)[0, 1] - (R^T M)[1, 0]`` over a full turn with the current theta
and the two zeros; the unit circle with the direction of ``[m11 + m22, m21 - m12]``
(that is ``theta*``) and the current ``(cos theta, sin theta)``.

:func:`~polar2d.knob.knob_verdict` (imported here from the maths layer, with
:func:`~polar2d.knob.is_degenerate_knob`) tells the zeros apart: ``r`` vanishes at
``theta*`` and at ``theta* + 180``, but only at ``theta*`` (where
``trace(R^T M) >= 0``) is ``R(theta)^T M`` the stretch S of the polar decomposition.
"""

import numpy as np

from ..knob import is_degenerate_knob, knob_angle, knob_matrix, knob_residual, knob_verdict
from ..polar import polar
from ..rotation import rotation
from ..shapes import circle
from ..style import ROLE
from .common import (
    as_shape,
    column_label_sides,
    fmt,
    frame_of,
    knob_vector,
    legend,
    nice_limit,
    shape_extent,
    shape_items,
    tick_step,
    wrap_degrees,
)
from .core import Arrow, Dots, Panel, Path, Text

__all__ = [
    "KnobScene",
    "knob_verdict",
    "is_degenerate_knob",
    "KNOB_LAYOUT",
    "label_side",
    "label_extent",
]

_GRID_DEG = np.linspace(-180.0, 180.0, 361)
_CIRCLE = circle(361)

#: panel rectangles (pixels) of the lesson explorer, 1800 x 720
KNOB_LAYOUT = {
    "size": (1800, 720),
    "shape": (95, 60, 480, 480),
    "residual": (720, 60, 600, 480),
    "circle": (1450, 80, 260, 260),
    "readout": (1350, 420),  # left end and top of the readout lines
}


class KnobScene:
    """The knob picture for matrix ``M`` at angle ``theta`` (radians).

    Parameters
    ----------
    M : array_like, shape (2, 2)
    theta : float
    style : polar2d.style.Style
    layout : dict
        ``size`` and the rectangles of ``shape``, ``residual`` and ``circle``.
    show_answer : bool
        Mark ``theta*``; False hides it (an exercise: find the zero first).
    step : float, optional
        The step (degrees) of the slider that turns theta: the slider value nearest a
        zero gets that zero's verdict (:func:`polar2d.knob.knob_verdict`).
    shape : optional
        ``"letter"`` (default), ``"circle"``, ``"grid"`` or points.
    scene : Scene, optional
        Add the panels to this scene (the lecture slide) instead of a new one.

    Attributes
    ----------
    scene : Scene
    M, theta, theta_star, residual, degenerate, verdict
    A : ndarray
        ``R(theta)^T M``, what the readouts show; ``S`` the polar factor of M.
    """

    def __init__(
        self,
        M,
        theta,
        style,
        layout=KNOB_LAYOUT,
        show_answer=True,
        shape=None,
        scene=None,
        step=None,
    ):
        from .core import Scene

        self.style = style
        self.scene = scene if scene is not None else Scene(*layout["size"], style)
        self.show_answer = bool(show_answer)
        self.step = step  # the theta slider's step (degrees): the verdict follows it
        self.layout = layout
        self.shape = as_shape(shape)
        s = self.scene
        self.p_shape = s.add(
            "knob_shape",
            Panel(layout["shape"], title=layout.get("title_shape", "F under M and under R(θ)")),
        )
        self.p_res = s.add(
            "knob_residual",
            Panel(
                layout["residual"],
                xlim=(-198, 198),
                title=layout.get("title_residual", "residual r(θ) = (RᵀM)₁₂ − (RᵀM)₂₁"),
                xticks=(-180, -90, 0, 90, 180),
                tick_format="{:g}°",
                zero_line=True,
            ),
        )
        self.p_circ = s.add(
            "knob_circle",
            Panel(layout["circle"], title="direction of\n(m11+m22, m21−m12)").square(
                1.35, step=1.0
            ),
        )
        self.p_circ.static.append(Path(_CIRCLE, ROLE["ref"], style.lw_ref))
        self._half = None
        self._top = None
        self.hold_limits = False  # True while a drag changes M: the axes stay put
        self.M = None
        self.theta = float(theta)
        M = _as_matrix(M)
        st = style
        legend(
            self.p_shape,
            [("■ F", ROLE["ref"]), ("■ M F", ROLE["M"]), ("□ R(θ) F", ROLE["rot"])],
            st.label,
            y=-0.1,
        )
        legend(self.p_res, [("● current θ", ROLE["rot"])], st.label, y=-0.12)
        self.update(M=M)

    # -- state
    def state(self):
        """What the picture shows: a dict that :meth:`update` takes back."""
        return {"M": self.M.copy(), "theta": self.theta, "show_answer": self.show_answer}

    def update(self, M=None, theta=None, show_answer=None):
        """Move to a new ``M``, ``theta`` (radians) or ``show_answer``; None keeps it.

        Everything is computed before anything is kept: when a computation fails
        the scene is as it was.
        """
        M = self.M if M is None else _as_matrix(M)
        theta = self.theta if theta is None else float(theta)
        show = self.show_answer if show_answer is None else bool(show_answer)
        new = self._compute(M, theta)
        self.__dict__.update(new)
        self.show_answer = show
        self._fit_axes()
        self._build_live()
        return self

    def set_matrix(self, M):
        return self.update(M=M)

    def set_theta(self, theta):
        return self.update(theta=theta)

    def set_show_answer(self, on=True):
        return self.update(show_answer=on)

    def release_limits(self):
        """After a drag: fit the axes to M again."""
        self.hold_limits = False
        self.update()

    def _compute(self, M, theta):
        """The numbers the picture and the readouts show, for ``M`` at ``theta``."""
        verdict = knob_verdict(M, theta, step=self.step)
        return dict(
            M=M,
            theta=theta,
            theta_star=float(knob_angle(M)),
            degenerate=is_degenerate_knob(M),
            residual=float(knob_residual(M, theta)),
            A=knob_matrix(M, theta),  # R(theta)^T M, the matrix the student reads
            S=polar(M)[1],
            verdict=verdict,
            # a zero reached to the slider's step, not exactly: the residual is not 0
            to_step=verdict in ("polar", "half-turn") and knob_verdict(M, theta) != verdict,
            # limits: rounded, changed only when M needs more room
            _want_half=nice_limit(
                max(shape_extent(self.shape, M), shape_extent(self.shape, np.eye(2)))
            ),
            _want_top=nice_limit(float(np.hypot(*knob_vector(M))), step=0.5, minimum=0.5),
        )

    def _fit_axes(self):
        half, top = self._want_half, self._want_top
        if half != self._half and not (self.hold_limits and self._half):
            self._half = half
            self.p_shape.square(half, step=tick_step(half))
        if top != self._top and not (self.hold_limits and self._top):
            self._top = top
            p = self.p_res
            p.ylim = (-top, top)
            step = tick_step(top) if top > 1 else 0.5
            k = int(np.floor(top / step + 1e-9))  # ticks from 0 outwards: 0 is labelled
            p.yticks = tuple(round(j * step, 10) for j in range(-k, k + 1))

    # -- items
    def _build_live(self):
        st, M = self.style, self.M
        lw = st.lw
        a, r, c = self.p_shape, self.p_res, self.p_circ
        a.live[:] = shape_items(self.shape, np.eye(2), ROLE["ref"], st.lw_ref, fill_alpha=0.15)
        a.live += shape_items(self.shape, M, ROLE["M"], lw, fill_alpha=0.35)
        a.live += shape_items(self.shape, rotation(self.theta), ROLE["rot"], lw)
        # M's columns: where M sends e1 and e2 (drag their tips to change M)
        sides = column_label_sides(a.to_pixels(M.T))
        for j, name in enumerate(("Me₁", "Me₂")):
            tip = M[:, j]
            ha, dx = sides[j]
            a.live.append(Arrow((0, 0), tip, ROLE["M"], 0.7 * lw, head=5 * lw))
            a.live.append(Dots([tip], "white", 1.1 * st.dot, edge=ROLE["M"], lw=0.5 * lw))
            a.live.append(
                Text(*tip, name, ROLE["M"], st.label, ha=ha, va="bottom", offset=(dx, 8))
            )

        deg = wrap_degrees(np.degrees(self.theta))
        star = np.degrees(self.theta_star)
        other = star - 180.0 if star > 0 else star + 180.0
        show = self.show_answer and not self.degenerate
        r.live[:] = [
            Path(
                np.column_stack([_GRID_DEG, knob_residual(M, np.radians(_GRID_DEG))]),
                "black",
                0.8 * lw,
            )
        ]
        r.live.append(Path([[deg, r.ylim[0]], [deg, r.ylim[1]]], ROLE["rot"], 0.6 * lw))
        if show:
            r.live.append(Dots([[star, 0.0]], ROLE["star"], 1.2 * st.dot, marker="D"))
            r.live.append(
                Dots(
                    [[other, 0.0]], None, 1.2 * st.dot, marker="D", edge=ROLE["star"], lw=0.6 * lw
                )
            )
            taken = []  # theta*'s label first, then the other one beside it
            for x, label in ((star, f"θ* = {star:.1f}°"), (other, "θ*±180°")):
                ha, dx = label_side(r, x, label, st.label, avoid=deg, lw=0.6 * lw, taken=taken)
                taken.append(label_extent(r, x, label, st.label, ha, dx))
                r.live.append(
                    Text(
                        x,
                        0,
                        label,
                        ROLE["star"],
                        st.label,
                        ha=ha,
                        va="bottom",
                        bold=True,
                        offset=(dx, 16),
                    )
                )
        if show:  # the legend of theta*'s marks, only when they are shown
            for x, text in ((0.36, "◆ θ* = atan2"), (0.68, "◇ θ*±180°")):
                r.live.append(Text(x, -0.12, text, ROLE["star"], st.label, va="top", frame=True))
        r.live.append(Dots([[deg, self.residual]], ROLE["rot"], st.dot))
        text, color = self.verdict_text
        x0, y0 = self.layout["readout"]
        rows = [(f"θ = {deg:.1f}°", "black"), (f"r(θ) = {fmt(self.residual, 3)}", "black")]
        rows += [(line, color) for line in text.split("\n")]
        for k, (line, col) in enumerate(rows):
            fx, fy = frame_of(r, x0, y0 + k * 1.45 * st.readout)
            r.live.append(Text(fx, fy, line, col, st.readout, va="top", frame=True, bold=k >= 2))

        c.live[:] = []
        if show:
            # theta* wide and out to the circle, theta narrower and shorter on top: where
            # they point the same way (after Snap; always in the jump explorer) both show
            u = np.array([np.cos(self.theta_star), np.sin(self.theta_star)])
            c.live.append(Arrow((0, 0), u, ROLE["star"], 1.8 * lw, head=6 * lw))
            c.live.append(
                Text(
                    *(0.55 * u + 0.4 * np.array([-u[1], u[0]])),
                    "θ*",
                    ROLE["star"],
                    st.title,
                    ha="center",
                    bold=True,
                )
            )
        v = np.array([np.cos(self.theta), np.sin(self.theta)])
        c.live.append(Arrow((0, 0), THETA_ARROW * v, ROLE["rot"], lw, head=5 * lw))
        c.live.append(Text(*(1.2 * v), "θ", ROLE["rot"], st.title, ha="center", bold=True))
        if self.degenerate:
            r.live.append(
                Text(
                    0.5,
                    0.3,
                    "degenerate knob:\nr(θ) = 0 for every θ",
                    ROLE["bad"],
                    st.title,
                    ha="center",
                    bold=True,
                    frame=True,
                )
            )

    @property
    def verdict_text(self):
        """``(text, colour)`` of the verdict, as the picture and the readout say it."""
        return VERDICTS[self.verdict + ("~" if self.to_step else "")]

    # -- handles
    def handle_at(self, px, py, radius=40.0):
        """The column (0 or 1) whose arrow tip is within ``radius`` pixels, or None."""
        tips = self.p_shape.to_pixels(self.M.T)
        d = np.hypot(tips[:, 0] - px, tips[:, 1] - py)
        j = int(np.argmin(d))
        return j if d[j] <= radius else None


#: the length of the current-theta arrow on the unit circle (theta*'s reaches the circle)
THETA_ARROW = 0.72


def label_extent(panel, x, text, size, ha, dx):
    """The pixel x extent of a label placed by :func:`label_side` (an estimate: 0.56 of
    the size per character, as the legends measure text)."""
    px = float(panel.to_pixels([x, 0.0])[0]) + dx
    w = 0.56 * size * len(text)
    return {"center": (px - 0.5 * w, px + 0.5 * w), "left": (px, px + w), "right": (px - w, px)}[
        ha
    ]


def label_side(panel, x, text, size, avoid, lw=0.0, gap=12.0, taken=()):
    """``(ha, dx)`` for a label over data x ``x`` of ``panel`` that keeps clear of the
    vertical line at data x ``avoid`` (the current theta), of the pixel extents
    ``taken`` by other labels, and inside the panel.

    Centred over its mark if it can be, else beside it, else just past the line (on
    the side that has room): the nearest place to the mark that is clear.
    """
    px = float(panel.to_pixels([x, 0.0])[0])
    line = float(panel.to_pixels([avoid, 0.0])[0])
    left, _, width, _ = panel.rect
    clear = 0.5 * lw + 4.0
    candidates = [
        ("center", 0.0),
        ("left", gap),
        ("right", -gap),
        ("left", max(gap, line + clear + gap - px)),  # all of it right of the line
        ("right", min(-gap, line - clear - gap - px)),  # all of it left of the line
    ]
    free = []
    for ha, dx in candidates:
        x0, x1 = label_extent(panel, x, text, size, ha, dx)
        inside = x0 >= left and x1 <= left + width
        crosses = x0 - clear < line < x1 + clear
        meets = any(x0 < b + gap and a - gap < x1 for a, b in taken)
        if inside and not crosses and not meets:
            toward = (ha == "left") == (line > px)  # on the line's side of the mark
            free.append((abs(dx), toward, ha, dx))
    if not free:
        return "center", 0.0
    *_, ha, dx = min(free, key=lambda c: c[:2])
    return ha, float(dx)


def _as_matrix(M):
    M = np.array(M, dtype=float)
    if M.shape != (2, 2) or not np.isfinite(M).all():
        raise ValueError(f"M must be a finite 2x2 matrix, got {M!r}")
    return M


VERDICTS = {
    "polar": ("symmetric, trace ≥ 0 ✓\nθ = θ*: this is S", ROLE["good"]),
    "polar~": ("✓ θ*, to the slider's step:\nR(θ)ᵀM is S, rounded", ROLE["good"]),
    "half-turn": ("symmetric, but trace < 0:\nhalf a turn off (θ*±180°)", ROLE["bad"]),
    "half-turn~": ("θ*±180°, to the slider's step:\nhalf a turn off (trace < 0)", ROLE["bad"]),
    "degenerate": ("symmetric for every θ\n(degenerate knob)", ROLE["good"]),
    "almost": ("almost: within 2° of θ*", ROLE["good"]),
    "no": ("not symmetric yet", ROLE["bad"]),
}

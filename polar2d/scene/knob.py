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

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np
import numpy.typing as npt

from ..knob import is_degenerate_knob, knob_angle, knob_matrix, knob_residual, knob_verdict
from ..polar import polar
from ..rotation import rotation
from ..shapes import circle
from ..style import ROLE
from .common import (
    ShapeLike,
    factor_items,
    finite_2x2,
    fmt,
    frame_of,
    knob_vector,
    nice_limit,
    shape_reference,
    tick_step,
    wrap_degrees,
)
from .core import Arrow, Dots, Layout, Panel, Path, Rect, Scene, Text
from .labels import column_label_sides, label_extent, label_side, legend, legend_row
from .model import Frame, SceneModel, changed_fields, frozen_array
from .shown import Declared, Dot, Shown, drawn_shape
from .ticks import ticks

if TYPE_CHECKING:
    from ..style import Style

_KnobSceneT = TypeVar("_KnobSceneT", bound="KnobScene")

__all__ = [
    "KnobScene",
    "KnobState",
    "KnobNumbers",
    "knob_verdict",
    "is_degenerate_knob",
    "KNOB_LAYOUT",
    "KnobLayout",
    "label_side",
    "label_extent",
]

_GRID_DEG = np.linspace(-180.0, 180.0, 361)
_CIRCLE = circle(361)
_CURRENT = "● current θ"  # the residual panel's legend


@dataclass(frozen=True, kw_only=True)
class KnobLayout(Layout):
    """Where the knob picture's panels sit (pixels); a panel that is None is left out
    (the deck's scenes show two of the three).

    ``readout`` is the left end and top of the readout lines (None: no readout);
    ``vector`` sizes the circle panel for the knob vector drawn at its length.
    """

    shape: Rect
    residual: Rect | None = None
    circle: Rect | None = None
    readout: tuple[float, float] | None = None
    vector: bool = False
    title_shape: str = "F under M and under R(θ)"
    title_residual: str = "residual r(θ) = (RᵀM)₁₂ − (RᵀM)₂₁"
    title_circle: str = "direction of\n(m11+m22, m21−m12)"


#: panel rectangles (pixels) of the lesson explorer, 1800 x 720
KNOB_LAYOUT = KnobLayout(
    size=(1800, 720),
    shape=(95, 60, 480, 480),
    residual=(720, 60, 600, 480),
    circle=(1450, 80, 260, 260),
    readout=(1350, 420),
)


@dataclass(frozen=True, slots=True, eq=False)
class KnobState:
    """What the knob picture shows: ``M`` at ``theta`` (radians), and what it hides."""

    M: np.ndarray
    theta: float
    show_answer: bool = True
    show_curve: bool = True
    show_vector: bool = False


@dataclass(frozen=True, slots=True, eq=False)
class KnobNumbers:
    """What the maths layer says about a :class:`KnobState` (see :class:`KnobScene`)."""

    v: np.ndarray  # (m11 + m22, m21 - m12): theta* is its direction
    v_norm: float
    u: np.ndarray
    theta_star: float
    degenerate: bool
    residual: float
    A: np.ndarray  # R(theta)^T M, the matrix the student reads
    trace: float
    S: np.ndarray
    verdict: str
    to_step: bool  # a zero reached to the slider's step, not exactly: r is not 0
    ref_scale: float  # F and R(theta) F drawn at this power of ten
    want_half: float  # limits: rounded, changed only when M needs more room
    want_top: float
    want_circ: float


@dataclass(frozen=True, slots=True)
class KnobFit:
    """The axes in force: the half-width of the F's panel, the residual's top, the
    circle panel's half-width (None before the first fit)."""

    half: float | None = None
    top: float | None = None
    circ: float | None = None


class KnobScene(SceneModel[KnobState, KnobNumbers, KnobFit]):
    """The knob picture for matrix ``M`` at angle ``theta`` (radians).

    Parameters
    ----------
    M : array_like, shape (2, 2)
    theta : float
    style : polar2d.style.Style
    layout : KnobLayout
        ``size`` and the rectangles of ``shape``, ``residual`` and ``circle``; a panel
        that is None is left out (the deck's three-panel scenes); ``readout`` (where
        the readout lines start) too.
    show_answer : bool
        Mark ``theta*``; False hides it (an exercise: find the zero first).
    show_curve : bool
        Draw the residual over a full turn; False hides it (how many zeros?).
    show_vector : bool
        Draw the knob vector ``v = [m11 + m22, m21 - m12]`` itself, at its length, in
        the circle panel (a layout with ``vector=True`` sizes the panel for it).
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
    frame : polar2d.scene.model.Frame
        What the picture shows now: its :class:`KnobState` (``frame.state``: ``M``,
        ``theta`` ...) and its :class:`KnobNumbers` (``frame.numbers``: ``theta_star``,
        ``residual``, ``verdict`` ...).
    M, theta, theta_star, residual, degenerate, verdict
    v : ndarray
        The knob vector ``[m11 + m22, m21 - m12]``; ``v_norm`` its length and ``u``
        ``v / |v|`` (``(cos theta*, sin theta*)``; ``(1, 0)`` when ``v = 0``).
    A : ndarray
        ``R(theta)^T M``, what the readouts show, and ``trace`` its trace; ``S`` the
        polar factor of M.
    ref_scale : float
        1, or the power of ten that the F and R(theta) F are drawn at where M F is
        more than 100 times larger or smaller than the F (the panel says so). The
        axes are always M's own units, so a drag of a column tip means what it shows.
    """

    layout: KnobLayout

    def __init__(
        self,
        M: npt.ArrayLike,
        theta: float,
        style: Style,
        layout: KnobLayout = KNOB_LAYOUT,
        show_answer: bool = True,
        shape: ShapeLike | None = None,
        scene: Scene | None = None,
        step: float | None = None,
        show_curve: bool = True,
        show_vector: bool = False,
    ) -> None:
        self._start(style, layout, shape, scene)
        self.step = step  # the theta slider's step (degrees): the verdict follows it
        self.p_shape = self._add("knob_shape", Panel(layout.shape, title=layout.title_shape))
        self.p_res: Panel | None = None
        self.p_circ: Panel | None = None
        if layout.residual is not None:
            self.p_res = self._add(
                "knob_residual",
                Panel(
                    layout.residual,
                    xlim=(-198, 198),
                    title=layout.title_residual,
                    xticks=(-180, -90, 0, 90, 180),
                    tick_format="{:g}°",
                    zero_line=True,
                ),
            )
        if layout.circle is not None:
            self.p_circ = self._add("knob_circle", Panel(layout.circle, title=layout.title_circle))
            self.p_circ.static.append(Path(_CIRCLE, ROLE["ref"], style.lw_ref))
        st = style
        legend(
            self.p_shape,
            [("■ F", ROLE["ref"]), ("■ M F", ROLE["M"]), ("□ R(θ) F", ROLE["rot"])],
            st.label,
            y=-0.1,
        )
        if self.p_res is not None:
            legend(self.p_res, [(_CURRENT, ROLE["rot"])], st.label, y=-0.12)
        first = KnobState(finite_2x2(M), float(theta), bool(show_answer), bool(show_curve),
                          bool(show_vector))  # fmt: skip
        self.commit(self.derive(self._checked(first)))

    # -- state
    def update(
        self: _KnobSceneT,
        M: npt.ArrayLike | None = None,
        theta: float | None = None,
        **flags: bool | None,
    ) -> _KnobSceneT:
        """Move to a new ``M``, ``theta`` (radians) or flags (``show_answer``,
        ``show_curve``, ``show_vector``); None keeps it.

        Everything is computed before anything is kept: when a computation fails
        the scene is as it was.
        """
        return super().update(M=M, theta=theta, **flags)

    def _next(self, old: KnobState | None, changes: dict[str, Any]) -> KnobState:
        assert old is not None  # the first state is made in __init__
        changes = changed_fields(old, changes, "flag")
        if "M" in changes:
            changes["M"] = finite_2x2(changes["M"])
        return self._checked(replace(old, **changes))

    @staticmethod
    def _checked(state: KnobState) -> KnobState:
        """``state`` with its matrix frozen and its theta and flags as float and bools."""
        return replace(
            state,
            M=frozen_array(state.M),
            theta=float(state.theta),
            show_answer=bool(state.show_answer),
            show_curve=bool(state.show_curve),
            show_vector=bool(state.show_vector),
        )

    def set_matrix(self: _KnobSceneT, M: npt.ArrayLike) -> _KnobSceneT:
        return self.update(M=M)

    def set_theta(self: _KnobSceneT, theta: float) -> _KnobSceneT:
        return self.update(theta=theta)

    def set_show_answer(self: _KnobSceneT, on: bool = True) -> _KnobSceneT:
        return self.update(show_answer=on)

    def _numbers(self, s: KnobState, old: Frame | None = None) -> KnobNumbers:
        """The numbers the picture and the readouts show, for ``s.M`` at ``s.theta``."""
        M, theta = s.M, s.theta
        verdict = knob_verdict(M, theta, step=self.step)
        A = knob_matrix(M, theta)
        size, ref, ref_scale = shape_reference(self.shape, M)
        v = knob_vector(M)
        v_norm = float(np.hypot(*v))
        return KnobNumbers(
            v=v,
            v_norm=v_norm,
            u=v / v_norm if v_norm > 0 else np.array([1.0, 0.0]),
            theta_star=float(knob_angle(M)),
            degenerate=bool(is_degenerate_knob(M)),
            residual=float(knob_residual(M, theta)),
            A=A,
            trace=float(np.trace(A)),
            S=polar(M)[1],
            verdict=verdict,
            to_step=verdict in ("polar", "half-turn") and knob_verdict(M, theta) != verdict,
            ref_scale=ref_scale,
            want_half=nice_limit(max(size, ref_scale * ref)),
            want_top=nice_limit(v_norm, step=0.5, minimum=0.5),
            want_circ=nice_limit(v_norm, minimum=1.35) if self.layout.vector else 1.35,
        )

    def _fit_axes(
        self,
        s: KnobState,
        n: KnobNumbers,
        fit: KnobFit | None,
        P: dict[str, Panel],
        hold: bool,
    ) -> KnobFit:
        half, top, circ = (None, None, None) if fit is None else (fit.half, fit.top, fit.circ)
        if n.want_half != half and not (hold and half):
            half = n.want_half
            P["knob_shape"].square(half, step=tick_step(half))
        c = P.get("knob_circle")
        # sized for v only while v is drawn: a hidden v's length is not given away
        want = n.want_circ if s.show_vector else 1.35
        if c is not None and want != circ:
            circ = want
            c.square(circ, step=1.0 if circ < 2.5 else tick_step(circ))
        r = P.get("knob_residual")
        if r is not None and n.want_top != top and not (hold and top):
            top = n.want_top
            r.ylim = (-top, top)
            r.yticks = ticks((-top, top), tick_step(top))  # multiples of the step: 0 is one
        return KnobFit(half, top, circ)

    # -- items
    def _build_live(self, s: KnobState, n: KnobNumbers, fit: KnobFit, P: dict[str, Panel]) -> None:
        st, M = self.style, s.M
        lw = st.lw
        a = P["knob_shape"]
        # the F and R(theta) F at ref_scale: 1 unless M F is far larger or smaller
        a.live[:] = factor_items(self.shape, M, rotation(s.theta), n.ref_scale, "R(θ)F", st)
        # M's columns: where M sends e1 and e2 (drag their tips to change M)
        sides = column_label_sides(a.to_pixels(M.T))
        for j, name in enumerate(("Me₁", "Me₂")):
            tip = M[:, j]
            ha, dx = sides[j]
            a.live.append(Arrow((0, 0), tip, ROLE["M"], 0.7 * lw, head=5 * lw))
            a.live.append(Dots([tip], "white", 1.1 * st.dot, edge=ROLE["M"], lw=0.5 * lw))
            a.live.append(
                Text(tip[0], tip[1], name, ROLE["M"], st.label, ha=ha, va="bottom", offset=(dx, 8))
            )
        r, c = P.get("knob_residual"), P.get("knob_circle")
        if r is not None:
            self._residual_items(r, s, n)
        if self.layout.readout is not None:
            self._readout_items(r or c or a, self.layout.readout, s, n)
        if c is not None:
            self._circle_items(c, s, n)

    def _residual_items(self, r: Panel, s: KnobState, n: KnobNumbers) -> None:
        st, M = self.style, s.M
        lw = st.lw
        deg = wrap_degrees(np.degrees(s.theta))
        star = np.degrees(n.theta_star)
        other = star - 180.0 if star > 0 else star + 180.0
        show = s.show_answer and not n.degenerate
        r.live[:] = []
        if s.show_curve:
            curve = np.column_stack([_GRID_DEG, knob_residual(M, np.radians(_GRID_DEG))])
            r.live.append(Path(curve, "black", 0.8 * lw))
        r.live.append(Path([[deg, r.ylim[0]], [deg, r.ylim[1]]], ROLE["rot"], 0.6 * lw))
        if show:
            r.live.append(Dots([[star, 0.0]], ROLE["star"], 1.2 * st.dot, marker="D"))
            r.live.append(
                Dots(
                    [[other, 0.0]], None, 1.2 * st.dot, marker="D", edge=ROLE["star"], lw=0.6 * lw
                )
            )
            # theta*'s label above the axis, the other zero's below, each beside the
            # current-theta line rather than across it
            taken: list[tuple[float, float]] = []
            for x, label, va, dy in ((star, f"θ* = {star:.1f}°", "bottom", 16),
                                     (other, "θ*±180°", "top", -16)):  # fmt: skip
                ha, dx = label_side(r, x, label, st.label, avoid=deg, lw=0.6 * lw, taken=taken)
                taken.append(label_extent(r, x, label, st.label, ha, dx))
                r.live.append(
                    Text(
                        x, 0, label, ROLE["star"], st.label, ha=ha, va=va, bold=True,
                        offset=(dx, dy),
                    )
                )  # fmt: skip
        if show:  # the legend of theta*'s marks, after the static one, when they are shown
            marks = [("◆ θ* = atan2", ROLE["star"]), ("◇ θ*±180°", ROLE["star"])]
            r.live += legend_row(r, marks, st.label, y=-0.12, after=[_CURRENT], right=1.05)
        r.live.append(Dots([[deg, n.residual]], ROLE["rot"], st.dot))
        if n.degenerate and s.show_curve:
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

    def _readout_items(
        self, host: Panel, at: tuple[float, float], s: KnobState, n: KnobNumbers
    ) -> None:
        """θ, r(θ) and the verdict, from the picture pixel ``at`` (the layout's readout)."""
        st = self.style
        deg = wrap_degrees(np.degrees(s.theta))
        text, color = verdict_text(n)
        x0, y0 = at
        rows = [(f"θ = {deg:.1f}°", "black"), (f"r(θ) = {fmt(n.residual, 3)}", "black")]
        rows += [(line, color) for line in text.split("\n")]
        for k, (line, col) in enumerate(rows):
            fx, fy = frame_of(host, x0, y0 + k * 1.45 * st.readout)
            host.live.append(
                Text(fx, fy, line, col, st.readout, va="top", frame=True, bold=k >= 2)
            )

    def _circle_items(self, c: Panel, s: KnobState, n: KnobNumbers) -> None:
        st = self.style
        lw = st.lw
        show = s.show_answer and not n.degenerate
        c.live[:] = []
        if s.show_vector:  # v itself, at its length: its direction is theta*
            if n.v_norm > 0:
                c.live.append(Arrow((0, 0), n.v, ROLE["M"], 0.8 * lw, head=5 * lw))
                c.live.append(
                    Text(n.v[0], n.v[1], "v", ROLE["M"], st.title, bold=True, va="bottom",
                         offset=(10, 8))
                )  # fmt: skip
            else:
                c.live.append(Dots([[0.0, 0.0]], ROLE["bad"], 1.2 * st.dot))
                c.live.append(
                    Text(0, 0, "v = 0", ROLE["bad"], st.title, bold=True, offset=(20, 20))
                )
        if show:
            # theta* wide and out to the circle, theta narrower and shorter on top: where
            # they point the same way (after Snap; always in the jump explorer) both show
            u = np.array([np.cos(n.theta_star), np.sin(n.theta_star)])
            c.live.append(Arrow((0, 0), u, ROLE["star"], 1.8 * lw, head=6 * lw))
            at = 0.55 * u + 0.4 * np.array([-u[1], u[0]])
            c.live.append(
                Text(
                    at[0],
                    at[1],
                    "θ*",
                    ROLE["star"],
                    st.title,
                    ha="center",
                    bold=True,
                )
            )
        v = np.array([np.cos(s.theta), np.sin(s.theta)])
        c.live.append(Arrow((0, 0), THETA_ARROW * v, ROLE["rot"], lw, head=5 * lw))
        c.live.append(
            Text(1.2 * v[0], 1.2 * v[1], "θ", ROLE["rot"], st.title, ha="center", bold=True)
        )

    @property
    def verdict_text(self) -> tuple[str, str]:
        """``(text, colour)`` of the verdict, as the picture and the readout say it."""
        return verdict_text(self.frame.numbers)

    def shown(self) -> list[Declared]:
        """What the picture shows (:mod:`polar2d.scene.shown`): the F under M and under
        R(theta); in the residual panel theta, r(theta), theta* (when it is shown) and the
        dot at the current theta."""
        s, n = self.frame.state, self.frame.numbers
        out = drawn_shape(self.p_shape, self.shape, s.M, ROLE["M"], 0.35)
        R = n.ref_scale * rotation(s.theta)  # drawn at the F's scale
        out += drawn_shape(self.p_shape, self.shape, R, ROLE["rot"])
        if self.p_res is not None:
            deg = wrap_degrees(np.degrees(s.theta))
            out += [
                Shown(self.p_res, "θ = NUM°", [deg]),
                Shown(self.p_res, "r(θ) = NUM", [n.residual]),
                Dot(self.p_res, (deg, n.residual)),
            ]
            if s.show_answer and not n.degenerate:
                out.append(Shown(self.p_res, "θ* = NUM°", [np.degrees(n.theta_star)]))
        return out

    # -- handles
    def handle_at(self, px: float, py: float, radius: float = 40.0) -> int | None:
        """The column (0 or 1) whose arrow tip is within ``radius`` pixels, or None."""
        tips = self.p_shape.to_pixels(self.frame.state.M.T)
        d = np.hypot(tips[:, 0] - px, tips[:, 1] - py)
        j = int(np.argmin(d))
        return j if d[j] <= radius else None


def verdict_text(n: KnobNumbers) -> tuple[str, str]:
    """``(text, colour)`` of the verdict of :class:`KnobNumbers` ``n``."""
    return VERDICTS[n.verdict + ("~" if n.to_step else "")]


#: the length of the current-theta arrow on the unit circle (theta*'s reaches the circle)
THETA_ARROW = 0.72


VERDICTS = {
    "polar": ("symmetric, trace ≥ 0 ✓\nθ = θ*: this is S", ROLE["good"]),
    "polar~": ("✓ θ*, to the slider's step:\nR(θ)ᵀM is S, rounded", ROLE["good"]),
    "half-turn": ("symmetric, but trace < 0:\nhalf a turn off (θ*±180°)", ROLE["bad"]),
    "half-turn~": ("θ*±180°, to the slider's step:\nhalf a turn off (trace < 0)", ROLE["bad"]),
    "degenerate": ("symmetric for every θ\n(degenerate knob)", ROLE["good"]),
    "almost": ("almost: within 2° of θ*", ROLE["good"]),
    "no": ("not symmetric yet", ROLE["bad"]),
}

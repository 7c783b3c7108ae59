"""Naive lerp against polar interpolation, as a scene.

Four panels: the F under the naive blend ``(1 - t) M0 + t M1``; the F under polar
interpolation (angle on the shorter arc, S blended) with the angle ``theta_t``
drawn as an arc; the area ``det`` of both against t; and the blended stretch
``S_t`` as an ellipse with its principal axes. Where the naive blend collapses the
F (to a point, or onto a line) the scene marks it and says so. A layout without a
panel's key leaves that panel out (the deck shows three at most); the flags
``show_lerp`` and ``show_polar`` hide a method's area (its curve, dot and number)
until it is revealed.
"""

import numpy as np

from ..interpolate import lerp, polar_keys
from ..style import ROLE
from .common import (
    BLEND_TS,
    UNIT_CIRCLE,
    BlendScene,
    collapse_kind,
    collapsed_text,
    det2,
    fmt,
    frame_of,
    nice_limit,
    shape_extent,
    shape_items,
    tick_step,
    titled_panel,
)
from .core import Arrow, Dots, Panel, Path, Text
from .labels import column_label_sides, legend
from .ticks import ticks

__all__ = [
    "InterpScene",
    "INTERP_LAYOUT",
    "collapse_kind",
    "ellipse_items",
    "det_limits",
    "polar_bulge",
]

_TS = BLEND_TS

#: panel rectangles (pixels) of the lesson explorer, 1800 x 720
INTERP_LAYOUT = {
    "size": (1800, 720),
    "lerp": (80, 60, 480, 480),
    "polar": (650, 60, 480, 480),
    "det": (1290, 60, 470, 230),
    "det_legend": -0.3,  # the det panel's legend, below its t axis (a fraction of it)
    "stretch": (1260, 450, 200, 200),
    "readout": (1490, 430),  # left end and top of the readout lines
    "readout_bulge": True,  # two more lines: where the polar area peaks above both ends
}

#: the theta_t arc's radius, as a fraction of the panel's half-width: outside the F
ARC_RADIUS = 0.9


def det_limits(dmin, dmax):
    """``(lo, hi)`` of the area axis for curves between ``dmin`` and ``dmax``.

    The axis shows the curves' own range, so that a bulge of a few per cent (the
    polar area above both ends, lesson 3) fills the panel instead of a line's width;
    it reaches down to 0 when the curves dip more than 40 % of the way to it (a
    collapse, or a naive blend between rotations). Limits are rounded to a step of
    the range's size, so that a small change of an end rarely moves them.

    Examples
    --------
    >>> [float(v) for v in det_limits(1.0, 1.059)]  # the shear's polar bulge
    [1.0, 1.06]
    >>> [float(v) for v in det_limits(0.0, 1.0)]  # half a turn: the naive blend collapses
    [0.0, 1.0]
    >>> [float(v) for v in det_limits(1.0, 1.0)]  # a flat line: a little room around it
    [0.99, 1.01]
    """
    dmin, dmax = float(dmin), float(dmax)
    scale = max(abs(dmin), abs(dmax), 1e-300)
    if dmin > 0 and dmin < 0.6 * dmax or dmax < 0 and dmax > 0.6 * dmin or dmin <= 0 <= dmax:
        dmin, dmax = min(dmin, 0.0), max(dmax, 0.0)
    span = max(dmax - dmin, 0.02 * scale)
    mid = 0.5 * (dmin + dmax)
    dmin, dmax = min(dmin, mid - 0.5 * span), max(dmax, mid + 0.5 * span)
    step = 10.0 ** np.floor(np.log10(span)) / 2.0
    lo, hi = np.floor(dmin / step + 1e-9) * step, np.ceil(dmax / step - 1e-9) * step
    return round(float(lo), 12) + 0.0, round(float(hi), 12) + 0.0


def polar_bulge(ts, dets, tol=1e-3):
    """``(t, det)`` where the polar area rises highest above both ends, or None.

    ``dets`` are the areas at ``ts`` (both ends included); a rise smaller than ``tol``
    times the larger end's size is no bulge.
    """
    d = np.asarray(dets, dtype=float)
    k = int(np.argmax(d))
    top = max(d[0], d[-1])
    if 0 < k < len(d) - 1 and d[k] - top > tol * max(abs(top), 1e-300):
        return float(ts[k]), float(d[k])
    return None


def ellipse_items(S, color, lw, center=(0.0, 0.0)):
    """S as the image of the unit circle, with its eigenvectors scaled by ``|lambda|``.

    An axis with a negative eigenvalue (a flip) is dashed.
    """
    S = np.asarray(S, dtype=float)
    c = np.asarray(center, dtype=float)
    lam, V = np.linalg.eigh(0.5 * (S + S.T))
    items = [Path(UNIT_CIRCLE @ S.T + c, color, lw)]
    for k in range(2):
        v = V[:, k] * abs(lam[k])
        dash = (3 * lw, 2 * lw) if lam[k] < 0 else None
        items.append(Path(np.array([c - v, c + v]), color, 0.8 * lw, dash=dash))
    return items, lam


class InterpScene(BlendScene):
    """The interpolation picture from ``M0`` to ``M1`` at ``t``.

    Attributes
    ----------
    scene : Scene
    M0, M1, t, ghosts
    det_M0, det_M1 : float
        Areas of the ends.
    M_lerp, M_polar : ndarray
        The naive blend and the polar one at t; ``det_lerp``, ``det_polar`` their areas.
    T_t, theta_t, S_t
        The parts at t (:meth:`polar2d.interpolate.PolarKeys.at`): ``M_polar`` is
        ``T_t R(theta_t) S_t``; ``theta_t`` in radians, ``det_S_t`` the area of S_t.
    show_lerp, show_polar : bool
        Draw that method's area against t (curve, dot, readout number).
    collapsed : str or None
        What the naive blend squashes the F to at t ("point", "line" or None).
    """

    def __init__(self, M0, M1, t, style, layout=INTERP_LAYOUT, shape=None, ghosts=False,
                 scene=None, stretch=True, handles=True, show_lerp=True,
                 show_polar=True):  # fmt: skip
        s = self._start(style, layout, shape, scene)
        st = style
        self.p_det = self.p_stretch = None
        self.p_lerp = self._blend_panel(
            "lerp",
            "naive lerp: (1−t) M0 + t M1",
            [("■ lerp F", ROLE["lerp"]), ("- - M0 F, M1 F", ROLE["ref"])],
        )
        self.p_polar = self._blend_panel(
            "polar",
            "polar: angle and S interpolated",
            [("■ polar F", ROLE["polar"]), ("◠ θₜ", ROLE["stretch"])],
        )
        if "det" in layout:
            self.p_det = s.add(
                "det",
                Panel(
                    layout["det"],
                    xlim=(-0.04, 1.04),
                    title=layout.get("title_det", "area: det against t"),
                    xlabel="t",
                    xticks=layout.get("det_ticks", (0, 0.25, 0.5, 0.75, 1)),
                    tick_format="{:g}",
                ),
            )
        if stretch and "stretch" in layout:
            self.p_stretch = s.add("stretch", Panel(layout["stretch"], title="Sₜ"))
        if self.p_det is not None and "det_legend" in layout:
            legend(
                self.p_det,
                [("— lerp", ROLE["lerp"]), ("— polar", ROLE["polar"])],
                st.label,
                y=layout["det_legend"],
            )
        self.show_lerp, self.show_polar = bool(show_lerp), bool(show_polar)
        self.ghosts = bool(ghosts)
        self.handles = bool(handles)  # M1's column arrows, to drag (not in files)
        self.t = float(t)
        self.M0 = self.M1 = None
        self._half = self._dlim = self._shalf = None
        self.update(M0=M0, M1=M1)

    def _blend_panel(self, key, title, entries):
        """The layout's panel ``key`` with its legend ``entries``; None where it has none."""
        if key not in self.layout:
            return None
        panel = titled_panel(self.scene, key, self.layout, key, title)
        legend(panel, entries, self.style.label, y=-0.1)
        return panel

    # -- state (see BlendScene.update: compute first, commit last)
    FLAGS = ("ghosts", "show_lerp", "show_polar")

    @staticmethod
    def _as_end(M):
        M = np.array(M, dtype=float)
        if M.shape not in ((2, 2), (3, 3)) or not np.isfinite(M).all():
            raise ValueError(f"an end must be a finite 2x2 or 3x3 matrix, got {M!r}")
        return M

    def _compute_ends(self, M0, M1):
        keys = polar_keys(M0, M1)  # both ends factored once: every t reads the parts
        lerps, polars = lerp(M0, M1, _TS), keys.matrix(_TS)
        ext = max(shape_extent(self.shape, A) for A in (*lerps[::10], *polars[::10]))
        d_lerp, d_polar = det2(lerps), det2(polars)
        ev = np.abs(np.concatenate([np.linalg.eigvalsh(S) for S in (keys.S0, keys.S1)]))
        return dict(
            keys=keys,
            det_M0=float(det2(M0)),
            det_M1=float(det2(M1)),
            _lerp=lerps,
            _polar=polars,
            bulge=polar_bulge(_TS, det2(polars)),
            _want_half=nice_limit(ext),
            _want_det={
                "lerp": (float(d_lerp.min()), float(d_lerp.max())),
                "polar": (float(d_polar.min()), float(d_polar.max())),
            },
            _want_shalf=nice_limit(float(ev.max()), minimum=1.1),
        )

    def _fit_axes(self):
        if self.hold_limits and self._half is not None:
            return
        half = self._want_half
        if half != self._half:
            self._half = half
            for p in (self.p_lerp, self.p_polar):
                if p is not None:
                    p.square(half, step=tick_step(half))
        self._fit_det()
        if self.p_stretch is not None and self._want_shalf != self._shalf:
            self._shalf = self._want_shalf
            self.p_stretch.square(self._shalf)

    def det_range(self):
        """``(lo, hi)`` that the area axis covers: the ends and the curves shown, rounded
        (:func:`det_limits`). While a curve is hidden the axis also reaches 0, so that
        its limits say nothing of the hidden curve (a question before its reveal)."""
        lows, highs = [self.det_M0, self.det_M1], [self.det_M0, self.det_M1]
        for on, key in ((self.show_lerp, "lerp"), (self.show_polar, "polar")):
            if on:
                lows.append(self._want_det[key][0])
                highs.append(self._want_det[key][1])
            else:
                lows.append(0.0)
                highs.append(0.0)
        return det_limits(min(lows), max(highs))

    def _fit_det(self):
        """The area axis for the curves shown (the flags may have changed)."""
        if self.p_det is None or (self.hold_limits and self._dlim is not None):
            return
        # the curves' own range (lesson 3's bulges show), rounded: a drag rarely moves it
        lo, hi = self.det_range()
        dlim = (lo - 0.12 * (hi - lo), hi + 0.12 * (hi - lo))
        if dlim != self._dlim:
            self._dlim = dlim
            self.p_det.ylim = dlim
            self.p_det.yticks = ticks(dlim, tick_step(0.5 * (hi - lo)))
            self.p_det.zero_line = lo < 0 < hi or lo == 0.0

    # -- items
    def _ends_and_ghosts(self, panel, frames, color):
        panel.live[:] = self.ends_and_ghosts((self.M0, self.M1), frames, color)

    def _build_live(self):
        st = self.style
        lw = st.lw
        a, b, d = self.p_lerp, self.p_polar, self.p_det
        if a is not None:
            self._lerp_items(a)
        if b is not None:
            self._polar_items(b)
        if d is not None:
            self._fit_det()  # a flag may have shown or hidden a curve
            d.live[:] = [Path([[self.t, d.ylim[0]], [self.t, d.ylim[1]]], ROLE["ref"], 0.5 * lw)]
            shown = (
                (self.show_lerp, self._lerp, self.det_lerp, ROLE["lerp"]),
                (self.show_polar, self._polar, self.det_polar, ROLE["polar"]),
            )
            d.live += [
                Path(np.column_stack([_TS, det2(frames)]), color, 0.8 * lw)
                for on, frames, _, color in shown
                if on
            ]
            d.live += [Dots([[self.t, v]], color, st.dot) for on, _, v, color in shown if on]
            if self.bulge is not None and self.show_polar:  # the polar area above both
                tb, db = self.bulge  # ends: a ring, and a line at the higher end's level
                ends = float(max(self.det_M0, self.det_M1))
                d.live.insert(0, Path([[0, ends], [1, ends]], ROLE["ref"], 0.3 * lw, dash=(4, 6)))
                d.live.append(
                    Dots([[tb, db]], None, 0.9 * st.dot, edge=ROLE["polar"], lw=0.4 * lw)
                )
        if self.p_stretch is not None:
            p = self.p_stretch
            items, _ = ellipse_items(self.S_t, ROLE["stretch"], 0.8 * lw)
            p.live[:] = items
        if "readout" in self.layout:
            self._readout_items()

    def _readout_items(self):
        st = self.style

        def area(on, value):
            return fmt(value, 3) if on else "?"

        rows = [
            (f"t = {self.t:.2f}", "black", False),
            (f"lerp det = {area(self.show_lerp, self.det_lerp)}", ROLE["lerp"], True),
            (f"polar det = {area(self.show_polar, self.det_polar)}", ROLE["polar"], True),
            (f"θₜ = {np.degrees(self.theta_t):.1f}°", ROLE["stretch"], True),
            (f"det Sₜ = {fmt(self.det_S_t, 3)}", ROLE["stretch"], True),
        ]
        if self.bulge is not None and self.show_polar and self.layout.get("readout_bulge"):
            tb, db = self.bulge
            rows.append((f"○ polar max {db:.4f}".rstrip("0"), ROLE["polar"], False))
            rows.append((f"    at t = {tb:.2f}", ROLE["polar"], False))
        x0, y0 = self.layout["readout"]
        box = self.p_det or self.p_polar or self.p_lerp
        for k, (text, color, bold) in enumerate(rows[: self.layout.get("readout_rows")]):
            fx, fy = frame_of(box, x0, y0 + k * 1.45 * st.readout)
            box.live.append(Text(fx, fy, text, color, st.readout, va="top", bold=bold, frame=True))

    def _lerp_items(self, a):
        st = self.style
        self._ends_and_ghosts(a, self._lerp, ROLE["lerp"])
        a.live += shape_items(self.shape, self.M_lerp, ROLE["lerp"], st.lw, fill_alpha=0.35)
        if self.collapsed:
            c = np.asarray(self.M_lerp, dtype=float)
            at = c[:2, 2] if c.shape == (3, 3) else np.zeros(2)
            if self.collapsed == "point":
                a.live.append(Dots([at], ROLE["lerp"], 1.3 * st.dot))
            a.live.append(collapsed_text(at[0], at[1], self.collapsed, st))

    def _polar_items(self, b):
        st = self.style
        lw = st.lw
        self._ends_and_ghosts(b, self._polar, ROLE["polar"])
        b.live += shape_items(self.shape, self.M_polar, ROLE["polar"], lw, fill_alpha=0.35)
        # theta_t as an arc from the x axis, around the F (not under it), labelled
        th = self.theta_t
        r = ARC_RADIUS * self._half
        a = np.linspace(0, th, 60)
        arc = r * np.column_stack([np.cos(a), np.sin(a)])
        o = self.M_polar[:2, 2] if np.shape(self.M_polar) == (3, 3) else np.zeros(2)
        b.live.append(Path(np.array([o, o + [r, 0]]), ROLE["stretch"], 0.4 * lw, dash=(8, 6)))
        b.live.append(Path(arc + o, ROLE["stretch"], 0.8 * lw))
        if abs(th) > 1e-9:
            tip = arc[-1] + o
            b.live.append(Dots([tip], ROLE["stretch"], 0.8 * st.dot))
            mid = o + (r - 0.12 * self._half) * np.array([np.cos(0.5 * th), np.sin(0.5 * th)])
            b.live.append(Text(*mid, "θₜ", ROLE["stretch"], st.label, ha="center", bold=True))
        # M1's columns: drag their tips to change the end keyframe
        o1 = self.M1[:2, 2] if self.M1.shape == (3, 3) else np.zeros(2)
        sides = column_label_sides(b.to_pixels(o1 + self.M1[:2, :2].T))
        for j, name in enumerate(("M1e₁", "M1e₂") if self.handles else ()):
            tip = o1 + self.M1[:2, j]
            ha, dx = sides[j]
            b.live.append(Arrow(o1, tip, ROLE["ref"], 0.5 * lw, head=4 * lw))
            b.live.append(Dots([tip], "white", st.dot, edge=ROLE["ref"], lw=0.45 * lw))
            b.live.append(
                Text(*tip, name, ROLE["ref"], st.label, ha=ha, va="bottom", offset=(dx, 6))
            )

    def handle_at(self, px, py, radius=40.0):
        """The column (0 or 1) of M1 whose arrow tip is within ``radius`` pixels, or None."""
        if self.p_polar is None:
            return None
        o1 = self.M1[:2, 2] if self.M1.shape == (3, 3) else np.zeros(2)
        tips = self.p_polar.to_pixels(o1 + self.M1[:2, :2].T)
        d = np.hypot(tips[:, 0] - px, tips[:, 1] - py)
        j = int(np.argmin(d))
        return j if d[j] <= radius else None

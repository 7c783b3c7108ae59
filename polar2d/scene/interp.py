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

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from ..entry import checked_matrix
from ..interpolate import lerp, polar_keys
from ..style import ROLE
from .blend import BlendNumbers, BlendScene
from .common import (
    BLEND_TS,
    UNIT_CIRCLE,
    ShapeLike,
    collapse_kind,
    collapsed_text,
    det2,
    fmt,
    frame_of,
    nice_limit,
    shape_extent,
    shape_items,
    tick_step,
)
from .core import Arrow, Dots, Layout, Panel, Path, Rect, Scene, Text
from .labels import column_label_sides, legend
from .model import frozen_array
from .shown import Declared, Dot, Shown
from .ticks import ticks

if TYPE_CHECKING:
    from ..style import Style

__all__ = [
    "InterpScene",
    "InterpState",
    "InterpNumbers",
    "INTERP_LAYOUT",
    "InterpLayout",
    "collapse_kind",
    "ellipse_items",
    "det_limits",
    "polar_bulge",
]

_TS = BLEND_TS


@dataclass(frozen=True, kw_only=True)
class InterpLayout(Layout):
    """Where the interpolation picture's panels sit (pixels); a panel that is None is
    left out (the deck shows three at most).

    ``det_legend`` puts the area panel's legend below its t axis (a fraction of the
    panel; None: no legend); ``readout`` is the left end and top of the readout lines
    (None: none), ``readout_rows`` how many of them (None: all), ``readout_bulge``
    two more lines: where the polar area peaks above both ends.
    """

    lerp: Rect | None = None
    polar: Rect | None = None
    det: Rect | None = None
    stretch: Rect | None = None
    det_ticks: tuple[float, ...] = (0, 0.25, 0.5, 0.75, 1)
    det_legend: float | None = None
    readout: tuple[float, float] | None = None
    readout_rows: int | None = None
    readout_bulge: bool = False
    title_lerp: str = "naive lerp: (1−t) M0 + t M1"
    title_polar: str = "polar: angle and S interpolated"
    title_det: str = "area: det against t"


#: panel rectangles (pixels) of the lesson explorer, 1800 x 720
INTERP_LAYOUT = InterpLayout(
    size=(1800, 720),
    lerp=(80, 60, 480, 480),
    polar=(650, 60, 480, 480),
    det=(1290, 60, 470, 230),
    det_legend=-0.3,
    stretch=(1260, 450, 200, 200),
    readout=(1490, 430),
    readout_bulge=True,
)

#: the theta_t arc's radius, as a fraction of the panel's half-width: outside the F
ARC_RADIUS = 0.9


def det_limits(dmin: float, dmax: float) -> tuple[float, float]:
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


def polar_bulge(
    ts: npt.ArrayLike, dets: npt.ArrayLike, tol: float = 1e-3
) -> tuple[float, float] | None:
    """``(t, det)`` where the polar area rises highest above both ends, or None.

    ``dets`` are the areas at ``ts`` (both ends included); a rise smaller than ``tol``
    times the larger end's size is no bulge.
    """
    t, d = np.asarray(ts, dtype=float), np.asarray(dets, dtype=float)
    k = int(np.argmax(d))
    top = max(d[0], d[-1])
    if 0 < k < len(d) - 1 and d[k] - top > tol * max(abs(top), 1e-300):
        return float(t[k]), float(d[k])
    return None


def ellipse_items(
    S: npt.ArrayLike, color: str, lw: float, center: npt.ArrayLike = (0.0, 0.0)
) -> tuple[list[Path], np.ndarray]:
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


@dataclass(frozen=True, slots=True, eq=False)
class InterpState:
    """The ends ``M0``, ``M1`` (2x2 or 3x3), ``t`` and what the picture shows or hides."""

    M0: np.ndarray
    M1: np.ndarray
    t: float
    ghosts: bool = False
    show_lerp: bool = True
    show_polar: bool = True


@dataclass(frozen=True, slots=True, eq=False)
class InterpNumbers(BlendNumbers):
    """The blends at t, and what the ends decide: their areas, the frames of both
    blends over t and the area of each frame (``det_curves``: lerp, polar), the polar
    area's bulge, and the limits the axes want."""

    det_M0: float
    det_M1: float
    lerp_frames: np.ndarray
    polar_frames: np.ndarray
    det_curves: tuple[np.ndarray, np.ndarray]
    bulge: tuple[float, float] | None
    want_half: float
    want_det: tuple[tuple[float, float], ...]  # (lo, hi) of each curve: lerp, polar
    want_shalf: float


@dataclass(frozen=True, slots=True)
class InterpFit:
    """The axes in force: the F panels' half-width, the area axis, S_t's half-width."""

    half: float | None = None
    dlim: tuple[float, float] | None = None
    shalf: float | None = None


class InterpScene(BlendScene[InterpState, InterpNumbers, InterpFit]):
    """The interpolation picture from ``M0`` to ``M1`` at ``t``.

    Attributes
    ----------
    scene : Scene
    frame : polar2d.scene.model.Frame
        What the picture shows now: an :class:`InterpState` (``frame.state``) and
        :class:`InterpNumbers` (``frame.numbers``).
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

    Numbers = InterpNumbers
    layout: InterpLayout

    def __init__(
        self,
        M0: npt.ArrayLike,
        M1: npt.ArrayLike,
        t: float,
        style: Style,
        layout: InterpLayout = INTERP_LAYOUT,
        shape: ShapeLike | None = None,
        ghosts: bool = False,
        scene: Scene | None = None,
        stretch: bool = True,
        handles: bool = True,
        show_lerp: bool = True,
        show_polar: bool = True,
    ) -> None:
        self._start(style, layout, shape, scene)
        st = style
        self.p_det: Panel | None = None
        self.p_stretch: Panel | None = None
        self.p_lerp = self._blend_panel(
            "lerp",
            layout.lerp,
            layout.title_lerp,
            [("■ lerp F", ROLE["lerp"]), ("- - M0 F, M1 F", ROLE["ref"])],
        )
        self.p_polar = self._blend_panel(
            "polar",
            layout.polar,
            layout.title_polar,
            [("■ polar F", ROLE["polar"]), ("◠ θₜ", ROLE["stretch"])],
        )
        if layout.det is not None:
            self.p_det = self._add(
                "det",
                Panel(
                    layout.det,
                    xlim=(-0.04, 1.04),
                    title=layout.title_det,
                    xlabel="t",
                    xticks=layout.det_ticks,
                    tick_format="{:g}",
                ),
            )
        if stretch and layout.stretch is not None:
            self.p_stretch = self._add("stretch", Panel(layout.stretch, title="Sₜ"))
        if self.p_det is not None and layout.det_legend is not None:
            legend(
                self.p_det,
                [("— lerp", ROLE["lerp"]), ("— polar", ROLE["polar"])],
                st.label,
                y=layout.det_legend,
            )
        self.handles = bool(handles)  # M1's column arrows, to drag (not in files)
        first = InterpState(
            frozen_array(self._as_end(M0, "M0")),
            frozen_array(self._as_end(M1, "M1")),
            min(max(float(t), 0.0), 1.0),
            bool(ghosts),
            bool(show_lerp),
            bool(show_polar),
        )
        self.commit(self.derive(first))

    def _blend_panel(
        self, key: str, rect: Rect | None, title: str, entries: list[tuple[str, str]]
    ) -> Panel | None:
        """The panel ``key`` at ``rect`` with its legend ``entries``; None where the
        layout has none."""
        if rect is None:
            return None
        panel = self._add(key, Panel(rect, title=title))
        legend(panel, entries, self.style.label, y=-0.1)
        return panel

    @staticmethod
    def _as_end(M: npt.ArrayLike, name: str) -> np.ndarray:
        return checked_matrix(M, name, max_entry=None)  # 2x2, or 3x3 affine

    def _compute_ends(self, M0: np.ndarray, M1: np.ndarray) -> dict[str, Any]:
        keys = polar_keys(M0, M1)  # both ends factored once: every t reads the parts
        lerps, polars = lerp(M0, M1, _TS), keys.matrix(_TS)
        ext = max(shape_extent(self.shape, A) for A in (*lerps[::10], *polars[::10]))
        curves = (det2(lerps), det2(polars))  # the area of every frame, once
        ev = np.abs(np.concatenate([np.linalg.eigvalsh(S) for S in (keys.S0, keys.S1)]))
        return dict(
            keys=keys,
            det_M0=float(det2(M0)),
            det_M1=float(det2(M1)),
            lerp_frames=lerps,
            polar_frames=polars,
            det_curves=curves,
            bulge=polar_bulge(_TS, curves[1]),
            want_half=nice_limit(ext),
            want_det=tuple((float(c.min()), float(c.max())) for c in curves),
            want_shalf=nice_limit(float(ev.max()), minimum=1.1),
        )

    def _fit_axes(
        self,
        s: InterpState,
        n: InterpNumbers,
        fit: InterpFit | None,
        P: dict[str, Panel],
        hold: bool,
    ) -> InterpFit:
        fit = fit or InterpFit()
        if hold and fit.half is not None:
            return fit
        half, dlim, shalf = fit.half, fit.dlim, fit.shalf
        if n.want_half != half:
            half = n.want_half
            for name in ("lerp", "polar"):
                if name in P:
                    P[name].square(half, step=tick_step(half))
        # the curves' own range (lesson 3's bulges show), rounded: a drag rarely moves it
        lo, hi = self.det_range(s, n)
        want = (lo - 0.12 * (hi - lo), hi + 0.12 * (hi - lo))
        d = P.get("det")
        if want != dlim and d is not None:
            dlim = want
            d.ylim = dlim
            d.yticks = ticks(dlim, tick_step(0.5 * (hi - lo)))
            d.zero_line = lo < 0 < hi or lo == 0.0
        if "stretch" in P and n.want_shalf != shalf:
            shalf = n.want_shalf
            P["stretch"].square(shalf)
        return InterpFit(half, dlim, shalf)

    def det_range(
        self, s: InterpState | None = None, n: InterpNumbers | None = None
    ) -> tuple[float, float]:
        """``(lo, hi)`` that the area axis covers for state ``s`` and numbers ``n`` (the
        frame shown, by default): the ends and the curves shown, rounded
        (:func:`det_limits`). While a curve is hidden the axis also reaches 0, so that
        its limits say nothing of the hidden curve (a question before its reveal)."""
        s = self.frame.state if s is None else s
        n = self.frame.numbers if n is None else n
        lows, highs = [n.det_M0, n.det_M1], [n.det_M0, n.det_M1]
        for on, (lo, hi) in zip((s.show_lerp, s.show_polar), n.want_det, strict=True):
            lows.append(lo if on else 0.0)
            highs.append(hi if on else 0.0)
        return det_limits(min(lows), max(highs))

    # -- items
    def _build_live(
        self, s: InterpState, n: InterpNumbers, fit: InterpFit, P: dict[str, Panel]
    ) -> None:
        st = self.style
        lw = st.lw
        a, b, d = P.get("lerp"), P.get("polar"), P.get("det")
        if a is not None:
            self._lerp_items(a, s, n)
        if b is not None:
            self._polar_items(b, s, n, fit)
        if d is not None:
            d.live[:] = [Path([[s.t, d.ylim[0]], [s.t, d.ylim[1]]], ROLE["ref"], 0.5 * lw)]
            shown = (
                (s.show_lerp, n.det_curves[0], n.det_lerp, ROLE["lerp"]),
                (s.show_polar, n.det_curves[1], n.det_polar, ROLE["polar"]),
            )
            d.live += [
                Path(np.column_stack([_TS, curve]), color, 0.8 * lw)
                for on, curve, _, color in shown
                if on
            ]
            d.live += [Dots([[s.t, v]], color, st.dot) for on, _, v, color in shown if on]
            if n.bulge is not None and s.show_polar:  # the polar area above both
                tb, db = n.bulge  # ends: a ring, and a line at the higher end's level
                ends = float(max(n.det_M0, n.det_M1))
                d.live.insert(0, Path([[0, ends], [1, ends]], ROLE["ref"], 0.3 * lw, dash=(4, 6)))
                d.live.append(
                    Dots([[tb, db]], None, 0.9 * st.dot, edge=ROLE["polar"], lw=0.4 * lw)
                )
        if "stretch" in P:
            items, _ = ellipse_items(n.S_t, ROLE["stretch"], 0.8 * lw)
            P["stretch"].live[:] = items
        host = d or b or a
        if self.layout.readout is not None and host is not None:
            self._readout_items(host, self.layout.readout, s, n)

    def _readout_items(
        self, box: Panel, at: tuple[float, float], s: InterpState, n: InterpNumbers
    ) -> None:
        st = self.style

        def area(on: bool, value: float) -> str:
            return fmt(value, 3) if on else "?"

        rows = [
            (f"t = {s.t:.2f}", "black", False),
            (f"lerp det = {area(s.show_lerp, n.det_lerp)}", ROLE["lerp"], True),
            (f"polar det = {area(s.show_polar, n.det_polar)}", ROLE["polar"], True),
            (f"θₜ = {np.degrees(n.theta_t):.1f}°", ROLE["stretch"], True),
            (f"det Sₜ = {fmt(n.det_S_t, 3)}", ROLE["stretch"], True),
        ]
        if n.bulge is not None and s.show_polar and self.layout.readout_bulge:
            tb, db = n.bulge
            rows.append((f"○ polar max {db:.4f}".rstrip("0"), ROLE["polar"], False))
            rows.append((f"    at t = {tb:.2f}", ROLE["polar"], False))
        x0, y0 = at
        for k, (text, color, bold) in enumerate(rows[: self.layout.readout_rows]):
            fx, fy = frame_of(box, x0, y0 + k * 1.45 * st.readout)
            box.live.append(Text(fx, fy, text, color, st.readout, va="top", bold=bold, frame=True))

    def _lerp_items(self, a: Panel, s: InterpState, n: InterpNumbers) -> None:
        st = self.style
        a.live[:] = self.ends_and_ghosts(s, (s.M0, s.M1), n.lerp_frames, ROLE["lerp"])
        a.live += shape_items(self.shape, n.M_lerp, ROLE["lerp"], st.lw, fill_alpha=0.35)
        if n.collapsed:
            c = np.asarray(n.M_lerp, dtype=float)
            at = c[:2, 2] if c.shape == (3, 3) else np.zeros(2)
            if n.collapsed == "point":
                a.live.append(Dots([at], ROLE["lerp"], 1.3 * st.dot))
            a.live.append(collapsed_text(at[0], at[1], n.collapsed, st))

    def _polar_items(self, b: Panel, s: InterpState, n: InterpNumbers, fit: InterpFit) -> None:
        st = self.style
        lw = st.lw
        b.live[:] = self.ends_and_ghosts(s, (s.M0, s.M1), n.polar_frames, ROLE["polar"])
        b.live += shape_items(self.shape, n.M_polar, ROLE["polar"], lw, fill_alpha=0.35)
        # theta_t as an arc from the x axis, around the F (not under it), labelled
        th, half = n.theta_t, fit.half
        assert half is not None  # fitted: the F panels have a half-width
        r = ARC_RADIUS * half
        a = np.linspace(0, th, 60)
        arc = r * np.column_stack([np.cos(a), np.sin(a)])
        o = n.M_polar[:2, 2] if np.shape(n.M_polar) == (3, 3) else np.zeros(2)
        b.live.append(Path(np.array([o, o + [r, 0]]), ROLE["stretch"], 0.4 * lw, dash=(8, 6)))
        b.live.append(Path(arc + o, ROLE["stretch"], 0.8 * lw))
        if abs(th) > 1e-9:
            tip = arc[-1] + o
            b.live.append(Dots([tip], ROLE["stretch"], 0.8 * st.dot))
            mid = o + (r - 0.12 * half) * np.array([np.cos(0.5 * th), np.sin(0.5 * th)])
            b.live.append(Text(mid[0], mid[1], "θₜ", ROLE["stretch"], st.label, ha="center",
                               bold=True))  # fmt: skip
        # M1's columns: drag their tips to change the end keyframe
        M1 = s.M1
        o1 = M1[:2, 2] if M1.shape == (3, 3) else np.zeros(2)
        sides = column_label_sides(b.to_pixels(o1 + M1[:2, :2].T))
        for j, name in enumerate(("M1e₁", "M1e₂") if self.handles else ()):
            tip = o1 + M1[:2, j]
            ha, dx = sides[j]
            b.live.append(Arrow(o1, tip, ROLE["ref"], 0.5 * lw, head=4 * lw))
            b.live.append(Dots([tip], "white", st.dot, edge=ROLE["ref"], lw=0.45 * lw))
            b.live.append(
                Text(tip[0], tip[1], name, ROLE["ref"], st.label, ha=ha, va="bottom",
                     offset=(dx, 6))
            )  # fmt: skip

    def shown(self) -> list[Declared]:
        """What the picture shows (:mod:`polar2d.scene.shown`): both blends' F at t, the
        dots of the areas shown against t, and the readout lines (t, both areas when
        shown, theta_t and det S_t)."""
        s, n = self.frame.state, self.frame.numbers
        out = self.blends_shown(self.p_lerp, self.p_polar)
        shown = ((s.show_lerp, n.det_lerp), (s.show_polar, n.det_polar))
        if self.p_det is not None:
            out += [Dot(self.p_det, (s.t, v)) for on, v in shown if on]
        if self.layout.readout is not None:
            box = self.p_det or self.p_polar or self.p_lerp
            rows = [
                ("t = NUM", s.t),
                ("lerp det = NUM", n.det_lerp if s.show_lerp else None),
                ("polar det = NUM", n.det_polar if s.show_polar else None),
                ("θₜ = NUM°", np.degrees(n.theta_t)),
                ("det Sₜ = NUM", n.det_S_t),
            ][: self.layout.readout_rows]
            out += [Shown(box, text, [v]) for text, v in rows if v is not None]
        return out

    def handle_at(self, px: float, py: float, radius: float = 40.0) -> int | None:
        """The column (0 or 1) of M1 whose arrow tip is within ``radius`` pixels, or None."""
        if self.p_polar is None:
            return None
        M1 = self.frame.state.M1
        o1 = M1[:2, 2] if M1.shape == (3, 3) else np.zeros(2)
        tips = self.p_polar.to_pixels(o1 + M1[:2, :2].T)
        d = np.hypot(tips[:, 0] - px, tips[:, 1] - py)
        j = int(np.argmin(d))
        return j if d[j] <= radius else None

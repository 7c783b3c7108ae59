"""The notes' pipeline, as a scene: decompose T, R, S, interpolate each part, compose.

Three areas: the F under the naive affine blend ``(1 - t) A0 + t A1``; the F under
the TRS pipeline (each keyframe decomposed as ``T R S``, the translation blended
linearly, the angle on the shorter arc, ``S`` entrywise, then composed); and a
readout of the three parts at t with the area (``det``) of both blends.

Both F panels share one fixed square view that covers both ends and every frame in
between, so the F never leaves the picture and the view does not jump while t
moves. The translation path (the straight segment from ``t0`` to ``t1``) is drawn
faintly in both panels, with a dot at ``T_t``: both blends move the origin the same
way; only the linear part differs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from ..affine import decompose_trs
from ..entry import checked_matrix
from ..interpolate import lerp, polar_keys
from ..linalg2 import det2
from ..polar import is_rotation
from ..rotation import rotation
from ..style import ROLE
from . import common
from .blend import BlendNumbers, BlendScene
from .common import ShapeLike, collapsed_text, fmt, nice_limit, shape_items
from .core import Arrow, Dots, Item, Layout, Panel, Path, Rect, Scene, Text
from .interp import ellipse_items
from .labels import legend
from .model import frozen_array
from .shown import Declared, Dot, Shown, entries

if TYPE_CHECKING:
    from ..style import Style

__all__ = ["TRSScene", "TRSState", "TRSNumbers", "TRS_LAYOUT", "TRSLayout"]

_TS = common.BLEND_TS
_CIRCLE = common.UNIT_CIRCLE


@dataclass(frozen=True, kw_only=True)
class TRSLayout(Layout):
    """Where the TRS picture's panels sit (pixels): the two F panels, the readout text
    of the parts, and (None: left out) R(theta_t) on the unit circle and S_t as an
    ellipse. ``legend_short`` leaves the dot at T_t out of the legends (the parts say
    T_t)."""

    lerp: Rect
    trs: Rect
    parts: Rect
    dial: Rect | None = None
    stretch: Rect | None = None
    legend_short: bool = False


#: panel rectangles (pixels) of the lesson explorer, 1800 x 668 (a little lower than the
#: other explorers': with its two keyframes and its table it must fit one screen)
TRS_LAYOUT = TRSLayout(
    size=(1800, 668),
    lerp=(85, 60, 560, 520),
    trs=(735, 60, 560, 520),
    parts=(1385, 60, 400, 330),
    dial=(1395, 450, 170, 170),
    stretch=(1605, 450, 170, 170),
)


@dataclass(frozen=True, slots=True, eq=False)
class TRSState:
    """The keyframes ``A0``, ``A1`` (3x3 affine), ``t`` and what the picture shows."""

    A0: np.ndarray
    A1: np.ndarray
    t: float
    ghosts: bool = False
    show_readoff: bool = False


@dataclass(frozen=True, slots=True, eq=False)
class TRSNumbers(BlendNumbers):
    """The blends at t, and what the keyframes decide (see :class:`TRSScene`)."""

    A: np.ndarray
    R_polar: np.ndarray
    S_polar: np.ndarray
    theta_polar: float
    R_trs: np.ndarray
    scales: np.ndarray
    gram_trs: np.ndarray
    trs_is_rotation: bool
    trs_mirror: bool
    columns_deg: float
    lerp_frames: np.ndarray
    polar_frames: np.ndarray
    angles: tuple[float, float]
    want_shalf: float
    want_circle: float
    want_view: tuple[float, tuple[float, float]]


@dataclass(frozen=True, slots=True)
class TRSFit:
    """The axes in force: the F panels' view (half, centre), S_t's half-width, and the
    power of ten of the unit circle behind S_t."""

    view: tuple[float, tuple[float, float]] | None = None
    shalf: float | None = None
    circle: float | None = None


class TRSScene(BlendScene[TRSState, TRSNumbers, TRSFit]):
    """The TRS pipeline picture from ``A0`` to ``A1`` (3x3 affine) at ``t``.

    Attributes
    ----------
    scene : Scene
    frame : polar2d.scene.model.Frame
        What the picture shows now: a :class:`TRSState` (``frame.state``) and
        :class:`TRSNumbers` (``frame.numbers``).
    A0, A1, t, ghosts
    A : ndarray
        ``A1``, the end matrix that the column-norm read-off is about.
    R_trs, scales : ndarray
        The column-norm read-off of ``A1`` (:func:`polar2d.decompose_trs`);
        ``gram_trs`` is ``R_trs^T R_trs``, ``trs_is_rotation`` whether ``R_trs`` is a
        rotation (:func:`polar2d.is_rotation`: the one verdict, which the table and
        the picture both show) and ``trs_mirror`` whether it mirrors (det < 0).
    R_polar, S_polar : ndarray
        The polar factors of ``A1``'s linear part; ``theta_polar`` the angle of
        ``R_polar`` (radians).
    M_lerp, M_polar : ndarray
        The naive blend and the pipeline at t; ``det_lerp``, ``det_polar`` their areas.
    T_t, theta_t, S_t
        The three parts at t (:meth:`polar2d.interpolate.PolarKeys.at`); ``theta_t``
        in radians.
    collapsed : str or None
        What the naive blend squashes the F to at t ("point", "line" or None).
    columns_deg : float
        The angle between A1's two columns (degrees): 90 when the column read-off
        is a rotation. ``show_readoff`` writes the read-off under the parts.

    A layout without a ``dial`` or a ``stretch`` leaves that panel out; ``scene`` adds the
    panels to a scene of the caller's (the deck's).
    """

    END_NAMES = ("A0", "A1")
    Numbers = TRSNumbers
    layout: TRSLayout

    @staticmethod
    def _as_end(A: npt.ArrayLike, name: str) -> np.ndarray:
        return _affine(A, name)

    def __init__(
        self,
        A0: npt.ArrayLike,
        A1: npt.ArrayLike,
        t: float,
        style: Style,
        layout: TRSLayout = TRS_LAYOUT,
        shape: ShapeLike | None = None,
        ghosts: bool = False,
        scene: Scene | None = None,
        show_readoff: bool = False,
    ) -> None:
        self._start(style, layout, shape, scene)
        st = style
        self.p_lerp = self._add("trs_lerp", Panel(layout.lerp, title="naive: (1−t) A0 + t A1"))
        self.p_trs = self._add("trs_pipeline", Panel(layout.trs, title="TRS: Tₜ · R(θₜ) · Sₜ"))
        x, y, w, h = layout.parts
        self.p_parts = self._add(
            "trs_parts", Panel(layout.parts, xlim=(0, w), ylim=(0, h), frame=False)
        )
        self.p_dial: Panel | None = None
        self.p_S: Panel | None = None
        if layout.dial is not None:
            self.p_dial = self._add("trs_dial", Panel(layout.dial, title="R(θₜ)").square(1.25))
            self.p_dial.static.append(Path(_CIRCLE, ROLE["ref"], style.lw_ref))
        if layout.stretch is not None:
            self.p_S = self._add("trs_stretch", Panel(layout.stretch, title="Sₜ"))
        # (a short legend leaves out the dot at T_t: the parts say T_t)
        tail = [] if layout.legend_short else [("● Tₜ", "black")]
        for panel, name, color in (
            (self.p_lerp, "naive", ROLE["lerp"]),
            (self.p_trs, "TRS", ROLE["polar"]),
        ):
            entries = [(f"■ {name} F", color), ("- - A0 F, A1 F", ROLE["ref"]), *tail]
            legend(panel, entries, st.label, y=-0.09)
        first = TRSState(
            frozen_array(_affine(A0, "A0")),
            frozen_array(_affine(A1, "A1")),
            min(max(float(t), 0.0), 1.0),
            bool(ghosts),
            bool(show_readoff),
        )
        self.commit(self.derive(first))

    def _compute_ends(self, A0: np.ndarray, A1: np.ndarray) -> dict[str, Any]:
        keys = polar_keys(A0, A1)  # both keyframes factored once: every t reads the parts
        R1, S1 = rotation(keys.theta1), keys.S1
        lerps, polars = lerp(A0, A1, _TS), keys.matrix(_TS)
        _, R_trs, scales = decompose_trs(A1)
        # is the read-off a rotation? one verdict, for the table and the picture alike
        c = np.clip(float(R_trs[:, 0] @ R_trs[:, 1]), -1.0, 1.0)
        ev = float(np.abs(np.concatenate([np.linalg.eigvalsh(S) for S in (keys.S0, S1)])).max())
        return dict(
            keys=keys,
            A=A1,
            R_polar=R1,
            S_polar=S1,
            theta_polar=float(keys.theta1),  # the angle of R_polar
            R_trs=R_trs,
            scales=scales,
            gram_trs=R_trs.T @ R_trs,
            trs_is_rotation=bool(is_rotation(R_trs)),
            trs_mirror=bool(det2(R_trs) < 0),
            columns_deg=float(np.degrees(np.arccos(c))),
            lerp_frames=lerps,
            polar_frames=polars,
            angles=(float(keys.theta0), float(keys.theta1)),
            want_shalf=nice_limit(ev, minimum=1.1),
            want_circle=ev,
            want_view=self._view_of(A0, A1, lerps, polars),
        )

    def _view_of(
        self, A0: np.ndarray, A1: np.ndarray, lerps: np.ndarray, polars: np.ndarray
    ) -> tuple[float, tuple[float, float]]:
        """(half, centre): one square view over both ends and every frame between."""
        kind, base = self.shape
        pts = base if isinstance(base, np.ndarray) else np.vstack(base)
        frames = np.concatenate([lerps, polars])
        # every frame's F at once: P L^T + t for each frame's linear part L and shift t
        P = pts @ np.swapaxes(frames[:, :2, :2], -1, -2) + frames[:, None, :2, 2]
        P = np.vstack([P.reshape(-1, 2), [[0.0, 0.0]], A0[:2, 2], A1[:2, 2]])
        center = np.round(0.5 * (P.min(0) + P.max(0)) / 0.25) * 0.25
        dx, dy = np.abs(P - center).max(axis=0)
        _, _, w, h = self.p_lerp.rect
        half = nice_limit(max(dy, dx * h / w) if w >= h else max(dx, dy * w / h), step=0.25)
        return float(half), (float(center[0]), float(center[1]))

    def _fit_axes(
        self, s: TRSState, n: TRSNumbers, fit: TRSFit | None, P: dict[str, Panel], hold: bool
    ) -> TRSFit:
        fit = fit or TRSFit()
        view, shalf, circle = fit.view, fit.shalf, fit.circle
        if n.want_view != view:
            view = half, center = n.want_view
            for name in ("trs_lerp", "trs_pipeline"):
                P[name].square(half, center=center, step=common.tick_step(half))
        S = P.get("trs_stretch")
        if S is not None and n.want_shalf != shalf:
            shalf = n.want_shalf
            S.square(shalf)
        items, k = common.circle_reference(n.want_circle, self.style)
        if S is not None and k != circle:  # the unit circle behind S_t, maybe rescaled
            circle = k
            S.set_static(items)
        return TRSFit(view, shalf, circle)

    # -- items
    def _frame_items(
        self,
        panel: Panel,
        s: TRSState,
        n: TRSNumbers,
        frames: np.ndarray,
        current: np.ndarray,
        color: str,
    ) -> None:
        st = self.style
        items: list[Item] = [
            Path(np.array([s.A0[:2, 2], s.A1[:2, 2]]), "black", 0.5 * st.lw, alpha=0.3)
        ]
        items += self.ends_and_ghosts(s, (s.A0, s.A1), frames, color)
        items += shape_items(self.shape, current, color, st.lw, fill_alpha=0.35)
        items.append(Dots([n.T_t], "black", 0.8 * st.dot))
        panel.live[:] = items

    def _build_live(self, s: TRSState, n: TRSNumbers, fit: TRSFit, P: dict[str, Panel]) -> None:
        st = self.style
        a, b = P["trs_lerp"], P["trs_pipeline"]
        self._frame_items(a, s, n, n.lerp_frames, n.M_lerp, ROLE["lerp"])
        if n.collapsed:
            x, y = n.M_lerp[:2, 2]
            a.live.append(collapsed_text(x, y, n.collapsed, st))
        self._frame_items(b, s, n, n.polar_frames, n.M_polar, ROLE["polar"])
        self._parts_items(P["trs_parts"], s, n)
        if "trs_dial" in P:
            self._dial_items(P["trs_dial"], n)
        if "trs_stretch" in P:
            items, _ = ellipse_items(n.S_t, ROLE["stretch"], 0.7 * st.lw)
            P["trs_stretch"].live[:] = items

    def shown(self) -> list[Declared]:
        """What the picture shows (:mod:`polar2d.scene.shown`): both blends' F at t, the dot
        at T_t, and the parts at t with both areas (and the read-off of A1's columns, when
        it is shown)."""
        p, s, n = self.p_parts, self.frame.state, self.frame.numbers
        out = self.blends_shown(self.p_lerp, self.p_trs) + [Dot(self.p_trs, n.T_t)]
        out += [
            Shown(p, "t = NUM", [s.t]),
            Shown(p, "Tₜ = (NUM, NUM)", n.T_t),
            Shown(p, "θₜ = NUM°", [np.degrees(n.theta_t)]),
            Shown(p, f"Sₜ = {entries(4)}", n.S_t),
            Shown(p, "naive blend NUM", [n.det_lerp]),
            Shown(p, "TRS pipeline NUM", [n.det_polar]),
        ]
        if s.show_readoff:
            out += [
                Shown(p, "NUM° apart", [n.columns_deg]),
                Shown(p, "lengths NUM, NUM", n.scales),
            ]
        return out

    def _dial_items(self, dial: Panel, n: TRSNumbers) -> None:
        """R(theta_t): its direction on the unit circle, the arc from 0, both ends grey."""
        st, th = self.style, n.theta_t
        items: list[Item] = []
        for a in n.angles:
            u = np.array([np.cos(a), np.sin(a)])
            items.append(Path(np.array([[0.0, 0.0], u]), ROLE["ref"], 0.5 * st.lw, dash=(8, 6)))
        arc = np.linspace(0.0, th, 40)
        items.append(Path(0.45 * np.column_stack([np.cos(arc), np.sin(arc)]), ROLE["rot"], 3.0))
        items.append(Arrow((0, 0), (np.cos(th), np.sin(th)), ROLE["rot"], 0.8 * st.lw))
        dial.live[:] = items

    def _parts_items(self, p: Panel, s: TRSState, n: TRSNumbers) -> None:
        st = self.style
        size = st.readout
        u = size / 26.0  # the rows below are spaced for 26 px text: scale them with it
        h = p.rect[3]
        T, S = n.T_t, n.S_t
        items: list[Item] = []

        def line(y: float, text: str, color: str, bold: bool = False) -> None:
            items.append(Text(0, h - u * y, text, color, size, va="middle", bold=bold))

        line(18, f"t = {s.t:.2f}", "black", bold=True)
        line(60, f"Tₜ = ({fmt(T[0])}, {fmt(T[1])})", "black")
        line(100, f"θₜ = {np.degrees(n.theta_t):.1f}°", ROLE["rot"])
        # S_t as a 2x2 matrix: two rows of numbers between brackets
        line(158, "Sₜ =", ROLE["stretch"])
        for i, y in enumerate((140, 176)):
            for j, x in enumerate((200.0, 300.0)):
                items.append(
                    Text(
                        u * x, h - u * y, fmt(S[i, j]), ROLE["stretch"], size, ha="right",
                        va="middle",
                    )
                )  # fmt: skip
        top, bot = h - u * 120, h - u * 196
        for x0, d in ((95.0, 10.0), (312.0, -10.0)):
            x0, d = u * x0, u * d
            pts = np.array([[x0 + d, top], [x0, top], [x0, bot], [x0 + d, bot]])
            items.append(Path(pts, ROLE["stretch"], 2.5 * u))
        line(232, "area (det):", "black")
        line(270, f"naive blend  {fmt(n.det_lerp, 3)}", ROLE["lerp"], bold=True)
        line(308, f"TRS pipeline  {fmt(n.det_polar, 3)}", ROLE["polar"], bold=True)
        if s.show_readoff:  # reading R and the scales off A1's columns
            ok = n.trs_is_rotation  # the table's verdict too
            color = ROLE["good"] if ok else ROLE["bad"]
            line(366, "A1's columns:", "black", bold=True)
            line(404, f"{n.columns_deg:.1f}° apart {'✓' if ok else '✗'}", color, bold=True)
            line(442, f"lengths {fmt(n.scales[0])}, {fmt(n.scales[1])}", "black")
            if ok:
                line(480, "they give R and S", color)
            else:
                line(480, "normalised: a mirror" if n.trs_mirror else "normalised: no rotation",
                     color)  # fmt: skip
        p.live[:] = items


def _affine(A: npt.ArrayLike, name: str = "A") -> np.ndarray:
    """A keyframe as a 3x3 affine matrix (a 2x2 is its linear part), checked."""
    A = np.array(A, dtype=float)
    if A.shape == (2, 2):
        B = np.eye(3)
        B[:2, :2] = A
        A = B
    return checked_matrix(A, name, [(3, 3)], max_entry=None)

"""Skinning, as a scene: one two-bone arm bent by phi, skinned three ways side by side.

Three panels show the arm's skin (a strip of vertices) under the linear, the polar and
the dual blend (:mod:`polar2d.skinning`), with its bones, the rest pose, the elbow's
vertex and the centre its blend turns about; two more show, against phi from 0 to 180
degrees, the area of the elbow (the square of skin around the joint) and the length of
the centreline, both as fractions of the rest pose. The curves can be hidden until
they are revealed (``curves``), and so can the linear blend (``show_linear``: its arm,
its numbers and its curves), while a question asks what it does. A layout may leave out
any of the five panels (the deck's scene shows two arms and one curve): a curve panel
draws the blends whose arms are shown.

The scene is a :class:`~polar2d.scene.model.SceneModel`: its state is a frozen
:class:`SkinState`, and an update builds the next frame from it -- the numbers
(:class:`SkinNumbers`, every maths call), then the items in drafts of the panels --
before it shows any of it: a failure leaves the scene as it was.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np
import numpy.typing as npt

from ..arm import arm_strip, elbow_bones, falloff_weights, polyline_length, strip_area
from ..linalg2 import det2, singular_kind
from ..rigid import centre_of_rotation
from ..skinning import blend_dual, blend_linear, blend_polar
from ..style import ROLE
from .common import fmt, frame_of
from .core import Dots, Item, Layout, Panel, Path, Poly, Rect, Scene, Text
from .labels import legend, legend_row
from .model import Frame, SceneModel, changed_fields
from .shown import Declared, Dot, Drawn, Shown

if TYPE_CHECKING:
    from ..style import Style

_SkinSceneT = TypeVar("_SkinSceneT", bound="SkinScene")

__all__ = ["SKIN_LAYOUT", "BLENDS", "SkinNumbers", "SkinScene", "SkinState", "ORIGINS"]
__all__ += ["SkinLayout"]

#: the blends, their colours and their panels' titles, in the order they are drawn
BLENDS = {
    "linear": (ROLE["lerp"], "linear blend"),
    "polar": (ROLE["polar"], "polar blend"),
    "dual": (ROLE["dual"], "dual blend"),
}
#: where the polar blend's angles are blended about: name -> point
ORIGINS = {"shoulder": (0.0, 0.0), "elbow": (1.0, 0.0)}
#: the arm: 2 long (the elbow at (1, 0)), 0.4 thick
LENGTH, THICKNESS = 2.0, 0.4
JOINT = np.array([LENGTH / 2, 0.0])
WIDTH_RANGE = (0.0, 2.0)
#: the bends the curves are drawn at (degrees)
CURVE_DEG = np.arange(0.0, 181.0, 2.0)


@dataclass(frozen=True, kw_only=True)
class SkinLayout(Layout):
    """Where the skinning picture's panels sit (pixels): an arm panel for each blend
    and the two curves' panels (None: left out); ``text`` is the picture's y of the
    first line of the numbers under each arm, ``legend`` that of the marks' legend
    (None: no legend)."""

    linear: Rect | None = None
    polar: Rect | None = None
    dual: Rect | None = None
    area: Rect | None = None
    length: Rect | None = None
    text: float = 445
    legend: float | None = None
    #: the numbers under each arm, in order: of "det", "area", "length", "moved"
    readouts: tuple[str, ...] = ("det", "area", "length", "moved")
    title_area: str = "area of the elbow ÷ rest"
    title_length: str = "centreline length ÷ rest"
    #: the ticks of the curves' axis of phi (degrees)
    phi_ticks: tuple[float, ...] = (0, 45, 90, 135, 180)
    #: what a curve panel says while its curves are hidden
    hidden_curves: str = "? tick “curves” to show"
    #: what an arm panel shows, ``(centre x, centre y, half)`` in data units, ``half``
    #: that of the panel's shorter side (None: the whole arm straight or bent, a margin
    #: round it); a closer view cuts the straight forearm off at the panel's edge
    arm_view: tuple[float, float, float] | None = None

    def arm(self, name: str) -> Rect | None:
        """The rectangle of the arm panel of blend ``name`` ("linear", "polar", "dual")."""
        return {"linear": self.linear, "polar": self.polar, "dual": self.dual}[name]


#: panel rectangles (pixels) of the explorer, 1800 x 660
SKIN_LAYOUT = SkinLayout(
    size=(1800, 660),
    linear=(64, 60, 360, 330),
    polar=(480, 60, 360, 330),
    dual=(900, 60, 360, 330),
    area=(1370, 60, 390, 170),
    length=(1370, 330, 390, 170),
    text=445,
    legend=622,
)

_STRIP = arm_strip(LENGTH, THICKNESS, columns=81, rows=5)
_ROWS, _COLS = _STRIP.shape[:2]
_MID, _ELBOW = _ROWS // 2, _COLS // 2  # the centreline, and the column at the joint
_POINTS = _STRIP.reshape(-1, 2)
#: the columns of the elbow: within half the arm's thickness of the joint
_BAND = np.abs(_STRIP[0, :, 0] - JOINT[0]) <= THICKNESS / 2 + 1e-12
_REST_AREA = float(strip_area(_STRIP[:, _BAND]))
_RUNGS = range(0, _COLS, 8)
#: where a label over the elbow sits (data y): above the skin of the arm folded flat
_ABOVE = THICKNESS / 2 + 0.05


#: the numbers under an arm: key -> (what it says before the number, its decimals), and
#: the field of :class:`SkinNumbers` that holds it
_READOUTS = {
    "det": ("elbow det = ", 3),
    "area": ("elbow area = ", 3),
    "length": ("length = ", 3),
    "moved": ("elbow moved ", 2),
}
_NUMBER_OF = {"det": "det_elbow", "area": "area", "length": "length", "moved": "moved"}


@dataclass(frozen=True, slots=True, eq=False)
class SkinState:
    """What the picture shows: the bend, the falloff, the polar origin, the curves.

    Attributes
    ----------
    phi : float
        The bend in radians, 0 (straight) to pi (folded).
    width : float
        The width of the weights' falloff across the joint (0 to 2: the whole arm).
    origin : str
        Where the polar blend's angles are blended about: "shoulder" or "elbow".
    curves : bool
        Show the curves against phi (False: hidden until revealed).
    numbers : bool
        Show the numbers under the arms and the collapse's label (False: "?", while a
        question about them is asked).
    show_linear : bool
        Show the linear blend: its skin, its numbers, the collapse's label and its
        curves (False: its panel keeps the bones and says "?").
    """

    phi: float = np.pi / 2
    width: float = 0.8
    origin: str = "shoulder"
    curves: bool = True
    numbers: bool = True
    show_linear: bool = True

    def checked(self) -> SkinState:
        """This state with its numbers as floats in range, or a ValueError that says why."""
        phi, width = float(self.phi), float(self.width)
        if not (np.isfinite(phi) and np.isfinite(width)):
            raise ValueError(f"phi and width must be finite numbers, got {phi} and {width}")
        if self.origin not in ORIGINS:
            raise ValueError(f"origin must be one of {list(ORIGINS)}, got {self.origin!r}")
        lo, hi = WIDTH_RANGE
        return replace(
            self,
            phi=min(max(phi, 0.0), np.pi),
            width=min(max(width, lo), hi),
            curves=bool(self.curves),
            numbers=bool(self.numbers),
            show_linear=bool(self.show_linear),
        )


@dataclass(frozen=True, slots=True, eq=False)
class SkinNumbers:
    """Every number the picture and the readouts show, for one state.

    The dicts are keyed by blend ("linear", "polar", "dual").

    Attributes
    ----------
    weights : ndarray, shape (n, 2)
        The vertices' weights (upper arm, forearm).
    hand : ndarray, shape (2,)
        The tip of the forearm.
    skin : dict of ndarray, shape (rows, columns, 2)
        The posed strip.
    det_elbow : dict of float
        det of the blended transform at the elbow vertex (weights 1/2, 1/2).
    area : dict of float
        The elbow's area (the skin within half the thickness of the joint) over its
        area at rest.
    length : dict of float
        The centreline's length over its length at rest.
    moved : dict of float
        How far the elbow vertex is from the joint (both bones keep the joint).
    centre : dict of ndarray or None
        The centre of the elbow vertex's turn (polar and dual; None when straight).
    collapsed : bool
        The linear blend squashes the elbow to a point (at 180 degrees).
    curve_area, curve_length : dict of ndarray, shape (len(CURVE_DEG),)
        The area and the length at each bend of :data:`CURVE_DEG`.
    """

    weights: np.ndarray
    hand: np.ndarray
    skin: dict[str, np.ndarray]
    det_elbow: dict[str, float]
    area: dict[str, float]
    length: dict[str, float]
    moved: dict[str, float]
    centre: dict[str, np.ndarray | None]
    collapsed: bool
    curve_area: Mapping[str, np.ndarray]
    curve_length: Mapping[str, np.ndarray]


def blends(weights: npt.ArrayLike, bones: np.ndarray, origin: str) -> dict[str, np.ndarray]:
    """``{blend: transforms (..., n, 3, 3)}`` of the three blends of ``bones``."""
    return {
        "linear": blend_linear(weights, bones),
        "polar": blend_polar(weights, bones, origin=ORIGINS[origin]),
        "dual": blend_dual(weights, bones),
    }


def posed(M: np.ndarray) -> np.ndarray:
    """The strip moved by per-vertex transforms ``M (..., n, 3, 3)``: (..., rows, cols, 2)."""
    P = (M[..., :2, :2] @ _POINTS[..., None])[..., 0] + M[..., :2, 2]
    return P.reshape(P.shape[:-2] + (_ROWS, _COLS, 2))


def measures(skin: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(area, length)`` of posed strips ``(..., rows, cols, 2)``, as fractions of rest."""
    area = strip_area(skin[..., _BAND, :]) / _REST_AREA
    length = polyline_length(skin[..., _MID, :, :]) / LENGTH
    return area, length


def skin_numbers(state: SkinState, before: SkinNumbers | None = None) -> SkinNumbers:
    """The :class:`SkinNumbers` of a checked ``state`` (``before``: the numbers of a
    state with the same width and origin, whose curves are kept)."""
    weights = falloff_weights(_POINTS[:, 0], JOINT[0], state.width)
    bones = elbow_bones(state.phi, JOINT)
    M = blends(weights, bones, state.origin)
    half = np.array([[0.5, 0.5]])
    at_elbow = blends(half, bones, state.origin)
    skin: dict[str, np.ndarray] = {}
    det_elbow: dict[str, float] = {}
    area: dict[str, float] = {}
    length: dict[str, float] = {}
    moved: dict[str, float] = {}
    centre: dict[str, np.ndarray | None] = {}
    for name, Mi in M.items():
        skin[name] = posed(Mi)
        a, ln = measures(skin[name])
        area[name], length[name] = float(a), float(ln)
        E = at_elbow[name][0]
        det_elbow[name] = float(det2(E[:2, :2]))
        moved[name] = float(np.hypot(*(skin[name][_MID, _ELBOW] - JOINT)))
        turns = name != "linear" and state.phi > 0
        centre[name] = centre_of_rotation(E) if turns else None
    curve_area: Mapping[str, np.ndarray]
    curve_length: Mapping[str, np.ndarray]
    if before is None:
        many = blends(weights, elbow_bones(np.radians(CURVE_DEG), JOINT), state.origin)
        curves = {name: measures(posed(Mi)) for name, Mi in many.items()}
        curve_area = {name: c[0] for name, c in curves.items()}
        curve_length = {name: c[1] for name, c in curves.items()}
    else:
        curve_area, curve_length = before.curve_area, before.curve_length
    L = at_elbow["linear"][0, :2, :2]
    return SkinNumbers(
        weights=weights,
        hand=bones[1, :2, :2] @ (JOINT + [1.0, 0.0]) + bones[1, :2, 2],
        skin=skin,
        det_elbow=det_elbow,
        area=area,
        length=length,
        moved=moved,
        centre=centre,
        collapsed=bool(singular_kind(L, size=THICKNESS) == "zero"),
        curve_area=curve_area,
        curve_length=curve_length,
    )


def _label_x(p: Panel) -> float:
    """Where a label over the elbow is centred (data x): over the joint, or nearer the
    panel's middle when the joint is right of it (a close view), to stay in the panel."""
    return min(float(JOINT[0]), 0.5 * (p.xlim[0] + p.xlim[1]))


class SkinScene(SceneModel[SkinState, SkinNumbers, None]):
    """The arm skinned three ways at the bend ``phi``, and the curves against phi.

    Attributes
    ----------
    scene : Scene
    frame : polar2d.scene.model.Frame
        What the picture shows now: a :class:`SkinState` (``frame.state``) and
        :class:`SkinNumbers` (``frame.numbers``).
    s : SkinState
        What is shown (``state()`` is it as a dict).
    n : SkinNumbers
        Its numbers, derived from ``s`` by the maths layer.
    panels : dict
        ``{blend: Panel}`` of the three arms; ``p_area`` and ``p_length`` the curves.
    """

    layout: SkinLayout

    def __init__(
        self,
        style: Style,
        layout: SkinLayout = SKIN_LAYOUT,
        scene: Scene | None = None,
        **state: Any,
    ) -> None:
        self._start(style, layout, None, scene)
        self.panels: dict[str, Panel] = {}
        for name, (_, title) in BLENDS.items():
            rect = layout.arm(name)
            if rect is not None:
                self.panels[name] = self._arm_panel(name, rect, title)
        self.p_area = self._curve_panel("area", layout.area, layout.title_area, (-0.05, 1.12))
        self.p_length = self._curve_panel("length", layout.length, layout.title_length, (0.9, 2.1))
        last = self.p_length if self.p_length is not None else self.p_area
        if last is not None:  # under the last curve panel: the blends it draws
            entries = [(f"— {name}", BLENDS[name][0]) for name in self.curve_blends]
            below = 1.7 * (style.tick + style.label)  # under the ticks and the axis label
            legend(last, entries, style.label, y=-below / last.rect[3])
        if layout.legend is not None:
            self._picture_legend(layout.legend)
        first = self._next(SkinState(), state)
        self.commit(self.derive(first))

    @property
    def s(self) -> SkinState:
        """The state shown now."""
        return self.frame.state

    @property
    def n(self) -> SkinNumbers:
        """The numbers of the state shown now."""
        return self.frame.numbers

    @property
    def curve_blends(self) -> list[str]:
        """The blends the curve panels draw: those whose arms are shown."""
        return list(self.panels)

    # -- the panels
    def _arm_panel(self, name: str, rect: Rect, title: str) -> Panel:
        p = self._add(f"skin_{name}", Panel(rect, title=title))
        x, y, w, h = p.rect
        view = self.layout.arm_view
        if view is None:  # the arm and a margin across, equal scale
            view = (LENGTH / 2, 0.5, 0.5 * (LENGTH + 0.7) * h / w)
        p.square(view[2], center=view[:2], step=0.5)
        rest = np.concatenate([_STRIP[0], _STRIP[-1, ::-1]])
        p.static.append(Poly(rest, edge=ROLE["ref"], lw=self.style.lw_ref, dash=(10, 8)))
        return p

    def _curve_panel(
        self, key: str, rect: Rect | None, title: str, ylim: tuple[float, float]
    ) -> Panel | None:
        if rect is None:
            return None
        p = self._add(
            f"skin_{key}",
            Panel(
                rect,
                xlim=(-6.0, 186.0),
                ylim=ylim,
                title=title,
                xlabel="φ (degrees)",
                xticks=self.layout.phi_ticks,
                yticks=(0, 0.5, 1) if key == "area" else (1, 1.5, 2),
            ),
        )
        p.static.append(Path([[-6.0, 1.0], [186.0, 1.0]], ROLE["ref"], 0.3 * self.style.lw,
                             dash=(4, 6)))  # fmt: skip
        return p

    def _picture_legend(self, at: float) -> None:
        """One row under the arms, at the picture's y ``at``: what the marks are."""
        first = next(iter(self.panels.values()), None)
        if first is None:
            return
        st = self.style
        y = frame_of(first, first.rect[0], at)[1]
        first.static += legend_row(
            first,
            [
                ("- - rest pose", ROLE["ref"]),
                ("— bones", ROLE["ink"]),
                ("┃ across the elbow", ROLE["text"]),
                ("● its middle", ROLE["text"]),
                ("◇ the centre it turns about", ROLE["text"]),
                ("○ the hand", ROLE["ref"]),
            ],
            st.label,
            y=y,
        )

    # -- state (replace, then derive; the frame is shown by commit)
    def update(self: _SkinSceneT, **changes: Any) -> _SkinSceneT:
        """Move to new ``phi``, ``width``, ``origin``, ``curves`` or ``numbers``; None
        keeps a value. All or nothing."""
        return super().update(**changes)

    def _next(self, old: SkinState | None, changes: dict[str, Any]) -> SkinState:
        old = SkinState() if old is None else old
        return replace(old, **changed_fields(old, changes, "state")).checked()

    def _numbers(self, s: SkinState, old: Frame | None = None) -> SkinNumbers:
        # the curves depend on the width and the origin alone: kept while they stay
        same = old is not None and (s.width, s.origin) == (old.state.width, old.state.origin)
        return skin_numbers(s, before=old.numbers if old is not None and same else None)

    def _fit_axes(
        self, s: SkinState, n: SkinNumbers, fit: None, P: dict[str, Panel], hold: bool
    ) -> None:
        return None  # the axes are fixed: the arm's reach, fractions of the rest pose

    def _build_live(self, s: SkinState, n: SkinNumbers, fit: None, P: dict[str, Panel]) -> None:
        for name in self.panels:
            arm = P[f"skin_{name}"]
            arm.live[:] = self._arm_items(name, arm, s, n)
        deg = float(np.degrees(s.phi))
        for key, values, now in (("area", n.curve_area, n.area),
                                 ("length", n.curve_length, n.length)):  # fmt: skip
            d = P.get(f"skin_{key}")
            if d is not None:
                d.live[:] = self._curve_items(d, values, now, deg, s)

    def set_phi(self: _SkinSceneT, phi: float) -> _SkinSceneT:
        return self.update(phi=phi)

    # -- items
    def _arm_items(self, name: str, p: Panel, s: SkinState, n: SkinNumbers) -> list[Item]:
        if name == "linear" and not s.show_linear:
            return self._hidden_arm_items(p, n)
        st = self.style
        color = BLENDS[name][0]
        P = n.skin[name]
        # each bone's half of the skin filled apart: where the arm folds over, darker
        items: list[Item] = []
        for half in (P[:, : _ELBOW + 1], P[:, _ELBOW:]):
            ring = np.concatenate([half[0], half[-1, ::-1]])
            items.append(Poly(ring, face=color, alpha=0.25))
        outline = np.concatenate([P[0], P[-1, ::-1]])
        items.append(Poly(outline, edge=color, lw=0.6 * st.lw))
        band = P[:, _BAND]  # the elbow, whose area the curves show
        ring = np.concatenate([band[0], band[-1, ::-1]])
        items.append(Poly(ring, edge=ROLE["ink"], lw=0.3 * st.lw, dash=(5, 4)))
        items += [Path(P[:, j], color, 0.3 * st.lw) for j in _RUNGS]
        items.append(Path(P[_MID], ROLE["ink"], 0.35 * st.lw, dash=(6, 5)))
        items += self._bone_items(n)
        # across the elbow: the column of vertices at the joint (a point when collapsed)
        items.append(Path(P[:, _ELBOW], ROLE["text"], 0.8 * st.lw))
        c = n.centre[name]
        if c is not None:  # under the vertex's dot, which may sit on it
            items.append(Dots([c], None, 1.1 * st.dot, marker="D", edge=ROLE["text"], lw=2.5))
        items.append(Dots([P[_MID, _ELBOW]], ROLE["text"], 0.75 * st.dot))
        if name == "polar":  # where its angles are blended about: a cross, named below
            o = np.array(ORIGINS[s.origin])
            r = 0.16
            items.append(Path([o - [r, 0], o + [r, 0]], ROLE["polar"], 0.6 * st.lw))
            items.append(Path([o - [0, r], o + [0, r]], ROLE["polar"], 0.6 * st.lw))
            items.append(Text(o[0] - 0.1, -THICKNESS / 2 - 0.1, f"+ origin: {s.origin}",
                              ROLE["text"], st.tick, ha="left", va="top"))  # fmt: skip
        if name == "linear" and n.collapsed and s.numbers:
            items.append(Text(_label_x(p), _ABOVE, "collapsed to a point", ROLE["lerp"],
                              st.readout, ha="center", va="bottom", bold=True))  # fmt: skip

        return items + self._readout_items(p, name, n if s.numbers else None)

    def _hidden_arm_items(self, p: Panel, n: SkinNumbers) -> list[Item]:
        """The linear blend's panel while it is hidden: the bones, and "?"."""
        st = self.style
        items = self._bone_items(n)
        # right of the elbow and above it: clear of the bones at the bends the deck asks
        items.append(Text(JOINT[0] + 1.5 * _ABOVE, 2 * _ABOVE, "?", ROLE["lerp"],
                          2 * st.readout, ha="left", va="bottom", bold=True))  # fmt: skip
        return items + self._readout_items(p, "linear", None)

    def _readout_items(self, p: Panel, name: str, n: SkinNumbers | None) -> list[Item]:
        """The numbers under the arm of blend ``name`` (None: each a "?")."""
        st = self.style
        items: list[Item] = []
        x0, color = p.rect[0], BLENDS[name][0]
        for k, key in enumerate(self.layout.readouts):
            label, digits = _READOUTS[key]
            value = "?" if n is None else fmt(getattr(n, _NUMBER_OF[key])[name], digits)
            fx, fy = frame_of(p, x0, self.layout.text + k * 1.4 * st.readout)
            items.append(Text(fx, fy, label + value, color if k == 0 else ROLE["text"],
                              st.readout, va="top", bold=k == 0, frame=True))  # fmt: skip
        return items

    def _bone_items(self, n: SkinNumbers) -> list[Item]:
        """The bones: the upper arm still, the forearm turned about the elbow."""
        st = self.style
        return [
            Path(np.array([[0.0, 0.0], JOINT, n.hand]), ROLE["ink"], 0.9 * st.lw),
            Dots(np.array([[0.0, 0.0], JOINT]), "white", 0.7 * st.dot, edge=ROLE["ink"], lw=2.5),
            Dots([n.hand], "white", st.dot, edge=ROLE["ref"], lw=3.0),
        ]

    def _curve_items(
        self,
        p: Panel,
        values: Mapping[str, np.ndarray],
        now: Mapping[str, float],
        deg: float,
        s: SkinState,
    ) -> list[Item]:
        st = self.style
        lo, hi = p.ylim
        items: list[Item] = [Path([[deg, lo], [deg, hi]], ROLE["ref"], 0.5 * st.lw)]
        if not s.curves:
            items.append(Text(0.5, 0.5, self.layout.hidden_curves, ROLE["ink"], st.label,
                              ha="center", frame=True))  # fmt: skip
            return items
        drawn = [b for b in self.curve_blends if s.show_linear or b != "linear"]
        for name in drawn:
            items.append(Path(np.column_stack([CURVE_DEG, values[name]]), BLENDS[name][0],
                              0.7 * st.lw))  # fmt: skip
        for name in drawn:
            items.append(Dots([[deg, now[name]]], BLENDS[name][0], 0.8 * st.dot))
        return items

    def shown(self) -> list[Declared]:
        """What the picture shows (:mod:`polar2d.scene.shown`): each blend's skin outlined,
        its numbers under it (when they are shown), its dots on the curves (when shown)."""
        s, n = self.s, self.n
        deg = float(np.degrees(s.phi))
        out: list[Declared] = []
        for name, p in self.panels.items():
            P = n.skin[name]
            out.append(Drawn(p, BLENDS[name][0], np.concatenate([P[0], P[-1, ::-1]])))
            if s.numbers:
                numbers = [n.det_elbow[name], n.area[name], n.length[name], n.moved[name]]
                text = "elbow det = NUM elbow area = NUM length = NUM elbow moved NUM"
                out.append(Shown(p, text, numbers))
            for curve, now in ((self.p_area, n.area), (self.p_length, n.length)):
                if s.curves and curve is not None:
                    out.append(Dot(curve, (deg, now[name])))
        return out

    # -- the drag
    def hand_at(self, px: float, py: float, radius: float = 40.0) -> Panel | None:
        """The arm panel whose hand is within ``radius`` picture pixels, or None."""
        for p in self.panels.values():
            hx, hy = p.to_pixels(self.n.hand)
            if np.hypot(hx - px, hy - py) <= radius:
                return p
        return None

    @staticmethod
    def phi_towards(point: npt.ArrayLike) -> float:
        """The bend that points the forearm at ``point`` (data), in [0, pi]: an elbow
        bends one way, so a point below the arm gives the nearer of straight and folded."""
        v = np.asarray(point, dtype=float) - JOINT
        a = float(np.arctan2(v[1], v[0]))
        if a < 0:
            a = 0.0 if a > -np.pi / 2 else np.pi
        return a

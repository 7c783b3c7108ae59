"""What lesson 7's 3D view shows, as data: the block F under two interpolations.

Numpy only; no drawing here. :class:`Interp3DScene` keeps a
:class:`polar2d.scene.core.Scene` -- the same kind of scene the 2D apps and the
exports paint -- with two panels, naive lerp and polar, whose data coordinates are
the camera's picture plane. Each update makes the frame in three steps:

1. each face of the F is moved by ``M_t`` and seen by a fixed camera (a gentle
   perspective from the front, a little from the right and above);
2. faces turned away from the camera are dropped, the rest sorted back to front
   (the painter's algorithm: a nearer face is painted over a farther one);
3. each face is shaded by how squarely it faces a fixed light.

The faces and the determinants are *live* items; the titles, the dashed start and end
outlines and the rotation axis are *static*: painted once, as the picture behind.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, TypeVar, Union

import numpy as np
import numpy.typing as npt

import polar2d as p2

from ..entry import checked_matrix
from ..linalg2 import is_singular
from ..presets import PRESETS_3D
from ..shapes3d import Solid, block_f
from ..style import NOTEBOOK, ROLE
from .core import Item, Layout, Panel, Path, Poly, Rect, Scene, Text
from .model import Frame, SceneModel, frozen_array
from .shown import Declared, Shown

if TYPE_CHECKING:
    from ..style import Style

_Interp3DSceneT = TypeVar("_Interp3DSceneT", bound="Interp3DScene")

__all__ = ["PRESETS_3D", "WIDTH", "HEIGHT", "AZIMUTH", "ELEVATION", "LAYOUT_3D"]
__all__ += ["Layout3D", "TextSizes3D"]
__all__ += ["Interp3DScene", "Solid3DState", "Solid3DNumbers", "build_scene", "view_rotation"]

WIDTH, HEIGHT = 1600, 700  # picture pixels; CSS scales the canvas to the page width
_SCALE = 150.0  # pixels per unit in the picture plane
_CENTRE_Y = 375.0  # pixel row of the origin
_CAMERA_DISTANCE = 9.0  # units from the origin: a gentle perspective
_LIGHT = np.array([-0.35, 0.45, 0.82]) / np.linalg.norm([-0.35, 0.45, 0.82])  # view frame


AZIMUTH, ELEVATION = -28.0, 18.0
#: how far the view may tip over the top or under the bottom (degrees)
MAX_ELEVATION = 85.0


def view_rotation(azimuth: float = AZIMUTH, elevation: float = ELEVATION) -> np.ndarray:
    """World to camera: turn about the vertical axis, then tip the top towards us.

    A larger ``azimuth`` turns the object's front to the right, a larger
    ``elevation`` tips its top towards the camera (both in degrees).

    Examples
    --------
    >>> R = view_rotation(90.0, 0.0)  # a quarter turn: the side faces the camera
    >>> (R @ [1.0, 0.0, 0.0]).round(12) + 0.0
    array([ 0.,  0., -1.])
    """
    a, e = np.radians(azimuth), np.radians(elevation)
    Ry = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    Rx = np.array([[1, 0, 0], [0, np.cos(e), -np.sin(e)], [0, np.sin(e), np.cos(e)]])
    return Rx @ Ry


_VIEW = view_rotation()


def _view_angles(azimuth: float, elevation: float) -> tuple[float, float]:
    """The view angle as the scene keeps it: azimuth in (-180, 180], elevation clipped."""
    a, e = float(azimuth), float(elevation)
    if not (np.isfinite(a) and np.isfinite(e)):
        raise ValueError(f"the view angle must be finite, got {azimuth!r}, {elevation!r}")
    a = -((-a + 180.0) % 360.0 - 180.0)  # to (-180, 180]
    return a, float(np.clip(e, -MAX_ELEVATION, MAX_ELEVATION))


def _rgb(hex_colour: str) -> np.ndarray:
    h = hex_colour.lstrip("#")
    return np.array([int(h[i : i + 2], 16) for i in (0, 2, 4)], dtype=float) / 255


def _hex(rgb: np.ndarray) -> str:
    r, g, b = (int(round(255 * float(np.clip(c, 0, 1)))) for c in rgb)
    return f"#{r:02x}{g:02x}{b:02x}"


def _mix(a: np.ndarray, b: np.ndarray, w: float) -> np.ndarray:
    return (1 - w) * a + w * b


def _project(points: np.ndarray, view: np.ndarray = _VIEW) -> tuple[np.ndarray, np.ndarray]:
    """World points (..., 3) to the picture plane (..., 2), and the camera frame."""
    pv = points @ view.T
    f = _CAMERA_DISTANCE / (_CAMERA_DISTANCE - pv[..., 2])
    return np.stack([f * pv[..., 0], f * pv[..., 1]], -1), pv


def _cofactor(M: np.ndarray) -> np.ndarray:
    """``det(M) M^-T`` from cross products of the columns; defined for singular M too."""
    a, b, c = M[:, 0], M[:, 1], M[:, 2]
    return np.column_stack([np.cross(b, c), np.cross(c, a), np.cross(a, b)])


def solid_faces(
    solid: Solid, M: np.ndarray, colour: str, view: np.ndarray = _VIEW
) -> tuple[list[Poly], float]:
    """The faces of `solid` under `M`: culled, sorted back to front, shaded.

    Returns ``(polys, det)``: :class:`~polar2d.scene.core.Poly` items in
    picture-plane coordinates, farthest first, and ``det M``. ``view`` turns the
    world into the camera's frame (:func:`view_rotation`).
    """
    P = solid.vertices @ M.T
    xy, pv = _project(P, view)
    det = float(np.linalg.det(M))
    # a singular M (polar2d.linalg2.is_singular) makes the F flat or a stick: no face
    # is "turned away"
    flat = bool(is_singular(M))
    # outward normals move with the cofactor matrix (the inverse transpose, scaled);
    # a mirroring M (det < 0) turns them inside out, so flip them back
    normals = solid.normals @ _cofactor(M).T * (1.0 if det >= 0 else -1.0)
    normals = normals @ view.T
    camera = np.array([0.0, 0.0, _CAMERA_DISTANCE])
    base = _rgb(colour)
    tint = {
        "front": base,
        "side": _mix(base, np.ones(3), 0.45),
        "back": _mix(base, np.zeros(3), 0.35),
    }
    edge = _hex(_mix(base, np.zeros(3), 0.55))
    faces = []
    for face, n, kind in zip(solid.faces, normals, solid.kinds, strict=True):
        centroid = pv[face].mean(axis=0)
        # back-face culling (a flat shape has no inside to hide)
        if not flat and np.dot(camera - centroid, n) <= 0:
            continue
        length = np.linalg.norm(n)
        light = max(0.0, float(np.dot(n, _LIGHT)) / length) if length > 1e-12 else 0.0
        faces.append((centroid[2], face, _hex(tint[kind] * (0.7 + 0.3 * light))))
    # the painter's algorithm: farthest first
    faces.sort(key=lambda f: f[0])
    # a flattened F is only its edges: draw them thick enough to see from the back
    lw = 7.0 if flat else 2.5
    return [Poly(xy[face], face=fill, edge=edge, lw=lw) for _, face, fill in faces], det


@dataclass(frozen=True)
class TextSizes3D:
    """The text sizes of the 3D picture (pixels): the panels' titles and formulas, the
    note on the dashed outlines, the axis's label, the determinants and t."""

    title: float
    formula: float
    note: float
    axis: float
    det: float
    t: float


@dataclass(frozen=True, kw_only=True)
class Layout3D(Layout):
    """Where things go in the 3D picture: the ``area`` the two panels share (pixels of
    the picture), ``scale`` pixels per unit, the origin's height ``centre_y`` in the
    area, rows of text (pixels from the area's top: ``title_y``, ``formula_y``; from
    its bottom: ``t_y``, ``det_y``), the divider's gaps at the bottom and the top, and
    the text ``sizes``. ``orbit`` makes the dashed outlines and the axis live items,
    so turning the camera repaints no picture."""

    area: Rect
    scale: float
    centre_y: float
    title_y: float
    formula_y: float
    t_y: float
    det_y: float
    divider: tuple[float, float]
    sizes: TextSizes3D
    orbit: bool = True


#: the lesson's picture (see :class:`Layout3D`)
LAYOUT_3D = Layout3D(
    size=(WIDTH, HEIGHT),
    area=(0, 0, WIDTH, HEIGHT),
    scale=_SCALE,
    centre_y=_CENTRE_Y,
    title_y=42,
    formula_y=90,
    t_y=38,
    det_y=34,
    divider=(90, 20),
    sizes=TextSizes3D(title=44, formula=30, note=24, axis=24, det=44, t=30),
    orbit=True,  # the view turns: the outlines and the axis move with it (live)
)

#: what the picture behind shows (:meth:`Interp3DScene._fit_axes`): True with ``orbit``
#: (the same picture for every key frame and camera), else the key frames, the axis
#: and the view angle it was built for
Shows3D = Union[bool, tuple[Any, ...]]


@dataclass(frozen=True, slots=True, eq=False)
class Solid3DState:
    """The key frames ``M0``, ``M1`` (3x3), ``t``, the rotation ``axis`` (or None) and
    the view angle in degrees."""

    M0: np.ndarray
    M1: np.ndarray
    t: float
    axis: np.ndarray | None
    azimuth: float
    elevation: float


@dataclass(frozen=True, slots=True, eq=False)
class Solid3DNumbers:
    """Both blends at t, their faces as the camera sees them, and their determinants."""

    view: np.ndarray  # world to camera (view_rotation of the state's angles)
    M_lerp: np.ndarray
    M_polar: np.ndarray
    lerp_faces: tuple[Poly, ...]
    polar_faces: tuple[Poly, ...]
    det_lerp: float
    det_polar: float


class Interp3DScene(SceneModel[Solid3DState, Solid3DNumbers, Shows3D]):
    """The two panels of the 3D view and what they show at `t`.

    Attributes
    ----------
    scene : polar2d.scene.core.Scene
        Panels ``"frame"`` (the whole area, in pixels from its bottom left),
        ``"lerp"`` and ``"polar"`` (picture-plane units, the origin in the middle).
    frame : polar2d.scene.model.Frame
        What the picture shows now: a :class:`Solid3DState` and
        :class:`Solid3DNumbers` (``frame.state``, ``frame.numbers``).
    det_lerp, det_polar : float
        The determinants (volume factors) at the current t.
    azimuth, elevation : float
        The view angle in degrees (:func:`view_rotation`; -28 and 18: a little from the
        right and above); part of the state, so an app's reset and rollback turn the
        view back too.
    """

    layout: Layout3D

    def __init__(
        self,
        M0: npt.ArrayLike,
        M1: npt.ArrayLike,
        t: float = 0.0,
        axis: npt.ArrayLike | None = None,
        solid: Solid | None = None,
        style: Style = NOTEBOOK,
        layout: Layout3D = LAYOUT_3D,
        scene: Scene | None = None,
        azimuth: float = AZIMUTH,
        elevation: float = ELEVATION,
    ) -> None:
        self.solid = block_f() if solid is None else solid
        self.style, self.layout = style, layout
        self.scene = scene if scene is not None else Scene(*layout.size, style)
        self._panels = {}
        ax, ay, aw, ah = layout.area
        scale, cy = layout.scale, layout.centre_y
        half_w = aw / 4 / scale
        ylim = (-(ah - cy) / scale, cy / scale)
        self.p_frame = self._add("frame", Panel((ax, ay, aw, ah), (0, aw), (0, ah), frame=False))
        self.p_lerp = self._add(
            "lerp", Panel((ax, ay, aw / 2, ah), (-half_w, half_w), ylim, frame=False)
        )
        self.p_polar = self._add(
            "polar", Panel((ax + aw / 2, ay, aw / 2, ah), (-half_w, half_w), ylim, frame=False)
        )
        az, el = _view_angles(azimuth, elevation)
        first = Solid3DState(
            _as_matrix3(M0, "M0"), _as_matrix3(M1, "M1"), float(t), _as_axis(axis), az, el
        )
        self.commit(self.derive(first))

    def update(
        self: _Interp3DSceneT,
        M0: npt.ArrayLike | None = None,
        M1: npt.ArrayLike | None = None,
        t: float | None = None,
        axis: npt.ArrayLike | None | bool = False,
        azimuth: float | None = None,
        elevation: float | None = None,
    ) -> _Interp3DSceneT:
        """Move to `t`, new key frames, a new ``axis`` (None for none) or view angle.

        The matrices and faces at `t` are computed before anything is kept.
        """
        return super().update(M0=M0, M1=M1, t=t, axis=axis, azimuth=azimuth, elevation=elevation)

    def _next(self, old: Solid3DState | None, changes: dict[str, Any]) -> Solid3DState:
        assert old is not None  # the first state is made in __init__
        new: dict[str, Any] = {}
        for name in ("M0", "M1"):
            if changes.get(name) is not None:
                new[name] = _as_matrix3(changes[name], name)
        if changes.get("t") is not None:
            new["t"] = float(changes["t"])
        if changes.get("axis", False) is not False:  # False keeps it, None is no axis
            new["axis"] = _as_axis(changes["axis"])
        az, el = changes.get("azimuth"), changes.get("elevation")
        new["azimuth"], new["elevation"] = _view_angles(
            old.azimuth if az is None else az, old.elevation if el is None else el
        )
        return replace(old, **new)

    def _numbers(self, s: Solid3DState, old: Frame | None = None) -> Solid3DNumbers:
        view = view_rotation(s.azimuth, s.elevation)
        M_lerp, M_polar = _blends(s.M0, s.M1, s.t)
        lerp_faces, det_lerp = solid_faces(self.solid, M_lerp, ROLE["lerp"], view)
        polar_faces, det_polar = solid_faces(self.solid, M_polar, ROLE["polar"], view)
        return Solid3DNumbers(view, M_lerp, M_polar, tuple(lerp_faces), tuple(polar_faces),
                              det_lerp, det_polar)  # fmt: skip

    def _fit_axes(
        self,
        s: Solid3DState,
        n: Solid3DNumbers,
        fit: Shows3D | None,
        P: dict[str, Panel],
        hold: bool,
    ) -> Shows3D:
        """The picture behind: built the first time and, without "orbit", again when the
        key frames, the axis or the view angle change. The fit is what it shows."""
        # with "orbit" the outlines and the axis are live, so the picture behind is the
        # same for every key frame and camera
        shows: Shows3D = (
            True if self.layout.orbit else (s.M0, s.M1, s.axis, s.azimuth, s.elevation)
        )
        if fit is not None and _same(fit, shows):
            return fit
        self._static(s, n, P)
        return shows

    def dets_at(self, t: float) -> tuple[float, float]:
        """``(det_lerp, det_polar)`` at ``t``, as the picture computes them at its own t
        (:func:`solid_faces`), without moving it (the deck's answers state them)."""
        s = self.frame.state
        lerp, polar = _blends(s.M0, s.M1, float(t))
        return float(np.linalg.det(lerp)), float(np.linalg.det(polar))

    def _outlines(self, s: Solid3DState, n: Solid3DNumbers) -> list[Item]:
        """The dashed outlines of the F at both ends, as the camera sees them."""
        items: list[Item] = []
        for Mk in (s.M0, s.M1):
            outline, _ = _project(self.solid.vertices[self.solid.outline] @ Mk.T, n.view)
            items.append(Poly(outline, edge=ROLE["ref"], lw=2.5, alpha=0.8, dash=(10, 8)))
        return items

    def _axis(self, s: Solid3DState, n: Solid3DNumbers) -> list[Item]:
        """The rotation axis through the origin, dash-dotted, labelled at its upper end."""
        if s.axis is None:
            return []
        axis_n = s.axis / np.linalg.norm(s.axis)
        # long enough to stand out of the F on the screen, however it leans
        reach = self.layout.scale * np.linalg.norm(_project(axis_n, n.view)[0])
        half = min(3.0, 215.0 / max(reach, 1e-9))
        ends, _ = _project(np.array([-half * axis_n, half * axis_n]), n.view)
        top = ends[np.argmax(ends[:, 1])]
        size = self.layout.sizes.axis
        return [
            Path(ends, ROLE["ink"], 3, dash=(18, 6, 3, 6)),
            Text(top[0], top[1], "axis", ROLE["ink"], size, va="top", offset=(12, -8)),
        ]

    def _static(self, s: Solid3DState, n: Solid3DNumbers, P: dict[str, Panel]) -> None:
        muted, ink = ROLE["muted"], ROLE["ink"]
        L, sizes = self.layout, self.layout.sizes
        _, _, aw, ah = L.area
        below, above = L.divider
        P["frame"].set_static(
            [
                Path([[aw / 2, below], [aw / 2, ah - above]], ROLE["grid"], 2),
                Text(12, 14, "dashed: the F at\nt = 0 and t = 1", muted, sizes.note,
                     va="bottom"),
            ]
        )  # fmt: skip
        panels = (
            (P["lerp"], "naive lerp", "(1 − t) · M0 + t · M1", ROLE["lerp"]),
            (P["polar"], "polar: slerp R, lerp S", "R(t) · S(t)", ROLE["polar"]),
        )
        for panel, title, formula, colour in panels:
            items: list[Item] = [
                Text(
                    0.5, 1 - L.title_y / ah, title, colour, sizes.title, ha="center",
                    bold=True, frame=True,
                ),
                Text(
                    0.5, 1 - L.formula_y / ah, formula, ink, sizes.formula, ha="center",
                    frame=True,
                ),
            ]  # fmt: skip
            if not L.orbit:
                items += self._outlines(s, n) + self._axis(s, n)
            panel.set_static(items)

    def _build_live(
        self, s: Solid3DState, n: Solid3DNumbers, fit: Shows3D, P: dict[str, Panel]
    ) -> None:
        L, sizes = self.layout, self.layout.sizes
        _, _, aw, ah = L.area
        P["frame"].live[:] = [
            Text(aw / 2, L.t_y, f"t = {s.t:.2f}", ROLE["ink"], sizes.t, ha="center",
                 va="bottom")
        ]  # fmt: skip
        # with "orbit" the outlines lie under the faces, the axis over them
        under, over = (self._outlines(s, n), self._axis(s, n)) if L.orbit else ([], [])
        for name, faces, det, colour in (
            ("lerp", n.lerp_faces, n.det_lerp, ROLE["lerp"]),
            ("polar", n.polar_faces, n.det_polar, ROLE["polar"]),
        ):
            label = Text(
                0.5,
                L.det_y / ah,
                f"det = {det + 0.0:.3f}",
                colour,
                sizes.det,
                ha="center",
                va="bottom",
                bold=True,
                frame=True,
            )
            P[name].live[:] = [*under, *faces, *over, label]

    def shown(self) -> list[Declared]:
        """What the picture shows (:mod:`polar2d.scene.shown`): t, and the area of each
        blend under its solid (naive, then polar)."""
        s, n = self.frame.state, self.frame.numbers
        dets = [n.det_lerp, n.det_polar]
        return [
            Shown(self.p_frame, "t = NUM", [s.t]),
            Shown((self.p_lerp, self.p_polar), "det = NUM", dets, every=True),
        ]


def _blends(M0: np.ndarray, M1: np.ndarray, t: float) -> tuple[np.ndarray, np.ndarray]:
    """The naive and the polar blend of two 3x3 key frames at ``t``."""
    return p2.lerp(M0, M1, t), p2.interp_polar3(M0, M1, t)


def _same(fit: Shows3D, shows: Shows3D) -> bool:
    """Whether the picture behind, built for ``fit``, is the one for ``shows``."""
    if isinstance(fit, bool) or isinstance(shows, bool):
        return fit is shows
    return all(
        a is b or (a is not None and b is not None and np.array_equal(a, b))
        for a, b in zip(fit, shows, strict=True)
    )


def _as_axis(axis: npt.ArrayLike | None) -> np.ndarray | None:
    """A rotation axis as a read-only 3-vector of length > 0, or None."""
    if axis is None:
        return None
    a = np.array(axis, dtype=float)
    if a.shape != (3,) or not np.isfinite(a).all() or not np.any(a):
        raise ValueError(f"the axis must be a finite non-zero 3-vector, got {axis!r}")
    return frozen_array(a)


def _as_matrix3(M: npt.ArrayLike, name: str = "a key frame") -> np.ndarray:
    """A key frame: a finite 3x3 matrix (a linear map of space), read-only."""
    return frozen_array(checked_matrix(M, name, [(3, 3)], max_entry=None, affine=False))


def build_scene(
    M0: npt.ArrayLike,
    M1: npt.ArrayLike,
    t: float,
    axis: npt.ArrayLike | None = None,
    solid: Solid | None = None,
    azimuth: float = AZIMUTH,
    elevation: float = ELEVATION,
) -> Interp3DScene:
    """The 3D view's picture at `t` as an :class:`Interp3DScene` (see there).

    Examples
    --------
    >>> M0, M1, axis = PRESETS_3D["180° about the vertical axis"]
    >>> s = build_scene(M0, M1, 0.5, axis)
    >>> round(s.det_lerp, 6) + 0.0, round(s.det_polar, 6)
    (0.0, 1.0)
    >>> sorted(s.scene.panels)
    ['frame', 'lerp', 'polar']
    """
    return Interp3DScene(M0, M1, t, axis=axis, solid=solid, azimuth=azimuth, elevation=elevation)

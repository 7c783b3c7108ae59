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

import numpy as np

import polar2d as p2

from ..presets import PRESETS_3D
from ..shapes3d import block_f
from ..style import NOTEBOOK, ROLE
from .core import Panel, Path, Poly, Scene, Text

__all__ = ["PRESETS_3D", "WIDTH", "HEIGHT", "AZIMUTH", "ELEVATION", "LAYOUT_3D"]
__all__ += ["Interp3DScene", "build_scene", "view_rotation"]

WIDTH, HEIGHT = 1600, 700  # picture pixels; CSS scales the canvas to the page width
_SCALE = 150.0  # pixels per unit in the picture plane
_CENTRE_Y = 375.0  # pixel row of the origin
_CAMERA_DISTANCE = 9.0  # units from the origin: a gentle perspective
_LIGHT = np.array([-0.35, 0.45, 0.82]) / np.linalg.norm([-0.35, 0.45, 0.82])  # view frame
_FLAT = 1e-6  # |det M| below this: the F is flat or a stick, no face is "turned away"


AZIMUTH, ELEVATION = -28.0, 18.0
#: how far the view may tip over the top or under the bottom (degrees)
MAX_ELEVATION = 85.0


def view_rotation(azimuth=AZIMUTH, elevation=ELEVATION):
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


def _view_angles(azimuth, elevation):
    """The view angle as the scene keeps it: azimuth in (-180, 180], elevation clipped."""
    a, e = float(azimuth), float(elevation)
    if not (np.isfinite(a) and np.isfinite(e)):
        raise ValueError(f"the view angle must be finite, got {azimuth!r}, {elevation!r}")
    a = -((-a + 180.0) % 360.0 - 180.0)  # to (-180, 180]
    return a, float(np.clip(e, -MAX_ELEVATION, MAX_ELEVATION))


def _rgb(hex_colour):
    h = hex_colour.lstrip("#")
    return np.array([int(h[i : i + 2], 16) for i in (0, 2, 4)], dtype=float) / 255


def _hex(rgb):
    r, g, b = (int(round(255 * float(np.clip(c, 0, 1)))) for c in rgb)
    return f"#{r:02x}{g:02x}{b:02x}"


def _mix(a, b, w):
    return (1 - w) * a + w * b


def _project(points, view=_VIEW):
    """World points (..., 3) to the picture plane (..., 2), and the camera frame."""
    pv = points @ view.T
    f = _CAMERA_DISTANCE / (_CAMERA_DISTANCE - pv[..., 2])
    return np.stack([f * pv[..., 0], f * pv[..., 1]], -1), pv


def _cofactor(M):
    """``det(M) M^-T`` from cross products of the columns; defined for singular M too."""
    a, b, c = M[:, 0], M[:, 1], M[:, 2]
    return np.column_stack([np.cross(b, c), np.cross(c, a), np.cross(a, b)])


def solid_faces(solid, M, colour, view=_VIEW):
    """The faces of `solid` under `M`: culled, sorted back to front, shaded.

    Returns ``(polys, det)``: :class:`~polar2d.scene.core.Poly` items in
    picture-plane coordinates, farthest first, and ``det M``. ``view`` turns the
    world into the camera's frame (:func:`view_rotation`).
    """
    P = solid.vertices @ M.T
    xy, pv = _project(P, view)
    det = float(np.linalg.det(M))
    flat = abs(det) < _FLAT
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


#: where things go in the lesson's picture: the area the two panels share (pixels of
#: the picture), pixels per unit, the origin's height in the area, rows of text
#: (pixels from the area's top or bottom) and text sizes; ``orbit`` makes the dashed
#: outlines and the axis live items, so turning the camera repaints no picture
LAYOUT_3D = {
    "size": (WIDTH, HEIGHT),
    "area": (0, 0, WIDTH, HEIGHT),
    "scale": _SCALE,
    "centre_y": _CENTRE_Y,
    "title_y": 42,
    "formula_y": 90,
    "t_y": 38,
    "det_y": 34,
    "divider": (90, 20),
    "sizes": {"title": 44, "formula": 30, "note": 24, "axis": 24, "det": 44, "t": 30},
    "orbit": True,  # the view turns: the outlines and the axis move with it (live)
}


class Interp3DScene:
    """The two panels of the 3D view and what they show at `t`.

    Attributes
    ----------
    scene : polar2d.scene.core.Scene
        Panels ``"frame"`` (the whole area, in pixels from its bottom left),
        ``"lerp"`` and ``"polar"`` (picture-plane units, the origin in the middle).
    det_lerp, det_polar : float
        The determinants (volume factors) at the current t.
    azimuth, elevation : float
        The view angle in degrees (:func:`view_rotation`; -28 and 18: a little from the
        right and above); part of the state, so an app's reset and rollback turn the
        view back too.
    """

    def __init__(self, M0, M1, t=0.0, axis=None, solid=None, style=NOTEBOOK, layout=LAYOUT_3D,
                 scene=None, azimuth=AZIMUTH, elevation=ELEVATION):  # fmt: skip
        self.solid = block_f() if solid is None else solid
        self.layout = layout
        self.scene = scene if scene is not None else Scene(*layout["size"], style)
        ax, ay, aw, ah = layout["area"]
        scale, cy = layout["scale"], layout["centre_y"]
        half_w = aw / 4 / scale
        ylim = (-(ah - cy) / scale, cy / scale)
        self.p_frame = self.scene.add(
            "frame", Panel((ax, ay, aw, ah), (0, aw), (0, ah), frame=False)
        )
        self.p_lerp = self.scene.add(
            "lerp", Panel((ax, ay, aw / 2, ah), (-half_w, half_w), ylim, frame=False)
        )
        self.p_polar = self.scene.add(
            "polar", Panel((ax + aw / 2, ay, aw / 2, ah), (-half_w, half_w), ylim, frame=False)
        )
        self.t = 0.0
        self.azimuth, self.elevation = _view_angles(azimuth, elevation)
        self.M0 = self.M1 = self.axis = None
        self.update(M0=M0, M1=M1, t=t, axis=axis)

    def state(self):
        """What the picture shows: a dict that :meth:`update` takes back."""
        return {
            "M0": self.M0.copy(),
            "M1": self.M1.copy(),
            "t": self.t,
            "axis": self.axis,
            "azimuth": self.azimuth,
            "elevation": self.elevation,
        }

    def update(self, M0=None, M1=None, t=None, axis=False, azimuth=None, elevation=None):
        """Move to `t`, new key frames, a new ``axis`` (None for none) or view angle.

        The matrices and faces at `t` are computed before anything is kept.
        """
        M0 = self.M0 if M0 is None else _as_matrix3(M0)
        M1 = self.M1 if M1 is None else _as_matrix3(M1)
        axis = self.axis if axis is False else axis
        t = self.t if t is None else float(t)
        az, el = _view_angles(
            self.azimuth if azimuth is None else azimuth,
            self.elevation if elevation is None else elevation,
        )
        view = view_rotation(az, el)
        M_lerp, M_polar = _blends(M0, M1, t)
        ends = self.M0 is None or not (
            np.array_equal(M0, self.M0)
            and np.array_equal(M1, self.M1)
            and np.array_equal(np.asarray(axis, dtype=float), np.asarray(self.axis, dtype=float))
        )
        turned = (az, el) != (self.azimuth, self.elevation)
        # the faces, computed first: a failure keeps the scene as it was
        lerp_faces = solid_faces(self.solid, M_lerp, ROLE["lerp"], view)
        polar_faces = solid_faces(self.solid, M_polar, ROLE["polar"], view)
        self.M0, self.M1, self.axis, self.t = M0, M1, axis, t
        self.azimuth, self.elevation = az, el
        self._view = view
        # what stands still: with "orbit" the outlines and the axis are live, so the
        # picture behind is the same for every key frame and camera
        first = not self.p_lerp.static
        if first or (not self.layout["orbit"] and (ends or turned)):
            self._static()
        self._live(lerp_faces, polar_faces)
        return self

    def dets_at(self, t):
        """``(det_lerp, det_polar)`` at ``t``, as the picture computes them at its own t
        (:func:`solid_faces`), without moving it (the deck's answers state them)."""
        return tuple(float(np.linalg.det(M)) for M in _blends(self.M0, self.M1, float(t)))

    def _outlines(self):
        """The dashed outlines of the F at both ends, as the camera sees them."""
        items = []
        for Mk in (self.M0, self.M1):
            outline, _ = _project(self.solid.vertices[self.solid.outline] @ Mk.T, self._view)
            items.append(Poly(outline, edge=ROLE["ref"], lw=2.5, alpha=0.8, dash=(10, 8)))
        return items

    def _axis(self):
        """The rotation axis through the origin, dash-dotted, labelled at its upper end."""
        if self.axis is None:
            return []
        n = np.asarray(self.axis, dtype=float) / np.linalg.norm(self.axis)
        # long enough to stand out of the F on the screen, however it leans
        reach = self.layout["scale"] * np.linalg.norm(_project(n, self._view)[0])
        half = min(3.0, 215.0 / max(reach, 1e-9))
        ends, _ = _project(np.array([-half * n, half * n]), self._view)
        top = ends[np.argmax(ends[:, 1])]
        size = self.layout["sizes"]["axis"]
        return [
            Path(ends, ROLE["ink"], 3, dash=(18, 6, 3, 6)),
            Text(*top, "axis", ROLE["ink"], size, va="top", offset=(12, -8)),
        ]

    def _static(self):
        muted, ink = ROLE["muted"], ROLE["ink"]
        L, sizes = self.layout, self.layout["sizes"]
        _, _, aw, ah = L["area"]
        below, above = L["divider"]
        fr = self.p_frame
        fr.static[:] = [
            Path([[aw / 2, below], [aw / 2, ah - above]], ROLE["grid"], 2),
            Text(12, 14, "dashed: the F at\nt = 0 and t = 1", muted, sizes["note"], va="bottom"),
        ]
        panels = (
            (self.p_lerp, "naive lerp", "(1 − t) · M0 + t · M1", ROLE["lerp"]),
            (self.p_polar, "polar: slerp R, lerp S", "R(t) · S(t)", ROLE["polar"]),
        )
        for panel, title, formula, colour in panels:
            items = [
                Text(
                    0.5, 1 - L["title_y"] / ah, title, colour, sizes["title"], ha="center",
                    bold=True, frame=True,
                ),
                Text(
                    0.5, 1 - L["formula_y"] / ah, formula, ink, sizes["formula"], ha="center",
                    frame=True,
                ),
            ]  # fmt: skip
            if not L["orbit"]:
                items += self._outlines() + self._axis()
            panel.static[:] = items
        self.scene.restatic()

    def _live(self, lerp_faces, polar_faces):
        L, sizes = self.layout, self.layout["sizes"]
        _, _, aw, ah = L["area"]
        self.p_frame.live[:] = [
            Text(aw / 2, L["t_y"], f"t = {self.t:.2f}", ROLE["ink"], sizes["t"], ha="center",
                 va="bottom")
        ]  # fmt: skip
        for panel, (faces, det), colour, name in (
            (self.p_lerp, lerp_faces, ROLE["lerp"], "det_lerp"),
            (self.p_polar, polar_faces, ROLE["polar"], "det_polar"),
        ):
            setattr(self, name, det)
            label = Text(
                0.5,
                L["det_y"] / ah,
                f"det = {det + 0.0:.3f}",
                colour,
                sizes["det"],
                ha="center",
                va="bottom",
                bold=True,
                frame=True,
            )
            # with "orbit" the outlines lie under the faces, the axis over them
            under, over = (self._outlines(), self._axis()) if L["orbit"] else ([], [])
            panel.live[:] = [*under, *faces, *over, label]


def _blends(M0, M1, t):
    """The naive and the polar blend of two 3x3 key frames at ``t``."""
    return p2.lerp(M0, M1, t), p2.interp_polar3(M0, M1, t)


def _as_matrix3(M):
    M = np.array(M, dtype=float)
    if M.shape != (3, 3) or not np.isfinite(M).all():
        raise ValueError(f"a key frame must be a finite 3x3 matrix, got {M!r}")
    return M


def build_scene(M0, M1, t, axis=None, solid=None, azimuth=AZIMUTH, elevation=ELEVATION):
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

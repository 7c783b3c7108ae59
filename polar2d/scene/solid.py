"""What lesson 7's 3D view shows, as data: the block F under two interpolations.

Numpy only; no drawing here. :class:`Interp3DScene` keeps a
:class:`polar2d.scene.core.Scene` -- the same kind of scene the 2D apps and the
exports paint -- with two panels, naive lerp and polar, whose data coordinates are
the camera's picture plane. Each update makes the frame in three steps:

1. each face of the F is moved by ``M_t`` and seen by the camera (a gentle
   perspective, from the view angle ``azimuth``, ``elevation``: by default from the
   front, a little from the right and above; the student may orbit it);
2. faces turned away from the camera are dropped, the rest sorted back to front
   (the painter's algorithm: a nearer face is painted over a farther one);
3. each face is shaded by how squarely it faces a fixed light.

The faces, the dashed start and end outlines, the rotation axis (on top of the faces,
so that it shows from every side) and the determinants are *live* items: they move when
the view turns. The titles stand still: they are *static*, painted once, as the
picture behind.
"""

import numpy as np

import polar2d as p2

from ..presets import PRESETS_3D
from ..shapes3d import block_f
from ..style import NOTEBOOK, ROLE
from .core import Panel, Path, Poly, Scene, Text

__all__ = [
    "PRESETS_3D",
    "WIDTH",
    "HEIGHT",
    "AZIMUTH",
    "ELEVATION",
    "Interp3DScene",
    "build_scene",
    "view_rotation",
]

WIDTH, HEIGHT = 1600, 700  # picture pixels; CSS scales the canvas to the page width
_SCALE = 150.0  # pixels per unit in the picture plane
_CENTRE_Y = 375.0  # pixel row of the origin
_CAMERA_DISTANCE = 9.0  # units from the origin: a gentle perspective
_LIGHT = np.array([-0.35, 0.45, 0.82]) / np.linalg.norm([-0.35, 0.45, 0.82])  # view frame
_FLAT = 1e-6  # |det M| below this: the F is flat or a stick, no face is "turned away"


#: the view angle the 3D view starts from (degrees)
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
    """The faces of `solid` under `M`, seen through `view`: culled, sorted, shaded.

    Returns ``(polys, det)``: :class:`~polar2d.scene.core.Poly` items in
    picture-plane coordinates, farthest first, and ``det M``. ``view`` is the
    world-to-camera rotation (:func:`view_rotation`); the light is fixed to the camera.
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


class Interp3DScene:
    """The two panels of the 3D view and what they show at `t`, from a view angle.

    Attributes
    ----------
    scene : polar2d.scene.core.Scene
        Panels ``"frame"`` (the whole picture, in pixels from the bottom left),
        ``"lerp"`` and ``"polar"`` (picture-plane units, the origin in the middle).
    det_lerp, det_polar : float
        The determinants (volume factors) at the current t.
    azimuth, elevation : float
        The view angle in degrees (:func:`view_rotation`); part of the state, so an
        app's reset and rollback turn the view back too.
    """

    def __init__(
        self,
        M0,
        M1,
        t=0.0,
        axis=None,
        solid=None,
        style=NOTEBOOK,
        azimuth=AZIMUTH,
        elevation=ELEVATION,
    ):
        self.solid = block_f() if solid is None else solid
        self.scene = Scene(WIDTH, HEIGHT, style)
        half_w = WIDTH / 4 / _SCALE
        ylim = (-(HEIGHT - _CENTRE_Y) / _SCALE, _CENTRE_Y / _SCALE)
        self.p_frame = self.scene.add(
            "frame", Panel((0, 0, WIDTH, HEIGHT), (0, WIDTH), (0, HEIGHT), frame=False)
        )
        self.p_lerp = self.scene.add(
            "lerp", Panel((0, 0, WIDTH / 2, HEIGHT), (-half_w, half_w), ylim, frame=False)
        )
        self.p_polar = self.scene.add(
            "polar", Panel((WIDTH / 2, 0, WIDTH / 2, HEIGHT), (-half_w, half_w), ylim, frame=False)
        )
        self.t = 0.0
        self.M0 = self.M1 = self.axis = None
        self.azimuth, self.elevation = _view_angles(azimuth, elevation)
        self._static()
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

        None keeps a value (``axis=False`` keeps the axis). Everything is computed
        before anything is kept.
        """
        M0 = self.M0 if M0 is None else _as_matrix3(M0)
        M1 = self.M1 if M1 is None else _as_matrix3(M1)
        axis = self.axis if axis is False else _as_axis(axis)
        t = self.t if t is None else float(t)
        az, el = _view_angles(
            self.azimuth if azimuth is None else azimuth,
            self.elevation if elevation is None else elevation,
        )
        M_lerp, M_polar = p2.lerp(M0, M1, t), p2.interp_polar3(M0, M1, t)
        live = self._live(M0, M1, axis, t, M_lerp, M_polar, view_rotation(az, el))
        self.M0, self.M1, self.axis, self.t = M0, M1, axis, t
        self.azimuth, self.elevation = az, el
        for panel, (items, det) in live.items():
            panel.live[:] = items
            if det is not None:
                setattr(self, "det_lerp" if panel is self.p_lerp else "det_polar", det)
        return self

    def _static(self):
        """The titles and the divider: what does not move, whatever the view."""
        muted, ink = ROLE["muted"], ROLE["ink"]
        self.p_frame.static[:] = [
            Path([[WIDTH / 2, 90], [WIDTH / 2, HEIGHT - 20]], ROLE["grid"], 2),
            Text(12, 14, "dashed: the F at\nt = 0 and t = 1", muted, 24, va="bottom"),
        ]
        panels = (
            (self.p_lerp, "naive lerp", "(1 − t) · M0 + t · M1", ROLE["lerp"]),
            (self.p_polar, "polar: slerp R, lerp S", "R(t) · S(t)", ROLE["polar"]),
        )
        for panel, title, formula, colour in panels:
            panel.static[:] = [
                Text(0.5, 1 - 42 / HEIGHT, title, colour, 44, ha="center", bold=True, frame=True),
                Text(0.5, 1 - 90 / HEIGHT, formula, ink, 30, ha="center", frame=True),
            ]
        self.scene.restatic()

    def _axis_items(self, axis, view):
        """The rotation axis through the origin, dash-dotted, labelled at its upper end."""
        n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
        # long enough to stand out of the F on the screen, however it leans
        reach = _SCALE * np.linalg.norm(_project(n, view)[0])
        half = min(3.0, 215.0 / max(reach, 1e-9))
        ends, _ = _project(np.array([-half * n, half * n]), view)
        top = ends[np.argmax(ends[:, 1])]
        return [
            Path(ends, ROLE["ink"], 3, dash=(18, 6, 3, 6)),
            Text(*top, "axis", ROLE["ink"], 24, va="top", offset=(12, -8)),
        ]

    def _live(self, M0, M1, axis, t, M_lerp, M_polar, view):
        """``{panel: (items, det)}``: everything that moves, for these values."""
        out = {
            self.p_frame: (
                [Text(WIDTH / 2, 38, f"t = {t:.2f}", ROLE["ink"], 30, ha="center", va="bottom")],
                None,
            )
        }
        for panel, M, colour in (
            (self.p_lerp, M_lerp, ROLE["lerp"]),
            (self.p_polar, M_polar, ROLE["polar"]),
        ):
            # faint reference outlines: the front of the F at the start and the end
            items = []
            for Mk in (M0, M1):
                outline, _ = _project(self.solid.vertices[self.solid.outline] @ Mk.T, view)
                items.append(Poly(outline, edge=ROLE["ref"], lw=2.5, alpha=0.8, dash=(10, 8)))
            faces, det = solid_faces(self.solid, M, colour, view)
            items += faces
            if axis is not None:
                items += self._axis_items(axis, view)
            items.append(
                Text(
                    0.5,
                    34 / HEIGHT,
                    f"det = {det + 0.0:.3f}",
                    colour,
                    44,
                    ha="center",
                    va="bottom",
                    bold=True,
                    frame=True,
                )
            )
            out[panel] = (items, det)
        return out


def _as_matrix3(M):
    M = np.array(M, dtype=float)
    if M.shape != (3, 3) or not np.isfinite(M).all():
        raise ValueError(f"a key frame must be a finite 3x3 matrix, got {M!r}")
    return M


def _as_axis(axis):
    if axis is None:
        return None
    n = np.array(axis, dtype=float)
    if n.shape != (3,) or not np.isfinite(n).all() or not np.linalg.norm(n) > 0:
        raise ValueError(f"axis must be a nonzero 3-vector or None, got {axis!r}")
    return tuple(float(x) for x in n)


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

"""What lesson 7's 3D view shows, as data: the block F under two interpolations.

Numpy only; no drawing here. :func:`build_scene` returns a :class:`Scene`: projected
polygons in canvas pixels with their colours, and text. It is made in three steps:

1. each face of the F is moved by ``M_t`` and seen by a fixed camera (a gentle
   perspective from the front, a little from the right and above);
2. faces turned away from the camera are dropped, the rest sorted back to front
   (the painter's algorithm: a nearer face is painted over a farther one);
3. each face is shaded by how squarely it faces a fixed light.

The painters in :mod:`polar2d.view3d` read a scene; neither computes anything.
"""

import numpy as np

import polar2d as p2

from .shapes3d import block_f
from .style import ROLE

__all__ = ["PRESETS_3D", "WIDTH", "HEIGHT", "Scene", "build_scene"]


WIDTH, HEIGHT = 1600, 700  # canvas pixels; CSS scales the canvas to the page width
_SCALE = 150.0  # pixels per unit at the origin
_CAMERA_DISTANCE = 9.0  # units from the origin: a gentle perspective
_LIGHT = np.array([-0.35, 0.45, 0.82]) / np.linalg.norm([-0.35, 0.45, 0.82])  # view frame
_FLAT = 1e-6  # |det M| below this: the F is flat or a stick, no face is "turned away"


def _turn(axis, degrees):
    """Rotation by `degrees` about `axis`, from the quaternion (cos φ/2, sin φ/2 n)."""
    n = np.asarray(axis, dtype=float)
    half = np.radians(degrees) / 2
    return p2.quat_to_matrix(np.r_[np.cos(half), np.sin(half) * n / np.linalg.norm(n)])


_TILTED = (0.3, 0.5, 1.0)  # out of the page, leaning: the F stays readable all the way
_S1 = np.array([[1.35, 0.25, 0.0], [0.25, 0.8, 0.1], [0.0, 0.1, 1.0]])  # stretch, tilted axes

# name -> (M0, M1, rotation axis to draw or None)
PRESETS_3D = {
    "120° about a tilted axis": (np.eye(3), _turn(_TILTED, 120), _TILTED),
    "180° about the vertical axis": (np.eye(3), _turn((0, 1, 0), 180), (0, 1, 0)),
    "rotation + stretch": (np.diag([0.8, 1.2, 1.0]), _turn((0.5, 0.3, 1), 150) @ _S1, None),
    "pose to pose": (_turn((1, 0, 0), -50), _turn((0.2, 1, 1), 140), None),
}


def _view_rotation(azimuth=-28.0, elevation=18.0):
    """World to camera: turn about the vertical axis, then tip the top towards us."""
    a, e = np.radians(azimuth), np.radians(elevation)
    Ry = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    Rx = np.array([[1, 0, 0], [0, np.cos(e), -np.sin(e)], [0, np.sin(e), np.cos(e)]])
    return Rx @ Ry


_VIEW = _view_rotation()


def _rgb(hex_colour):
    h = hex_colour.lstrip("#")
    return np.array([int(h[i : i + 2], 16) for i in (0, 2, 4)], dtype=float) / 255


def _hex(rgb):
    r, g, b = (int(round(255 * float(np.clip(c, 0, 1)))) for c in rgb)
    return f"#{r:02x}{g:02x}{b:02x}"


def _mix(a, b, w):
    return (1 - w) * a + w * b


def _project(points, centre):
    """World points (..., 3) to canvas pixels (..., 2) and depth (larger is nearer)."""
    pv = points @ _VIEW.T
    f = _CAMERA_DISTANCE / (_CAMERA_DISTANCE - pv[..., 2])
    xy = np.stack([centre[0] + _SCALE * f * pv[..., 0], centre[1] - _SCALE * f * pv[..., 1]], -1)
    return xy, pv


def _cofactor(M):
    """``det(M) M^-T`` from cross products of the columns; defined for singular M too."""
    a, b, c = M[:, 0], M[:, 1], M[:, 2]
    return np.column_stack([np.cross(b, c), np.cross(c, a), np.cross(a, b)])


class Scene:
    """What one frame shows, as data: a list of items painted in order.

    Each item is a dict. ``kind="polygon"``: ``points`` (N, 2) canvas pixels, ``fill``
    and ``stroke`` colours (or None), ``width`` in pixels, ``alpha``, ``dash`` (a list
    of pixel lengths or None). ``kind="text"``: ``x``, ``y`` (baseline), ``text``,
    ``size`` in pixels, ``colour``, ``align`` ("left", "center", "right"), ``bold``.
    """

    def __init__(self, width=WIDTH, height=HEIGHT):
        self.width, self.height = width, height
        self.items = []
        self.info = {}

    def polygon(self, points, fill=None, stroke=None, width=2.0, alpha=1.0, dash=None):
        self.items.append(
            dict(
                kind="polygon",
                points=np.asarray(points, dtype=float),
                fill=fill,
                stroke=stroke,
                width=float(width),
                alpha=float(alpha),
                dash=dash,
            )
        )

    def text(self, x, y, text, size=32, colour="#000000", align="center", bold=False):
        self.items.append(
            dict(
                kind="text", x=x, y=y, text=text, size=size, colour=colour, align=align, bold=bold
            )
        )

    def polygons(self):
        """The polygon items' points: what both painters must receive."""
        return [it["points"] for it in self.items if it["kind"] == "polygon"]


def _add_solid(scene, solid, M, colour, centre):
    """The faces of `solid` under `M`: culled, sorted back to front, shaded."""
    P = solid.vertices @ M.T
    xy, pv = _project(P, centre)
    det = float(np.linalg.det(M))
    flat = abs(det) < _FLAT
    # outward normals move with the cofactor matrix (the inverse transpose, scaled);
    # a mirroring M (det < 0) turns them inside out, so flip them back
    normals = solid.normals @ _cofactor(M).T * (1.0 if det >= 0 else -1.0)
    normals = normals @ _VIEW.T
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
    for _, face, fill in faces:
        # a flattened F is only its edges: draw them thick enough to see from the back
        scene.polygon(xy[face], fill=fill, stroke=edge, width=7.0 if flat else 2.5)
    return det


def build_scene(M0, M1, t, axis=None, solid=None):
    """The two panels at `t`: naive ``lerp`` on the left, ``interp_polar3`` on the right.

    Parameters
    ----------
    M0, M1 : array_like, shape (3, 3)
        The key frames.
    t : float
    axis : array_like, shape (3,), optional
        A rotation axis to draw (dashed) through the origin.
    solid : shapes3d.Solid, optional
        Default: :func:`polar2d.shapes3d.block_f`.

    Returns
    -------
    Scene
        ``scene.info`` holds ``det_lerp`` and ``det_polar``.

    Examples
    --------
    >>> M0, M1, axis = PRESETS_3D["180° about the vertical axis"]
    >>> s = build_scene(M0, M1, 0.5, axis)
    >>> round(s.info["det_lerp"], 6) + 0.0, round(s.info["det_polar"], 6)
    (0.0, 1.0)
    """
    solid = block_f() if solid is None else solid
    M0 = np.asarray(M0, dtype=float)
    M1 = np.asarray(M1, dtype=float)
    t = float(t)
    panels = [
        ("naive lerp", "(1 − t) · M0 + t · M1", ROLE["lerp"], p2.lerp(M0, M1, t)),
        ("polar: slerp R, lerp S", "R(t) · S(t)", ROLE["polar"], p2.interp_polar3(M0, M1, t)),
    ]
    grey = ROLE["ref"]
    scene = Scene()
    scene.polygon([[0, 0], [WIDTH, 0], [WIDTH, HEIGHT], [0, HEIGHT]], fill="#ffffff")
    scene.polygon([[WIDTH / 2, 20], [WIDTH / 2, HEIGHT - 90]], stroke=ROLE["grid"], width=2)
    for k, (title, formula, colour, M) in enumerate(panels):
        centre = (WIDTH / 4 + k * WIDTH / 2, 375.0)
        scene.text(centre[0], 58, title, size=44, colour=colour, bold=True)
        scene.text(centre[0], 100, formula, size=30, colour=ROLE["ink"])
        if axis is not None:
            n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
            # long enough to stand out of the F on the screen, however it leans
            reach = np.linalg.norm(_project(n, centre)[0] - centre)
            half = min(3.0, 215.0 / max(reach, 1e-9))
            ends, _ = _project(np.array([-half * n, half * n]), centre)
            scene.polygon(ends, stroke=ROLE["muted"], width=2, dash=[18, 6, 3, 6])
            top = ends[np.argmin(ends[:, 1])]
            scene.text(
                top[0] + 12, top[1] + 20, "axis", size=24, colour=ROLE["muted"], align="left"
            )
        # faint reference outlines: the front of the F at the start and the end
        for Mk in (M0, M1):
            outline, _ = _project(solid.vertices[solid.outline] @ Mk.T, centre)
            scene.polygon(outline, stroke=grey, width=2.5, alpha=0.8, dash=[10, 8])
        det = _add_solid(scene, solid, M, colour, centre)
        scene.info["det_lerp" if k == 0 else "det_polar"] = det
        scene.text(
            centre[0], HEIGHT - 34, f"det = {det + 0.0:.3f}", size=44, colour=colour, bold=True
        )
    scene.text(WIDTH / 2, HEIGHT - 38, f"t = {t:.2f}", size=30, colour=ROLE["ink"])
    scene.text(
        12,
        HEIGHT - 10,
        "dashed: the F at t = 0 and t = 1",
        size=26,
        colour=ROLE["muted"],
        align="left",
    )
    return scene

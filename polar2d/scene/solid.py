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

__all__ = ["PRESETS_3D", "WIDTH", "HEIGHT", "Interp3DScene", "build_scene"]

WIDTH, HEIGHT = 1600, 700  # picture pixels; CSS scales the canvas to the page width
_SCALE = 150.0  # pixels per unit in the picture plane
_CENTRE_Y = 375.0  # pixel row of the origin
_CAMERA_DISTANCE = 9.0  # units from the origin: a gentle perspective
_LIGHT = np.array([-0.35, 0.45, 0.82]) / np.linalg.norm([-0.35, 0.45, 0.82])  # view frame
_FLAT = 1e-6  # |det M| below this: the F is flat or a stick, no face is "turned away"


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


def _project(points):
    """World points (..., 3) to the picture plane (..., 2), and the camera frame."""
    pv = points @ _VIEW.T
    f = _CAMERA_DISTANCE / (_CAMERA_DISTANCE - pv[..., 2])
    return np.stack([f * pv[..., 0], f * pv[..., 1]], -1), pv


def _cofactor(M):
    """``det(M) M^-T`` from cross products of the columns; defined for singular M too."""
    a, b, c = M[:, 0], M[:, 1], M[:, 2]
    return np.column_stack([np.cross(b, c), np.cross(c, a), np.cross(a, b)])


def solid_faces(solid, M, colour):
    """The faces of `solid` under `M`: culled, sorted back to front, shaded.

    Returns ``(polys, det)``: :class:`~polar2d.scene.core.Poly` items in
    picture-plane coordinates, farthest first, and ``det M``.
    """
    P = solid.vertices @ M.T
    xy, pv = _project(P)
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
    # a flattened F is only its edges: draw them thick enough to see from the back
    lw = 7.0 if flat else 2.5
    return [Poly(xy[face], face=fill, edge=edge, lw=lw) for _, face, fill in faces], det


class Interp3DScene:
    """The two panels of the 3D view and what they show at `t`.

    Attributes
    ----------
    scene : polar2d.scene.core.Scene
        Panels ``"frame"`` (the whole picture, in pixels from the bottom left),
        ``"lerp"`` and ``"polar"`` (picture-plane units, the origin in the middle).
    det_lerp, det_polar : float
        The determinants (volume factors) at the current t.
    """

    def __init__(self, M0, M1, t=0.0, axis=None, solid=None, style=NOTEBOOK):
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
        self.update(M0=M0, M1=M1, t=t, axis=axis)

    def state(self):
        """What the picture shows: a dict that :meth:`update` takes back."""
        return {"M0": self.M0.copy(), "M1": self.M1.copy(), "t": self.t, "axis": self.axis}

    def update(self, M0=None, M1=None, t=None, axis=False):
        """Move to `t`; new key frames (or ``axis``, None for none) repaint the statics.

        The matrices at `t` are computed before anything is kept.
        """
        M0 = self.M0 if M0 is None else _as_matrix3(M0)
        M1 = self.M1 if M1 is None else _as_matrix3(M1)
        axis = self.axis if axis is False else axis
        t = self.t if t is None else float(t)
        M_lerp, M_polar = p2.lerp(M0, M1, t), p2.interp_polar3(M0, M1, t)
        ends = self.M0 is None or not (
            np.array_equal(M0, self.M0)
            and np.array_equal(M1, self.M1)
            and np.array_equal(np.asarray(axis, dtype=float), np.asarray(self.axis, dtype=float))
        )
        self.M0, self.M1, self.axis, self.t = M0, M1, axis, t
        if ends:
            self._static()
        self._live(M_lerp, M_polar)
        return self

    def _static(self):
        muted, ink = ROLE["muted"], ROLE["ink"]
        fr = self.p_frame
        fr.static[:] = [
            Path([[WIDTH / 2, 90], [WIDTH / 2, HEIGHT - 20]], ROLE["grid"], 2),
            Text(12, 14, "dashed: the F at t = 0 and t = 1", muted, 26, va="bottom"),
        ]
        panels = (
            (self.p_lerp, "naive lerp", "(1 − t) · M0 + t · M1", ROLE["lerp"]),
            (self.p_polar, "polar: slerp R, lerp S", "R(t) · S(t)", ROLE["polar"]),
        )
        for panel, title, formula, colour in panels:
            items = [
                Text(0.5, 1 - 42 / HEIGHT, title, colour, 44, ha="center", bold=True, frame=True),
                Text(0.5, 1 - 90 / HEIGHT, formula, ink, 30, ha="center", frame=True),
            ]
            if self.axis is not None:
                n = np.asarray(self.axis, dtype=float) / np.linalg.norm(self.axis)
                # long enough to stand out of the F on the screen, however it leans
                reach = _SCALE * np.linalg.norm(_project(n)[0])
                half = min(3.0, 215.0 / max(reach, 1e-9))
                ends, _ = _project(np.array([-half * n, half * n]))
                top = ends[np.argmax(ends[:, 1])]
                items += [
                    Path(ends, muted, 2, dash=(18, 6, 3, 6)),
                    Text(*top, "axis", muted, 24, va="top", offset=(12, -8)),
                ]
            # faint reference outlines: the front of the F at the start and the end
            for Mk in (self.M0, self.M1):
                outline, _ = _project(self.solid.vertices[self.solid.outline] @ Mk.T)
                items.append(Poly(outline, edge=ROLE["ref"], lw=2.5, alpha=0.8, dash=(10, 8)))
            panel.static[:] = items
        self.scene.restatic()

    def _live(self, M_lerp, M_polar):
        t = self.t
        self.p_frame.live[:] = [
            Text(WIDTH / 2, 38, f"t = {t:.2f}", ROLE["ink"], 30, ha="center", va="bottom")
        ]
        for panel, M, colour, name in (
            (self.p_lerp, M_lerp, ROLE["lerp"], "det_lerp"),
            (self.p_polar, M_polar, ROLE["polar"], "det_polar"),
        ):
            faces, det = solid_faces(self.solid, M, colour)
            setattr(self, name, det)
            label = Text(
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
            panel.live[:] = [*faces, label]


def _as_matrix3(M):
    M = np.array(M, dtype=float)
    if M.shape != (3, 3) or not np.isfinite(M).all():
        raise ValueError(f"a key frame must be a finite 3x3 matrix, got {M!r}")
    return M


def build_scene(M0, M1, t, axis=None, solid=None):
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
    return Interp3DScene(M0, M1, t, axis=axis, solid=solid)

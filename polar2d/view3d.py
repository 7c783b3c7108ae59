"""Lesson 7's 3D view: the naive blend beside the polar one, on a block letter F.

The live path is one way: a t step → the two matrices (:func:`polar2d.lerp`,
:func:`polar2d.interp_polar3`) → a :class:`Scene` → a painter. The scene is plain
data -- projected polygons in canvas pixels with their colours, and text -- built
by the kernel:

1. each face of the F is moved by ``M_t`` and seen by a fixed camera (a gentle
   perspective from the front, a little from the right and above);
2. faces turned away from the camera are dropped, the rest sorted back to front
   (the painter's algorithm: a nearer face is painted over a farther one);
3. each face is shaded by how squarely it faces a fixed light.

Two painters read the same scene: :func:`paint_canvas` sends it to an ipycanvas
``Canvas`` that the browser paints (a slider step is a handful of vertex arrays, no
image), and :func:`paint_matplotlib` draws it with matplotlib for
:meth:`Interp3DView.savefig`, so a saved file and the live view agree.

Read the source with ``polar2d.view3d.Interp3DView??`` in a notebook.
"""

import html

import ipywidgets as W
import numpy as np

import polar2d as p2

from .plotting import COLORS
from .shapes3d import block_f
from .widgets import _guarded, _link_play, _t_slider

__all__ = ["PRESETS_3D", "Scene", "build_scene", "paint_canvas", "paint_matplotlib"]
__all__ += ["Interp3DView", "interp3d_view"]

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


_TILTED = (1.0, 2.0, 0.6)
_S1 = np.array([[1.35, 0.25, 0.0], [0.25, 0.8, 0.1], [0.0, 0.1, 1.0]])  # stretch, tilted axes

# name -> (M0, M1, rotation axis to draw or None)
PRESETS_3D = {
    "120° about a tilted axis": (np.eye(3), _turn(_TILTED, 120), _TILTED),
    "180° about the vertical axis": (np.eye(3), _turn((0, 1, 0), 180), (0, 1, 0)),
    "rotation + stretch": (np.diag([0.8, 1.2, 1.0]), _turn((0.3, 1, 0.2), 150) @ _S1, None),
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
        ("naive lerp", "(1 − t) · M0 + t · M1", COLORS["vermillion"], p2.lerp(M0, M1, t)),
        ("polar: slerp R, lerp S", "R(t) · S(t)", COLORS["blue"], p2.interp_polar3(M0, M1, t)),
    ]
    grey = COLORS["grey"]
    scene = Scene()
    scene.polygon([[0, 0], [WIDTH, 0], [WIDTH, HEIGHT], [0, HEIGHT]], fill="#ffffff")
    scene.polygon([[WIDTH / 2, 20], [WIDTH / 2, HEIGHT - 90]], stroke="#d0d0d0", width=2)
    for k, (title, formula, colour, M) in enumerate(panels):
        centre = (WIDTH / 4 + k * WIDTH / 2, 375.0)
        scene.text(centre[0], 58, title, size=44, colour=colour, bold=True)
        scene.text(centre[0], 100, formula, size=30, colour="#333333")
        if axis is not None:
            n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
            ends, _ = _project(np.array([-1.5 * n, 1.5 * n]), centre)
            scene.polygon(ends, stroke="#555555", width=2, dash=[18, 6, 3, 6])
            top = ends[np.argmin(ends[:, 1])]
            scene.text(top[0] + 12, top[1] + 20, "axis", size=24, colour="#555555", align="left")
        # faint reference outlines: the front of the F at the start and the end
        for Mk in (M0, M1):
            outline, _ = _project(solid.vertices[solid.outline] @ Mk.T, centre)
            scene.polygon(outline, stroke=grey, width=2.5, alpha=0.8, dash=[10, 8])
        det = _add_solid(scene, solid, M, colour, centre)
        scene.info["det_lerp" if k == 0 else "det_polar"] = det
        scene.text(
            centre[0], HEIGHT - 34, f"det = {det + 0.0:.3f}", size=44, colour=colour, bold=True
        )
    scene.text(WIDTH / 2, HEIGHT - 38, f"t = {t:.2f}", size=30, colour="#333333")
    scene.text(
        12,
        HEIGHT - 10,
        "dashed: the F at t = 0 and t = 1",
        size=26,
        colour="#555555",
        align="left",
    )
    return scene


# ---------------------------------------------------------------------------- painters


def paint_canvas(canvas, scene):
    """Send `scene` to an ipycanvas ``Canvas`` in one message (``hold_canvas``)."""
    from ipycanvas import hold_canvas

    # ipycanvas sends "draw on this canvas now" only when the target changes, and a
    # browser that connects later (Voila runs the notebook before the page exists)
    # never hears it: then every later command is dropped. Say it again every time.
    manager = getattr(canvas, "_canvas_manager", None)
    if hasattr(manager, "_current_canvas"):
        manager._current_canvas = None
    with hold_canvas():
        canvas.clear()
        for it in scene.items:
            if it["kind"] == "polygon":
                canvas.global_alpha = it["alpha"]
                if it["fill"] is not None:
                    canvas.fill_style = it["fill"]
                    canvas.fill_polygon(it["points"])
                if it["stroke"] is not None:
                    canvas.set_line_dash(it["dash"] or [])
                    canvas.line_width = it["width"]
                    canvas.line_join = "round"
                    canvas.stroke_style = it["stroke"]
                    if it["fill"] is None and len(it["points"]) == 2:
                        canvas.stroke_line(*it["points"][0], *it["points"][1])
                    else:
                        canvas.stroke_polygon(it["points"])
            else:
                canvas.global_alpha = 1.0
                canvas.font = f"{'bold ' if it['bold'] else ''}{it['size']}px sans-serif"
                canvas.text_align = it["align"]
                canvas.fill_style = it["colour"]
                canvas.fill_text(it["text"], it["x"], it["y"])
        canvas.set_line_dash([])
        canvas.global_alpha = 1.0


def paint_matplotlib(ax, scene):
    """Draw `scene` on a matplotlib ``Axes`` in canvas pixel coordinates (y down)."""
    from matplotlib.patches import Polygon

    fig = ax.figure
    pt = 72.0 / fig.dpi * fig.get_figwidth() * fig.dpi / scene.width  # one pixel, in points
    ax.set_xlim(0, scene.width)
    ax.set_ylim(scene.height, 0)
    ax.set_axis_off()
    for z, it in enumerate(scene.items):
        if it["kind"] == "polygon":
            dash = None if it["dash"] is None else (0, [d / it["width"] for d in it["dash"]])
            patch = Polygon(
                it["points"],
                closed=not (it["fill"] is None and len(it["points"]) == 2),
                facecolor=it["fill"] or "none",
                edgecolor=it["stroke"] or "none",
                linewidth=it["width"] * pt,
                linestyle=dash or "solid",
                joinstyle="round",
                alpha=it["alpha"],
                zorder=z,
            )
            ax.add_patch(patch)
        else:
            ax.text(
                it["x"],
                it["y"],
                it["text"],
                fontsize=it["size"] * pt,
                color=it["colour"],
                ha=it["align"],
                va="baseline",
                fontweight="bold" if it["bold"] else "normal",
                zorder=z,
            )


# -------------------------------------------------------------------------------- app


class Interp3DView(W.VBox):
    """The 3D view of lesson 7 (see :func:`interp3d_view`).

    Attributes
    ----------
    t : ipywidgets.FloatSlider
        0 to 1 (class ``p2-t``).
    play : ipywidgets.Play
        Runs t from 0 to 1 (class ``p2-play``).
    preset : ipywidgets.Dropdown
        The key frame pairs of :data:`PRESETS_3D` (class ``p2-preset``).
    canvas : ipycanvas.Canvas
        1600 x 700 pixels, shown at the page width (class ``p2-view3d-canvas``).
    readout : ipywidgets.HTML
        Both determinants at t (class ``p2-readout``; the numbers in spans of class
        ``p2-det-lerp`` and ``p2-det-polar``).
    """

    _steps = 100

    def __init__(self, preset="120° about a tilted axis", t=0.0, **kwargs):
        from ipycanvas import Canvas

        super().__init__(**kwargs)
        if preset not in PRESETS_3D:
            raise ValueError(f"preset must be one of {list(PRESETS_3D)}, got {preset!r}")
        self.canvas = Canvas(
            width=WIDTH, height=HEIGHT, layout=W.Layout(width="100%", height="auto")
        )
        self.canvas.add_class("p2-view3d-canvas")
        self.t = _t_slider(t, "24em")
        self.play = W.Play(
            value=int(round(float(t) * self._steps)),
            min=0,
            max=self._steps,
            step=1,
            interval=40,
            description="play",
            repeat=False,
        )
        self.play.add_class("p2-play")
        self.preset = W.Dropdown(
            options=list(PRESETS_3D),
            value=preset,
            description="key frames",
            layout=W.Layout(width="auto"),
        )
        self.preset.add_class("p2-preset")
        self.readout = W.HTML()
        self.readout.add_class("p2-readout")
        self.message = W.HTML(layout=W.Layout(min_height="0"))
        self.message.add_class("p2-message")
        self.message.style.text_color = "#A34100"
        self.M0, self.M1, self.axis = PRESETS_3D[preset]

        say = self._say
        self.t.observe(_guarded(say)(self._on_t), names="value")
        _link_play(self.play, self.t, self._steps, say)
        self.preset.observe(_guarded(say)(self._on_preset), names="value")
        # under Voila a canvas drops what was sent before the browser view existed:
        # paint again whenever a view says it is ready
        self.canvas.on_client_ready(_guarded(say)(self.paint))

        self.children = [
            W.HBox(
                [self.play, self.t, self.preset],
                layout=W.Layout(align_items="center", grid_gap="8px", flex_flow="row wrap"),
            ),
            self.readout,
            self.message,
            self.canvas,
        ]
        self.add_class("p2-view3d")
        self.paint()

    def _say(self, text):
        self.message.value = html.escape(text, quote=False)

    def _on_t(self, change):
        self.paint()

    def _on_preset(self, change):
        self.M0, self.M1, self.axis = PRESETS_3D[change["new"]]
        self.paint()

    def scene(self):
        """The current frame as a :class:`Scene`."""
        return build_scene(self.M0, self.M1, self.t.value, self.axis)

    def paint(self):
        """Build the scene at the current t and send it to the canvas."""
        scene = self.scene()
        paint_canvas(self.canvas, scene)
        col = COLORS
        self.readout.value = (
            f"at t = {self.t.value:.2f}: "
            f"<span style='color:{col['vermillion']}'>naive det = "
            f"<b class='p2-det-lerp'>{scene.info['det_lerp'] + 0.0:.3f}</b></span>, "
            f"<span style='color:{col['blue']}'>polar det = "
            f"<b class='p2-det-polar'>{scene.info['det_polar'] + 0.0:.3f}</b></span>"
        )
        self.message.value = ""
        return scene

    def savefig(self, path, dpi=100):
        """Save the current frame with matplotlib (Agg, no pyplot); returns the path."""
        return save_scene(self.scene(), path, dpi=dpi)


def save_scene(scene, path, dpi=100):
    """Paint `scene` with :func:`paint_matplotlib` into an image file at `path`."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(scene.width / dpi, scene.height / dpi), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_axes((0, 0, 1, 1))
    paint_matplotlib(ax, scene)
    fig.savefig(path, dpi=dpi, facecolor="white")
    return path


def interp3d_view(preset="120° about a tilted axis", t=0.0):
    """The lesson 7 view: naive lerp beside polar interpolation of a 3D block F.

    A t slider and Play, and a menu of key frame pairs. Each panel shows its
    determinant (the volume scale): the naive blend shrinks, the polar one keeps 1
    between two rotations.

    Examples
    --------
    >>> view = interp3d_view()
    >>> view.t.value = 0.5
    >>> round(float(view.readout.value.split("p2-det-polar'>")[1][:5]), 3)
    1.0
    """
    return Interp3DView(preset=preset, t=t)

"""Lesson 7's 3D view: the naive blend beside the polar one, on a block letter F.

The live path is one way: a t step → the two matrices (:func:`polar2d.lerp`,
:func:`polar2d.interp_polar3`) → a :class:`~polar2d.scene3d.Scene` of projected,
sorted, shaded polygons (:mod:`polar2d.scene3d`) → a painter. Two painters read the
same scene: :func:`paint_canvas` sends it to an ipycanvas ``Canvas`` that the
browser paints (a slider step is a handful of vertex arrays, no image), and
:func:`paint_matplotlib` draws it with matplotlib for :meth:`Interp3DView.savefig`,
so a saved file and the live view agree.

Read the source with ``polar2d.view3d.Interp3DView??`` in a notebook.
"""

import ipywidgets as W

from .controls import Player, guarded, message_line, say, t_slider
from .scene3d import HEIGHT, PRESETS_3D, WIDTH, Scene, build_scene
from .style import FONT_FAMILY, ROLE

__all__ = ["PRESETS_3D", "Scene", "build_scene", "paint_canvas", "paint_matplotlib"]
__all__ += ["save_scene", "Interp3DView", "interp3d_view"]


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
                canvas.font = f"{'bold ' if it['bold'] else ''}{it['size']}px {FONT_FAMILY}"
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
    player : controls.Player
        Its ``widget`` (also ``play``) runs t from 0 to 1 with a hold at each end
        (class ``p2-play``).
    preset : ipywidgets.Dropdown
        The key frame pairs of :data:`PRESETS_3D` (class ``p2-preset``).
    canvas : ipycanvas.Canvas
        1600 x 700 pixels, shown at the page width (class ``p2-view3d-canvas``).
    readout : ipywidgets.HTML
        Both determinants at t (class ``p2-readout``; the numbers in spans of class
        ``p2-det-lerp`` and ``p2-det-polar``).
    """

    def __init__(self, preset="120° about a tilted axis", t=0.0, **kwargs):
        from ipycanvas import Canvas

        super().__init__(**kwargs)
        if preset not in PRESETS_3D:
            raise ValueError(f"preset must be one of {list(PRESETS_3D)}, got {preset!r}")
        self.canvas = Canvas(
            width=WIDTH, height=HEIGHT, layout=W.Layout(width="100%", height="auto")
        )
        self.canvas.add_class("p2-view3d-canvas")
        self.t = t_slider(t, "24em")
        self.player = Player(self.t, self._say)
        self.play = self.player.widget
        self.preset = W.Dropdown(
            options=list(PRESETS_3D),
            value=preset,
            description="key frames",
            layout=W.Layout(width="auto"),
        )
        self.preset.add_class("p2-preset")
        self.readout = W.HTML()
        self.readout.add_class("p2-readout")
        self.message = message_line()
        self.M0, self.M1, self.axis = PRESETS_3D[preset]

        report = self._say
        self.t.observe(guarded(report)(self._on_t), names="value")
        self.preset.observe(guarded(report)(self._on_preset), names="value")
        # under Voila a canvas drops what was sent before the browser view existed:
        # paint again whenever a view says it is ready
        self.canvas.on_client_ready(guarded(report)(self.paint))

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
        say(self.message, text)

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
        self.readout.value = (
            f"at t = {self.t.value:.2f}: "
            f"<span style='color:{ROLE['lerp']}'>naive det = "
            f"<b class='p2-det-lerp'>{scene.info['det_lerp'] + 0.0:.3f}</b></span>, "
            f"<span style='color:{ROLE['polar']}'>polar det = "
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

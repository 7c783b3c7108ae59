"""Lesson 7's 3D view: the naive blend beside the polar one, on a block letter F.

The live path is one way, as in the 2D apps: a t step → the two matrices
(:func:`polar2d.lerp`, :func:`polar2d.interp_polar3`) → the scene's live items, the
F's faces projected, culled, sorted and shaded (:mod:`polar2d.scene3d`) → the
browser paints them (:class:`polar2d.paint.canvas.LiveCanvas`: a slider step is a
handful of vertex arrays, no image). What stands still -- titles, the dashed start
and end outlines, the rotation axis -- is painted once by matplotlib as the picture
behind. :meth:`Interp3DView.savefig` paints the same scene with matplotlib
(:func:`polar2d.paint.mpl.savefig`), so a file and the live view agree.

Read the source with ``polar2d.view3d.Interp3DView??`` in a notebook.
"""

import ipywidgets as W

from ..controls import Player, guarded, message_line, say, t_slider
from ..paint import mpl
from ..paint.canvas import LiveCanvas
from ..scene.solid import PRESETS_3D, Interp3DScene
from ..style import ROLE

__all__ = ["PRESETS_3D", "Interp3DView", "interp3d_view"]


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
    model : scene3d.Interp3DScene
        What the view shows; ``model.scene`` is the scene both painters read.
    live : paint.canvas.LiveCanvas
        Its ``widget`` is the canvas, 1600 x 700 pixels shown at the page width
        (classes ``p2-canvas`` and ``p2-view3d-canvas``).
    readout : ipywidgets.HTML
        Both determinants at t (class ``p2-readout``; the numbers in spans of class
        ``p2-det-lerp`` and ``p2-det-polar``).
    """

    def __init__(self, preset="120° about a tilted axis", t=0.0, **kwargs):
        super().__init__(**kwargs)
        if preset not in PRESETS_3D:
            raise ValueError(f"preset must be one of {list(PRESETS_3D)}, got {preset!r}")
        M0, M1, axis = PRESETS_3D[preset]
        self.model = Interp3DScene(M0, M1, t, axis=axis)
        self.live = LiveCanvas(self.model.scene, css_class="p2-view3d-canvas")
        self.canvas = self.live.widget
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

        report = self._say
        self.t.observe(guarded(report)(self._on_t), names="value")
        self.preset.observe(guarded(report)(self._on_preset), names="value")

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
        self._show()

    def _say(self, text):
        say(self.message, text)

    def _on_t(self, change):
        self.model.update(t=change["new"])
        self._show()

    def _on_preset(self, change):
        M0, M1, axis = PRESETS_3D[change["new"]]
        self.model.update(M0=M0, M1=M1, axis=axis)
        self._show()

    def _show(self):
        """Paint the scene (the picture behind only when it changed) and the readout."""
        self.live.paint()
        m = self.model
        self.readout.value = (
            f"at t = {m.t:.2f}: "
            f"<span style='color:{ROLE['lerp']}'>naive det = "
            f"<b class='p2-det-lerp'>{m.det_lerp + 0.0:.3f}</b></span>, "
            f"<span style='color:{ROLE['polar']}'>polar det = "
            f"<b class='p2-det-polar'>{m.det_polar + 0.0:.3f}</b></span>"
        )
        self.message.value = ""

    def savefig(self, path, **kwargs):
        """Save the current picture with matplotlib (Agg, no pyplot); returns the path."""
        return mpl.savefig(self.model.scene, path, **kwargs)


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

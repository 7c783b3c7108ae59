"""What every app has: a scene, its live canvas, a message line, savefig and hotkeys.

An app is an ``ipywidgets.VBox`` of class ``p2-app``. Its live path is one way:
a control event calls the mathematics, the scene updates its items, and the
canvas paints them (:meth:`App.repaint`). ``app.figure`` is the scene model (it
holds the numbers the picture shows: ``residual``, ``det_lerp``...).
"""

import ipywidgets as W
import numpy as np

from ..controls import Hotkeys, Player, guarded, message_line, say, t_slider
from ..paint import mpl
from ..paint.canvas import LiveCanvas
from ..scene.core import Panel
from ..style import ROLE

__all__ = ["App", "MatrixDrag"]

_NOTEBOOK_CSS = f"""
<style>
.p2-app .p2-canvas {{ max-width: 100%; }}
.p2-app:focus {{ outline: 2px solid {ROLE["focus"]}; outline-offset: 2px; }}
</style>
"""


class App(W.VBox):
    """Base of the apps; subclasses set ``self.figure`` and call :meth:`_finish`."""

    figure = None
    canvas_class = "p2-canvas"

    def _start(self):
        self.message = message_line()
        self.add_class("p2-app")

    def _say(self, text):
        say(self.message, text)

    def guard(self, fn):
        return guarded(self._say)(fn)

    def _make_canvas(self):
        self.live = LiveCanvas(self.figure.scene, css_class=self.canvas_class)
        return self.live.widget

    def repaint(self):
        """Paint the scene as it is now (the live layer; the static one if it changed)."""
        self.live.paint()

    def hotkeys(self, keys, legend, scope="app"):
        self.hotkey_widget = Hotkeys(
            {k: self.guard(f) for k, f in keys.items()},
            legend=legend,
            scope=scope,
            report=self._say,
        )
        return self.hotkey_widget

    # -- pieces several apps have
    def _make_readout(self):
        """The readout line ``self.readout`` (class ``p2-readout``)."""
        self.readout = W.HTML()
        self.readout.add_class("p2-readout")
        return self.readout

    def _make_t_controls(self, t, width="24em", repeat=False, ghosts=True):
        """The t slider ``self.t``, its ``player`` (``play`` its widget), and ``ghosts``.

        ``ghosts`` is the ghost-frames checkbox (class ``p2-ghosts``); with
        ``ghosts=False`` there is none.
        """
        self.t = t_slider(t, width)
        self.player = Player(self.t, self._say, repeat=repeat)
        self.play = self.player.widget
        if ghosts:
            self.ghosts = W.Checkbox(
                value=False,
                description="ghost frames",
                indent=False,
                layout=W.Layout(width="auto"),
            )
            self.ghosts.add_class("p2-ghosts")

    def _t_keys(self):
        """The keys of the t controls: Space plays or pauses, Left/Right step t by 0.05."""
        return {
            "Space": self.player.toggle,
            "ArrowLeft": lambda: self.step(-0.05),
            "ArrowRight": lambda: self.step(0.05),
        }

    def step(self, dt):
        """Move t by ``dt``, staying in [0, 1] (apps with a t slider)."""
        self.t.value = float(np.clip(round(self.t.value + dt, 6), 0.0, 1.0))

    def turn(self, degrees):
        """Turn theta by ``degrees``, wrapping round at +-180 (apps with a theta slider)."""
        value = self.theta.value + degrees
        self.theta.value = (value + 180.0) % 360.0 - 180.0 if abs(value) > 180 else value

    def _reset_ends(self, first, second):
        """Play stops; ``first``, ``second`` and t go back to ``self._start_state``."""
        E0, E1, t = self._start_state
        self.play.playing = False
        first.set_value(E0)
        second.set_value(E1)
        self.t.value = t

    def _on_t(self, change):
        self.figure.update(t=change["new"])
        self.repaint()

    def _on_ghosts(self, change):
        self.figure.set_ghosts(change["new"])
        self.repaint()

    def _drag_input(self, panel, matrix_input):
        """Dragging the column tips in the scene's panel ``panel`` (a name) sets the input.

        The scene's axes hold still during a drag (see :class:`MatrixDrag`).
        """
        self.drag = MatrixDrag(
            self.live,
            self.figure.handle_at,
            lambda: getattr(self.figure, panel),
            lambda: matrix_input.value,
            self.guard(matrix_input.set_value),
            scenes=[self.figure],
        )

    def savefig(self, path, **kwargs):
        """Write the picture as it is now (the same scene, painted by matplotlib)."""
        return mpl.savefig(self.figure.scene, path, **kwargs)

    @staticmethod
    def css():
        return W.HTML(_NOTEBOOK_CSS)


class MatrixDrag:
    """Drag the tips of a matrix's column arrows on a live canvas.

    ``handle_at(x, y)`` finds a tip (picture pixels), and the panel's pixel-to-data
    map *as it was at mouse-down* converts the pointer, so the tip stays under the
    pointer even when the new matrix widens the axes. The new matrix goes to
    ``set_matrix(M)``. Entries are rounded to 0.05, so the matrix shown stays readable.
    ``released()`` is called when the button is let go (an app may change its layout
    then, not during the drag: that would move the canvas under the pointer).
    """

    def __init__(
        self, live, handle_at, panel, get_matrix, set_matrix, scenes=(), step=0.05, released=None
    ):
        self.handle_at, self.panel, self.released = handle_at, panel, released
        self.get_matrix, self.set_matrix, self.step = get_matrix, set_matrix, float(step)
        self.live, self.scenes = live, tuple(scenes)
        self.column = None
        live.on_mouse(down=self.down, move=self.move, up=self.up)

    def down(self, x, y):
        self.column = self.handle_at(x, y)
        if self.column is not None:
            p = self.panel()
            self._map = Panel(p.rect, p.xlim, p.ylim)  # frozen until mouse-up
            for s in self.scenes:  # and the axes with it: no static repaint per move
                s.hold_limits = True

    def move(self, x, y):
        if self.column is None:
            return
        tip = self._map.to_data(x, y)
        tip = np.round(np.round(tip / self.step) * self.step, 10)
        M = np.array(self.get_matrix(), dtype=float)
        if M.shape == (3, 3):  # the arrows start at the translation
            tip = tip - M[:2, 2]
        if np.allclose(M[:2, self.column], tip):
            return
        M[:2, self.column] = tip
        self.set_matrix(M)

    def up(self, x=None, y=None):
        if self.column is None:
            return
        if x is not None and y is not None:
            self.move(x, y)  # where the button was let go
        self.column = None
        for s in self.scenes:  # now fit the axes to the new matrix
            s.release_limits()
        self.live.paint()
        if self.released is not None:
            self.released()

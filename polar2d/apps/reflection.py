"""The reflection explorer: a mirror image (det M < 0) factored two ways.

Left, the rotation form ``M = R S`` that :func:`polar2d.polar` returns: R is always
a rotation, so the flip is in S (one negative eigenvalue, its axis dashed). Right,
the classical form ``M = Q P`` (``polar(M, allow_reflection=True)``): Q is a
reflection and P a pure stretch. Type M or choose a preset; R resets (key).
"""

import functools

from ..controls import matrix_html
from ..presets import PRESETS
from ..scene.reflection import ReflectionScene
from ..style import NOTEBOOK
from .base import App
from .inputs import MatrixInput, singular_message

__all__ = ["ReflectionExplorer", "reflection_explorer"]


class ReflectionExplorer(App):
    """The rotation form against the classical form (see :func:`reflection_explorer`).

    Attributes
    ----------
    matrix : MatrixInput
        M, typed or a preset; singular matrices are refused with a message.
    readout : ipywidgets.HTML
        The four factors as matrices (class ``p2-readout``).
    figure : polar2d.scene.reflection.ReflectionScene
        Painted live on ``live.widget`` (class ``p2-reflection-figure``).
    """

    canvas_class = "p2-reflection-figure"

    def __init__(self, M=None, **kwargs):
        super().__init__(**kwargs)
        self._start()
        M = PRESETS["reflection"] if M is None else M
        self.matrix = MatrixInput(M, "M", validate=functools.partial(singular_message, name="M"))
        self.message = self.matrix.message
        self._make_readout()
        self.figure = ReflectionScene(self.matrix.value, NOTEBOOK)
        canvas = self._make_canvas()
        self.matrix.observe_value(self._on_matrix)
        self._start_M = self.matrix.value
        keys = self.hotkeys({"r": self.reset}, "keys (pointer over the app): R reset")
        self.children = [self.css(), self.matrix, canvas, keys, self.readout]
        self.add_class("p2-reflection-explorer")
        self._refresh_text()
        self.repaint()

    def reset(self):
        """Back to the matrix the app started with."""
        self.matrix.set_value(self._start_M)

    def _on_matrix(self, M):
        # an error goes back to the input, which keeps its last good matrix; so does the picture
        old = self.figure.M
        try:
            self.figure.update(M=M)
        except Exception:
            self.figure.update(M=old)
            raise
        self._refresh_text()
        self.repaint()

    def _refresh_text(self):
        f = self.figure
        td = "<td style='padding:4px 14px;vertical-align:middle'>"
        self.readout.value = (
            "<table class='p2-reflection-table' style='border-collapse:collapse'><tr>"
            f"{td}rotation form: M = R S</td>{td}R = {matrix_html(f.R)}</td>"
            f"{td}S = {matrix_html(f.S)}</td></tr><tr>"
            f"{td}classical form: M = Q P</td>{td}Q = {matrix_html(f.Q)}</td>"
            f"{td}P = {matrix_html(f.P)}</td></tr></table>"
        )


def reflection_explorer(M=None):
    """A matrix with det < 0 as ``R S`` (R a rotation) and as ``Q P`` (Q a reflection).

    Returns a :class:`ReflectionExplorer`, an ``ipywidgets.VBox``: display it last in a cell.

    Parameters
    ----------
    M : array_like, shape (2, 2), optional
        Default: the "reflection" preset (a mirror, scaled and rotated).

    Examples
    --------
    >>> app = reflection_explorer()
    >>> round(app.figure.det_R, 12), round(app.figure.det_Q, 12)
    (1.0, -1.0)
    >>> bool(app.figure.eig_S[-1] < 0), bool(app.figure.eig_P[-1] > 0)
    (True, True)
    """
    return ReflectionExplorer(M)

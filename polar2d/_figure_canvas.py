"""Where a matplotlib figure lives: an ipympl widget canvas, or Agg shown as an Image.

Figures are made with :func:`new_figure`, never through ``pyplot``, so a figure is
shown only where a widget layout puts it (no second copy under the cell). Inside a
Jupyter kernel with ipympl installed the canvas is ipympl's widget; elsewhere (tests,
scripts) it is Agg, and :func:`figure_widget` wraps it in an ``ipywidgets.Image``
refreshed on each draw. Set ``POLAR2D_CANVAS=agg`` or ``=ipympl`` to force one.
"""

import importlib
import importlib.util
import io
import os
import sys
import warnings
from base64 import b64encode

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["new_figure", "figure_widget"]

#: the default figure size (inches) and dpi; presentation style changes the size
DEFAULT_SIZE = {False: (8.0, 3.6), True: (8.6, 3.7)}


def _canvas_kind(canvas=None):
    """``"ipympl"`` or ``"agg"``: the argument, ``$POLAR2D_CANVAS``, or what fits."""
    kind = canvas or os.environ.get("POLAR2D_CANVAS", "auto")
    kind = kind.lower()
    if kind not in ("auto", "ipympl", "agg"):
        raise ValueError(f"canvas must be 'auto', 'ipympl' or 'agg', got {canvas!r}")
    if kind != "auto":
        return kind
    # ipympl only where a kernel can talk to a browser; Agg in scripts and tests
    ip = None
    if "IPython" in sys.modules:
        ip = sys.modules["IPython"].get_ipython()
    if ip is None or getattr(ip, "kernel", None) is None:
        return "agg"
    if importlib.util.find_spec("ipympl") is None:
        return "agg"
    return "ipympl"


def _ipympl_backend():
    """``ipympl.backend_nbagg``, imported without switching the pyplot backend.

    ``import ipympl`` calls ``matplotlib.use("module://ipympl.backend_nbagg")`` when
    matplotlib is already imported; with pyplot loaded that switches the student's
    backend and closes all their open figures. The apps need only ipympl's Canvas
    class, so ``matplotlib.use`` is made a no-op for the time of the import.
    """
    mod = sys.modules.get("ipympl.backend_nbagg")
    if mod is not None:
        return mod
    real_use = matplotlib.use
    matplotlib.use = lambda *args, **kwargs: None
    try:
        return importlib.import_module("ipympl.backend_nbagg")
    finally:
        matplotlib.use = real_use


class _ImageCanvas(FigureCanvasAgg):
    """An Agg canvas shown through an ``ipywidgets.Image`` (when ipympl is missing).

    ``draw_idle`` draws at once (as Agg does) and, once a widget has been asked for,
    sends the new PNG to it. ``add_class`` and ``_dom_classes`` go to the widget, so
    code written for ipympl's canvas works unchanged.
    """

    def __init__(self, figure=None):
        super().__init__(figure)
        self._widget = None

    @property
    def widget(self):
        if self._widget is None:
            import ipywidgets

            self._widget = ipywidgets.Image(format="png")
            self.draw()  # renders and pushes the first picture
        return self._widget

    def add_class(self, name):
        self.widget.add_class(name)

    @property
    def _dom_classes(self):
        return self.widget._dom_classes

    def _push(self):
        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(np.asarray(self.buffer_rgba())).save(buf, format="png")
        self._widget.value = buf.getvalue()

    def draw(self, *args, **kwargs):
        super().draw(*args, **kwargs)
        if self._widget is not None:
            self._push()


_figure_count = [0]


def new_figure(figsize=None, dpi=None, canvas=None):
    """A matplotlib Figure on an ipympl widget canvas or an Agg canvas, outside pyplot.

    Parameters
    ----------
    figsize : (float, float), optional
        Inches; default from the current style (8 x 3.6, or 8.6 x 3.7 in presentation).
    dpi : float, optional
        Default 100.
    canvas : {"auto", "ipympl", "agg"}, optional
        ``"auto"`` (default, or ``$POLAR2D_CANVAS``) picks ipympl inside a Jupyter
        kernel where it is installed, Agg elsewhere.

    Notes
    -----
    The figure is not registered with ``pyplot``: it never shows by itself, so a
    widget layout can place ``fig.canvas`` (or :func:`figure_widget`) exactly once.
    The ipympl canvas gets no header, footer, toolbar or resize handle; a manager is
    attached because the canvas routes browser messages (resize, draw) through it.

    Examples
    --------
    >>> fig = new_figure(canvas="agg")
    >>> tuple(fig.canvas.get_width_height())
    (800, 360)
    """
    from .plotting import presentation_on

    fig = Figure(figsize=figsize or DEFAULT_SIZE[presentation_on()], dpi=dpi or 100)
    fig.patch.set_facecolor("white")
    if _canvas_kind(canvas) == "ipympl":
        backend = _ipympl_backend()
        Canvas, FigureManager = backend.Canvas, backend.FigureManager

        c = Canvas(fig)
        _figure_count[0] += 1
        with warnings.catch_warnings():
            # ipympl's own Toolbar trips a traitlets DeprecationWarning; not ours to fix
            warnings.simplefilter("ignore", DeprecationWarning)
            manager = FigureManager(c, 1000 + _figure_count[0])
        c.header_visible = False
        c.footer_visible = False
        c.toolbar_visible = False
        c.resizable = False
        c.capture_scroll = False
        # the toolbar reports the cursor position on every mouse move; not needed
        toolbar = getattr(manager, "toolbar", None)
        cid = getattr(toolbar, "_id_drag", None)
        if cid is not None:
            c.mpl_disconnect(cid)
    else:
        _ImageCanvas(fig)
    return fig


def figure_widget(fig):
    """The ipywidget that shows `fig`: the ipympl canvas itself, or an Image for Agg.

    An ipympl canvas gets its first picture here (``_data_url`` and ``_size``), so a
    browser view shows the figure as soon as it exists, before its first round trip
    to the kernel -- and exported notebooks show a picture too.
    """
    canvas = fig.canvas
    if isinstance(canvas, _ImageCanvas):
        return canvas.widget
    try:
        from ipywidgets import DOMWidget
    except ImportError:  # pragma: no cover - ipywidgets is a dependency
        DOMWidget = ()
    if isinstance(canvas, DOMWidget):
        if getattr(canvas, "_data_url", "") is None and hasattr(canvas, "manager"):
            _first_picture(canvas)
        return canvas
    # a figure made elsewhere (e.g. pyplot with Agg): show a picture of it
    img = _ImageCanvas(fig)
    return img.widget


def _first_picture(canvas):
    """Keep a PNG of the figure as the ipympl canvas's initial ``_data_url``.

    The PNG comes from ``savefig``, not from ``canvas.draw()``: a draw before any view
    exists makes ipympl queue an image message that the browser view later fails to
    paint ("Error setting state: ... drawImage ... broken"), as the browser tests saw.
    """
    buf = io.BytesIO()
    canvas.figure.savefig(buf, format="png", dpi="figure")
    canvas._data_url = "data:image/png;base64," + b64encode(buf.getvalue()).decode("ascii")
    w, h = canvas.figure.bbox.size
    ratio = getattr(canvas, "device_pixel_ratio", 1) or 1
    canvas._size = (float(w / ratio), float(h / ratio))
    w, h = canvas.figure.bbox.size
    ratio = getattr(canvas, "device_pixel_ratio", 1) or 1
    canvas._size = (float(w / ratio), float(h / ratio))

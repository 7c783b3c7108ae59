"""Figures for the lessons, built once and updated in place.

Every figure here is a small class: the constructor draws all artists once, with fixed
axis limits, and ``update(...)`` moves them (``set_xy``, ``set_data``, ``set_text``) and
asks the canvas to redraw with ``fig.canvas.draw_idle()``. Nothing is cleared,
re-created or re-laid-out on an update, so a slider feels smooth.

- :class:`KnobFigure` -- the knob: a shape under ``M`` and under ``R(theta)``, the
  residual ``r(theta)`` over a full turn, and the unit vector of
  ``[m11 + m22, m21 - m12]`` on a circle.
- :class:`InterpFigure` -- naive lerp and polar interpolation side by side, and the
  area (det) against ``t`` for both.
- :class:`TRSFigure` -- column-norm read-off against the polar rotation (lesson 4).
- :func:`draw_symmetric` -- a symmetric matrix as an ellipse with its principal axes.
- :func:`newton_convergence` -- the Newton iterates of ``X <- (X + X^-T) / 2``.

Where figures live (the canvas)
-------------------------------
Figures are made with :func:`new_figure`, never through ``pyplot``, so a figure is
shown only where a widget layout puts it (no second copy under the cell). Inside a
Jupyter kernel with ipympl installed the canvas is ipympl's widget; elsewhere (tests,
scripts, benchmarks, the CLI) it is Agg, and :func:`figure_widget` wraps it in an
``ipywidgets.Image`` refreshed on each ``draw_idle``. Set ``POLAR2D_CANVAS=agg`` or
``=ipympl`` to force one. Figures are ``8 x 3.6`` inches at 100 dpi (800 x 360
pixels); :func:`set_presentation` switches to large fonts and thick lines.

Read the source with ``polar2d.plotting.KnobFigure??`` in a notebook.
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
from matplotlib.backend_bases import DrawEvent
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Polygon
from matplotlib.ticker import MaxNLocator

import polar2d as p2

from . import shapes

__all__ = [
    "COLORS",
    "new_figure",
    "figure_widget",
    "set_presentation",
    "presentation_on",
    "draw_symmetric",
    "SymmetricArtist",
    "KnobFigure",
    "InterpFigure",
    "TRSFigure",
    "NewtonFigure",
    "newton_convergence",
]

# Okabe & Ito's colour-blind-safe palette (https://jfly.uni-koeln.de/color/).
COLORS = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
    "grey": "#8C8C8C",
}
# one meaning per colour, the same in every figure
C_M = COLORS["blue"]  # the shape under M
C_ROT = COLORS["orange"]  # the shape under R(theta); the current knob angle
C_STAR = COLORS["green"]  # the atan2 solution theta*
C_LERP = COLORS["vermillion"]  # naive entrywise interpolation
C_POLAR = COLORS["blue"]  # polar interpolation
C_REF = COLORS["grey"]  # reference outlines: the untransformed shape, start and end

_STYLES = {
    False: {
        "figsize": (8.0, 3.6),
        "dpi": 100,
        "title_lerp": "naive lerp: (1−t) M0 + t M1",
        "title_polar": "polar: angle and S interpolated",
        "title_res": "knob residual r(θ) = (RᵀM)₁₂ − (RᵀM)₂₁",
        "font": 9.5,
        "title": 10.5,
        "legend": 8.5,
        "lw": 2.0,
        "lw_ref": 1.2,
        "ms": 7.0,
    },
    True: {
        "figsize": (8.6, 3.7),
        "dpi": 100,
        "title_lerp": "naive lerp",
        "title_polar": "polar interpolation",
        "title_res": "residual r(θ)",
        "font": 13.0,
        "title": 15.0,
        "legend": 12.0,
        "lw": 3.5,
        "lw_ref": 2.0,
        "ms": 11.0,
    },
}
_state = {"presentation": False}


def set_presentation(on=True):
    """Large fonts and thick lines for figures built afterwards; returns the old setting.

    Examples
    --------
    >>> old = set_presentation(True)
    >>> presentation_on()
    True
    >>> _ = set_presentation(old)
    """
    old = _state["presentation"]
    _state["presentation"] = bool(on)
    return old


def presentation_on():
    """Whether :func:`set_presentation` is on."""
    return _state["presentation"]


def _style():
    return _STYLES[_state["presentation"]]


# --------------------------------------------------------------------------- canvases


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
    st = _style()
    fig = Figure(figsize=figsize or st["figsize"], dpi=dpi or st["dpi"])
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


# --------------------------------------------------------------------------- helpers


def _nice_limit(r, step=0.5, minimum=1.2):
    """Round a half-width up to a multiple of `step`, so limits rarely change."""
    r = max(float(r) * 1.12, minimum)
    return step * np.ceil(r / step - 1e-9)


def _style_axes(ax, title=None, xlabel=None, ylabel=None):
    st = _style()
    ax.tick_params(labelsize=st["font"])
    if title:
        ax.set_title(title, fontsize=st["title"])
    if xlabel:
        ax.set_xlabel(xlabel, fontsize=st["font"], labelpad=1)
    if ylabel:
        ax.set_ylabel(ylabel, fontsize=st["font"], labelpad=1)
    ax.set_autoscale_on(False)
    ax.grid(True, color="#e6e6e6", lw=0.8, zorder=0)
    ax.set_axisbelow(True)


def _legend_below(ax, ncols=3, offset=0.1):
    st = _style()
    return ax.legend(
        loc="upper center",
        bbox_to_anchor=(0.5, -offset),
        ncols=ncols,
        fontsize=st["legend"],
        frameon=False,
        borderaxespad=0.0,
        handlelength=1.5,
        columnspacing=1.0,
        handletextpad=0.4,
    )


def _square(ax, lim, center=(0.0, 0.0)):
    cx, cy = center
    ax.set_xlim(cx - lim, cx + lim)
    ax.set_ylim(cy - lim, cy + lim)
    ax.set_aspect("equal", adjustable="box")
    loc = MaxNLocator(nbins=5, steps=[1, 2, 5, 10])
    ax.xaxis.set_major_locator(loc)
    ax.yaxis.set_major_locator(MaxNLocator(nbins=5, steps=[1, 2, 5, 10]))


def _as_shape(shape):
    """Normalise a shape argument to ("polygon", (N,2)) or ("lines", [(k,2), ...])."""
    if shape is None:
        shape = "letter"
    if isinstance(shape, str):
        name = shape.lower()
        if name in ("letter", "f", "letter_f"):
            return "polygon", shapes.letter_f()
        if name == "circle":
            return "polygon", shapes.circle()
        if name == "grid":
            return "lines", shapes.unit_grid()
        raise ValueError(f"shape must be 'letter', 'circle', 'grid' or points, got {shape!r}")
    if isinstance(shape, (list, tuple)) and shape and np.ndim(shape[0]) == 2:
        return "lines", [np.asarray(p, dtype=float) for p in shape]
    P = np.asarray(shape, dtype=float)
    if P.ndim != 2 or P.shape[1] != 2 or len(P) < 2:
        raise ValueError(f"shape points must have shape (N, 2), got {P.shape}")
    return "polygon", P


def _joined(lines):
    """Polylines joined into one array with NaN rows between them (one Line2D)."""
    out = []
    for p in lines:
        out.append(p)
        out.append(np.full((1, 2), np.nan))
    return np.vstack(out[:-1])


class _ShapeArtist:
    """A shape drawn once (filled polygon, or polylines) and moved by ``set_points``."""

    def __init__(
        self, ax, kind, points, color, fill=True, alpha=0.3, lw=2.0, ls="-", label=None, zorder=3
    ):
        self.kind = kind
        self.base = points if kind == "polygon" else _joined(points)
        P = self.base
        if kind == "polygon":
            self.artist = Polygon(
                P,
                closed=True,
                facecolor=color if fill else "none",
                edgecolor=color,
                alpha=None,
                lw=lw,
                ls=ls,
                label=label,
                zorder=zorder,
            )
            if fill:
                self.artist.set_facecolor(matplotlib.colors.to_rgba(color, alpha))
            ax.add_patch(self.artist)
        else:
            (self.artist,) = ax.plot(
                P[:, 0], P[:, 1], color=color, lw=lw, ls=ls, label=label, zorder=zorder
            )

    def set_points(self, P):
        if self.kind == "polygon":
            self.artist.set_xy(P)
        else:
            self.artist.set_data(P[:, 0], P[:, 1])

    def points(self):
        """The drawn points (copy), for tests."""
        if self.kind == "polygon":
            return np.array(self.artist.get_xy())
        return np.column_stack(self.artist.get_data())

    def show(self, A):
        """Draw the base shape mapped by the 2x2 or 3x3 matrix A."""
        self.set_points(shapes.transform(A, self.base))

    def set_visible(self, on):
        self.artist.set_visible(on)


def _fmt(x, digits=2):
    x = float(x)
    if abs(x) < 0.5 * 10.0**-digits:
        x = 0.0
    return f"{x:.{digits}f}"


class _FigureView:
    """Shared plumbing: the Figure, its widget, redraws and display in a notebook."""

    fig = None

    @property
    def canvas(self):
        return self.fig.canvas

    @property
    def widget(self):
        """The ipywidget that shows this figure (place it in a layout once)."""
        return figure_widget(self.fig)

    def draw_idle(self):
        self.fig.canvas.draw_idle()

    # -- fast redraws: the static part is rendered once and kept as a picture
    _moving = ()
    _background = None
    _background_key = None
    static_dirty = True

    def _install_fast_draw(self, moving):
        """Redraw only `moving` artists over a saved background (blitting).

        The canvas's ``draw`` (what ``draw_idle`` and ipympl's draw requests end in)
        is replaced, on this canvas only, by one that restores the saved picture of
        everything else and draws just the artists a slider moves. Whoever changes
        a static artist sets ``static_dirty``; the next draw is then a full one, and
        so is any draw after a change of size or dpi. ``savefig`` is untouched.
        """
        canvas = self.fig.canvas
        if not isinstance(canvas, FigureCanvasAgg):
            return
        self._moving = tuple(moving)
        self.static_dirty = True
        canvas.draw = self._fast_draw
        # counters for tests and benchmarks
        self.draw_counts = {"full": 0, "fast": 0}

    def _fast_draw(self, *args, **kwargs):
        canvas = self.fig.canvas
        key = (tuple(canvas.get_width_height(physical=True)), self.fig.dpi)
        full = self.static_dirty or self._background is None or key != self._background_key
        if full:
            shown = [(a, a.get_visible()) for a in self._moving]
            for a, _ in shown:
                a.set_visible(False)
            try:
                FigureCanvasAgg.draw(canvas)
            finally:
                for a, vis in shown:
                    a.set_visible(vis)
            self._background = canvas.copy_from_bbox(self.fig.bbox)
            self._background_key = key
            self.static_dirty = False
            self.draw_counts["full"] += 1
        else:
            canvas.restore_region(self._background)
            self.draw_counts["fast"] += 1
        renderer = canvas.get_renderer()
        for a in self._moving:
            if a.get_visible():
                a.draw(renderer)
        if not full:  # a full draw has announced itself already
            DrawEvent("draw_event", canvas, renderer)._process()
        # hand the new pixels on, as the canvas's own draw would
        if isinstance(canvas, _ImageCanvas):
            if canvas._widget is not None:
                canvas._push()
        elif hasattr(canvas, "manager") and hasattr(canvas, "_png_is_old"):
            canvas._png_is_old = True
            canvas.manager.refresh_all()
            # before a browser view exists ipympl keeps the picture as bare base64 in
            # _data_url, which a view created later cannot load; give it its data: prefix
            url = getattr(canvas, "_data_url", None)
            if getattr(canvas, "syncing_data_url", False) and isinstance(url, str):
                if not url.startswith("data:"):
                    canvas._data_url = "data:image/png;base64," + url

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def savefig(self, *args, **kwargs):
        """``fig.savefig``, for pictures of the current state."""
        return self.fig.savefig(*args, **kwargs)


# --------------------------------------------------------------------------- S ellipse


class SymmetricArtist:
    """A symmetric 2x2 matrix drawn as an ellipse with its two principal axes.

    The ellipse is the image of the unit circle under ``S``; the axes are the
    eigenvectors ``v_i`` drawn from ``-|lambda_i| v_i`` to ``|lambda_i| v_i``, solid
    for a positive eigenvalue and dashed for a negative one (a flip along that axis).

    Attributes
    ----------
    ellipse : Line2D
    axes : list of two Line2D, largest ``|lambda|`` first
    labels : list of two Text
    eigenvalues, eigenvectors : ndarray
        The current ``lambda_i`` and unit ``v_i`` (columns), largest ``|lambda|`` first.
    """

    def __init__(
        self,
        S,
        ax,
        center=(0.0, 0.0),
        color=None,
        label="S (unit circle)",
        axis_colors=None,
        show_labels=True,
    ):
        st = _style()
        color = color or COLORS["purple"]
        axis_colors = axis_colors or (COLORS["vermillion"], COLORS["sky"])
        self.ax = ax
        self.center = np.asarray(center, dtype=float)
        self._circle = shapes.circle(129)
        (self.ellipse,) = ax.plot([], [], color=color, lw=st["lw"], label=label, zorder=4)
        self.axes = []
        self.labels = []
        for k in range(2):
            (line,) = ax.plot(
                [],
                [],
                color=axis_colors[k],
                lw=st["lw"],
                zorder=5,
                solid_capstyle="round",
                label=f"principal axis {k + 1}",
            )
            self.axes.append(line)
            txt = ax.text(
                0,
                0,
                "",
                color=axis_colors[k],
                fontsize=st["legend"],
                ha="center",
                va="center",
                zorder=6,
                bbox=dict(fc="white", ec="none", alpha=0.8, pad=1.0),
            )
            txt.set_visible(show_labels)
            self.labels.append(txt)
        self.update(S, redraw=False)

    def update(self, S, redraw=True):
        S = np.asarray(S, dtype=float)
        if S.shape != (2, 2):
            raise ValueError(f"S must have shape (2, 2), got {S.shape}")
        S = 0.5 * (S + S.T)
        lam, V = np.linalg.eigh(S)
        order = np.argsort(-np.abs(lam), kind="stable")
        lam, V = lam[order], V[:, order]
        # eigenvectors have no sign of their own: point them to the right (or up)
        flip = (V[0] < -1e-12) | ((np.abs(V[0]) <= 1e-12) & (V[1] < 0))
        V = np.where(flip, -V, V)
        self.eigenvalues, self.eigenvectors = lam, V
        E = self._circle @ S.T + self.center
        self.ellipse.set_data(E[:, 0], E[:, 1])
        for k in range(2):
            half = abs(lam[k]) * V[:, k]
            a, b = self.center - half, self.center + half
            self.axes[k].set_data([a[0], b[0]], [a[1], b[1]])
            self.axes[k].set_linestyle("-" if lam[k] >= 0 else "--")
            # beside the outer half of the axis, on its left: inside the picture
            normal = np.array([-V[1, k], V[0, k]])
            tip = self.center + 0.65 * abs(lam[k]) * V[:, k] + 0.15 * normal
            self.labels[k].set_ha(
                "left" if normal[0] > 0.3 else "right" if normal[0] < -0.3 else "center"
            )
            self.labels[k].set_va(
                "bottom" if normal[1] > 0.3 else "top" if normal[1] < -0.3 else "center"
            )
            self.labels[k].set_position(tip)
            self.labels[k].set_text(f"λ{k + 1}={lam[k]:.2f}")
        if redraw and self.ax.figure.canvas is not None:
            self.ax.figure.canvas.draw_idle()
        return self

    @property
    def fig(self):
        return self.ax.figure

    def _repr_mimebundle_(self, **kwargs):
        # a figure of its own (draw_symmetric without ax) shows itself as the last line
        if getattr(self, "own_figure", False):
            return figure_widget(self.fig)._repr_mimebundle_(**kwargs)
        return {"text/plain": f"<SymmetricArtist eigenvalues={self.eigenvalues.round(3)}>"}


def draw_symmetric(S, ax=None, center=(0.0, 0.0), **kwargs):
    """Draw a symmetric 2x2 matrix as an ellipse with its principal axes.

    Parameters
    ----------
    S : array_like, shape (2, 2)
        Symmetric (it is symmetrised first). A negative eigenvalue is drawn dashed.
    ax : matplotlib Axes, optional
        Where to draw; a new square figure when omitted (limits fixed to fit).
    center : (float, float)

    Returns
    -------
    SymmetricArtist
        ``.update(S)`` moves the ellipse and axes in place.

    Examples
    --------
    >>> art = draw_symmetric([[2.0, 1.0], [1.0, 2.0]])
    >>> art.eigenvalues
    array([3., 1.])
    >>> np.abs(art.axes[0].get_xydata()).round(4)     # +-3 (1, 1)/sqrt(2)
    array([[2.1213, 2.1213],
           [2.1213, 2.1213]])
    """
    own = ax is None
    if own:
        fig = new_figure(figsize=(3.6, 4.0))
        ax = fig.add_axes([0.15, 0.26, 0.8, 0.67])
        S_ = np.asarray(S, dtype=float)
        lim = _nice_limit(np.abs(np.linalg.eigvalsh(0.5 * (S_ + S_.T))).max() + 0.3)
        _style_axes(ax, title="symmetric factor S", xlabel="x", ylabel="y")
        _square(ax, lim, center)
    art = SymmetricArtist(S, ax, center=center, **kwargs)
    art.own_figure = own
    if own:
        _legend_below(ax, ncols=1, offset=0.12)
    return art


# --------------------------------------------------------------------------- knob


def _knob_vector(M):
    M = np.asarray(M, dtype=float)
    return np.array([M[0, 0] + M[1, 1], M[1, 0] - M[0, 1]])


def is_degenerate_knob(M, rtol=1e-12):
    """True when ``m11 + m22 = m21 - m12 = 0`` (to `rtol` of the size of M).

    Then ``R(theta)^T M`` is symmetric for every theta.

    Examples
    --------
    >>> is_degenerate_knob([[1, 0], [0, -1]]), is_degenerate_knob([[0, -1], [1, 0]])
    (True, False)
    """
    M = np.asarray(M, dtype=float)
    return bool(np.hypot(*_knob_vector(M)) <= rtol * max(np.linalg.norm(M), 1e-300))


class KnobFigure(_FigureView):
    """The knob: turn theta until ``R(theta)^T M`` is symmetric.

    Three panels, drawn once:

    1. the shape (letter F) faint, under ``M`` (filled) and under ``R(theta)``
       (outline): at the right theta the outline is turned like ``M F``;
    2. the residual ``r(theta) = (R^T M)[0, 1] - (R^T M)[1, 0]`` over a full turn
       (-180 to 180 degrees), the current theta, the atan2 solution ``theta*`` and
       the other zero ``theta* + 180``;
    3. the unit circle with ``[m11 + m22, m21 - m12] / |.|`` (which is
       ``(cos theta*, sin theta*)``) and the current ``(cos theta, sin theta)``.

    Parameters
    ----------
    M : array_like, shape (2, 2)
    theta : float
        The knob angle in **radians** (as everywhere in ``polar2d``); the figure shows
        degrees.
    ax : sequence of three Axes, optional
        Draw into these (shape, residual, circle) instead of a new figure.
    fig : Figure, optional
        Draw into this figure (three axes are added).
    shape : optional
        ``"letter"`` (default), ``"circle"``, ``"grid"`` or points.
    show_answer : bool
        Mark ``theta*`` (default). False hides the marks until :meth:`set_show_answer`.

    Attributes
    ----------
    fig : Figure
    M, theta : the current matrix and angle (radians)
    theta_star : ``knob_angle(M)`` in radians
    degenerate : bool, every theta works
    """

    def __init__(self, M, theta=0.0, ax=None, fig=None, shape=None, canvas=None, show_answer=True):
        st = _style()
        self.show_answer = bool(show_answer)
        if ax is not None:
            self.ax_shape, self.ax_res, self.ax_circ = ax
            self.fig = self.ax_shape.figure
        else:
            self.fig = fig if fig is not None else new_figure(canvas=canvas)
            self.ax_shape = self.fig.add_axes([0.055, 0.2, 0.27, 0.69])
            self.ax_res = self.fig.add_axes([0.415, 0.2, 0.335, 0.69])
            self.ax_circ = self.fig.add_axes([0.785, 0.2, 0.195, 0.64])
        kind, base = _as_shape(shape)
        a1, a2, a3 = self.ax_shape, self.ax_res, self.ax_circ
        lw, ms = st["lw"], st["ms"]

        # 1. the shape under M and under R(theta)
        _style_axes(a1, title="F under M and under R(θ)")
        self.ref = _ShapeArtist(
            a1, kind, base, C_REF, fill=True, alpha=0.15, lw=st["lw_ref"], label="F", zorder=2
        )
        self.shape_M = _ShapeArtist(
            a1, kind, base, C_M, fill=True, alpha=0.35, lw=lw, label="M F", zorder=3
        )
        self.shape_R = _ShapeArtist(
            a1, kind, base, C_ROT, fill=False, lw=lw, ls="-", label="R(θ) F", zorder=4
        )
        _legend_below(a1, ncols=3)

        # 2. the residual over a full turn
        _style_axes(a2, title=st["title_res"], xlabel="θ (degrees)", ylabel="r(θ)")
        self._grid_deg = np.linspace(-180.0, 180.0, 361)
        a2.set_xlim(-188, 188)  # room for the marks at +-180
        a2.set_xticks([-180, -90, 0, 90, 180])
        a2.axhline(0.0, color="black", lw=0.8, zorder=1)
        (self.res_curve,) = a2.plot(
            [], [], color=COLORS["black"], lw=lw * 0.8, label="r(θ)", zorder=3
        )
        self.res_now_line = a2.axvline(0.0, color=C_ROT, lw=lw * 0.8, zorder=2)
        (self.res_now,) = a2.plot([], [], "o", color=C_ROT, ms=ms, label="current θ", zorder=5)
        (self.res_star,) = a2.plot(
            [], [], "D", color=C_STAR, ms=ms, zorder=6, label="θ* = atan2(m21−m12, m11+m22)"
        )
        (self.res_other,) = a2.plot(
            [],
            [],
            "D",
            mfc="white",
            mec=C_STAR,
            mew=2,
            ms=ms,
            zorder=6,
            label="θ* ± 180° (other zero)",
        )
        self.star_label = a2.annotate(
            "θ*",
            (0, 0),
            xytext=(0, 8),
            textcoords="offset points",
            ha="center",
            va="bottom",
            color=C_STAR,
            fontsize=st["title"],
            fontweight="bold",
            zorder=7,
        )
        self.other_label = a2.annotate(
            "θ*±180°",
            (0, 0),
            xytext=(0, 8),
            textcoords="offset points",
            ha="center",
            va="bottom",
            color=C_STAR,
            fontsize=st["legend"],
            zorder=7,
        )
        self.res_text = a2.text(
            0.02,
            0.97,
            "",
            transform=a2.transAxes,
            ha="left",
            va="top",
            fontsize=st["legend"],
            color="black",
            bbox=dict(fc="white", ec=C_ROT, alpha=0.9),
            zorder=8,
        )
        self.degenerate_text = a2.text(
            0.5,
            0.3,
            "degenerate knob:\nr(θ) = 0 for every θ",
            transform=a2.transAxes,
            ha="center",
            va="center",
            fontsize=st["title"],
            color=COLORS["vermillion"],
            bbox=dict(fc="white", ec=COLORS["vermillion"], alpha=0.9),
            zorder=10,
        )

        # 3. the unit circle
        _style_axes(a3)
        a3.set_title("unit vector of\n(m11+m22, m21−m12)", fontsize=st["legend"])
        circ = shapes.circle(181)
        a3.plot(circ[:, 0], circ[:, 1], color=C_REF, lw=st["lw_ref"], zorder=2)
        _square(a3, 1.3)
        a3.set_xticks([-1, 0, 1])
        a3.set_yticks([-1, 0, 1])
        (self.vec_star,) = a3.plot(
            [],
            [],
            color=C_STAR,
            lw=lw,
            marker="D",
            markevery=[1],
            ms=ms,
            label="(cos θ*, sin θ*)",
            zorder=4,
        )
        (self.vec_now,) = a3.plot(
            [],
            [],
            color=C_ROT,
            lw=lw,
            marker="o",
            markevery=[1],
            ms=ms * 0.8,
            label="(cos θ, sin θ)",
            zorder=5,
        )
        self.vec_star_label, self.vec_now_label = (
            a3.text(
                0,
                0,
                text,
                color=color,
                fontsize=st["title"],
                fontweight="bold",
                ha="center",
                va="center",
                zorder=6,
            )
            for text, color in (("θ*", C_STAR), ("θ", C_ROT))
        )
        _legend_below(a3, ncols=1)

        self.M = None
        self.theta = float(theta)
        self._lim = None
        self._set_matrix(M)
        self._set_theta(theta)
        if ax is None and fig is None:  # our own figure: redraw only what theta moves
            self._install_fast_draw(
                [
                    self.shape_R.artist,
                    self.res_now_line,
                    self.res_now,
                    self.vec_now,
                    self.vec_now_label,
                    self.res_text,
                ]
            )

    # -- updates
    def _set_matrix(self, M):
        self.static_dirty = True
        M = np.array(M, dtype=float)
        if M.shape != (2, 2) or not np.isfinite(M).all():
            raise ValueError(f"M must be a finite 2x2 matrix, got {M!r}")
        self.M = M
        self.theta_star = float(p2.knob_angle(M))
        self.degenerate = is_degenerate_knob(M)
        self.shape_M.show(M)
        # limits: fixed, rounded, changed only when M needs more room
        extent = max(
            np.abs(self.shape_M.points()).max(initial=0), np.abs(self.ref.points()).max(initial=0)
        )
        lim = _nice_limit(extent)
        if lim != self._lim:
            _square(self.ax_shape, lim)
            self._lim = lim
        r = p2.knob_residual(M, np.radians(self._grid_deg))
        self.res_curve.set_data(self._grid_deg, r)
        amp = float(np.hypot(*_knob_vector(M)))
        top = _nice_limit(amp, step=0.5, minimum=0.5)
        self.ax_res.set_ylim(-top, top)
        star = np.degrees(self.theta_star)
        other = star - 180.0 if star > 0 else star + 180.0
        self.res_star.set_data([star], [0.0])
        self.res_other.set_data([other], [0.0])
        self.star_label.xy = (star, 0.0)
        self.other_label.xy = (other, 0.0)
        c, s = np.cos(self.theta_star), np.sin(self.theta_star)
        self.vec_star.set_data([0.0, c], [0.0, s])
        self.vec_star_label.set_position((0.55 * c - 0.22 * s, 0.55 * s + 0.22 * c))
        for art in (
            self.res_star,
            self.res_other,
            self.vec_star,
            self.star_label,
            self.other_label,
            self.vec_star_label,
        ):
            art.set_visible(self.show_answer and not self.degenerate)
        self.degenerate_text.set_visible(self.degenerate)

    def set_show_answer(self, on=True):
        """Show or hide the marks of theta* (for exercises: find it first)."""
        self.show_answer = bool(on)
        self._set_matrix(self.M)
        self.draw_idle()
        return self

    def _set_theta(self, theta):
        self.theta = float(theta)
        R = p2.rotation(self.theta)
        self.shape_R.show(R)
        deg = np.degrees(self.theta)
        deg_w = (deg + 180.0) % 360.0 - 180.0
        if deg_w == -180.0 and deg > 0:
            deg_w = 180.0
        r = float(p2.knob_residual(self.M, self.theta))
        self.res_now_line.set_xdata([deg_w, deg_w])
        self.res_now.set_data([deg_w], [r])
        c, s = np.cos(self.theta), np.sin(self.theta)
        self.vec_now.set_data([0.0, c], [0.0, s])
        self.vec_now_label.set_position((1.17 * c, 1.17 * s))
        self.res_text.set_text(f"θ = {deg_w:.1f}°   r(θ) = {_fmt(r, 3)}")
        self.residual = r

    def update(self, M=None, theta=None):
        """Change the matrix and/or the angle (radians); only what changed is redrawn."""
        if M is not None:
            self._set_matrix(M)
        if M is not None or theta is not None:
            self._set_theta(self.theta if theta is None else theta)
            self.draw_idle()
        return self


# --------------------------------------------------------------------------- interpolation


def _det(A):
    return np.linalg.det(np.asarray(A)[..., :2, :2])


class InterpFigure(_FigureView):
    """Naive lerp and polar interpolation side by side, and the area against t.

    Panels: ``(1 - t) M0 + t M1`` applied to the shape; the polar interpolation (angle
    on the shortest arc, S lerped) applied to the same shape, with the same limits;
    and ``det`` of both against ``t`` with the current t marked. The start and end
    shapes are faint outlines in both panels; ghost frames at ``t = 0.25, 0.5, 0.75``
    can be switched on.

    Parameters
    ----------
    M0, M1 : array_like, shape (2, 2) or (3, 3)
        The ends (3x3: homogeneous affine, translation in the last column).
    t : float
        In [0, 1].
    shape : optional
        ``"letter"`` (default), ``"circle"``, ``"grid"``, an (N, 2) polygon or a list
        of (k, 2) polylines (e.g. ``shapes.unit_grid()``).
    ghosts : bool
        Show the ghost frames.
    ghost_ts : sequence of float

    Attributes
    ----------
    fig : Figure
    M0, M1, t : current ends and parameter
    M_lerp, M_polar : the two interpolated matrices at t
    det_lerp, det_polar : their determinants (area scale)
    """

    def __init__(
        self,
        M0,
        M1,
        t=0.0,
        shape=None,
        ghosts=False,
        ghost_ts=(0.25, 0.5, 0.75),
        ax=None,
        fig=None,
        canvas=None,
    ):
        st = _style()
        if ax is not None:
            self.ax_lerp, self.ax_polar, self.ax_area = ax
            self.fig = self.ax_lerp.figure
        else:
            self.fig = fig if fig is not None else new_figure(canvas=canvas)
            self.ax_lerp = self.fig.add_axes([0.05, 0.2, 0.29, 0.69])
            self.ax_polar = self.fig.add_axes([0.365, 0.2, 0.29, 0.69])
            self.ax_area = self.fig.add_axes([0.76, 0.2, 0.225, 0.69])
        kind, base = _as_shape(shape)
        lw, ms = st["lw"], st["ms"]
        self.ghost_ts = tuple(float(g) for g in ghost_ts)
        self._ghosts_on = bool(ghosts)

        self.panels = {}
        for key, ax_, color, title in (
            ("lerp", self.ax_lerp, C_LERP, st["title_lerp"]),
            ("polar", self.ax_polar, C_POLAR, st["title_polar"]),
        ):
            _style_axes(ax_, title=title)
            p = {
                "start": _ShapeArtist(
                    ax_,
                    kind,
                    base,
                    C_REF,
                    fill=False,
                    lw=st["lw_ref"],
                    ls="--",
                    label="t = 0",
                    zorder=2,
                ),
                "end": _ShapeArtist(
                    ax_,
                    kind,
                    base,
                    C_REF,
                    fill=False,
                    lw=st["lw_ref"],
                    ls=":",
                    label="t = 1",
                    zorder=2,
                ),
                "ghosts": [
                    _ShapeArtist(ax_, kind, base, color, fill=False, lw=st["lw_ref"], zorder=2)
                    for _ in self.ghost_ts
                ],
                "now": _ShapeArtist(
                    ax_, kind, base, color, fill=True, alpha=0.35, lw=lw, label="at t", zorder=4
                ),
            }
            for g in p["ghosts"]:
                g.artist.set_alpha(0.45)
                g.set_visible(self._ghosts_on)
            p["text"] = ax_.text(
                0.03,
                0.97,
                "",
                transform=ax_.transAxes,
                ha="left",
                va="top",
                fontsize=st["legend"],
                color=color,
                fontweight="bold",
                bbox=dict(fc="white", ec="none", alpha=0.85),
                zorder=10,
            )
            _legend_below(ax_, ncols=3)
            self.panels[key] = p
        self.ax_polar.tick_params(labelleft=False)

        a = self.ax_area
        _style_axes(a, title="area scale det M(t)", xlabel="t", ylabel="det")
        a.set_xlim(0.0, 1.0)
        a.set_xticks([0, 0.25, 0.5, 0.75, 1])
        a.set_xticklabels(["0", "", "0.5", "", "1"])
        a.axhline(0.0, color="black", lw=0.8, zorder=1)
        self._ts = np.linspace(0.0, 1.0, 101)
        (self.det_lerp_curve,) = a.plot([], [], color=C_LERP, lw=lw, label="lerp")
        (self.det_polar_curve,) = a.plot([], [], color=C_POLAR, lw=lw, ls="--", label="polar")
        self.t_line = a.axvline(0.0, color=COLORS["black"], lw=1.0, zorder=2)
        (self.det_lerp_dot,) = a.plot([], [], "o", color=C_LERP, ms=ms, zorder=5)
        (self.det_polar_dot,) = a.plot([], [], "s", color=C_POLAR, ms=ms * 0.8, zorder=6)
        _legend_below(a, ncols=2, offset=0.2)

        self._lim = None
        self.t = float(t)
        self._set_ends(M0, M1)
        self._set_t(self.t)
        if ax is None and fig is None:  # our own figure: redraw only what t moves
            self._install_fast_draw(
                [
                    self.panels["lerp"]["now"].artist,
                    self.panels["polar"]["now"].artist,
                    self.panels["lerp"]["text"],
                    self.panels["polar"]["text"],
                    self.t_line,
                    self.det_lerp_dot,
                    self.det_polar_dot,
                ]
            )

    # -- updates
    def _set_ends(self, M0, M1):
        self.static_dirty = True
        M0 = np.array(M0, dtype=float)
        M1 = np.array(M1, dtype=float)
        self.M0, self.M1 = M0, M1
        lerp_path = p2.lerp(M0, M1, self._ts)
        polar_path = p2.interp_polar(M0, M1, self._ts)
        self.det_lerp_curve.set_data(self._ts, _det(lerp_path))
        self.det_polar_curve.set_data(self._ts, _det(polar_path))
        # fixed, rounded limits that hold the whole of both paths
        base = self.panels["lerp"]["now"].base
        pts = np.concatenate(
            [
                shapes.transform(A, base).reshape(-1, 2)
                for A in np.concatenate([lerp_path[::10], polar_path[::5]])
            ]
        )
        pts = pts[np.isfinite(pts).all(axis=1)]
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        center = np.round(0.5 * (lo + hi) / 0.5) * 0.5
        lim = _nice_limit(np.abs(pts - center).max())
        if (lim, tuple(center)) != self._lim:
            for ax_ in (self.ax_lerp, self.ax_polar):
                _square(ax_, lim, center)
            self._lim = (lim, tuple(center))
        dets = np.concatenate([_det(lerp_path), _det(polar_path)])
        lo, hi = min(0.0, dets.min()), max(0.0, dets.max())
        pad = 0.12 * max(hi - lo, 0.5)
        self.ax_area.set_ylim(lo - pad, hi + pad)
        for p in self.panels.values():
            p["start"].show(M0)
            p["end"].show(M1)
        for g_l, g_p, tg in zip(
            self.panels["lerp"]["ghosts"],
            self.panels["polar"]["ghosts"],
            self.ghost_ts,
            strict=True,
        ):
            g_l.show(p2.lerp(M0, M1, tg))
            g_p.show(p2.interp_polar(M0, M1, tg))

    def _set_t(self, t):
        t = float(t)
        self.t = t
        self.M_lerp = p2.lerp(self.M0, self.M1, t)
        self.M_polar = p2.interp_polar(self.M0, self.M1, t)
        self.det_lerp = float(_det(self.M_lerp))
        self.det_polar = float(_det(self.M_polar))
        self.panels["lerp"]["now"].show(self.M_lerp)
        self.panels["polar"]["now"].show(self.M_polar)
        self.panels["lerp"]["text"].set_text(f"t = {t:.2f}   det = {_fmt(self.det_lerp)}")
        self.panels["polar"]["text"].set_text(f"t = {t:.2f}   det = {_fmt(self.det_polar)}")
        self.t_line.set_xdata([t, t])
        self.det_lerp_dot.set_data([t], [self.det_lerp])
        self.det_polar_dot.set_data([t], [self.det_polar])

    def set_ghosts(self, on=True):
        """Show or hide the ghost frames."""
        self._ghosts_on = bool(on)
        self.static_dirty = True
        for p in self.panels.values():
            for g in p["ghosts"]:
                g.set_visible(self._ghosts_on)
        self.draw_idle()
        return self

    @property
    def ghosts(self):
        return self._ghosts_on

    def update(self, t=None, M0=None, M1=None, ghosts=None):
        """Change t and/or the ends and/or the ghosts; only what changed is recomputed."""
        changed = False
        if M0 is not None or M1 is not None:
            self._set_ends(self.M0 if M0 is None else M0, self.M1 if M1 is None else M1)
            changed = True
        if t is not None or changed:
            self._set_t(self.t if t is None else t)
            changed = True
        if ghosts is not None and bool(ghosts) != self._ghosts_on:
            for p in self.panels.values():
                for g in p["ghosts"]:
                    g.set_visible(bool(ghosts))
            self.static_dirty = True
            self._ghosts_on = bool(ghosts)
            changed = True
        if changed:
            self.draw_idle()
        return self


# --------------------------------------------------------------------------- TRS read-off


class TRSFigure(_FigureView):
    """Lesson 4: the column-norm read-off of ``T R S`` against the polar rotation.

    Left: the shape under the affine ``A`` with its translation (the last column) as
    an arrow. Right: the shape under the two candidate rotations: the polar ``R``
    (always rigid) and the read-off ``R_trs`` (columns of the linear part divided by
    their lengths), which is not a rotation for a shear -- the F comes out sheared.

    Parameters
    ----------
    A : array_like, shape (3, 3) or (2, 2)
    ax : sequence of two Axes, optional
        Draw into these (the moved shape, the rotation parts).
    fig : Figure, optional
        Draw into this figure (two axes are added).
    """

    def __init__(self, A, ax=None, fig=None, shape=None, canvas=None):
        st = _style()
        if ax is not None:
            self.ax_A, self.ax_R = ax
            self.fig = self.ax_A.figure
        else:
            self.fig = fig if fig is not None else new_figure(canvas=canvas)
            self.ax_A = self.fig.add_axes([0.06, 0.2, 0.40, 0.69])
            self.ax_R = self.fig.add_axes([0.56, 0.2, 0.40, 0.69])
        kind, base = _as_shape(shape)
        lw = st["lw"]
        _style_axes(self.ax_A, title="A = T · (linear part): the F moved")
        self.ref_A = _ShapeArtist(
            self.ax_A,
            kind,
            base,
            C_REF,
            fill=True,
            alpha=0.15,
            lw=st["lw_ref"],
            label="F",
            zorder=2,
        )
        self.shape_A = _ShapeArtist(
            self.ax_A, kind, base, C_M, fill=True, alpha=0.35, lw=lw, label="A F", zorder=3
        )
        self.arrow_t = self.ax_A.annotate(
            "",
            xy=(0, 0),
            xytext=(0, 0),
            arrowprops=dict(
                arrowstyle="-|>", color=COLORS["black"], lw=lw * 0.8, mutation_scale=18
            ),
            zorder=5,
        )
        self.t_text = self.ax_A.text(
            0.03,
            0.97,
            "",
            transform=self.ax_A.transAxes,
            fontsize=st["legend"],
            ha="left",
            va="top",
            zorder=6,
            bbox=dict(fc="white", ec="none", alpha=0.85),
        )
        _legend_below(self.ax_A, ncols=2)
        _style_axes(self.ax_R, title="rotation part: polar R vs column read-off")
        self.ref_R = _ShapeArtist(
            self.ax_R,
            kind,
            base,
            C_REF,
            fill=True,
            alpha=0.15,
            lw=st["lw_ref"],
            label="F",
            zorder=2,
        )
        self.shape_polar = _ShapeArtist(
            self.ax_R,
            kind,
            base,
            C_POLAR,
            fill=True,
            alpha=0.3,
            lw=lw,
            label="R F (polar)",
            zorder=3,
        )
        self.shape_trs = _ShapeArtist(
            self.ax_R,
            kind,
            base,
            C_LERP,
            fill=False,
            lw=lw,
            label="R_trs F (column norms)",
            zorder=4,
        )
        _legend_below(self.ax_R, ncols=3)
        self.trs_text = self.ax_R.text(
            0.03,
            0.97,
            "",
            transform=self.ax_R.transAxes,
            ha="left",
            va="top",
            fontsize=st["legend"],
            bbox=dict(fc="white", ec="none", alpha=0.85),
        )
        self._lims = None
        self._set(A)

    def _set(self, A):
        A = np.array(A, dtype=float)
        if A.shape == (2, 2):
            A3 = np.eye(3)
            A3[:2, :2] = A
            A = A3
        self.A = A
        self.t_polar, self.R_polar, self.S_polar = p2.decompose(A)
        self.t_trs, self.R_trs, self.scales = p2.decompose_trs(A)
        self.shape_A.show(A)
        self.shape_polar.show(self.R_polar)
        self.shape_trs.show(self.R_trs)
        t = A[:2, 2]
        self.arrow_t.xy = (t[0], t[1])
        self.arrow_t.set_position((0.0, 0.0))
        self.t_text.set_text(f"translation t = ({t[0]:.2f}, {t[1]:.2f})  (last column)")
        off = float((self.R_trs.T @ self.R_trs)[0, 1])
        self.orthogonality = off
        ok = abs(off) < 1e-9
        self.trs_text.set_text(
            f"(R_trsᵀ R_trs)₁₂ = {_fmt(off, 3)}"
            + ("  (a rotation)" if ok else "  ≠ 0: not a rotation")
        )
        pts = np.concatenate([self.shape_A.points(), self.ref_A.points(), [[0, 0], t]])
        pts = pts[np.isfinite(pts).all(axis=1)]
        center = np.round(0.5 * (pts.min(0) + pts.max(0)) / 0.5) * 0.5
        limA = _nice_limit(np.abs(pts - center).max())
        ptsR = np.concatenate([self.shape_trs.points(), self.ref_R.points()])
        limR = _nice_limit(np.abs(ptsR[np.isfinite(ptsR).all(axis=1)]).max())
        lims = (limA, tuple(center), limR)
        if lims != self._lims:
            _square(self.ax_A, limA, center)
            _square(self.ax_R, limR)
            self._lims = lims

    def update(self, A):
        self._set(A)
        self.draw_idle()
        return self


# --------------------------------------------------------------------------- Newton


class NewtonFigure(_FigureView):
    """Convergence of Newton's iteration ``X <- (X + X^-T) / 2`` (log scale).

    Plots, against the step k, the distance to the limit ``|X_k - R|_F`` and the
    orthogonality defect ``|X_k^T X_k - I|_F``; the second drops roughly by squaring
    once it is small (quadratic convergence).

    Attributes
    ----------
    errors, defects : ndarray
        The plotted values.
    """

    def __init__(self, history, ax=None, canvas=None):
        st = _style()
        if ax is None:
            fig = new_figure(figsize=(5.0, 3.4), canvas=canvas)
            ax = fig.add_axes([0.15, 0.16, 0.80, 0.72])
        self.ax = ax
        self.fig = ax.figure
        _style_axes(
            ax, title="Newton: X ← (X + X⁻ᵀ)/2", xlabel="step k", ylabel="error (log scale)"
        )
        ax.set_yscale("log")
        (self.err_line,) = ax.plot(
            [], [], "o-", color=C_POLAR, lw=st["lw"], ms=st["ms"], label="|X_k − R|"
        )
        (self.def_line,) = ax.plot(
            [], [], "s--", color=C_LERP, lw=st["lw"], ms=st["ms"] * 0.8, label="|X_kᵀX_k − I|"
        )
        ax.axhline(np.finfo(float).eps, color=C_REF, lw=1, ls=":", zorder=1)
        ax.legend(loc="upper right", fontsize=st["legend"], framealpha=0.85)
        self.update(history, redraw=False)

    def update(self, history, redraw=True):
        H = np.asarray(history, dtype=float)
        if H.ndim != 3 or H.shape[1] != H.shape[2] or len(H) < 1:
            raise ValueError(f"history must have shape (k + 1, n, n), got {H.shape}")
        n = H.shape[-1]
        floor = 1e-17  # exact zeros cannot go on a log axis
        self.errors = np.maximum(np.linalg.norm(H - H[-1], axis=(1, 2)), floor)
        XtX = np.swapaxes(H, -1, -2) @ H
        self.defects = np.maximum(np.linalg.norm(XtX - np.eye(n), axis=(1, 2)), floor)
        k = np.arange(len(H))
        self.err_line.set_data(k, self.errors)
        self.def_line.set_data(k, self.defects)
        self.ax.set_xlim(-0.3, max(len(H) - 1, 1) + 0.3)
        top = max(self.errors.max(), self.defects.max(), 1.0)
        self.ax.set_ylim(1e-17, 10.0 ** np.ceil(np.log10(top) + 0.5))
        self.ax.set_xticks(k if len(k) <= 12 else np.arange(0, len(k), 2))
        if redraw:
            self.draw_idle()
        return self


def newton_convergence(history, ax=None):
    """Plot the Newton iterates of ``p2.polar_newton(M, history=True)``.

    Parameters
    ----------
    history : array_like, shape (k + 1, n, n)
        The iterates ``X_0 = M, ..., X_k = R`` (the third value returned with
        ``history=True``).
    ax : Axes, optional

    Returns
    -------
    NewtonFigure

    Examples
    --------
    >>> R, S, H = p2.polar_newton([[2.0, 1.0], [0.0, 1.0]], history=True)
    >>> view = newton_convergence(H)
    >>> bool(view.defects[-1] < 1e-12 < view.defects[0])
    True
    """
    return NewtonFigure(history, ax=ax)

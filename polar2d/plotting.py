"""Figures that students make and keep: matplotlib, built once and updated in place.

The apps paint their live pictures in the browser (:mod:`polar2d.apps`,
:mod:`polar2d.paint`); what is here are the small figures a lesson makes for a
student to keep and re-run, on ipympl or Agg:

- :func:`draw_symmetric` -- a symmetric matrix as an ellipse with its principal axes;
- :func:`newton_convergence` -- the Newton iterates of ``X <- (X + X^-T) / 2``.

Each is a small class whose constructor draws all artists once, with fixed limits,
and whose ``update(...)`` moves them and asks the canvas to redraw.

Figures are made with :func:`new_figure` (ipympl in a kernel, Agg elsewhere; see
:mod:`polar2d._figure_canvas`) and shown with :func:`figure_widget`.

Read the source with ``polar2d.plotting.draw_symmetric??`` in a notebook.
"""

import numpy as np
from matplotlib.ticker import MaxNLocator

from . import shapes
from . import style as _style_module
from ._figure_canvas import figure_widget, new_figure

__all__ = [
    "COLORS",
    "new_figure",
    "figure_widget",
    "set_presentation",
    "presentation_on",
    "draw_symmetric",
    "SymmetricArtist",
    "NewtonFigure",
    "newton_convergence",
]

COLORS = _style_module.COLORS
C_LERP = _style_module.ROLE["lerp"]  # naive entrywise interpolation
C_POLAR = _style_module.ROLE["polar"]  # polar interpolation
C_REF = _style_module.ROLE["ref"]  # reference outlines

_STYLES = {
    False: {
        "font": 9.5,
        "title": 10.5,
        "legend": 8.5,
        "lw": 2.0,
        "lw_ref": 1.2,
        "ms": 7.0,
    },
    True: {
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
    ax.grid(True, color=_style_module.ROLE["grid"], lw=0.8, zorder=0)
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
    >>> import polar2d as p2
    >>> R, S, H = p2.polar_newton([[2.0, 1.0], [0.0, 1.0]], history=True)
    >>> view = newton_convergence(H)
    >>> bool(view.defects[-1] < 1e-12 < view.defects[0])
    True
    """
    return NewtonFigure(history, ax=ax)

"""The matplotlib painter: a scene as a figure, for files and for the static picture.

:func:`figure` paints the axes of every panel (frame, ticks, labels, titles, grid)
and the static items; :func:`paint_live` adds the live items on top (and removes
the ones it added before, so a GIF can reuse one figure for all its frames).
:func:`background_png` is the picture the live canvas paints over.

Everything is placed in picture pixels, through the scene's own transform, on an
overlay axes that covers the whole figure: the figure is ``width / dpi`` inches at
``dpi``, so one picture pixel is one figure pixel and the canvas painter, which
reads the same primitives, agrees with it.
"""

import io

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Polygon, Rectangle

from ..scene.primitives import primitives, text_line_positions
from ..style import ROLE

__all__ = ["figure", "paint_live", "background_png", "savefig", "FramePainter", "DPI"]

DPI = 100.0
_PT = 72.0 / DPI  # points per picture pixel
_FAMILY = ["DejaVu Sans"]  # ships with matplotlib; the browser asks for it first
_VA = {"top": "top", "middle": "center", "bottom": "bottom"}


def _axes_for(fig, scene, panel):
    W, H = scene.width, scene.height
    x, y, w, h = panel.rect
    ax = fig.add_axes([x / W, 1.0 - (y + h) / H, w / W, h / H])
    ax.set_xlim(*panel.xlim)
    ax.set_ylim(*panel.ylim)
    ax.set_autoscale_on(False)
    ax.set_aspect("auto")
    st = scene.style
    if not panel.frame:
        ax.set_axis_off()
    else:
        ax.set_xticks(panel.xticks)
        ax.set_yticks(panel.yticks)
        ax.set_xticklabels([panel.tick_format.format(v + 0.0) for v in panel.xticks])
        ax.set_yticklabels([panel.ytick_format.format(v + 0.0) for v in panel.yticks])
        ax.tick_params(labelsize=st.tick * _PT, width=1.5, length=6, pad=4)
        for spine in ax.spines.values():
            spine.set_linewidth(1.5)
        ax.grid(True, color=ROLE["grid"], lw=1.2)
        ax.set_axisbelow(True)
        if panel.zero_line:
            ax.axhline(0.0, color="black", lw=1.5, zorder=1)
        if panel.xlabel:
            ax.set_xlabel(panel.xlabel, fontsize=st.label * _PT, labelpad=2)
        if panel.ylabel:
            ax.set_ylabel(panel.ylabel, fontsize=st.label * _PT, labelpad=2)
    if panel.title:
        ax.set_title(panel.title, fontsize=st.title * _PT, pad=8)
    return ax


def figure(scene, live=False):
    """A new figure (Agg canvas, outside pyplot) with the axes and the static items.

    With ``live=True`` the live items are painted too (the whole current picture).
    """
    fig = Figure(figsize=(scene.width / DPI, scene.height / DPI), dpi=DPI)
    FigureCanvasAgg(fig)
    fig.patch.set_facecolor(scene.background)
    for panel in scene.panels.values():
        _axes_for(fig, scene, panel)
    ov = fig.add_axes([0, 0, 1, 1], zorder=10)
    ov.set_xlim(0, scene.width)
    ov.set_ylim(scene.height, 0)
    ov.set_axis_off()
    ov.patch.set_alpha(0.0)
    fig._p2_overlay = ov
    fig._p2_live = []
    _paint(ov, primitives(scene, "static"), [])
    if live:
        paint_live(fig, scene)
    return fig


def paint_live(fig, scene):
    """Replace the live items painted on ``fig`` by those of ``scene`` now."""
    for art in fig._p2_live:
        art.remove()
    fig._p2_live = []
    _paint(fig._p2_overlay, primitives(scene, "live"), fig._p2_live)
    return fig


def _clip(ov, prim):
    x, y, w, h = prim["clip"]
    return Rectangle((x, y), w, h, transform=ov.transData)


def _dashes(dash, lw):
    if not dash:
        return "solid"
    lw = max(lw, 1e-6)
    return (0, tuple(d / lw for d in dash))


def _paint(ov, prims, keep):
    z = [2.0]

    def add(art):
        z[0] += 0.001
        art.set_zorder(z[0])
        keep.append(art)

    for p in prims:
        kind = p["kind"]
        if kind == "poly":
            face = "none" if p["face"] is None else p["face"]
            poly = Polygon(
                p["pts"],
                closed=True,
                facecolor=face,
                edgecolor="none" if p["edge"] is None or p["lw"] <= 0 else p["edge"],
                lw=p["lw"] * _PT,
                linestyle=_dashes(p["dash"], p["lw"]),
                joinstyle="round",
            )
            if p["face"] is not None:
                from matplotlib.colors import to_rgba

                poly.set_facecolor(to_rgba(p["face"], p["alpha"]))
            ov.add_patch(poly)
            poly.set_clip_path(_clip(ov, p))
            add(poly)
        elif kind == "path":
            P = p["pts"]
            (line,) = ov.plot(
                P[:, 0],
                P[:, 1],
                color=p["color"],
                lw=p["lw"] * _PT,
                alpha=p["alpha"],
                solid_capstyle="round",
                solid_joinstyle="round",
                linestyle=_dashes(p["dash"], p["lw"]),
            )
            line.set_clip_path(_clip(ov, p))
            add(line)
        elif kind == "dots":
            P = p["pts"]
            face = "white" if p["face"] is None else p["face"]
            edge = p["edge"] or p["face"] or "black"
            ms = 2.0 * p["r"] * _PT * (1.0 if p["marker"] == "o" else 1.25)
            (line,) = ov.plot(
                P[:, 0],
                P[:, 1],
                linestyle="none",
                marker=p["marker"],
                ms=ms,
                mfc=face,
                mec=edge,
                mew=p["lw"] * _PT,
            )
            line.set_clip_path(_clip(ov, p))
            add(line)
        elif kind == "text":
            for line_text, y in zip(p["lines"], text_line_positions(p), strict=True):
                art = ov.text(
                    p["x"],
                    y,
                    line_text,
                    color=p["color"],
                    fontsize=p["size"] * _PT,
                    ha=p["ha"],
                    va=_VA[p["va"]],
                    fontweight="bold" if p["bold"] else "normal",
                    family=_FAMILY,
                    clip_on=False,
                )
                add(art)


def background_png(scene, scale=1.0):
    """The static picture of ``scene`` as PNG bytes (axes, ticks, static items).

    ``scale`` sizes it: ``scale`` image pixels per picture pixel.
    """
    fig = figure(scene)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI * float(scale), facecolor=fig.get_facecolor())
    return buf.getvalue()


def savefig(scene, path, **kwargs):
    """Write the whole current picture of ``scene`` (static and live) to ``path``."""
    fig = figure(scene, live=True)
    kwargs.setdefault("dpi", DPI)
    kwargs.setdefault("facecolor", fig.get_facecolor())
    fig.savefig(path, **kwargs)
    return path


def rgba(scene):
    """The whole current picture as an ``(H, W, 4)`` uint8 array (tests, GIF frames)."""
    fig = figure(scene, live=True)
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba()).copy()


class FramePainter:
    """Paint one scene again and again, fast: the static layer once, the live one a frame.

    What the live canvas does in the browser, done with matplotlib for files (GIF and
    HTML frames): the axes, ticks and static items are drawn only when the scene's
    :meth:`~polar2d.scene.core.Scene.static_key` changes; each :meth:`frame` draws
    the live items on a transparent layer and lays it over them. ``scale`` sizes the
    picture (0.5: half the scene's pixels).
    """

    def __init__(self, scene, scale=1.0):
        self.scene, self.dpi = scene, DPI * float(scale)
        self._key = self._background = None
        self._live = Figure(figsize=(scene.width / DPI, scene.height / DPI), dpi=self.dpi)
        FigureCanvasAgg(self._live)
        self._live.patch.set_alpha(0.0)
        ov = self._live.add_axes([0, 0, 1, 1])
        ov.set_xlim(0, scene.width)
        ov.set_ylim(scene.height, 0)
        ov.set_axis_off()
        ov.patch.set_alpha(0.0)
        self._live._p2_overlay, self._live._p2_live = ov, []

    def frame(self):
        """The whole picture as it is now: an ``(H, W, 3)`` uint8 array."""
        if self.scene.static_key() != self._key:
            self._key = self.scene.static_key()
            fig = figure(self.scene)
            fig.set_dpi(self.dpi)
            fig.canvas.draw()
            self._background = np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(np.float32)
        paint_live(self._live, self.scene)
        self._live.canvas.draw()
        top = np.asarray(self._live.canvas.buffer_rgba()).astype(np.float32)
        alpha = top[..., 3:] / 255.0
        out = self._background * (1.0 - alpha) + top[..., :3] * alpha
        return np.clip(out + 0.5, 0, 255).astype(np.uint8)

"""The matplotlib painter: a scene as a figure, for files and for the static picture.

:func:`figure` paints the axes of every panel (frame, ticks, labels, titles, grid)
and the static items; :func:`paint_live` adds the live items on top (and removes
the ones it added before, so a GIF can reuse one figure for all its frames).
:func:`background_png` is the picture the live canvas paints over.

Everything is placed in picture pixels, through the scene's own transform, on an
overlay axes that covers the whole figure: the figure is ``width / dpi`` inches at
``dpi``, so one picture pixel is one figure pixel and the canvas painter, which
reads the same primitives, agrees with it. Every function paints in a palette
(:mod:`polar2d.paint.palette`; :data:`~polar2d.style.LIGHT` unless told).
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import os
from collections.abc import Callable, Iterable
from typing import IO, Any

import numpy as np
from matplotlib import rc_context
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.markers import MarkerStyle
from matplotlib.patches import Polygon, Rectangle
from matplotlib.text import Text

from ..scene.core import Panel, Scene
from ..scene.primitives import Fill, Label, Marks, Primitive, Stroke
from ..scene.ticks import tick_labels
from ..style import LIGHT, Palette
from .palette import axes_colours, themed

__all__ = ["figure", "paint_live", "background_png", "savefig", "rgba", "FramePainter", "DPI"]

DPI = 100.0
_PT = 72.0 / DPI  # points per picture pixel
_FAMILY = ["DejaVu Sans"]  # ships with matplotlib; the browser asks for it first


class _Canvas(FigureCanvasAgg):
    """Agg drawing text unhinted: glyph advances as the browser lays them out.

    Hinted (matplotlib's default) a line of text comes out about 1 % wider than in
    the browser, so a long readout ends a few pixels apart in a file and live.
    """

    def draw(self) -> None:
        with rc_context(_UNHINTED):
            super().draw()

    def print_figure(self, *args: Any, **kwargs: Any) -> Any:  # savefig
        with rc_context(_UNHINTED):
            return super().print_figure(*args, **kwargs)


_UNHINTED: dict[Any, Any] = {"text.hinting": "no_hinting"}


class SceneFigure(Figure):
    """A figure of a scene: its overlay axes (the whole figure, in picture pixels) and
    the artists of the live items painted on it last (:func:`paint_live`)."""

    _p2_overlay: Axes
    _p2_live: list[Artist]
    _p2_palette: Palette


def _axes_for(fig: Figure, scene: Scene, panel: Panel, palette: Palette) -> Axes:
    W, H = scene.width, scene.height
    x, y, w, h = panel.rect
    ax = fig.add_axes((x / W, 1.0 - (y + h) / H, w / W, h / H))
    ax.set_xlim(*panel.xlim)
    ax.set_ylim(*panel.ylim)
    ax.set_autoscale_on(False)
    ax.set_aspect("auto")
    st = scene.style
    ink = axes_colours(palette)
    if not panel.frame:
        ax.set_axis_off()
    else:
        ax.set_xticks(panel.xticks)
        ax.set_yticks(panel.yticks)
        ax.set_xticklabels(tick_labels(panel.xticks, panel.tick_format))
        ax.set_yticklabels(tick_labels(panel.yticks, panel.ytick_format))
        ax.tick_params(labelsize=st.tick * _PT, width=1.5, length=6, pad=4,
                       color=ink["frame"], labelcolor=ink["text"])  # fmt: skip
        ax.set_facecolor(palette.backdrop(scene.background))
        for spine in ax.spines.values():
            spine.set_linewidth(1.5)
            spine.set_edgecolor(ink["frame"])
        ax.grid(True, color=ink["grid"], lw=1.2)
        ax.set_axisbelow(True)
        if panel.zero_line:
            ax.axhline(0.0, color=ink["frame"], lw=1.5, zorder=1)
        if panel.xlabel:
            ax.set_xlabel(panel.xlabel, fontsize=st.label * _PT, labelpad=2, color=ink["text"])
        if panel.ylabel:
            ax.set_ylabel(panel.ylabel, fontsize=st.label * _PT, labelpad=2, color=ink["text"])
    if panel.title:
        ax.set_title(panel.title, fontsize=st.title * _PT, pad=8, color=ink["text"])
    return ax


def figsize(scene: Scene) -> tuple[float, float]:
    """The scene's size in inches at :data:`DPI`, never a hair short of its pixels.

    820 / 100 * 100 is 819.99...: matplotlib before 3.11 truncates that to 819 rows
    (3.11 rounds), so the size is nudged up to the next float.
    """
    w, h = (float(np.nextafter(n / DPI, np.inf)) for n in (scene.width, scene.height))
    return w, h


def figure(scene: Scene, live: bool = False, palette: Palette = LIGHT) -> SceneFigure:
    """A new figure (Agg canvas, outside pyplot) with the axes and the static items.

    With ``live=True`` the live items are painted too (the whole current picture).
    ``palette`` colours it (:mod:`polar2d.paint.palette`); the figure keeps it for
    :func:`paint_live`.
    """
    fig = SceneFigure(figsize=figsize(scene), dpi=DPI)
    _Canvas(fig)
    fig.patch.set_facecolor(palette.backdrop(scene.background))
    for panel in scene.panels.values():
        _axes_for(fig, scene, panel, palette)
    ov = fig.add_axes((0, 0, 1, 1), zorder=10)
    ov.set_xlim(0, scene.width)
    ov.set_ylim(scene.height, 0)
    ov.set_axis_off()
    ov.patch.set_alpha(0.0)
    fig._p2_overlay = ov
    fig._p2_live = []
    fig._p2_palette = palette
    _paint(ov, themed(scene, "static", palette), [])
    if live:
        paint_live(fig, scene)
    return fig


def paint_live(fig: SceneFigure, scene: Scene) -> SceneFigure:
    """Replace the live items painted on ``fig`` by those of ``scene`` now."""
    for art in fig._p2_live:
        art.remove()
    fig._p2_live = []
    _paint(fig._p2_overlay, themed(scene, "live", fig._p2_palette), fig._p2_live)
    return fig


def _clip(ov: Axes, prim: Fill | Stroke | Marks) -> Rectangle:
    x, y, w, h = prim.clip
    return Rectangle((x, y), w, h, transform=ov.transData)


def _dashes(dash: tuple[float, ...] | None, lw: float) -> str | tuple[float, tuple[float, ...]]:
    """A pixel dash pattern as matplotlib's (offset, pattern in line widths)."""
    return "solid" if dash is None else (0, tuple(d / lw for d in dash))


# a marker's size (points) for a reach of one picture pixel: a disc's diameter is its
# size; matplotlib's "D" is a unit square turned 45 degrees, tips at size / sqrt(2)
_MARKER_SIZE = {"o": 2.0 * _PT, "D": np.sqrt(2.0) * _PT}


def _poly(ov: Axes, p: Fill) -> Artist:
    face = "none" if p.face is None else to_rgba(p.face, p.alpha)
    return ov.add_patch(
        Polygon(
            p.pts,
            closed=True,
            facecolor=face,
            edgecolor="none" if p.edge is None else p.edge,
            lw=p.lw * _PT,
            linestyle=_dashes(p.dash, p.lw),
            joinstyle="round",
            capstyle="round",  # dashes end round, as in the browser
        )
    )


def _path(ov: Axes, p: Stroke) -> Line2D:
    (line,) = ov.plot(
        p.pts[:, 0],
        p.pts[:, 1],
        color=p.color,
        lw=p.lw * _PT,
        alpha=p.alpha,
        solid_capstyle="round",
        solid_joinstyle="round",
        dash_capstyle="round",
        linestyle=_dashes(p.dash, p.lw),
    )
    return line


def _dots(ov: Axes, p: Marks) -> Line2D:
    (line,) = ov.plot(
        p.pts[:, 0],
        p.pts[:, 1],
        linestyle="none",
        marker=MarkerStyle(p.marker, joinstyle="round"),  # as the browser joins lines
        ms=p.r * _MARKER_SIZE[p.marker],
        mfc=p.face,
        mec="none" if p.edge is None else p.edge,
        mew=p.lw * _PT,
    )
    return line


def _texts(ov: Axes, p: Label) -> list[Text]:
    return [
        ov.text(
            p.x,
            y,
            line,
            color=p.color,
            fontsize=p.size * _PT,
            ha=p.ha,
            va="baseline",
            fontweight="bold" if p.bold else "normal",
            family=_FAMILY,
            clip_on=False,
        )
        for line, y in zip(p.lines, p.ys, strict=True)
    ]


_SHAPES: dict[str, Callable[[Axes, Any], Artist]] = {"poly": _poly, "path": _path, "dots": _dots}


def _paint(ov: Axes, prims: Iterable[Primitive], keep: list[Artist]) -> None:
    """Paint ``prims`` on the overlay axes ``ov``; their artists are added to ``keep``."""
    z = 2.0
    for p in prims:
        arts: list[Artist]
        if isinstance(p, Label):
            arts = list(_texts(ov, p))
        else:
            art = _SHAPES[p.kind](ov, p)
            art.set_clip_path(_clip(ov, p))
            arts = [art]
        for art in arts:
            z += 0.001
            art.set_zorder(z)
            keep.append(art)


def background_png(scene: Scene, scale: float = 1.0, palette: Palette = LIGHT) -> bytes:
    """The static picture of ``scene`` as PNG bytes (axes, ticks, static items).

    ``scale`` sizes it: ``scale`` image pixels per picture pixel. Pictures are kept by
    what they show (:func:`static_digest`), a few dozen of them: an app built again, or
    a scene that goes back to axes it had, is not drawn again.
    """
    key = (static_digest(scene, palette), float(scale))
    png = _BACKGROUNDS.pop(key, None)
    if png is None:
        fig = figure(scene, palette=palette)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=DPI * float(scale), facecolor=fig.get_facecolor())
        png = buf.getvalue()
    _BACKGROUNDS[key] = png  # the most recent last
    while len(_BACKGROUNDS) > _KEEP:
        del _BACKGROUNDS[next(iter(_BACKGROUNDS))]
    return png


_BACKGROUNDS: dict[tuple[str, float], bytes] = {}  # (static_digest, scale) -> PNG, oldest first
_KEEP = 48


def static_digest(scene: Scene, palette: Palette = LIGHT) -> str:
    """A digest of everything the static picture shows: size, style, palette, axes,
    static items."""
    h = hashlib.sha1()
    st = scene.style
    h.update(repr((scene.width, scene.height, scene.background, vars(st))).encode())
    h.update(palette.name.encode())
    for p in scene.panels.values():
        h.update(repr((p.axes_key(), p.xlabel, p.ylabel, p.frame, p.zero_line)).encode())
        h.update(repr((p.tick_format, p.ytick_format)).encode())
    for prim in themed(scene, "static", palette):
        h.update(type(prim).__name__.encode())
        for f in dataclasses.fields(prim):
            v = getattr(prim, f.name)
            h.update(f.name.encode())
            h.update(
                np.ascontiguousarray(v).tobytes()
                if isinstance(v, np.ndarray)
                else repr(v).encode()
            )
    return h.hexdigest()


def savefig(
    scene: Scene, path: str | os.PathLike[str] | IO[Any], palette: Palette = LIGHT, **kwargs: Any
) -> str | os.PathLike[str] | IO[Any]:
    """Write the whole current picture of ``scene`` (static and live) to ``path``."""
    fig = figure(scene, live=True, palette=palette)
    kwargs.setdefault("dpi", DPI)
    kwargs.setdefault("facecolor", fig.get_facecolor())
    fig.savefig(path, **kwargs)
    return path


def rgba(scene: Scene, palette: Palette = LIGHT) -> np.ndarray:
    """The whole current picture as an ``(H, W, 4)`` uint8 array (tests, GIF frames)."""
    fig = figure(scene, live=True, palette=palette)
    return pixels(fig).copy()


def pixels(fig: Figure) -> np.ndarray:
    """``fig`` drawn on its Agg canvas: its pixels, ``(H, W, 4)`` uint8 (a view of the
    canvas's buffer: copy it to keep it past the next draw)."""
    canvas = fig.canvas
    assert isinstance(canvas, FigureCanvasAgg)  # every figure here is made on one
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())


class FramePainter:
    """Paint one scene again and again, fast: the static layer once, the live one a frame.

    What the live canvas does in the browser, done with matplotlib for files (GIF and
    HTML frames): the axes, ticks and static items are drawn only when the scene's
    :meth:`~polar2d.scene.core.Scene.static_key` changes; each :meth:`frame` draws
    the live items on a transparent layer and lays it over them. ``scale`` sizes the
    picture (0.5: half the scene's pixels); ``palette`` colours it.
    """

    def __init__(self, scene: Scene, scale: float = 1.0, palette: Palette = LIGHT) -> None:
        self.scene, self.dpi, self.palette = scene, DPI * float(scale), palette
        self._key: tuple[object, ...] | None = None
        self._background: np.ndarray | None = None
        self._live = SceneFigure(figsize=figsize(scene), dpi=self.dpi)
        _Canvas(self._live)
        self._live.patch.set_alpha(0.0)
        ov = self._live.add_axes((0, 0, 1, 1))
        ov.set_xlim(0, scene.width)
        ov.set_ylim(scene.height, 0)
        ov.set_axis_off()
        ov.patch.set_alpha(0.0)
        self._live._p2_overlay, self._live._p2_live = ov, []
        self._live._p2_palette = palette

    def frame(self) -> np.ndarray:
        """The whole picture as it is now: an ``(H, W, 3)`` uint8 array."""
        if self._background is None or self.scene.static_key() != self._key:
            self._key = self.scene.static_key()
            fig = figure(self.scene, palette=self.palette)
            fig.set_dpi(self.dpi)
            self._background = pixels(fig)[..., :3].astype(np.float32)
        paint_live(self._live, self.scene)
        top = pixels(self._live).astype(np.float32)
        alpha = top[..., 3:] / 255.0
        out = self._background * (1.0 - alpha) + top[..., :3] * alpha
        return np.clip(out + 0.5, 0, 255).astype(np.uint8)

"""The browser painter: a scene on an ipycanvas ``MultiCanvas``, painted live.

Layer 0 holds the static picture (matplotlib's axes, ticks, labels and static
items, as one PNG from :func:`polar2d.paint.mpl.background_png`); it is painted
again only when the scene's :meth:`~polar2d.scene.core.Scene.static_key` changes.
Layer 1 holds the live items and is cleared and painted on every :meth:`paint`, in
one message (``hold_canvas``), from the same primitives as the matplotlib painter.

The canvas is ``scene.width x scene.height`` pixels and the browser scales it to
the width of its box (CSS), so it is crisp at device scale 2 and fills the page.
:meth:`LiveCanvas.set_resolution` paints the same picture at ``k`` canvas pixels per
picture pixel instead (the deck: one canvas pixel per device pixel, measured in the
browser). A browser view that appears later (a second tab, Voila's page) starts blank,
so everything is painted again from ``on_client_ready``.

The canvas follows the theme of the JupyterLab page that shows it: its
:class:`ThemeWatch` (shown beside it, invisible) tells the kernel "light" or "dark",
and both layers are painted again in that palette (:mod:`polar2d.paint.palette`).

The static pictures are kept, one ``ipywidgets.Image`` (a PNG) per scene, static key
and resolution (the last few), so a canvas that shows several scenes in turn (the deck)
switches between them without painting a picture again or sending it again:
:meth:`LiveCanvas.prefetch` paints them ahead, one per turn of the kernel's event loop.
The browser decodes a PNG on every ``drawImage`` of an image widget (100 ms for a
2880 x 1500 picture), so the pictures shown last are also kept decoded, each in an
``ipycanvas.Canvas`` that is never displayed: showing one again is a copy of pixels.
"""

from __future__ import annotations

import asyncio
import sys
import types
import warnings
from collections import OrderedDict
from collections.abc import Callable, Iterable, Iterator
from typing import Any

import anywidget
import ipycanvas.canvas as _ipycanvas
import ipywidgets as W
import numpy as np
import traitlets
from ipycanvas import Canvas, MultiCanvas, hold_canvas

from ..scene.core import Scene
from ..scene.primitives import Fill, Label, Marks, Primitive, Stroke
from ..style import FONT_FAMILY, LIGHT, PALETTES, Palette
from . import mpl
from .palette import themed

__all__ = ["LiveCanvas", "ThemeWatch", "paint_primitives", "fast_styles", "KNOWN_IPYCANVAS"]


class LiveCanvas:
    """Paint ``scene`` in the browser; ``widget`` is what a layout shows.

    Parameters
    ----------
    scene : Scene
        What it paints; assign another scene of the same size to ``scene`` to switch.
    css_class : str
        Added to the canvas widget (tests and styles find it by this class).

    Attributes
    ----------
    widget : ipycanvas.MultiCanvas
    resolution : float
        Canvas pixels per picture pixel (1 unless :meth:`set_resolution` changed it).
    palette : polar2d.style.Palette
        The colours it paints in (:data:`~polar2d.style.LIGHT` until the page says
        otherwise: :meth:`set_palette`).
    theme : ThemeWatch
        Reports the page's theme; a layout shows it next to ``widget``.
    paints : dict
        How often each layer was painted (tests and benchmarks read it).
    rendered : int
        How many static pictures matplotlib painted (the rest were kept ones).
    """

    #: how many static pictures are kept (each a PNG that the browser holds too)
    KEEP = 24
    #: how many of them are kept decoded as well (each width x height x 4 bytes)
    DECODED = 10

    def __init__(self, scene: Scene, css_class: str = "p2-canvas") -> None:
        self.scene = scene
        self.resolution = 1.0
        self.palette = LIGHT
        self.widget = MultiCanvas(
            2,
            width=scene.width,
            height=scene.height,
            layout=W.Layout(width="100%", height="auto"),
        )
        self.widget.add_class("p2-canvas")
        if css_class != "p2-canvas":
            self.widget.add_class(css_class)
        # (scene id, static key, resolution) -> Image
        self._images: OrderedDict[tuple[object, ...], Any] = OrderedDict()
        # the same keys -> Canvas with the picture drawn
        self._decoded: OrderedDict[tuple[object, ...], Any] = OrderedDict()
        self._static_key: tuple[object, ...] | None = None
        self._queue: Iterator[Scene | Callable[[], object]] = iter(())
        self.paints = {"static": 0, "live": 0}
        self.rendered = 0
        self.widget.on_client_ready(self._on_client_ready)
        self.theme = ThemeWatch()
        self.theme.observe(lambda change: self.set_palette(change["new"]), names="theme")

    # -- painting
    def paint(self) -> None:
        """Paint what changed: the static layer if its key changed, the live layer always."""
        with hold_canvas():
            if self._key() != self._static_key:
                self._paint_static()
            self._paint_live()

    def set_resolution(self, k: float) -> bool:
        """Paint at ``k`` canvas pixels per picture pixel (the canvas is resized)."""
        k = float(k)
        if not (0.1 <= k <= 8.0):
            raise ValueError(f"resolution must be between 0.1 and 8, got {k!r}")
        if abs(k - self.resolution) < 1e-6:
            return False
        self.resolution = k
        self.widget.width = round(self.scene.width * k)
        self.widget.height = round(self.scene.height * k)
        self._static_key = None  # a resized canvas is blank: everything again
        self.paint()
        return True

    def set_palette(self, palette: Palette | str) -> bool:
        """Paint in ``palette`` (a :class:`~polar2d.style.Palette` or its name) from now on."""
        palette = PALETTES[palette] if isinstance(palette, str) else palette
        if palette is self.palette:
            return False
        self.palette = palette
        self._static_key = None
        self.paint()
        return True

    def _key(self) -> tuple[object, ...]:
        return (id(self.scene), self.scene.static_key(), self.resolution, self.palette.name)

    def _on_client_ready(self) -> None:
        with hold_canvas():
            self._paint_static()
            self._paint_live()

    def _image(self, scene: Scene, decoded: bool = False) -> Any:
        """The static picture of ``scene`` now, at this resolution: kept, or painted;
        with ``decoded``, a canvas that holds it decoded."""
        key = (id(scene), scene.static_key(), self.resolution, self.palette.name)
        image = self._images.get(key)
        if image is None:
            png = mpl.background_png(scene, scale=self.resolution, palette=self.palette)
            image = self._images[key] = W.Image(value=png, format="png")
            self.rendered += 1
            while len(self._images) > self.KEEP:
                old_key, old = self._images.popitem(last=False)
                old.close()
                if old_key in self._decoded:
                    self._decoded.pop(old_key).close()
        self._images.move_to_end(key)
        if not decoded:
            return image
        picture = self._decoded.get(key)
        if picture is None:
            picture = Canvas(width=self.widget.width, height=self.widget.height)
            picture.draw_image(image, 0, 0)  # the browser decodes the PNG once
            self._decoded[key] = picture
            while len(self._decoded) > self.DECODED:
                self._decoded.popitem(last=False)[1].close()
        self._decoded.move_to_end(key)
        return picture

    def _paint_static(self) -> None:
        picture = self._image(self.scene, decoded=True)
        self._static_key = self._key()
        bg = self.widget[0]
        bg.clear()
        bg.draw_image(picture, 0, 0)
        self.paints["static"] += 1

    def _paint_live(self) -> None:
        layer = self.widget[1]
        k = self.resolution
        if k != 1.0:  # clear the whole canvas, then paint in picture pixels
            layer.set_transform(1, 0, 0, 1, 0, 0)
        layer.clear()
        if k != 1.0:
            layer.set_transform(k, 0, 0, k, 0, 0)
        paint_primitives(layer, themed(self.scene, "live", self.palette))
        self.paints["live"] += 1

    def keep(self, scene: Scene, decoded: bool = False) -> None:
        """Paint the static picture of ``scene`` as it is now into the kept ones (with
        ``decoded``, decoded in the browser too, ready to be shown)."""
        self._image(scene, decoded)

    def prefetch(self, jobs: Iterable[Scene | Callable[[], object]]) -> bool:
        """Paint static pictures ahead of time, one job per turn of the kernel's event
        loop (key presses are served in between). A job is a scene (:meth:`keep` it)
        or a callable (it calls :meth:`keep` itself); ``jobs`` may be an iterator, read
        one job at a time as they run (so making a job may wait for its turn too). A new
        call replaces the jobs not run yet. Without a running event loop (a script, a
        test) nothing happens: pictures are painted when they are shown.
        """
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            return False
        self._queue = iter(jobs)
        loop.call_later(0.05, self._prefetch_one, loop, self._queue)
        return True

    def _prefetch_one(
        self, loop: asyncio.AbstractEventLoop, queue: Iterator[Scene | Callable[[], object]]
    ) -> None:
        if queue is not self._queue:  # replaced by a newer prefetch
            return
        job = next(queue, None)
        if job is None:
            return
        try:
            job() if callable(job) else self.keep(job)
        finally:
            loop.call_later(0.02, self._prefetch_one, loop, queue)

    # -- events
    def on_mouse(
        self,
        down: Callable[[float, float], object] | None = None,
        move: Callable[[float, float], object] | None = None,
        up: Callable[[float, float], object] | None = None,
    ) -> None:
        """Register callbacks ``f(x, y)`` in picture pixels."""

        def picture(f: Callable[[float, float], object]) -> Callable[[float, float], object]:
            return lambda x, y: f(x / self.resolution, y / self.resolution)

        if down is not None:
            self.widget.on_mouse_down(picture(down))
        if move is not None:
            self.widget.on_mouse_move(picture(move))
        if up is not None:
            self.widget.on_mouse_up(picture(up))
            self.widget.on_mouse_out(picture(up))


_THEME_ESM = r"""
function render({ model, el }) {
  el.classList.add("p2-theme-watch");
  el.style.display = "none";
  // JupyterLab marks its theme on the body; a page without one (Voila, a book) is light
  const read = () => document.body.getAttribute("data-jp-theme-light") === "false"
      ? "dark" : "light";
  const send = () => {
    const now = read();
    if (model.get("theme") !== now) { model.set("theme", now); model.save_changes(); }
  };
  send();
  const watch = new MutationObserver(send);
  watch.observe(document.body, { attributes: true, attributeFilter: ["data-jp-theme-light"] });
  return () => watch.disconnect();
}
export default { render };
"""


class ThemeWatch(anywidget.AnyWidget):
    """Tells the kernel the theme of the page that shows it: ``theme`` is ``"light"`` or
    ``"dark"`` (JupyterLab's ``data-jp-theme-light`` on the page's body; a page with no
    theme, Voila's or a book's, is light). It shows nothing.

    A :class:`LiveCanvas` paints in :data:`polar2d.style.PALETTES` ``[theme]``. When two
    pages show one app in two themes, the one that changed last is painted.
    """

    _esm = _THEME_ESM
    theme = traitlets.Unicode("light").tag(sync=True)

    @traitlets.validate("theme")
    def _known(self, proposal: dict[str, Any]) -> str:
        if proposal["value"] not in PALETTES:
            raise traitlets.TraitError(
                f"theme must be one of {list(PALETTES)}, got {proposal['value']!r}"
            )
        return proposal["value"]


def _font(size: float, bold: bool) -> str:
    """The CSS font of a text of ``size`` pixels (not rounded: matplotlib does not round)."""
    return f"{'bold ' if bold else ''}{size:.6g}px {FONT_FAMILY}"


# -- ipycanvas' private pieces, checked once (each style is one command to the browser)
#: the ipycanvas versions whose private pieces :func:`fast_styles` has been checked on
KNOWN_IPYCANVAS = "0.13 and 0.14"
# the styles the pen sets
_STYLES = (
    "fill_style",
    "stroke_style",
    "global_alpha",
    "font",
    "text_align",
    "text_baseline",
    "line_width",
    "line_cap",
    "line_join",
)


def fast_styles(module: types.ModuleType) -> tuple[int, dict[str, int]] | None:
    """``(set_command, attrs)`` from ipycanvas' canvas module, or None with a warning.

    Setting a style through ipycanvas' public API validates and records it on the
    Python side first (most of a paint's time); the pen sends the same "set" command
    straight to the canvas manager instead. That uses three private pieces of
    ``ipycanvas.canvas``: ``COMMANDS["set"]``, ``Canvas.ATTRS`` and the canvas's
    ``_canvas_manager.send_command``. When any of them is missing or has another
    shape, the pen goes through the public API (slower, the same picture) and this
    warns once, naming the versions known to work.
    """
    commands = getattr(module, "COMMANDS", None)
    canvas = getattr(module, "Canvas", None)
    attrs = getattr(canvas, "ATTRS", None)
    traits = getattr(canvas, "class_trait_names", None)
    ok = (
        isinstance(commands, dict)
        and isinstance(commands.get("set"), int)
        and isinstance(attrs, dict)
        and all(isinstance(attrs.get(name), int) for name in _STYLES)
        and callable(getattr(getattr(module, "_CanvasManager", None), "send_command", None))
        and callable(traits)
        and "_canvas_manager" in traits()
    )
    if ok and isinstance(commands, dict) and isinstance(attrs, dict):  # (ok says so)
        return commands["set"], dict(attrs)
    version = getattr(sys.modules.get("ipycanvas"), "__version__", "?")
    warnings.warn(
        f"ipycanvas {version} no longer has the private COMMANDS, Canvas.ATTRS and "
        f"_canvas_manager that the live canvas sends styles through (known to work: "
        f"ipycanvas {KNOWN_IPYCANVAS}), so it paints through ipycanvas' public API, "
        "which is slower.",
        RuntimeWarning,
        stacklevel=2,
    )
    return None


_FAST = fast_styles(_ipycanvas)


class _Pen:
    """A canvas layer that sends a style only when it changes (each one is a command).

    ``save``/``restore`` keep the remembered styles in step with the browser's own
    state stack. On an ipycanvas canvas whose private pieces are as expected
    (:func:`fast_styles`) a style goes straight to its canvas manager.
    """

    def __init__(self, c: Any, fast: tuple[int, dict[str, int]] | None | bool = None) -> None:
        fast = _FAST if fast is None else fast
        self.c = c
        self.style: dict[str, Any] = {}
        self._stack: list[dict[str, Any]] = []
        self._send: Callable[[Any, list[Any]], object] | None = None
        if isinstance(fast, tuple) and isinstance(c, _ipycanvas.Canvas):
            self._set, self._attrs = fast
            self._send = c._canvas_manager.send_command

    def set(self, name: str, value: Any) -> None:
        if self.style.get(name, _UNSET) == value:
            return
        self.style[name] = value
        if name == "line_dash":
            self.c.set_line_dash(list(value))
        elif self._send is not None:
            self._send(self.c, [self._set, [self._attrs[name], value]])
        else:
            setattr(self.c, name, value)

    def save(self) -> None:
        self._stack.append(dict(self.style))
        self.c.save()

    def restore(self) -> None:
        self.style = self._stack.pop()
        self.c.restore()


_UNSET = object()


def paint_primitives(
    c: Any, prims: Iterable[Primitive], fast: tuple[int, dict[str, int]] | None | bool = None
) -> None:
    """Issue the canvas commands for ``prims`` (from :mod:`polar2d.scene.primitives`).

    ``fast=False`` sends every style through ipycanvas' public API (see
    :func:`fast_styles`); by default the pen sends them directly when it can.
    """
    pen = _Pen(c, fast)
    pen.set("line_cap", "round")
    pen.set("line_join", "round")
    pen.set("line_dash", ())
    pen.set("global_alpha", 1.0)
    clip: tuple[float, float, float, float] | None = None
    for p in prims:
        if p.clip != clip:
            if clip is not None:
                pen.restore()
            if p.clip is not None:
                pen.save()
                c.begin_path()
                c.rect(*p.clip)
                c.clip()
            clip = p.clip
        _PAINT[p.kind](c, pen, p)
    if clip is not None:
        pen.restore()
    pen.set("line_dash", ())
    pen.set("global_alpha", 1.0)


def _poly(c: Any, pen: _Pen, p: Fill) -> None:
    if p.face is not None:
        pen.set("global_alpha", p.alpha)
        pen.set("fill_style", p.face)
        c.fill_polygon(p.pts)
    if p.edge is not None:
        pen.set("global_alpha", 1.0)
        pen.set("line_dash", p.dash or ())
        pen.set("stroke_style", p.edge)
        pen.set("line_width", p.lw)
        c.stroke_polygon(p.pts)


def _path(c: Any, pen: _Pen, p: Stroke) -> None:
    pen.set("line_dash", p.dash or ())
    pen.set("global_alpha", p.alpha)
    pen.set("stroke_style", p.color)
    pen.set("line_width", p.lw)
    c.stroke_lines(p.pts)


def _dots(c: Any, pen: _Pen, p: Marks) -> None:
    pen.set("line_dash", ())
    pen.set("global_alpha", 1.0)
    pen.set("fill_style", p.face)
    if p.edge is not None:
        pen.set("stroke_style", p.edge)
        pen.set("line_width", p.lw)
    P, r = p.pts, p.r
    if p.marker == "o":
        c.fill_circles(P[:, 0], P[:, 1], r)
        if p.edge is not None:
            c.stroke_circles(P[:, 0], P[:, 1], r)
        return
    for x, y in P:  # a diamond, its tips r from the centre
        poly = np.array([[x, y - r], [x + r, y], [x, y + r], [x - r, y]])
        c.fill_polygon(poly)
        if p.edge is not None:
            c.stroke_polygon(poly)


def _text(c: Any, pen: _Pen, p: Label) -> None:
    pen.set("global_alpha", 1.0)
    pen.set("fill_style", p.color)
    pen.set("font", _font(p.size, p.bold))
    pen.set("text_align", p.ha)
    pen.set("text_baseline", "alphabetic")
    for line, y in zip(p.lines, p.ys, strict=True):
        c.fill_text(line, p.x, y)


_PAINT: dict[str, Callable[[Any, _Pen, Any], None]] = {
    "poly": _poly,
    "path": _path,
    "dots": _dots,
    "text": _text,
}

"""The browser painter: a scene on an ipycanvas ``MultiCanvas``, painted live.

Layer 0 holds the static picture (matplotlib's axes, ticks, labels and static
items, as one PNG from :func:`polar2d.paint.mpl.background_png`); it is painted
again only when the scene's :meth:`~polar2d.scene.core.Scene.static_key` changes.
Layer 1 holds the live items and is cleared and painted on every :meth:`paint`, in
one message (``hold_canvas``), from the same primitives as the matplotlib painter.

The canvas is ``scene.width x scene.height`` pixels and the browser scales it to
the width of its box (CSS), so it is crisp at device scale 2 and fills the page.
A browser view that appears later (a second tab, Voila's page) starts blank, so
everything is painted again from ``on_client_ready``.
"""

import ipycanvas.canvas as _ipycanvas
import ipywidgets as W
import numpy as np
from ipycanvas import MultiCanvas, hold_canvas

from ..scene.primitives import primitives, text_line_positions
from ..style import FONT_FAMILY
from . import mpl

__all__ = ["LiveCanvas"]


class LiveCanvas:
    """Paint ``scene`` in the browser; ``widget`` is what a layout shows.

    Parameters
    ----------
    scene : Scene
    css_class : str
        Added to the canvas widget (tests and styles find it by this class).

    Attributes
    ----------
    widget : ipycanvas.MultiCanvas
    paints : dict
        How often each layer was painted (tests and benchmarks read it).
    """

    def __init__(self, scene, css_class="p2-canvas"):
        self.scene = scene
        self.widget = MultiCanvas(
            2,
            width=scene.width,
            height=scene.height,
            layout=W.Layout(width="100%", height="auto"),
        )
        self.widget.add_class("p2-canvas")
        if css_class != "p2-canvas":
            self.widget.add_class(css_class)
        self._image = W.Image(format="png")
        self._static_key = None
        self.paints = {"static": 0, "live": 0}
        self.widget.on_client_ready(self._on_client_ready)

    # -- painting
    def paint(self):
        """Paint what changed: the static layer if its key changed, the live layer always."""
        with hold_canvas():
            key = self.scene.static_key()
            if key != self._static_key:
                self._paint_static()
            self._paint_live()

    def _on_client_ready(self):
        with hold_canvas():
            self._paint_static(render=self._image.value == b"")
            self._paint_live()

    def _paint_static(self, render=True):
        key = self.scene.static_key()
        if render or key != self._static_key:
            self._image.value = mpl.background_png(self.scene)
        self._static_key = key
        bg = self.widget[0]
        bg.clear()
        bg.draw_image(self._image, 0, 0, self.scene.width, self.scene.height)
        self.paints["static"] += 1

    def _paint_live(self):
        layer = self.widget[1]
        layer.clear()
        paint_primitives(layer, primitives(self.scene, "live"))
        self.paints["live"] += 1

    # -- events
    def on_mouse(self, down=None, move=None, up=None):
        """Register callbacks ``f(x, y)`` in picture pixels."""
        if down is not None:
            self.widget.on_mouse_down(down)
        if move is not None:
            self.widget.on_mouse_move(move)
        if up is not None:
            self.widget.on_mouse_up(up)
            self.widget.on_mouse_out(up)


def _font(size, bold):
    return f"{'bold ' if bold else ''}{size:.0f}px {FONT_FAMILY}"


class _Pen:
    """A canvas layer that sends a style only when it changes (each one is a command).

    ``save``/``restore`` keep the remembered styles in step with the browser's own
    state stack.
    """

    def __init__(self, c):
        self.c, self.style, self._stack = c, {}, []
        # ipycanvas validates and records a style on the Python side before it sends
        # it (most of a paint's time); the pen sends the same "set" command directly
        self._send = getattr(getattr(c, "_canvas_manager", None), "send_command", None)
        self._attrs = getattr(c, "ATTRS", None)

    def set(self, name, value):
        if self.style.get(name, _UNSET) == value:
            return
        self.style[name] = value
        if name == "line_dash":
            self.c.set_line_dash(list(value))
        elif self._send is not None and self._attrs and name in self._attrs:
            self._send(self.c, [_SET, [self._attrs[name], value]])
        else:
            setattr(self.c, name, value)

    def save(self):
        self._stack.append(dict(self.style))
        self.c.save()

    def restore(self):
        self.style = self._stack.pop()
        self.c.restore()


_UNSET = object()
_SET = _ipycanvas.COMMANDS["set"]


def paint_primitives(c, prims):
    """Issue the canvas commands for ``prims`` (from :mod:`polar2d.scene.primitives`)."""
    pen = _Pen(c)
    pen.set("line_cap", "round")
    pen.set("line_join", "round")
    pen.set("line_dash", ())
    pen.set("global_alpha", 1.0)
    clip = None
    for p in prims:
        want = p.get("clip")
        if want != clip:
            if clip is not None:
                pen.restore()
            if want is not None:
                pen.save()
                c.begin_path()
                c.rect(*want)
                c.clip()
            clip = want
        kind = p["kind"]
        if kind == "poly":
            if p["face"] is not None:
                pen.set("global_alpha", p["alpha"])
                pen.set("fill_style", p["face"])
                c.fill_polygon(p["pts"])
            if p["edge"] is not None and p["lw"] > 0:
                pen.set("global_alpha", 1.0)
                pen.set("line_dash", tuple(p["dash"] or ()))
                pen.set("stroke_style", p["edge"])
                pen.set("line_width", p["lw"])
                c.stroke_polygon(p["pts"])
        elif kind == "path":
            pen.set("line_dash", tuple(p["dash"] or ()))
            pen.set("global_alpha", p["alpha"])
            pen.set("stroke_style", p["color"])
            pen.set("line_width", p["lw"])
            c.stroke_lines(p["pts"])
        elif kind == "dots":
            pen.set("line_dash", ())
            pen.set("global_alpha", 1.0)
            _dots(c, pen, p)
        elif kind == "text":
            pen.set("global_alpha", 1.0)
            pen.set("fill_style", p["color"])
            pen.set("font", _font(p["size"], p["bold"]))
            pen.set("text_align", p["ha"])
            pen.set("text_baseline", p["va"])
            for line, y in zip(p["lines"], text_line_positions(p), strict=True):
                c.fill_text(line, p["x"], y)
    if clip is not None:
        pen.restore()
    pen.set("line_dash", ())
    pen.set("global_alpha", 1.0)


def _dots(c, pen, p):
    P, r = p["pts"], p["r"]
    face = "white" if p["face"] is None else p["face"]
    edge = p["edge"] or p["face"]
    pen.set("fill_style", face)
    stroke = edge is not None and p["lw"] > 0
    if stroke:
        pen.set("stroke_style", edge)
        pen.set("line_width", p["lw"])
    if p["marker"] == "o":
        c.fill_circles(P[:, 0], P[:, 1], r)
        if stroke:
            c.stroke_circles(P[:, 0], P[:, 1], r)
        return
    d = 1.25 * r
    for x, y in P:
        poly = np.array([[x, y - d], [x + d, y], [x, y + d], [x - d, y]])
        c.fill_polygon(poly)
        if stroke:
            c.stroke_polygon(poly)

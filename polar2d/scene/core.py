"""A scene: what a picture shows, as data, with no drawing.

A :class:`Scene` is a picture of a fixed size in pixels, cut into :class:`Panel` s.
Each panel has a rectangle on the picture, data limits, a title and axis labels,
and two lists of items in data coordinates:

- ``static`` -- what stays still (reference outlines, the unit circle): painted once,
  with the axes, as a picture behind the live layer;
- ``live`` -- what moves (shapes, the current theta, dots, readouts): painted on every
  update.

Items are small records (:class:`Poly`, :class:`Path`, :class:`Dots`, :class:`Text`,
:class:`Arrow`). Two painters read the same scene: :mod:`polar2d.paint.mpl`
(matplotlib, for files) and :mod:`polar2d.paint.canvas` (the browser, live). Both
place data coordinates with :meth:`Panel.to_pixels`, so they agree to the pixel.
"""

import numpy as np

from .ticks import ticks

__all__ = ["Poly", "Path", "Dots", "Text", "Arrow", "Panel", "Scene"]

# what painters paint is in :mod:`.primitives`


class _Item:
    __slots__ = ()

    def __eq__(self, other):
        if type(self) is not type(other):
            return NotImplemented
        for name in self.__slots__:
            a, b = getattr(self, name), getattr(other, name)
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if not np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True):
                    return False
            elif a != b:
                return False
        return True

    __hash__ = None

    def __repr__(self):
        def short(v):
            return v.shape if isinstance(v, np.ndarray) else v

        fields = ", ".join(f"{n}={short(getattr(self, n))!r}" for n in self.__slots__)
        return f"{type(self).__name__}({fields})"


def _points(P):
    P = np.asarray(P, dtype=float)
    if P.ndim != 2 or P.shape[1] != 2:
        raise ValueError(f"points must have shape (N, 2), got {P.shape}")
    return P


class Poly(_Item):
    """A closed polygon: ``face`` colour (or None) at ``alpha``, ``edge`` outline."""

    __slots__ = ("points", "face", "edge", "alpha", "lw", "dash")

    def __init__(self, points, face=None, edge=None, alpha=1.0, lw=0.0, dash=None):
        self.points = _points(points)
        self.face, self.edge = face, edge
        self.alpha, self.lw = float(alpha), float(lw)
        self.dash = None if dash is None else tuple(float(d) for d in dash)


class Path(_Item):
    """An open polyline of width ``lw``; ``dash`` is a pixel pattern such as (18, 10)."""

    __slots__ = ("points", "color", "lw", "dash", "alpha")

    def __init__(self, points, color, lw, dash=None, alpha=1.0):
        self.points = _points(points)
        self.color, self.lw, self.alpha = color, float(lw), float(alpha)
        self.dash = None if dash is None else tuple(float(d) for d in dash)


class Dots(_Item):
    """Markers of radius ``size`` pixels: ``"o"`` discs or ``"D"`` diamonds.

    ``face=None`` draws a hollow marker (white inside) with an ``edge`` ring.
    """

    __slots__ = ("points", "face", "edge", "size", "marker", "lw")

    def __init__(self, points, face, size, marker="o", edge=None, lw=3.0):
        if marker not in ("o", "D"):
            raise ValueError(f"marker must be 'o' or 'D', got {marker!r}")
        self.points = _points(points)
        self.face, self.edge = face, edge
        self.size, self.marker, self.lw = float(size), marker, float(lw)


class Text(_Item):
    """Text at ``(x, y)``: data coordinates, or with ``frame=True`` fractions of the panel.

    ``ha`` is "left", "center" or "right"; ``va`` is "top", "middle" or "bottom".
    ``offset`` moves it by pixels (right, up) after placing.
    """

    __slots__ = ("x", "y", "text", "color", "size", "ha", "va", "bold", "frame", "offset")

    def __init__(
        self,
        x,
        y,
        text,
        color,
        size,
        ha="left",
        va="middle",
        bold=False,
        frame=False,
        offset=(0.0, 0.0),
    ):
        if ha not in ("left", "center", "right") or va not in ("top", "middle", "bottom"):
            raise ValueError(f"bad text alignment {ha!r}, {va!r}")
        self.x, self.y, self.text = float(x), float(y), str(text)
        self.color, self.size = color, float(size)
        self.ha, self.va, self.bold, self.frame = ha, va, bool(bold), bool(frame)
        self.offset = (float(offset[0]), float(offset[1]))


class Arrow(_Item):
    """A line from ``tail`` to ``tip`` with a filled head of ``head`` pixels."""

    __slots__ = ("tail", "tip", "color", "lw", "head")

    def __init__(self, tail, tip, color, lw, head=None):
        self.tail = np.asarray(tail, dtype=float).reshape(2)
        self.tip = np.asarray(tip, dtype=float).reshape(2)
        self.color, self.lw = color, float(lw)
        self.head = 4.0 * self.lw if head is None else float(head)


class Panel:
    """One rectangle of the picture with its own data coordinates.

    Parameters
    ----------
    rect : (x, y, w, h)
        Pixels of the picture, from its top-left corner.
    xlim, ylim : (min, max)
        Data limits.
    title, xlabel, ylabel : str
    xticks, yticks : sequence of float, optional
        Tick positions (default: none). Tick labels are ``tick_format`` of each.
    frame : bool
        Draw axes (spines, ticks, grid). False: a bare area for text.
    """

    def __init__(
        self,
        rect,
        xlim=(0.0, 1.0),
        ylim=(0.0, 1.0),
        title="",
        xlabel="",
        ylabel="",
        xticks=(),
        yticks=(),
        tick_format="{:g}",
        frame=True,
        zero_line=False,
    ):
        self.rect = tuple(float(v) for v in rect)
        self.xlim, self.ylim = tuple(map(float, xlim)), tuple(map(float, ylim))
        self.title, self.xlabel, self.ylabel = title, xlabel, ylabel
        self.xticks, self.yticks = tuple(map(float, xticks)), tuple(map(float, yticks))
        self.tick_format, self.frame, self.zero_line = tick_format, bool(frame), bool(zero_line)
        self.ytick_format = "{:g}"
        self.static = []
        self.live = []

    def square(self, half, center=(0.0, 0.0), step=None):
        """Equal scale on both axes: the shorter side spans ``center +- half``.

        With ``step``, ticks at multiples of ``step`` (at most
        :data:`~polar2d.scene.ticks.MAX_TICKS` an axis: :func:`~polar2d.scene.ticks.ticks`).
        """
        x, y, w, h = self.rect
        cx, cy = map(float, center)
        hx, hy = (half * w / h, half) if w >= h else (half, half * h / w)
        self.xlim, self.ylim = (cx - hx, cx + hx), (cy - hy, cy + hy)
        if step:
            self.xticks = ticks(self.xlim, step)
            self.yticks = ticks(self.ylim, step)
        return self

    def to_pixels(self, P):
        """Data coordinates ``(..., 2)`` to picture pixels (y down)."""
        P = np.asarray(P, dtype=float)
        x, y, w, h = self.rect
        (x0, x1), (y0, y1) = self.xlim, self.ylim
        px = x + (P[..., 0] - x0) * (w / (x1 - x0))
        py = y + (y1 - P[..., 1]) * (h / (y1 - y0))
        return np.stack([px, py], axis=-1)

    def to_data(self, px, py):
        """Picture pixels to data coordinates (the inverse of :meth:`to_pixels`)."""
        x, y, w, h = self.rect
        (x0, x1), (y0, y1) = self.xlim, self.ylim
        return np.array([x0 + (px - x) * (x1 - x0) / w, y1 - (py - y) * (y1 - y0) / h])

    def frame_to_pixels(self, fx, fy):
        """Fractions of the panel (0..1, y up) to picture pixels."""
        x, y, w, h = self.rect
        return x + fx * w, y + (1.0 - fy) * h

    def contains(self, px, py):
        x, y, w, h = self.rect
        return x <= px <= x + w and y <= py <= y + h

    def axes_key(self):
        """What the static picture of this panel depends on (besides static items)."""
        return (self.rect, self.xlim, self.ylim, self.xticks, self.yticks, self.title)


class Scene:
    """A picture of ``width x height`` pixels: a background colour and named panels."""

    def __init__(self, width, height, style, background="white"):
        self.width, self.height = int(width), int(height)
        self.style = style
        self.background = background
        self.panels = {}
        self.static_version = 0

    def add(self, name, panel):
        self.panels[name] = panel
        return panel

    def __getitem__(self, name):
        return self.panels[name]

    def static_key(self):
        """Changes whenever the static picture must be painted again."""
        return (self.width, self.height, self.static_version) + tuple(
            p.axes_key() for p in self.panels.values()
        )

    def restatic(self):
        """Say that static items changed (the background is painted again)."""
        self.static_version += 1

    def clear_live(self):
        for p in self.panels.values():
            p.live.clear()

    def live_items(self):
        """``[(panel, item), ...]`` in painting order."""
        return [(p, it) for p in self.panels.values() for it in p.live]

    def static_items(self):
        return [(p, it) for p in self.panels.values() for it in p.static]

    def panel_at(self, px, py):
        """The name of the panel under picture pixel ``(px, py)``, or None."""
        for name, p in self.panels.items():
            if p.contains(px, py):
                return name
        return None

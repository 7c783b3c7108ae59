"""A scene flattened for painting: primitives in picture pixels (both painters read these).

:func:`primitives` turns each item of a layer into frozen values -- :class:`Fill`
(a polygon), :class:`Stroke` (a polyline), :class:`Marks` (markers) and
:class:`Label` (lines of text) -- in picture pixels, with nothing left to decide:
the colours, widths, marker reach and each text line's baseline are settled here,
once.
The matplotlib painter and the canvas painter paint exactly this list, and map
each field to their own calls; neither resolves a default.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Union

import numpy as np

from .core import Arrow, Dots, Item, Panel, Path, Poly, Rect, Scene, Text
from .values import Value

__all__ = [
    "primitives",
    "Primitive",
    "Fill",
    "Stroke",
    "Marks",
    "Label",
    "LINE_SPACING",
    "ASCENT",
    "DESCENT",
    "DIAMOND_REACH",
]

LINE_SPACING = 1.25
#: where a line's baseline sits below its top, and above its bottom, in text sizes:
#: the ascent of "l" and the descent of "p" in DejaVu Sans, as matplotlib lays out a
#: line (so that "top", "middle" and "bottom" mean one place in both painters)
ASCENT, DESCENT = 0.76, 0.21
#: a diamond marker reaches this many times its ``size`` from its centre to a tip
DIAMOND_REACH = 1.25

_VALUE = dict(frozen=True, slots=True, eq=False, repr=False)  # Value compares arrays


@dataclass(**_VALUE)
class Fill(Value):
    """A closed polygon ``pts`` (N, 2): ``face`` at ``alpha`` (or None), ``edge`` outline
    (or None) of width ``lw`` and ``dash``, clipped to ``clip`` (x, y, w, h)."""

    kind: ClassVar[str] = "poly"
    pts: np.ndarray
    face: str | None
    edge: str | None
    alpha: float
    lw: float
    dash: tuple[float, ...] | None
    clip: Rect


@dataclass(**_VALUE)
class Stroke(Value):
    """An open polyline ``pts`` (N, 2) in ``color`` of width ``lw``, at ``alpha``."""

    kind: ClassVar[str] = "path"
    pts: np.ndarray
    color: str
    lw: float
    dash: tuple[float, ...] | None
    alpha: float
    clip: Rect


@dataclass(**_VALUE)
class Marks(Value):
    """Markers at ``pts`` (N, 2): ``"o"`` discs of radius ``r``, or ``"D"`` diamonds whose
    tips are ``r`` from the centre; filled with ``face``, ringed with ``edge`` (or None)
    of width ``lw``."""

    kind: ClassVar[str] = "dots"
    pts: np.ndarray
    face: str
    edge: str | None
    r: float
    marker: str
    lw: float
    clip: Rect


@dataclass(**_VALUE)
class Label(Value):
    """Lines of text anchored at ``(x, y)``: line k has its baseline at ``ys[k]`` and is
    aligned ``ha`` ("left", "center", "right") on ``x`` (text is not clipped)."""

    kind: ClassVar[str] = "text"
    x: float
    y: float
    lines: tuple[str, ...]
    ys: tuple[float, ...]
    color: str
    size: float
    ha: str
    bold: bool
    clip: ClassVar[None] = None


#: what a painter paints
Primitive = Union[Fill, Stroke, Marks, Label]


def _arrow_parts(
    tail: np.ndarray, tip: np.ndarray, head: float
) -> tuple[np.ndarray, np.ndarray] | None:
    """Pixel geometry of an arrow: the shaft (shortened) and the head triangle; None
    for an arrow of no length."""
    d = tip - tail
    n = float(np.hypot(*d))
    if n < 1e-9:
        return None
    u = d / n
    v = np.array([-u[1], u[0]])
    head = min(head, 0.6 * n)
    base = tip - head * u
    tri = np.array([tip, base + 0.55 * head * v, base - 0.55 * head * v])
    return np.array([tail, base + 0.2 * head * u]), tri


def _baselines(y: float, n: int, size: float, va: str) -> tuple[float, ...]:
    """The baseline of each of ``n`` lines of text whose block is anchored ``va`` at ``y``."""
    step = LINE_SPACING * size
    first = {"top": y, "bottom": y - (n - 1) * step, "middle": y - 0.5 * (n - 1) * step}[va]
    # from the line's top, middle or bottom down to its baseline
    drop = {"top": ASCENT, "middle": 0.5 * (ASCENT - DESCENT), "bottom": -DESCENT}[va] * size
    return tuple(first + drop + k * step for k in range(n))


def _label(panel: Panel, it: Text) -> Label:
    """A text item at its pixel anchor (frame or data coordinates, plus its offset)."""
    if it.frame:
        x, y = panel.frame_to_pixels(it.x, it.y)
    else:
        x, y = panel.to_pixels([it.x, it.y])
    x, y = float(x) + it.offset[0], float(y) - it.offset[1]
    lines = tuple(it.text.split("\n"))
    ys = _baselines(y, len(lines), it.size, it.va)
    return Label(x, y, lines, ys, it.color, it.size, it.ha, it.bold)


def _trim(seg: np.ndarray, rect: Rect) -> np.ndarray:
    """The part of the segment ``seg`` (2, 2) inside ``rect`` (x, y, w, h), or ``seg``.

    A dashed line is dashed from where it starts; matplotlib starts it again where
    the line enters the figure, the browser does not. Trimmed to its panel first, a
    dashed segment starts at the same place in both.
    """
    x, y, w, h = rect
    p, d = seg[0], seg[1] - seg[0]
    lo, hi = 0.0, 1.0
    for q, dq, a, b in ((p[0], d[0], x, x + w), (p[1], d[1], y, y + h)):
        if abs(dq) < 1e-12:
            if not a <= q <= b:
                return seg
            continue
        t0, t1 = sorted(((a - q) / dq, (b - q) / dq))
        lo, hi = max(lo, t0), min(hi, t1)
    if lo >= hi:
        return seg
    return np.array([p + lo * d, p + hi * d])


def _pixels(panel: Panel, P: np.ndarray) -> np.ndarray:
    px = panel.to_pixels(P)
    px.setflags(write=False)
    return px


def _flatten(panel: Panel, it: Item) -> list[Primitive]:
    """The primitives of one item of ``panel``."""
    clip = panel.rect
    if isinstance(it, Poly):
        pts = _pixels(panel, it.points)
        return [Fill(pts, it.face, it.edge, it.alpha, it.lw, it.dash, clip)]
    if isinstance(it, Path):
        pts = _pixels(panel, it.points)
        if it.dash is not None and len(pts) == 2:
            pts = _trim(pts, clip)
            pts.setflags(write=False)
        return [Stroke(pts, it.color, it.lw, it.dash, it.alpha, clip)]
    if isinstance(it, Dots):
        r = it.size * (DIAMOND_REACH if it.marker == "D" else 1.0)
        return [Marks(_pixels(panel, it.points), it.face, it.edge, r, it.marker, it.lw, clip)]
    if isinstance(it, Text):
        return [_label(panel, it)]
    if isinstance(it, Arrow):  # a solid opaque shaft and a filled head with no edge
        assert it.head is not None  # resolved when the arrow was made
        parts = _arrow_parts(panel.to_pixels(it.tail), panel.to_pixels(it.tip), it.head)
        if parts is None:
            return []
        shaft, tri = parts
        return [
            Stroke(shaft, it.color, it.lw, None, 1.0, clip),
            Fill(tri, it.color, None, 1.0, 0.0, None, clip),
        ]
    raise TypeError(f"unknown scene item {it!r}")  # pragma: no cover - items are made above


def primitives(scene: Scene, layer: str) -> list[Primitive]:
    """What a painter paints for ``layer`` ("static" or "live"), in picture pixels.

    Returns a list of :class:`Fill`, :class:`Stroke`, :class:`Marks` and
    :class:`Label` values in painting order; ``clip`` is the panel rectangle that
    shapes are clipped to (text is not clipped). Both painters paint exactly this
    list, so a file and the live view show the same picture.
    """
    out: list[Primitive] = []
    for panel in scene.panels.values():
        for it in getattr(panel, layer):
            out += _flatten(panel, it)
    return out

"""Where labels go: legend rows under a panel, and labels that keep clear of lines.

Text is measured by an estimate, :data:`CHAR_WIDTH` of its size per character (the
painters do not measure it for us): a legend row advances by it, and a label beside a
mark (:func:`label_side`) is placed where that estimate keeps it clear of a line, of
the other labels and of the panel's edges.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np
import numpy.typing as npt

from .core import Panel, Text

__all__ = [
    "CHAR_WIDTH",
    "legend",
    "legend_row",
    "label_extent",
    "label_side",
    "column_label_sides",
]

#: the width of a character, as a fraction of the text size (an estimate)
CHAR_WIDTH = 0.56


def legend_row(
    panel: Panel,
    entries: Iterable[tuple[str, str]],
    size: float,
    y: float = -0.10,
    x: float = 0.0,
    gap: float = 0.06,
    after: Iterable[str] = (),
    right: float | None = None,
) -> list[Text]:
    """The texts of a legend below ``panel``: ``entries`` is ``[(text, colour), ...]``.

    Each entry starts with a coloured mark, so colour and words say the same thing.
    The row starts at ``x`` (a fraction of the panel's width), past the texts ``after``
    that are there already. With ``right``, an entry that would end past that fraction
    starts a new row below, at the left.
    """
    width, height = panel.rect[2], panel.rect[3]
    pos = x
    for text in after:
        pos += (CHAR_WIDTH * size * (len(text) + 1)) / width + gap
    items = []
    for text, color in entries:
        if right is not None and pos + CHAR_WIDTH * size * len(text) / width > right:
            pos, y = 0.0, y - 1.3 * size / height  # no room left: a new row
        items.append(Text(pos, y, text, color, size, ha="left", va="top", frame=True))
        pos += (CHAR_WIDTH * size * (len(text) + 1)) / width + gap
    return items


def legend(
    panel: Panel,
    entries: Iterable[tuple[str, str]],
    size: float,
    y: float = -0.10,
    x: float = 0.0,
    gap: float = 0.06,
) -> list[Text]:
    """Static legend texts below a panel (:func:`legend_row`, added to ``panel.static``)."""
    items = legend_row(panel, entries, size, y=y, x=x, gap=gap)
    panel.static.extend(items)
    return items


def label_extent(
    panel: Panel, x: float, text: str, size: float, ha: str, dx: float
) -> tuple[float, float]:
    """The pixel x extent of a label placed by :func:`label_side` (an estimate:
    :data:`CHAR_WIDTH` of the size per character, as the legends measure text)."""
    px = float(panel.to_pixels([x, 0.0])[0]) + dx
    w = CHAR_WIDTH * size * len(text)
    return {"center": (px - 0.5 * w, px + 0.5 * w), "left": (px, px + w), "right": (px - w, px)}[
        ha
    ]


def label_side(
    panel: Panel,
    x: float,
    text: str,
    size: float,
    avoid: float,
    lw: float = 0.0,
    gap: float = 12.0,
    taken: Sequence[tuple[float, float]] = (),
) -> tuple[str, float]:
    """``(ha, dx)`` for a label over data x ``x`` of ``panel`` that keeps clear of the
    vertical line at data x ``avoid`` (the current theta), of the pixel extents
    ``taken`` by other labels, and inside the panel.

    Centred over its mark if it can be, else beside it, else just past the line (on
    the side that has room): the nearest place to the mark that is clear.
    """
    px = float(panel.to_pixels([x, 0.0])[0])
    line = float(panel.to_pixels([avoid, 0.0])[0])
    left, _, width, _ = panel.rect
    clear = 0.5 * lw + 4.0
    candidates = [
        ("center", 0.0),
        ("left", gap),
        ("right", -gap),
        ("left", max(gap, line + clear + gap - px)),  # all of it right of the line
        ("right", min(-gap, line - clear - gap - px)),  # all of it left of the line
    ]
    free = []
    for ha, dx in candidates:
        x0, x1 = label_extent(panel, x, text, size, ha, dx)
        inside = x0 >= left and x1 <= left + width
        crosses = x0 - clear < line < x1 + clear
        meets = any(x0 < b + gap and a - gap < x1 for a, b in taken)
        if inside and not crosses and not meets:
            toward = (ha == "left") == (line > px)  # on the line's side of the mark
            free.append((abs(dx), toward, ha, dx))
    if not free:
        return "center", 0.0
    *_, ha, dx = min(free, key=lambda c: c[:2])
    return ha, float(dx)


def column_label_sides(tips_px: npt.ArrayLike, near: float = 90.0) -> list[tuple[str, float]]:
    """``[(ha, dx), ...]``: where the labels of two column arrows go, given their tips in
    picture pixels. Beside each tip on the right; when the tips are within ``near``
    pixels of each other, the label of the tip further left goes on its left side.
    """
    (x0, y0), (x1, y1) = np.asarray(tips_px, dtype=float)
    sides = [("left", 10.0), ("left", 10.0)]
    if np.hypot(x1 - x0, y1 - y0) < near:
        sides[0 if x0 < x1 or (x0 == x1 and y0 > y1) else 1] = ("right", -10.0)
    return sides

"""A scene flattened for painting: primitives in picture pixels (both painters read these).

:func:`primitives` turns each item of a layer into dicts of pixel arrays and styles;
the matplotlib painter and the canvas painter paint exactly this list.
"""

import numpy as np

from .core import Arrow, Dots, Path, Poly, Text

__all__ = ["primitives", "text_line_positions", "LINE_SPACING"]


def _arrow_parts(tail, tip, head):
    """Pixel geometry of an arrow: the shaft (shortened) and the head triangle."""
    d = tip - tail
    n = float(np.hypot(*d))
    if n < 1e-9:
        return None, None
    u = d / n
    v = np.array([-u[1], u[0]])
    head = min(head, 0.6 * n)
    base = tip - head * u
    tri = np.array([tip, base + 0.55 * head * v, base - 0.55 * head * v])
    return np.array([tail, base + 0.2 * head * u]), tri


# Each point-shaped item: its primitive kind and the primitive key -> item attribute.
_SHAPES = {
    Poly: ("poly", dict(face="face", edge="edge", alpha="alpha", lw="lw", dash="dash")),
    Path: ("path", dict(color="color", lw="lw", dash="dash", alpha="alpha")),
    Dots: ("dots", dict(face="face", edge="edge", r="size", marker="marker", lw="lw")),
}


def _shaft(pts, arrow, clip):
    """An arrow's shaft: a solid opaque path in the arrow's colour."""
    return dict(
        kind="path", pts=pts, color=arrow.color, lw=arrow.lw, dash=None, alpha=1.0, clip=clip
    )


def _arrow_head(tri, arrow, clip):
    """An arrow's head: a filled triangle with no edge."""
    return dict(
        kind="poly", pts=tri, face=arrow.color, edge=None, alpha=1.0, lw=0.0, dash=None, clip=clip
    )


def _text(panel, it):
    """A text item at its pixel anchor (frame or data coordinates, plus its offset)."""
    if it.frame:
        x, y = panel.frame_to_pixels(it.x, it.y)
    else:
        x, y = panel.to_pixels([it.x, it.y])
    return dict(
        kind="text",
        x=float(x) + it.offset[0],
        y=float(y) - it.offset[1],
        lines=it.text.split("\n"),
        color=it.color,
        size=it.size,
        ha=it.ha,
        va=it.va,
        bold=it.bold,
    )


def primitives(scene, layer):
    """What a painter paints for ``layer`` ("static" or "live"), in picture pixels.

    Returns a list of dicts, one per primitive: ``kind`` is "poly", "path", "dots" or
    "text"; points are ``(N, 2)`` pixel arrays; ``clip`` is the panel rectangle
    that shapes are clipped to (text is not clipped). Both painters paint exactly
    this list, so a file and the live view show the same picture.
    """
    out = []
    for panel in scene.panels.values():
        clip = panel.rect
        for it in getattr(panel, layer):
            if isinstance(it, Arrow):
                shaft, tri = _arrow_parts(
                    panel.to_pixels(it.tail), panel.to_pixels(it.tip), it.head
                )
                if shaft is not None:
                    out += [_shaft(shaft, it, clip), _arrow_head(tri, it, clip)]
            elif isinstance(it, Text):
                out.append(_text(panel, it))
            elif type(it) in _SHAPES:
                kind, fields = _SHAPES[type(it)]
                prim = dict(kind=kind, pts=panel.to_pixels(it.points))
                prim.update({key: getattr(it, attr) for key, attr in fields.items()})
                out.append(dict(prim, clip=clip))
            else:  # pragma: no cover - only the item classes above are made
                raise TypeError(f"unknown scene item {it!r}")
    return out


LINE_SPACING = 1.25


def text_line_positions(prim):
    """The baseline-free anchor ``y`` of each line of a text primitive (both painters)."""
    n = len(prim["lines"])
    step = LINE_SPACING * prim["size"]
    if prim["va"] == "top":
        first = prim["y"]
    elif prim["va"] == "bottom":
        first = prim["y"] - (n - 1) * step
    else:
        first = prim["y"] - 0.5 * (n - 1) * step
    return [first + k * step for k in range(n)]

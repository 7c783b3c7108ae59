"""The colours both painters paint: a scene's primitives in one palette.

A scene names its colours for white paper (:data:`polar2d.style.ROLE`). Before a
painter paints, :func:`themed` maps every primitive's colours through a
:class:`~polar2d.style.Palette`: text to a shade that reaches 4.5:1 on the
palette's background, lines and fills to their own hue (on a dark background, only as
light as they must be to show). The matplotlib painter and the canvas painter both
paint what :func:`themed` returns, so a file and the live view agree in every palette.

:data:`~polar2d.style.LIGHT` is the default everywhere a picture leaves the browser
(the PNG of the display bundle, files, pages); the live canvas follows the theme of
the JupyterLab page that shows it (:class:`polar2d.paint.canvas.ThemeWatch`).
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Any

from ..scene.primitives import Label, Primitive, primitives
from ..style import DARK, LIGHT, PALETTES, ROLE, Palette

if TYPE_CHECKING:
    from ..scene.core import Scene

__all__ = ["themed", "axes_colours", "LIGHT", "DARK", "PALETTES"]

#: the colour fields of each kind of primitive, and whether they are text
_FIELDS = {"poly": ("face", "edge"), "path": ("color",), "dots": ("face", "edge")}


def themed(scene: Scene, layer: str, palette: Palette = LIGHT) -> list[Primitive]:
    """The primitives of ``scene``'s ``layer`` with their colours in ``palette``.

    >>> from polar2d.scene.core import Panel, Scene, Text
    >>> from polar2d.style import NOTEBOOK, ROLE
    >>> s = Scene(100, 100, NOTEBOOK)
    >>> s.add("a", Panel((0, 0, 100, 100))).live.append(Text(0.5, 0.5, "t", ROLE["rot"], 20))
    >>> themed(s, "live")[0].color, themed(s, "live", DARK)[0].color  # orange text
    ('#9E6D00', '#E69F00')
    """
    out: list[Primitive] = []
    for p in primitives(scene, layer):
        changes: dict[str, Any]
        if isinstance(p, Label):
            changes = {"color": palette.text(p.color)}
        else:
            changes = {f: palette.line(getattr(p, f)) for f in _FIELDS[p.kind]
                       if getattr(p, f) is not None}  # fmt: skip
        same = all(getattr(p, f) == v for f, v in changes.items())
        out.append(p if same else dataclasses.replace(p, **changes))
    return out


def axes_colours(palette: Palette = LIGHT) -> dict[str, str]:
    """The colours of a panel's frame in ``palette``: ``text`` (ticks, labels,
    titles), ``frame`` (spines, ticks, the zero line) and ``grid``."""
    return {
        "text": palette.text("black"),
        "frame": palette.line("black"),
        "grid": palette.line(ROLE["grid"]),
    }

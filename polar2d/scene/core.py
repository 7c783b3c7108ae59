"""A scene: what a picture shows, as data, with no drawing.

A :class:`Scene` is a picture of a fixed size in pixels, cut into :class:`Panel` s.
Each panel has a rectangle on the picture, data limits, a title and axis labels,
and two lists of items in data coordinates:

- ``static`` -- what stays still (reference outlines, the unit circle): painted once,
  with the axes, as a picture behind the live layer;
- ``live`` -- what moves (shapes, the current theta, dots, readouts): painted on every
  update.

Items are frozen values (:class:`Poly`, :class:`Path`, :class:`Dots`, :class:`Text`,
:class:`Arrow`): what they mean is settled when they are made (a hollow marker's
ring, an outline of width 0, a default arrow head), so neither painter decides it.
Two painters read the same scene: :mod:`polar2d.paint.mpl` (matplotlib, for files)
and :mod:`polar2d.paint.canvas` (the browser, live). Both place data coordinates
with :meth:`Panel.to_pixels`, so they agree to the pixel.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Union

import numpy as np
import numpy.typing as npt

from .ticks import ticks
from .values import Value, colour, dash_pattern, points, positive, unit, vector

if TYPE_CHECKING:
    from ..style import Style

__all__ = ["Poly", "Path", "Dots", "Text", "Arrow", "Panel", "PanelView", "Scene"]
__all__ += ["HOLLOW", "RING", "Item", "Layout", "Rect"]

#: the inside of a hollow marker (a Dots item made with ``face=None``)
HOLLOW = "white"
#: the ring of a hollow marker made with neither ``face`` nor ``edge``
RING = "black"

# what painters paint is in :mod:`.primitives`

_VA = ("top", "middle", "bottom")
_VALUE = dict(frozen=True, slots=True, eq=False, repr=False)
#: a rectangle of the picture in pixels: ``(x, y, width, height)`` from its top-left corner
Rect = tuple[float, float, float, float]

# every new list of static items gets a number never used before: a picture painted
# for one list is never taken for another (see Scene.static_key)
_STATIC_TOKENS = itertools.count(1)


@dataclass(**_VALUE)
class Poly(Value):
    """A closed polygon: ``face`` colour (or None) at ``alpha``, ``edge`` outline.

    Resolved when made: an outline needs both ``edge`` and ``lw > 0`` (otherwise
    ``edge`` is None and ``lw`` 0); ``alpha`` is the face's only (the outline is
    opaque); a polygon with neither face nor outline is refused.
    """

    points: np.ndarray
    face: str | None = None
    edge: str | None = None
    alpha: float = 1.0
    lw: float = 0.0
    dash: tuple[float, ...] | None = None

    if TYPE_CHECKING:  # what it is made from (the fields are those resolved)

        def __init__(
            self,
            points: npt.ArrayLike,
            face: str | None = None,
            edge: str | None = None,
            alpha: float = 1.0,
            lw: float = 0.0,
            dash: Sequence[float] | None = None,
        ) -> None: ...

    def __post_init__(self) -> None:
        lw = float(self.lw)
        edge = None if self.edge is None or lw <= 0 else colour(self.edge, "Poly edge")
        face = None if self.face is None else colour(self.face, "Poly face")
        if face is None and edge is None:
            raise ValueError("a Poly needs a face, or an edge with lw > 0: it would draw nothing")
        self._resolve(
            points=points(self.points),
            face=face,
            edge=edge,
            alpha=unit(self.alpha, "Poly alpha"),
            lw=lw if edge is not None else 0.0,
            dash=dash_pattern(self.dash) if edge is not None else None,
        )


@dataclass(**_VALUE)
class Path(Value):
    """An open polyline of width ``lw`` (> 0); ``dash`` is a pixel pattern such as (18, 10)."""

    points: np.ndarray
    color: str
    lw: float
    dash: tuple[float, ...] | None = None
    alpha: float = 1.0

    if TYPE_CHECKING:

        def __init__(
            self,
            points: npt.ArrayLike,
            color: str,
            lw: float,
            dash: Sequence[float] | None = None,
            alpha: float = 1.0,
        ) -> None: ...

    def __post_init__(self) -> None:
        self._resolve(
            points=points(self.points),
            color=colour(self.color, "Path color"),
            lw=positive(self.lw, "Path lw"),
            dash=dash_pattern(self.dash),
            alpha=unit(self.alpha, "Path alpha"),
        )


@dataclass(**_VALUE)
class Dots(Value):
    """Markers of radius ``size`` pixels: ``"o"`` discs or ``"D"`` diamonds.

    Resolved when made: ``face=None`` is a hollow marker, :data:`HOLLOW` inside, with
    a ring in ``edge`` (:data:`RING` when no edge is given either); a filled marker's
    ring is its ``face`` unless ``edge`` says otherwise. ``lw`` is the ring's width; with
    ``lw <= 0`` there is no ring (``edge`` None).
    """

    points: np.ndarray
    face: str  # resolved: HOLLOW for a hollow marker
    size: float
    marker: str = "o"
    edge: str | None = None
    lw: float = 3.0

    if TYPE_CHECKING:

        def __init__(
            self,
            points: npt.ArrayLike,
            face: str | None,
            size: float,
            marker: str = "o",
            edge: str | None = None,
            lw: float = 3.0,
        ) -> None: ...

    def __post_init__(self) -> None:
        if self.marker not in ("o", "D"):
            raise ValueError(f"marker must be 'o' or 'D', got {self.marker!r}")
        hollow = self.face is None
        face = HOLLOW if hollow else colour(self.face, "Dots face")
        edge = self.edge if self.edge is not None else (RING if hollow else face)
        lw = float(self.lw)
        self._resolve(
            points=points(self.points),
            face=face,
            size=positive(self.size, "Dots size"),
            edge=colour(edge, "Dots edge") if lw > 0 else None,
            lw=max(lw, 0.0),
        )


@dataclass(**_VALUE)
class Text(Value):
    """Text at ``(x, y)``: data coordinates, or with ``frame=True`` fractions of the panel.

    ``ha`` is "left", "center" or "right"; ``va`` is "top", "middle" or "bottom".
    ``offset`` moves it by pixels (right, up) after placing.
    """

    x: float
    y: float
    text: str
    color: str
    size: float
    ha: str = "left"
    va: str = "middle"
    bold: bool = False
    frame: bool = False
    offset: tuple[float, float] = (0.0, 0.0)

    def __post_init__(self) -> None:
        if self.ha not in ("left", "center", "right") or self.va not in (
            "top",
            "middle",
            "bottom",
        ):
            raise ValueError(f"bad text alignment {self.ha!r}, {self.va!r}")
        self._resolve(
            x=float(self.x),
            y=float(self.y),
            text=str(self.text),
            color=colour(self.color, "Text color"),
            size=positive(self.size, "Text size"),
            bold=bool(self.bold),
            frame=bool(self.frame),
            offset=(float(self.offset[0]), float(self.offset[1])),
        )


@dataclass(**_VALUE)
class Arrow(Value):
    """A line from ``tail`` to ``tip`` with a filled head of ``head`` pixels (``4 lw``)."""

    tail: np.ndarray
    tip: np.ndarray
    color: str
    lw: float
    head: float | None = None

    if TYPE_CHECKING:

        def __init__(
            self,
            tail: npt.ArrayLike,
            tip: npt.ArrayLike,
            color: str,
            lw: float,
            head: float | None = None,
        ) -> None: ...

    def __post_init__(self) -> None:
        lw = positive(self.lw, "Arrow lw")
        self._resolve(
            tail=vector(self.tail),
            tip=vector(self.tip),
            color=colour(self.color, "Arrow color"),
            lw=lw,
            head=4.0 * lw if self.head is None else positive(self.head, "Arrow head"),
        )


@dataclass(frozen=True, kw_only=True)
class Layout:
    """Where a scene's panels sit: the picture's ``size`` (width, height) in pixels.

    Each scene model has its own layout record (a subclass) with the :data:`Rect` of
    each of its panels, None for a panel it leaves out, and the places of its texts.
    """

    size: tuple[int, int]


#: what a panel holds: the scene's items
Item = Union[Poly, Path, Dots, Text, Arrow]


@dataclass(frozen=True, slots=True, eq=False)
class PanelView:
    """What a panel shows at one moment: its axes, its titles and its items.

    A scene model builds the next picture in drafts (:meth:`Panel.draft`), keeps each
    one as a view (:meth:`Panel.view`) and swaps the views in at the end
    (:meth:`Panel.show`): only assignments, so nothing can fail half way.
    """

    xlim: tuple[float, float]
    ylim: tuple[float, float]
    xticks: tuple[float, ...]
    yticks: tuple[float, ...]
    zero_line: bool
    title: str
    static: tuple[Item, ...]
    live: tuple[Item, ...]
    static_token: int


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
        rect: Sequence[float],
        xlim: Sequence[float] = (0.0, 1.0),
        ylim: Sequence[float] = (0.0, 1.0),
        title: str = "",
        xlabel: str = "",
        ylabel: str = "",
        xticks: Iterable[float] = (),
        yticks: Iterable[float] = (),
        tick_format: str = "{:g}",
        frame: bool = True,
        zero_line: bool = False,
    ) -> None:
        x, y, w, h = (float(v) for v in rect)
        self.rect: Rect = (x, y, w, h)
        self.xlim, self.ylim = _limits(xlim), _limits(ylim)
        self.title, self.xlabel, self.ylabel = title, xlabel, ylabel
        self.xticks: tuple[float, ...] = tuple(map(float, xticks))
        self.yticks: tuple[float, ...] = tuple(map(float, yticks))
        self.tick_format, self.frame, self.zero_line = tick_format, bool(frame), bool(zero_line)
        self.ytick_format = "{:g}"
        self.static: list[Item] = []
        self.live: list[Item] = []
        self.static_token = next(_STATIC_TOKENS)

    # -- the next picture, built aside and swapped in
    def draft(self, view: PanelView | None = None) -> Panel:
        """A copy to build the next picture in: the same rectangle, axes and items
        (copies of the lists; those of ``view`` where it is given), so that changing it
        leaves this panel as it is."""
        d = Panel(self.rect, self.xlim, self.ylim, self.title, self.xlabel, self.ylabel,
                  self.xticks, self.yticks, self.tick_format, self.frame,
                  self.zero_line)  # fmt: skip
        d.ytick_format = self.ytick_format
        d.static, d.live = list(self.static), list(self.live)
        d.static_token = self.static_token
        if view is not None:
            d.show(view)
        return d

    def set_static(self, items: Iterable[Item]) -> None:
        """Replace the static items (the picture behind is painted again)."""
        self.static = list(items)
        self.static_token = next(_STATIC_TOKENS)

    def view(self) -> PanelView:
        """What this panel shows now, as a :class:`PanelView`."""
        return PanelView(self.xlim, self.ylim, self.xticks, self.yticks, self.zero_line,
                         self.title, tuple(self.static), tuple(self.live),
                         self.static_token)  # fmt: skip

    def show(self, view: PanelView) -> None:
        """Show ``view`` (from :meth:`view` of a draft): assignments only."""
        self.xlim, self.ylim = view.xlim, view.ylim
        self.xticks, self.yticks = view.xticks, view.yticks
        self.zero_line, self.title = view.zero_line, view.title
        self.static, self.live = list(view.static), list(view.live)
        self.static_token = view.static_token

    def square(
        self, half: float, center: Sequence[float] = (0.0, 0.0), step: float | None = None
    ) -> Panel:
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

    def to_pixels(self, P: npt.ArrayLike) -> np.ndarray:
        """Data coordinates ``(..., 2)`` to picture pixels (y down)."""
        P = np.asarray(P, dtype=float)
        x, y, w, h = self.rect
        (x0, x1), (y0, y1) = self.xlim, self.ylim
        px = x + (P[..., 0] - x0) * (w / (x1 - x0))
        py = y + (y1 - P[..., 1]) * (h / (y1 - y0))
        return np.stack([px, py], axis=-1)

    def to_data(self, px: float, py: float) -> np.ndarray:
        """Picture pixels to data coordinates (the inverse of :meth:`to_pixels`)."""
        x, y, w, h = self.rect
        (x0, x1), (y0, y1) = self.xlim, self.ylim
        return np.array([x0 + (px - x) * (x1 - x0) / w, y1 - (py - y) * (y1 - y0) / h])

    def frame_to_pixels(self, fx: float, fy: float) -> tuple[float, float]:
        """Fractions of the panel (0..1, y up) to picture pixels."""
        x, y, w, h = self.rect
        return x + fx * w, y + (1.0 - fy) * h

    def contains(self, px: float, py: float) -> bool:
        x, y, w, h = self.rect
        return x <= px <= x + w and y <= py <= y + h

    def axes_key(self) -> tuple[object, ...]:
        """What the static picture of this panel depends on (besides static items)."""
        return (self.rect, self.xlim, self.ylim, self.xticks, self.yticks, self.title)


class Scene:
    """A picture of ``width x height`` pixels: a background colour and named panels."""

    def __init__(self, width: int, height: int, style: Style, background: str = "white") -> None:
        self.width, self.height = int(width), int(height)
        self.style = style
        self.background = background
        self.panels: dict[str, Panel] = {}
        self.static_version = 0

    def add(self, name: str, panel: Panel) -> Panel:
        self.panels[name] = panel
        return panel

    def __getitem__(self, name: str) -> Panel:
        return self.panels[name]

    def static_key(self) -> tuple[object, ...]:
        """Changes whenever the static picture must be painted again."""
        panels = self.panels.values()
        return (
            (self.width, self.height, self.static_version)
            + tuple(p.axes_key() for p in panels)
            + tuple(p.static_token for p in panels)
        )

    def restatic(self) -> None:
        """Say that static items changed (the background is painted again)."""
        self.static_version = next(_STATIC_TOKENS)

    def clear_live(self) -> None:
        for p in self.panels.values():
            p.live.clear()

    def live_items(self) -> list[tuple[Panel, Item]]:
        """``[(panel, item), ...]`` in painting order."""
        return [(p, it) for p in self.panels.values() for it in p.live]

    def static_items(self) -> list[tuple[Panel, Item]]:
        return [(p, it) for p in self.panels.values() for it in p.static]

    def panel_at(self, px: float, py: float) -> str | None:
        """The name of the panel under picture pixel ``(px, py)``, or None."""
        for name, p in self.panels.items():
            if p.contains(px, py):
                return name
        return None


def _limits(lim: Sequence[float]) -> tuple[float, float]:
    lo, hi = lim
    return float(lo), float(hi)

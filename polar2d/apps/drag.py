"""Dragging on a live canvas: the tips of a matrix's column arrows (the 2D apps), or a
handle that stands for a point (the hand of the skinning app's arm)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from ..scene.core import Panel

if TYPE_CHECKING:
    from ..paint.canvas import LiveCanvas
    from ..scene.model import SceneModel

__all__ = ["MatrixDrag", "PointDrag"]


class MatrixDrag:
    """Drag the tips of a matrix's column arrows on a live canvas.

    ``handle_at(x, y)`` finds a tip (picture pixels), and the panel's pixel-to-data
    map *as it was at mouse-down* converts the pointer, so the tip stays under the
    pointer even when the new matrix widens the axes. The new matrix goes to
    ``set_matrix(M)``. Entries are rounded to 0.05, so the matrix shown stays readable.
    ``released()`` is called when the button is let go (an app may change its layout
    then, not during the drag: that would move the canvas under the pointer).
    """

    def __init__(
        self,
        live: LiveCanvas,
        handle_at: Callable[[float, float], int | None],
        panel: Callable[[], Panel],
        get_matrix: Callable[[], npt.ArrayLike],
        set_matrix: Callable[[np.ndarray], object],
        scenes: Iterable[SceneModel] = (),
        step: float = 0.05,
        released: Callable[[], object] | None = None,
    ) -> None:
        self.handle_at, self.panel, self.released = handle_at, panel, released
        self.get_matrix, self.set_matrix, self.step = get_matrix, set_matrix, float(step)
        self.live, self.scenes = live, tuple(scenes)
        self.column: int | None = None
        live.on_mouse(down=self.down, move=self.move, up=self.up)

    def down(self, x: float, y: float) -> None:
        self.column = self.handle_at(x, y)
        if self.column is not None:
            p = self.panel()
            self._map = Panel(p.rect, p.xlim, p.ylim)  # frozen until mouse-up
            for s in self.scenes:  # and the axes with it: no static repaint per move
                s.hold_limits = True

    def move(self, x: float, y: float) -> None:
        if self.column is None:
            return
        tip = self._map.to_data(x, y)
        tip = np.round(np.round(tip / self.step) * self.step, 10)
        M = np.array(self.get_matrix(), dtype=float)
        if M.shape == (3, 3):  # the arrows start at the translation
            tip = tip - M[:2, 2]
        if np.allclose(M[:2, self.column], tip):
            return
        M[:2, self.column] = tip
        self.set_matrix(M)

    def up(self, x: float | None = None, y: float | None = None) -> None:
        if self.column is None:
            return
        if x is not None and y is not None:
            self.move(x, y)  # where the button was let go
        self.column = None
        for s in self.scenes:  # now fit the axes to the new matrix
            s.release_limits()
        self.live.paint()
        if self.released is not None:
            self.released()


class PointDrag:
    """Drag a handle on a live canvas; each move says where the pointer is, in data.

    ``handle_at(x, y)`` (picture pixels) gives the panel of a handle under the pointer,
    or None; that panel's pixel-to-data map is frozen at mouse-down, as
    :class:`MatrixDrag` does, and every move (and the release) calls ``moved(point)``
    with the pointer in its data coordinates. Moves that land on the same point as the
    last one are dropped.
    """

    def __init__(
        self,
        live: LiveCanvas,
        handle_at: Callable[[float, float], Panel | None],
        moved: Callable[[np.ndarray], object],
    ) -> None:
        self.handle_at, self.moved = handle_at, moved
        self.live = live
        self.active = False
        self._map: Panel | None = None
        self._last: np.ndarray | None = None
        live.on_mouse(down=self.down, move=self.move, up=self.up)

    def down(self, x: float, y: float) -> None:
        p = self.handle_at(x, y)
        self.active = p is not None
        if p is not None:
            self._map, self._last = Panel(p.rect, p.xlim, p.ylim), None

    def move(self, x: float, y: float) -> None:
        if not self.active or self._map is None:
            return
        point = self._map.to_data(x, y)
        if self._last is not None and np.allclose(point, self._last):
            return
        self._last = point
        self.moved(point)

    def up(self, x: float | None = None, y: float | None = None) -> None:
        if not self.active:
            return
        if x is not None and y is not None:
            self.move(x, y)
        self.active = False

"""What a picture shows, declared: the numbers in its texts and the shapes it draws.

A scene model says what its picture shows (``model.shown()``) and an app adds what its
readout line shows (:meth:`polar2d.apps.checks.AppChecks.readouts`), as these records.
Each names the model's own numbers, the values a student should read. The test suite
reads the picture and the readout back and compares (``tests/test_readouts.py``): one
computation of each quantity, shown twice, agrees with itself. Nothing here draws or
reads anything: the records are a declaration, like a plugin's hooks.

A pattern is the text around the numbers, with ``NUM`` where each number stands (a
space stands for any white space, or none); ``values`` are the numbers, in order.

>>> Shown(READOUT, "t = NUM", [0.5])
Shown(where='readout', pattern='t = NUM', values=(0.5,), every=False)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Union

import numpy as np
import numpy.typing as npt

from ..shapes import transform
from .common import Shape
from .core import Panel

__all__ = ["Shown", "Said", "Drawn", "Dot", "READOUT", "NUM", "entries", "drawn_shape"]
__all__ += ["Where", "Declared"]

#: ``where`` of a :class:`Shown` that is the app's readout line, not a panel
READOUT = "readout"
#: where a number stands in a pattern
NUM = "NUM"


def entries(n: int) -> str:
    """``n`` numbers in a row, as a pattern: ``entries(4)`` for a 2x2 matrix."""
    return " ".join([NUM] * n)


#: where texts are read: a panel, some panels, None (every panel) or READOUT
Where = Union[Panel, tuple[Panel, ...], str, None]


def _floats(values: npt.ArrayLike) -> tuple[float, ...]:
    return tuple(float(v) for v in np.ravel(np.asarray(values, dtype=float)))


@dataclass(frozen=True)
class Shown:
    """Texts of ``where`` show ``values`` in ``pattern``, each to the digits it is shown with.

    ``where`` is a panel, a tuple of panels, None (every panel of the app's scene) or
    :data:`READOUT` (the app's readout line). ``every``: the numbers of every match of
    the pattern in ``where``, in order, are ``values`` (a pattern with one ``NUM``),
    rather than the first match's.
    """

    where: Where
    pattern: str
    values: tuple[float, ...] = ()
    every: bool = False

    if TYPE_CHECKING:  # what it is made from: numbers (array_like), kept as floats

        def __init__(
            self, where: Where, pattern: str, values: npt.ArrayLike = (), every: bool = False
        ) -> None: ...

    def __post_init__(self) -> None:
        object.__setattr__(self, "values", _floats(self.values))

    def __repr__(self) -> str:
        where = self.where if isinstance(self.where, str) or self.where is None else "panel"
        return (
            f"Shown(where={where!r}, pattern={self.pattern!r}, values={self.values!r}, "
            f"every={self.every!r})"
        )


@dataclass(frozen=True, eq=False)
class Said:
    """The texts of ``where`` (as for :class:`Shown`) hold ``text`` (``shown``), or not."""

    where: Where
    text: str
    shown: bool = True


@dataclass(frozen=True, eq=False)
class Drawn:
    """``panel`` draws a polygon with these ``points`` (a shape under a matrix), outlined
    in ``color``, its face at ``alpha`` (None: any)."""

    panel: Panel
    color: str
    points: np.ndarray
    alpha: float | None = None


@dataclass(frozen=True, eq=False)
class Dot:
    """``panel`` marks the point ``xy`` with a dot."""

    panel: Panel
    xy: tuple[float, float]

    if TYPE_CHECKING:  # what it is made from: a point (array_like), kept as two floats

        def __init__(self, panel: Panel, xy: npt.ArrayLike) -> None: ...

    def __post_init__(self) -> None:
        x, y = _floats(self.xy)
        object.__setattr__(self, "xy", (x, y))


#: what a picture or a readout line shows, declared
Declared = Union[Shown, Said, Drawn, Dot]


def drawn_shape(
    panel: Panel, shape: Shape, M: npt.ArrayLike, color: str, alpha: float | None = None
) -> list[Declared]:
    """The :class:`Drawn` of a polygon ``shape`` (``("polygon", points)``) under ``M``
    (2x2, or 3x3 affine), or none for a shape of lines (a grid): ``[]`` or ``[Drawn]``."""
    kind, base = shape
    if kind != "polygon":
        return []
    return [Drawn(panel, color, transform(np.asarray(M, dtype=float), base), alpha)]

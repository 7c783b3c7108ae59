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

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..shapes import transform

__all__ = ["Shown", "Said", "Drawn", "Dot", "READOUT", "NUM", "entries", "drawn_shape"]

#: ``where`` of a :class:`Shown` that is the app's readout line, not a panel
READOUT = "readout"
#: where a number stands in a pattern
NUM = "NUM"


def entries(n: int) -> str:
    """``n`` numbers in a row, as a pattern: ``entries(4)`` for a 2x2 matrix."""
    return " ".join([NUM] * n)


def _floats(values: Any) -> tuple[float, ...]:
    return tuple(float(v) for v in np.ravel(np.asarray(values, dtype=float)))


@dataclass(frozen=True)
class Shown:
    """Texts of ``where`` show ``values`` in ``pattern``, each to the digits it is shown with.

    ``where`` is a panel, a tuple of panels, None (every panel of the app's scene) or
    :data:`READOUT` (the app's readout line). ``every``: the numbers of every match of
    the pattern in ``where``, in order, are ``values`` (a pattern with one ``NUM``),
    rather than the first match's.
    """

    where: Any
    pattern: str
    values: Any = ()  # numbers (array_like), kept as a tuple of floats
    every: bool = False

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

    where: Any
    text: str
    shown: bool = True


@dataclass(frozen=True, eq=False)
class Drawn:
    """``panel`` draws a polygon with these ``points`` (a shape under a matrix), outlined
    in ``color``, its face at ``alpha`` (None: any)."""

    panel: Any
    color: str
    points: np.ndarray
    alpha: float | None = None


@dataclass(frozen=True, eq=False)
class Dot:
    """``panel`` marks the point ``xy`` with a dot."""

    panel: Any
    xy: tuple[float, float]


def drawn_shape(panel: Any, shape: tuple, M: Any, color: str, alpha: float | None = None):
    """The :class:`Drawn` of a polygon ``shape`` (``("polygon", points)``) under ``M``
    (2x2, or 3x3 affine), or none for a shape of lines (a grid): ``[]`` or ``[Drawn]``."""
    kind, base = shape
    if kind != "polygon":
        return []
    return [Drawn(panel, color, transform(np.asarray(M, dtype=float), base), alpha)]

"""Frozen values: the base of the scene's items and of the painters' primitives.

A :class:`Value` is made once, resolved when it is made and never changed: its
arrays are read-only copies. The checks here say what both painters can read the
same way (a colour, a dash pattern, a width), so a value neither painter would
paint alike is refused where it is made, with a message naming the field.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import fields
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
import numpy.typing as npt

__all__ = ["Value", "colour", "points", "vector", "dash_pattern", "positive", "unit"]

# colour names that matplotlib and the browser read as the same colour
_NAMES = ("black", "white")


def colour(c: object, what: str) -> str:
    """``c`` if both painters read it as the same colour: ``#rgb``, ``#rrggbb`` or a name."""
    ok = isinstance(c, str) and (
        c in _NAMES or (c.startswith("#") and len(c) in (4, 7) and _is_hex(c[1:]))
    )
    if not ok or not isinstance(c, str):
        raise ValueError(f"{what} must be '#rrggbb', '#rgb', 'black' or 'white', got {c!r}")
    return c


def _is_hex(digits: str) -> bool:
    return all(ch in "0123456789abcdefABCDEF" for ch in digits)


def points(P: npt.ArrayLike) -> np.ndarray:
    P = np.array(P, dtype=float)  # a copy: the item does not change when P does
    if P.ndim != 2 or P.shape[1] != 2:
        raise ValueError(f"points must have shape (N, 2), got {P.shape}")
    P.setflags(write=False)
    return P


def vector(v: npt.ArrayLike) -> np.ndarray:
    v = np.array(v, dtype=float).reshape(2)
    v.setflags(write=False)
    return v


def dash_pattern(dash: Sequence[float] | None) -> tuple[float, ...] | None:
    """A pixel dash pattern as a tuple, or None for a solid line (``()`` is solid too)."""
    if dash is None or len(dash) == 0:
        return None
    lengths = tuple(float(d) for d in dash)
    if min(lengths) < 0 or sum(lengths) <= 0:
        raise ValueError(f"dash must be lengths >= 0 that add up to more than 0, got {lengths}")
    return lengths


def positive(x: float, what: str) -> float:
    x = float(x)
    if not x > 0:
        raise ValueError(f"{what} must be > 0, got {x}")
    return x


def unit(x: float, what: str) -> float:
    x = float(x)
    if not 0.0 <= x <= 1.0:
        raise ValueError(f"{what} must be in [0, 1], got {x}")
    return x


class Value:
    """A frozen value: its fields are resolved when it is made, and never change."""

    __slots__ = ()
    if TYPE_CHECKING:  # every Value is a dataclass (its subclasses are made with one)
        __dataclass_fields__: ClassVar[dict[str, Any]]

    def _resolve(self, **values: Any) -> None:
        for name, value in values.items():
            object.__setattr__(self, name, value)

    def _values(self) -> list[Any]:
        return [getattr(self, f.name) for f in fields(self)]

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Value) or type(self) is not type(other):
            return NotImplemented
        for a, b in zip(self._values(), other._values(), strict=True):
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if not np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True):
                    return False
            elif a != b:
                return False
        return True

    def __hash__(self) -> int:
        return hash(
            tuple(
                (v.shape, v.tobytes()) if isinstance(v, np.ndarray) else v for v in self._values()
            )
        )

    def __repr__(self) -> str:
        def short(v: Any) -> Any:
            return v.shape if isinstance(v, np.ndarray) else v

        shown = ", ".join(f"{f.name}={short(getattr(self, f.name))!r}" for f in fields(self))
        return f"{type(self).__name__}({shown})"

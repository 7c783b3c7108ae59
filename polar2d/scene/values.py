"""Frozen values: the base of the scene's items and of the painters' primitives.

A :class:`Value` is made once, resolved when it is made and never changed: its
arrays are read-only copies. The checks here say what both painters can read the
same way (a colour, a dash pattern, a width), so a value neither painter would
paint alike is refused where it is made, with a message naming the field.
"""

from dataclasses import fields

import numpy as np

__all__ = ["Value", "colour", "points", "vector", "dash_pattern", "positive", "unit"]

# colour names that matplotlib and the browser read as the same colour
_NAMES = ("black", "white")


def colour(c, what):
    """``c`` if both painters read it as the same colour: ``#rgb``, ``#rrggbb`` or a name."""
    ok = isinstance(c, str) and (
        c in _NAMES or (c.startswith("#") and len(c) in (4, 7) and _is_hex(c[1:]))
    )
    if not ok:
        raise ValueError(f"{what} must be '#rrggbb', '#rgb', 'black' or 'white', got {c!r}")
    return c


def _is_hex(digits):
    return all(ch in "0123456789abcdefABCDEF" for ch in digits)


def points(P):
    P = np.array(P, dtype=float)  # a copy: the item does not change when P does
    if P.ndim != 2 or P.shape[1] != 2:
        raise ValueError(f"points must have shape (N, 2), got {P.shape}")
    P.setflags(write=False)
    return P


def vector(v):
    v = np.array(v, dtype=float).reshape(2)
    v.setflags(write=False)
    return v


def dash_pattern(dash):
    """A pixel dash pattern as a tuple, or None for a solid line (``()`` is solid too)."""
    if dash is None or len(dash) == 0:
        return None
    dash = tuple(float(d) for d in dash)
    if min(dash) < 0 or sum(dash) <= 0:
        raise ValueError(f"dash must be lengths >= 0 that add up to more than 0, got {dash}")
    return dash


def positive(x, what):
    x = float(x)
    if not x > 0:
        raise ValueError(f"{what} must be > 0, got {x}")
    return x


def unit(x, what):
    x = float(x)
    if not 0.0 <= x <= 1.0:
        raise ValueError(f"{what} must be in [0, 1], got {x}")
    return x


class Value:
    """A frozen value: its fields are resolved when it is made, and never change."""

    __slots__ = ()

    def _resolve(self, **values):
        for name, value in values.items():
            object.__setattr__(self, name, value)

    def _values(self):
        return [getattr(self, f.name) for f in fields(self)]

    def __eq__(self, other):
        if type(self) is not type(other):
            return NotImplemented
        for a, b in zip(self._values(), other._values(), strict=True):
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if not np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True):
                    return False
            elif a != b:
                return False
        return True

    def __hash__(self):
        return hash(
            tuple(
                (v.shape, v.tobytes()) if isinstance(v, np.ndarray) else v for v in self._values()
            )
        )

    def __repr__(self):
        def short(v):
            return v.shape if isinstance(v, np.ndarray) else v

        shown = ", ".join(f"{f.name}={short(getattr(self, f.name))!r}" for f in fields(self))
        return f"{type(self).__name__}({shown})"

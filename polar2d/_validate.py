"""Input checks shared by the math modules.

Every public function turns its array-like arguments into float arrays here, so that
bad input fails early with a ``ValueError`` that names the argument and says what was
wrong with it, instead of a numpy error (or warning) from deep inside a computation.
"""

import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

__all__ = [
    "as_float",
    "as_matrix",
    "as_affine",
    "batch_shape",
    "check_bool",
    "check_choice",
    "check_max_iter",
    "check_tolerance",
]


def as_float(x: npt.ArrayLike, name: str) -> np.ndarray:
    """Return `x` as a finite float64 ndarray, or raise ``ValueError`` naming `name`.

    Subclasses of ndarray (``np.matrix``) become plain arrays, so that ``@`` and
    indexing mean what they mean for arrays; masked arrays are refused, since their
    mask would be silently dropped.

    Examples
    --------
    >>> as_float([1, 2], "theta")
    array([1., 2.])
    >>> as_float("0.5", "t")
    Traceback (most recent call last):
    ...
    ValueError: t must be numeric, got a str
    >>> as_float(np.ma.masked_array([1.0, 2.0], mask=[0, 1]), "t")
    Traceback (most recent call last):
    ...
    ValueError: t is a masked array: fill or drop the masked entries first (t.filled(...))
    """
    if isinstance(x, np.ma.MaskedArray):
        raise ValueError(
            f"{name} is a masked array: fill or drop the masked entries first ({name}.filled(...))"
        )
    try:
        a = np.asarray(x)  # a plain ndarray, also for subclasses such as np.matrix
    except ValueError as err:  # ragged nested sequences
        raise ValueError(f"{name} must be a numeric array, got a ragged sequence") from err
    if a.dtype == object:
        a = _real_objects(a, name)
    if a.dtype.kind not in "biuf":
        if a.dtype.kind == "c":
            what = "complex numbers"
        elif a.dtype.kind in "US":
            what = "a str" if a.ndim == 0 else "strings"
        else:
            what = f"dtype {a.dtype}"
        raise ValueError(f"{name} must be numeric, got {what}")
    wide = a.dtype.kind == "f" and a.dtype.itemsize > 8  # longdouble
    with np.errstate(over="ignore", invalid="ignore"):
        f = a.astype(np.float64, copy=False)
        # one cheap pass: a sum of finite numbers is finite unless it overflows; only
        # then look entry by entry
        finite = np.isfinite(np.add.reduce(f, axis=None))
    if not finite and not np.isfinite(f).all():
        if wide and np.isfinite(a).all():
            raise ValueError(f"{name} has entries beyond the float64 range (about 1.8e308)")
        raise ValueError(f"{name} contains NaN or infinity")
    return f


def _real_objects(a: np.ndarray, name: str) -> np.ndarray:
    """An object array of Python numbers (ints beyond int64, Fractions) as float64; any
    other object array is returned as it is, for the dtype message."""
    items = a.ravel().tolist()
    if not all(isinstance(v, numbers.Real) for v in items):
        return a
    try:
        return np.array([float(v) for v in items], dtype=np.float64).reshape(a.shape)
    except OverflowError:
        raise ValueError(f"{name} has entries beyond the float64 range (about 1.8e308)") from None


def as_matrix(M: npt.ArrayLike, name: str, n: int | None = None) -> np.ndarray:
    """Return `M` as a float array of shape ``(..., n, n)``.

    With ``n=None`` any square trailing shape is accepted.

    Examples
    --------
    >>> as_matrix([[1, 0], [0, 1]], "M", n=2).shape
    (2, 2)
    >>> as_matrix([1, 2, 3], "M", n=2)
    Traceback (most recent call last):
    ...
    ValueError: M must have shape (..., 2, 2), got shape (3,)
    """
    a = as_float(M, name)
    if n is None:
        if a.ndim < 2 or a.shape[-1] != a.shape[-2]:
            raise ValueError(f"{name} must have shape (..., n, n), got shape {a.shape}")
    elif a.ndim < 2 or a.shape[-2:] != (n, n):
        raise ValueError(f"{name} must have shape (..., {n}, {n}), got shape {a.shape}")
    return a


def as_affine(A: npt.ArrayLike, name: str, atol: float = 1e-9) -> np.ndarray:
    """Return `A` as ``(..., 3, 3)`` homogeneous affine or ``(..., 2, 2)`` linear matrices.

    A 3x3 matrix must have the last row ``[0, 0, 1]`` (to within `atol`).

    Examples
    --------
    >>> as_affine([[1, 0, 0], [0, 1, 0], [0, 1, 1]], "A")
    Traceback (most recent call last):
    ...
    ValueError: A must be affine: its last row must be [0, 0, 1], got [0.0, 1.0, 1.0]
    """
    a = as_float(A, name)
    if a.ndim < 2 or a.shape[-2:] not in ((2, 2), (3, 3)):
        raise ValueError(
            f"{name} must have shape (..., 3, 3) (affine) or (..., 2, 2) (linear), "
            f"got shape {a.shape}"
        )
    if a.shape[-1] == 3:
        last = a[..., 2, :]
        bad = np.abs(last - [0.0, 0.0, 1.0]).max(axis=-1) > atol
        if np.any(bad):
            first_bad = last[np.unravel_index(np.argmax(bad), bad.shape)] if bad.ndim else last
            row = [float(v) for v in first_bad]
            raise ValueError(f"{name} must be affine: its last row must be [0, 0, 1], got {row}")
    return a


def batch_shape(**shapes: Sequence[int]) -> tuple[int, ...]:
    """The broadcast of the named batch shapes, or a ``ValueError`` that names them.

    Examples
    --------
    >>> batch_shape(A0=(3,), t=(1,))
    (3,)
    >>> batch_shape(A0=(3,), A1=(), t=(4,))
    Traceback (most recent call last):
    ...
    ValueError: the batch shapes of A0 (3,), A1 () and t (4,) do not broadcast together
    """
    try:
        return np.broadcast_shapes(*shapes.values())
    except ValueError:
        parts = [f"{name} {tuple(shape)}" for name, shape in shapes.items()]
        listed = ", ".join(parts[:-1]) + " and " + parts[-1]
        raise ValueError(f"the batch shapes of {listed} do not broadcast together") from None


def check_bool(value: Any, name: str) -> bool:
    """`value` as a Python bool; only ``True``/``False`` (or numpy bools) are accepted.

    Examples
    --------
    >>> check_bool(np.True_, "allow_reflection")
    True
    >>> check_bool("no", "allow_reflection")
    Traceback (most recent call last):
    ...
    ValueError: allow_reflection must be True or False, got 'no'
    """
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {_short(value)}")
    return bool(value)


def check_tolerance(value: Any, name: str) -> float:
    """`value` as a float: a real, finite, non-negative number (not a bool or a str).

    Examples
    --------
    >>> check_tolerance(1e-12, "tol")
    1e-12
    >>> check_tolerance("1e-12", "tol")
    Traceback (most recent call last):
    ...
    ValueError: tol must be a finite number >= 0, got '1e-12'
    """
    ok = isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))
    if ok:
        try:
            with np.errstate(over="ignore", invalid="ignore"):
                f = float(value)
        except OverflowError:  # an int beyond the float range
            f = np.inf
        ok = np.isfinite(f) and f >= 0
    if not ok:
        raise ValueError(f"{name} must be a finite number >= 0, got {_short(value)}")
    return f


def check_max_iter(value: Any, name: str = "max_iter") -> int:
    """`value` as an int >= 1 (a bool is not accepted).

    Examples
    --------
    >>> check_max_iter(True)
    Traceback (most recent call last):
    ...
    ValueError: max_iter must be a positive integer, got True
    """
    ok = isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))
    if not (ok and value >= 1):
        raise ValueError(f"{name} must be a positive integer, got {_short(value)}")
    return int(value)


def check_choice(value: Any, name: str, choices: Sequence[str]) -> str:
    """`value`, which must be one of the strings `choices`.

    Examples
    --------
    >>> check_choice("svd", "method", ("atan2", "normalize"))
    Traceback (most recent call last):
    ...
    ValueError: method must be one of ('atan2', 'normalize'), got 'svd'
    """
    if not (isinstance(value, str) and value in choices):
        raise ValueError(f"{name} must be one of {choices}, got {_short(value)}")
    return value


def _short(value: Any, limit: int = 60) -> str:
    """``repr(value)``, cut to `limit` characters, for an error message."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."

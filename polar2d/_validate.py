"""Input checks shared by the math modules.

Every public function turns its array-like arguments into float arrays here, so that
bad input fails early with a ``ValueError`` that names the argument and says what was
wrong with it, instead of a numpy error from deep inside a computation.
"""

import numpy as np

__all__ = ["as_float", "as_matrix", "as_affine"]


def as_float(x, name):
    """Return `x` as a finite float ndarray, or raise ``ValueError`` naming `name`.

    Examples
    --------
    >>> as_float([1, 2], "theta")
    array([1., 2.])
    >>> as_float("0.5", "t")
    Traceback (most recent call last):
    ...
    ValueError: t must be numeric, got a str
    """
    if isinstance(x, np.ndarray):
        a = x
    else:
        try:
            a = np.asarray(x)
        except ValueError as err:  # ragged nested sequences
            raise ValueError(f"{name} must be a numeric array, got a ragged sequence") from err
    if a.dtype.kind not in "biuf":
        if a.dtype.kind == "c":
            what = "complex numbers"
        elif a.dtype.kind in "US":
            what = "a str" if a.ndim == 0 else "strings"
        else:
            what = f"dtype {a.dtype}"
        raise ValueError(f"{name} must be numeric, got {what}")
    a = a.astype(np.float64, copy=False)
    # one cheap pass: a sum of finite numbers is finite unless it overflows; only
    # then look entry by entry
    with np.errstate(over="ignore", invalid="ignore"):
        finite = np.isfinite(np.add.reduce(a, axis=None))
    if not finite and not np.isfinite(a).all():
        raise ValueError(f"{name} contains NaN or infinity")
    return a


def as_matrix(M, name, n=None):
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


def as_affine(A, name, atol=1e-9):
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

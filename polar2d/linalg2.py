"""Exact scaling by powers of two, and the 2x2 determinant that uses it.

Multiplying a float by ``2^k`` only changes its exponent, so it is exact (unless the
result leaves the float range). The math modules scale a matrix by ``2^-e`` before a
formula that squares or multiplies its entries, which keeps every product in range,
and scale the answer back by ``2^e`` (or ``2^(2e)`` for a determinant) at the end.
"""

import numpy as np

from ._validate import as_matrix

__all__ = ["det2", "SQUARE_SAFE_MIN", "SQUARE_SAFE_MAX"]

#: Numbers of magnitude between these two can be squared, or multiplied by one
#: another, without underflow (the square stays a normal float, >= 2.2e-308) or
#: overflow (it stays below 1.8e308), with room for a sum of a few such products.
SQUARE_SAFE_MIN = 1e-150
SQUARE_SAFE_MAX = 1e150


def pow2_exponent(a, axes=(-2, -1)):
    """Integer ``e`` per matrix such that ``2^-e a`` has its largest entry in [0.5, 1).

    Where every entry is zero, ``e = 0``.
    """
    big = np.abs(a).max(axis=axes, initial=0.0)
    _, e = np.frexp(big)  # frexp(0) = (0, 0)
    return e


def scale_back(x, e, what):
    """``2^e x``; a result beyond the float64 range raises ``ValueError`` (no warning)."""
    with np.errstate(over="ignore", under="ignore"):
        out = np.ldexp(x, e)
    if not np.isfinite(out).all():
        raise ValueError(f"{what} overflows float64: its entries would exceed 1.8e308")
    return out


def det2(M):
    """Determinants ``m11 m22 - m12 m21`` of 2x2 matrices, free of spurious over/underflow.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2)

    Returns
    -------
    det : ndarray, shape (...)
        ``+-inf`` where the determinant itself is beyond the float64 range, ``0`` where
        it is below the smallest subnormal; no warnings either way.

    Notes
    -----
    The determinant is the signed area scale of ``M``: the unit square goes to a
    parallelogram of area ``|det M|``, mirrored when ``det M < 0``. Each row is first
    scaled by a power of two (largest entry in [0.5, 1)) and the result scaled back,
    so entries near ``1e200`` or ``1e-200``, whose products overflow or underflow,
    are fine, even in one matrix.

    Examples
    --------
    >>> float(det2([[2, 1], [1, 3]]))
    5.0
    >>> float(det2(1e-200 * np.eye(2)))        # 1e-400 is below every float
    0.0
    >>> det2([[[1e200, 0], [0, 1e-200]], [[0, -1], [1, 0]]])
    array([1., 1.])
    """
    M = as_matrix(M, "M", n=2)
    return _det2(M)


def det2_sign(M):
    """Sign of det M (-1, 0 or 1) for validated `M`, even where det M underflows."""
    # the plain products first: their sign is right wherever they neither underflow
    # to 0 nor overflow; only those matrices are scaled
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        d = np.array(M[..., 0, 0] * M[..., 1, 1] - M[..., 0, 1] * M[..., 1, 0])
    odd = ~np.isfinite(d) | (d == 0)
    if odd.any():
        d[odd] = _det2_scaled(M[odd])[0]
    return np.sign(d)


def _det2_scaled(M):
    """``(d, e)`` with ``det M = 2^e d``, ``|d| <= 2``: each row of `M` is scaled by its
    own power of two (``det`` scales by the product of the row factors)."""
    e = pow2_exponent(M, axes=-1)  # (..., 2): one exponent per row
    Ms = np.ldexp(M, -e[..., :, None])
    return Ms[..., 0, 0] * Ms[..., 1, 1] - Ms[..., 0, 1] * Ms[..., 1, 0], e.sum(axis=-1)


def _det2(M):
    """:func:`det2` for validated `M`."""
    d, e = _det2_scaled(M)
    with np.errstate(over="ignore", under="ignore"):
        out = np.ldexp(d, e)
    return out if out.ndim else out[()]

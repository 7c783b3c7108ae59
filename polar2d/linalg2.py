"""Exact scaling by powers of two, the 2x2 determinant, and how singular a matrix is.

Multiplying a float by ``2^k`` only changes its exponent, so it is exact (unless the
result leaves the float range). The math modules scale a matrix by ``2^-e`` before a
formula that squares or multiplies its entries, which keeps every product in range,
and scale the answer back by ``2^e`` (or ``2^(2e)`` for a determinant) at the end.

"Singular" has one meaning in the package (:func:`singular_kind`): the ratio
``sigma2 / sigma1`` of the two singular values (:func:`singular_ratio`) is at most
:data:`SINGULAR_RTOL`. That ratio is how thin the ellipse is that ``M`` makes of the
unit circle. It does not change when ``M`` is scaled, so no matrix is called singular
for its size alone, and a stretch such as ``diag(1000, 0.001)`` (det 1, ratio 1e-6)
is not singular either.
"""

from typing import Literal, cast

import numpy as np
import numpy.typing as npt

from ._validate import as_affine, as_matrix, check_tolerance

__all__ = [
    "det2",
    "singular_ratio",
    "singular_kind",
    "is_singular",
    "SINGULAR_RTOL",
    "SQUARE_SAFE_MIN",
    "SQUARE_SAFE_MAX",
]

#: A 2x2 map whose singular values have ``sigma2 <= SINGULAR_RTOL * sigma1`` is
#: singular. ``sigma2`` is the distance from M to the nearest singular matrix, so such
#: an M becomes singular when its entries change in their eighth digit: half of the
#: 16 digits of float64 (the threshold is ``sqrt(eps)``, about 1.5e-8).
SINGULAR_RTOL = float(np.sqrt(np.finfo(np.float64).eps))

#: Numbers of magnitude between these two can be squared, or multiplied by one
#: another, without underflow (the square stays a normal float, >= 2.2e-308) or
#: overflow (it stays below 1.8e308), with room for a sum of a few such products.
SQUARE_SAFE_MIN = 1e-150
SQUARE_SAFE_MAX = 1e150


def pow2_exponent(a: np.ndarray, axes: int | tuple[int, ...] = (-2, -1)) -> np.ndarray:
    """Integer ``e`` per matrix such that ``2^-e a`` has its largest entry in [0.5, 1).

    Where every entry is zero, ``e = 0``.
    """
    big = np.abs(a).max(axis=axes, initial=0.0)
    _, e = np.frexp(big)  # frexp(0) = (0, 0)
    return e


def pow2_scaled(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(2^-e M, e)`` with the largest entry of each scaled matrix in [0.5, 1)."""
    e = pow2_exponent(M)
    return np.ldexp(M, -e[..., None, None]), e


def scale_back(x: np.ndarray, e: npt.ArrayLike, what: str) -> np.ndarray:
    """``2^e x``; a result beyond the float64 range raises ``ValueError`` (no warning)."""
    with np.errstate(over="ignore", under="ignore"):
        out = np.ldexp(x, e)
    if not np.isfinite(out).all():
        raise ValueError(f"{what} overflows float64: its entries would exceed 1.8e308")
    return out


def det2(M: npt.ArrayLike) -> np.ndarray:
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


def _sigma1_and_ratio(L):
    """``(sigma1 * 2^-e, sigma2 / sigma1, e)`` for validated ``(..., 2, 2)`` L.

    Both singular values from the closed form: with ``p = |[m11 + m22, m21 - m12]|``
    (the knob vector) and ``q = |[m11 - m22, m12 + m21]|``, ``sigma1 = (p + q) / 2``;
    then ``sigma2 = |det L| / sigma1``, which has no cancellation.
    """
    Ls, e = pow2_scaled(L)  # largest entry in [0.5, 1): nothing overflows
    a, b, c, d = Ls[..., 0, 0], Ls[..., 0, 1], Ls[..., 1, 0], Ls[..., 1, 1]
    sigma1 = 0.5 * (np.hypot(a + d, c - b) + np.hypot(a - d, b + c))
    det, k = _det2_scaled(Ls)  # det Ls = 2^k det
    zero = sigma1 == 0
    with np.errstate(under="ignore"):
        ratio = np.ldexp(np.abs(det) / np.where(zero, 1.0, sigma1) ** 2, k)
    # rounding can lift the ratio of a rotation a hair above 1
    ratio = np.where(zero, 0.0, np.minimum(ratio, 1.0))
    return sigma1, ratio, e


def singular_ratio(M: npt.ArrayLike) -> np.ndarray:
    """The ratio ``sigma2 / sigma1`` of the singular values of the linear part of `M`.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2) or (..., 3, 3)
        Linear maps, or homogeneous affine matrices (their linear part is used).

    Returns
    -------
    ratio : ndarray, shape (...)
        In [0, 1]: 1 for a rotation times a number, 0 for a rank-1 (or the zero)
        matrix. It is the width over the length of the ellipse that `M` makes of the
        unit circle, and does not change when `M` is scaled.

    Notes
    -----
    ``sigma1 sigma2 = |det M|`` and ``sigma1 = (p + q) / 2`` with ``p`` the length of
    the knob vector ``[m11 + m22, m21 - m12]`` and ``q`` that of
    ``[m11 - m22, m12 + m21]``, so ``sigma2 / sigma1 = |det M| / sigma1^2``. `M` is
    first scaled by a power of two (exact; the ratio is the same), so entries near
    1e300 or 1e-300 neither overflow nor underflow, and nothing warns.

    Examples
    --------
    >>> float(singular_ratio([[1000, 0], [0, 0.001]]))       # det 1, but thin
    1e-06
    >>> float(singular_ratio([[1, 2], [2, 4]])), float(singular_ratio(1e300 * np.eye(2)))
    (0.0, 1.0)
    """
    L = as_affine(M, "M")[..., :2, :2]
    ratio = _sigma1_and_ratio(L)[1]
    return ratio if ratio.ndim else ratio[()]


Kind = Literal["zero", "singular", "regular"]


def singular_kind(M: npt.ArrayLike, size: float | None = None) -> Kind | np.ndarray:
    """``"zero"``, ``"singular"`` or ``"regular"``: what the linear part of `M` is.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2) or (..., 3, 3)
        Linear maps, or homogeneous affine matrices (their linear part is used).
    size : float, optional
        A length to measure ``sigma1`` against. Without it only the matrix of zeros is
        ``"zero"``; with it, also a matrix with ``sigma1 <= SINGULAR_RTOL * size``
        (a picture of that size shrinks to a point).

    Returns
    -------
    str, or ndarray of str with shape (...)
        ``"zero"`` (it maps everything to a point); ``"singular"`` (rank 1 to the
        threshold: ``sigma2 / sigma1 <= SINGULAR_RTOL``, everything onto a line); else
        ``"regular"``.

    Examples
    --------
    >>> singular_kind([[1, 2], [2, 4]]), singular_kind(np.zeros((2, 2)))
    ('singular', 'zero')
    >>> singular_kind([[1000, 0], [0, 0.001]]), singular_kind(1e300 * np.eye(2))
    ('regular', 'regular')
    >>> singular_kind(1e-12 * np.eye(2), size=1.0)
    'zero'
    >>> singular_kind(np.stack([np.eye(2), [[1e-10, 0], [0, 1]]]))
    array(['regular', 'singular'], dtype='<U8')
    """
    L = as_affine(M, "M")[..., :2, :2]
    sigma1, ratio, e = _sigma1_and_ratio(L)
    zero = sigma1 == 0
    if size is not None:
        size = check_tolerance(size, "size")
        with np.errstate(over="ignore", under="ignore"):
            zero = zero | (np.ldexp(sigma1, e) <= SINGULAR_RTOL * size)
    kind = np.where(zero, "zero", np.where(ratio <= SINGULAR_RTOL, "singular", "regular"))
    return kind if kind.ndim else cast(Kind, str(kind))


def is_singular(M: npt.ArrayLike) -> bool | np.ndarray:
    """True where the square matrices `M` (any size) are singular, in the one sense.

    Parameters
    ----------
    M : array_like, shape (..., n, n)
        Linear maps of any dimension (a 3x3 is a map of space here, not an affine
        matrix of the plane as in :func:`singular_kind`).

    Returns
    -------
    bool or ndarray of bool, shape (...)
        ``sigma_n <= SINGULAR_RTOL * sigma_1`` (the zero matrix too): what
        :func:`singular_kind` calls ``"singular"`` or ``"zero"`` for a 2x2.

    Examples
    --------
    >>> is_singular([[1, 2], [2, 4]]), is_singular(np.diag([1.0, 1e-9, 1.0]))
    (True, True)
    >>> is_singular(np.diag([1e-200, 1e-200, 1e-200])), is_singular(np.zeros((3, 3)))
    (False, True)
    """
    M = as_matrix(M, "M")
    if M.shape[-1] == 2:
        out = _sigma1_and_ratio(M)[1] <= SINGULAR_RTOL
    else:
        Ms, _ = pow2_scaled(M)  # the same ratio, and nothing overflows in the SVD
        sv = np.linalg.svd(Ms, compute_uv=False)
        out = sv[..., -1] <= SINGULAR_RTOL * sv[..., 0]
    return out if np.ndim(out) else bool(out)

"""Affine matrices ``A = T R S`` in homogeneous coordinates.

A 2D affine map ``x -> L x + t`` is the 3x3 matrix ``[[L, t], [0, 0, 1]]``. Multiplying
by a translation on the left only writes ``t`` into the last column, so ``t`` is read
off directly and the polar decomposition acts on the linear part ``L``.
"""

import numpy as np
import numpy.typing as npt

from ._validate import as_affine, as_float, as_matrix, batch_shape, check_bool, check_choice
from .linalg2 import SQUARE_SAFE_MAX, pow2_exponent, scale_back
from .polar import _polar

__all__ = ["decompose", "compose", "decompose_trs", "to_homogeneous"]


def _split(A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Translation ``(..., 2)`` and linear part ``(..., 2, 2)`` of validated `A`."""
    if A.shape[-1] == 3:
        return A[..., :2, 2].copy(), A[..., :2, :2]
    return np.zeros(A.shape[:-2] + (2,)), A


def decompose(
    A: npt.ArrayLike, method: str = "atan2", allow_reflection: bool = False
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Split affine matrices into translation, rotation and symmetric stretch.

    Parameters
    ----------
    A : array_like, shape (..., 3, 3) or (..., 2, 2)
        Homogeneous affine matrices (last row ``[0, 0, 1]``), or linear 2x2 maps,
        for which the translation is zero.
    method, allow_reflection
        Passed to :func:`polar2d.polar` for the linear part.

    Returns
    -------
    t : ndarray, shape (..., 2)
        Translation: the last column of `A`.
    R : ndarray, shape (..., 2, 2)
        Rotation (or, with ``allow_reflection=True``, orthogonal).
    S : ndarray, shape (..., 2, 2)
        Symmetric, with ``R @ S`` the linear part of `A`.

    Notes
    -----
    ``T R S = [[R S, t], [0, 0, 1]]``: the product of ``R`` and ``S`` carries no
    translation, and the translation on the left adds ``t`` to the last column.

    Examples
    --------
    >>> A = [[0, -2, 5], [2, 0, 1], [0, 0, 1]]
    >>> t, R, S = decompose(A)
    >>> t
    array([5., 1.])
    >>> S.round(12)
    array([[2., 0.],
           [0., 2.]])
    >>> np.allclose(compose(t, R, S), A)
    True
    """
    method = check_choice(method, "method", ("atan2", "normalize", "newton"))
    allow_reflection = check_bool(allow_reflection, "allow_reflection")
    A = as_affine(A, "A")
    t, L = _split(A)
    R, S = _polar(L, method, allow_reflection)
    return t, R, S


def compose(t: npt.ArrayLike, R: npt.ArrayLike, S: npt.ArrayLike) -> np.ndarray:
    """Affine matrices ``T R S`` from their parts.

    Parameters
    ----------
    t : array_like, shape (..., 2)
        Translations.
    R, S : array_like, shape (..., 2, 2)
        Rotations and stretches (any 2x2 matrices are accepted).

    Returns
    -------
    A : ndarray, shape (..., 3, 3)
        ``[[R @ S, t], [0, 0, 1]]``; the batch shapes of the three parts broadcast.

    Raises
    ------
    ValueError
        For a wrong shape or bad entries, batch shapes that do not broadcast, or a
        product ``R @ S`` beyond the float64 range.

    Examples
    --------
    >>> compose([1, 2], np.eye(2), np.diag([3, 4]))
    array([[3., 0., 1.],
           [0., 4., 2.],
           [0., 0., 1.]])
    """
    t = as_float(t, "t")
    if t.ndim < 1 or t.shape[-1] != 2:
        raise ValueError(f"t must have shape (..., 2), got shape {t.shape}")
    R = as_matrix(R, "R", n=2)
    S = as_matrix(S, "S", n=2)
    batch_shape(t=t.shape[:-1], R=R.shape[:-2], S=S.shape[:-2])
    return _embed(_product(R, S), t)


def _product(R, S):
    """``R @ S`` without a spurious overflow: factors with entries beyond
    SQUARE_SAFE_MAX are multiplied after an exact power-of-two scaling."""
    big = max(np.abs(R).max(initial=0.0), np.abs(S).max(initial=0.0))
    if big <= SQUARE_SAFE_MAX:
        return R @ S
    a, b = pow2_exponent(R)[..., None, None], pow2_exponent(S)[..., None, None]
    return scale_back(np.ldexp(R, -a) @ np.ldexp(S, -b), a + b, "R @ S")


def to_homogeneous(L: npt.ArrayLike, t: npt.ArrayLike | None = None) -> np.ndarray:
    """Embed linear maps and translations in 3x3 homogeneous matrices ``[[L, t], [0, 0, 1]]``.

    Parameters
    ----------
    L : array_like, shape (..., 2, 2)
        Linear parts.
    t : array_like, shape (..., 2), optional
        Translations; zero when omitted. The batch shapes of `L` and `t` broadcast.

    Returns
    -------
    A : ndarray, shape (..., 3, 3)
        ``A @ [x, y, 1] = [L @ [x, y] + t, 1]``: the affine map as one matrix, so that
        composing maps is multiplying matrices.

    Examples
    --------
    >>> to_homogeneous([[0, -1], [1, 0]], [2, 3])
    array([[ 0., -1.,  2.],
           [ 1.,  0.,  3.],
           [ 0.,  0.,  1.]])
    >>> to_homogeneous(np.eye(2)[None].repeat(4, axis=0)).shape
    (4, 3, 3)
    """
    L = as_matrix(L, "L", n=2)
    if t is None:
        t = np.zeros(2)
    else:
        t = as_float(t, "t")
        if t.ndim < 1 or t.shape[-1] != 2:
            raise ValueError(f"t must have shape (..., 2), got shape {t.shape}")
    batch_shape(L=L.shape[:-2], t=t.shape[:-1])
    return _embed(L, t)


def _embed(L, t):
    """:func:`to_homogeneous` for validated `L` and `t` whose batch shapes broadcast."""
    batch = np.broadcast_shapes(L.shape[:-2], t.shape[:-1])
    A = np.zeros(batch + (3, 3))
    A[..., :2, :2] = L
    A[..., :2, 2] = t
    A[..., 2, 2] = 1.0
    return A


def decompose_trs(A: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Read translation, rotation and axis scales off a true ``T R S`` matrix.

    Parameters
    ----------
    A : array_like, shape (..., 3, 3) or (..., 2, 2)

    Returns
    -------
    t : ndarray, shape (..., 2)
        The last column (zero for 2x2 input).
    R : ndarray, shape (..., 2, 2)
        The columns of the linear part, each divided by its length. A zero column
        is replaced by the coordinate axis it stands for.
    scales : ndarray, shape (..., 2)
        The column lengths (a length beyond the float64 range raises ``ValueError``).

    Notes
    -----
    A rotation has orthonormal columns ``r1, r2``; multiplying it on the right by
    ``diag(s1, s2)`` only scales them to ``s1 r1, s2 r2``, which stay orthogonal. So
    the lengths of the columns are the scales and the normalised columns are the
    rotation. This is exact only when the matrix really is ``T R diag(s)``: for a
    shear the columns are not orthogonal, and the ``R`` returned here is not a
    rotation (``R^T R != I``) -- compare with :func:`decompose`, which always is.
    A negative scale comes back as a positive one with a reflected ``R``. Each
    column is scaled by a power of two before its length is taken (``hypot``), so
    columns near 1e-200 or 1e200 neither underflow nor overflow.

    Examples
    --------
    >>> t, R, s = decompose_trs([[0, -3, 1], [2, 0, 1], [0, 0, 1]])
    >>> s
    array([2., 3.])
    >>> R
    array([[ 0., -1.],
           [ 1.,  0.]])
    >>> t, R, s = decompose_trs([[1, 1], [0, 1]])        # a shear
    >>> (R.T @ R).round(3)                               # not the identity
    array([[1.   , 0.707],
           [0.707, 1.   ]])
    """
    A = as_affine(A, "A")
    t, L = _split(A)
    # each column scaled exactly by a power of two, largest entry in [0.5, 1)
    e = pow2_exponent(L, axes=-2)[..., None, :]
    Ls = np.ldexp(L, -e)
    norms = np.hypot(Ls[..., 0, :], Ls[..., 1, :])[..., None, :]
    zero = norms == 0
    R = np.where(zero, np.eye(2), Ls / np.where(zero, 1.0, norms))
    scales = scale_back(norms, e, "the column lengths of A")[..., 0, :]
    return t, R, scales

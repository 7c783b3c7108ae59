"""Affine matrices ``A = T R S`` in homogeneous coordinates.

A 2D affine map ``x -> L x + t`` is the 3x3 matrix ``[[L, t], [0, 0, 1]]``. Multiplying
by a translation on the left only writes ``t`` into the last column, so ``t`` is read
off directly and the polar decomposition acts on the linear part ``L``.
"""

import numpy as np

from ._validate import as_affine, as_float, as_matrix
from .polar import polar

__all__ = ["decompose", "compose", "decompose_trs"]


def _split(A):
    """Translation ``(..., 2)`` and linear part ``(..., 2, 2)`` of validated `A`."""
    if A.shape[-1] == 3:
        return A[..., :2, 2].copy(), A[..., :2, :2]
    return np.zeros(A.shape[:-2] + (2,)), A


def decompose(A, method="atan2", allow_reflection=False):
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
    A = as_affine(A, "A")
    t, L = _split(A)
    R, S = polar(L, method=method, allow_reflection=allow_reflection)
    return t, R, S


def compose(t, R, S):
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
    return _assemble(t, R @ S)


def _assemble(t, L):
    """``[[L, t], [0, 0, 1]]`` for translations ``(..., 2)`` and linear parts ``(..., 2, 2)``."""
    batch = np.broadcast_shapes(t.shape[:-1], L.shape[:-2])
    A = np.zeros(batch + (3, 3))
    A[..., :2, :2] = L
    A[..., :2, 2] = t
    A[..., 2, 2] = 1.0
    return A


def decompose_trs(A):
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
        The column lengths.

    Notes
    -----
    A rotation has orthonormal columns ``r1, r2``; multiplying it on the right by
    ``diag(s1, s2)`` only scales them to ``s1 r1, s2 r2``, which stay orthogonal. So
    the lengths of the columns are the scales and the normalised columns are the
    rotation. This is exact only when the matrix really is ``T R diag(s)``: for a
    shear the columns are not orthogonal, and the ``R`` returned here is not a
    rotation (``R^T R != I``) -- compare with :func:`decompose`, which always is.
    A negative scale comes back as a positive one with a reflected ``R``.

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
    scales = np.sqrt((L * L).sum(axis=-2))
    zero = scales == 0
    R = L / np.where(zero, 1.0, scales)[..., None, :]
    if np.any(zero):
        R = np.where(zero[..., None, :], np.eye(2), R)
    return t, R, scales

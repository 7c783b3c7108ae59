"""Interpolating transformations: entry by entry, and through the polar factors.

``lerp`` blends matrix entries and is what goes wrong: between two rotations the
blend is a rotation times a shrink. ``interp_polar`` blends the translation and the
symmetric stretch linearly and the rotation by its angle, so a rotation stays one.
"""

import numpy as np  # noqa: F401  (the doctest examples use np)

from ._validate import as_affine, as_float, as_matrix
from .affine import _assemble
from .polar import polar
from .rotation import angle, rotation, wrap_angle

__all__ = ["lerp", "interp_polar"]


def _t_column(t):
    """`t` shaped to broadcast against ``(..., n, n)`` matrices."""
    return t[..., None, None]


def lerp(A0, A1, t):
    """Entrywise linear interpolation ``(1 - t) A0 + t A1``.

    Parameters
    ----------
    A0, A1 : array_like, shape (..., n, n)
        Matrices at ``t = 0`` and ``t = 1``; batch shapes broadcast.
    t : array_like, shape (...)
        Broadcasts against the batch shape: a scalar gives one matrix per input
        matrix; a ``(k,)`` array with single matrices gives ``(k, n, n)``.

    Returns
    -------
    ndarray, shape (..., n, n)
        Exactly `A0` at ``t = 0`` and exactly `A1` at ``t = 1``.

    Notes
    -----
    Halfway between the identity and a rotation by ``phi`` this is
    ``cos(phi / 2)`` times the rotation by ``phi / 2``: the right direction with the
    wrong size. The area scale (determinant) drops to ``cos^2(phi / 2)``, which is zero
    for a half turn.

    Examples
    --------
    >>> R90 = [[0, -1], [1, 0]]
    >>> lerp(np.eye(2), R90, 0.5)
    array([[ 0.5, -0.5],
           [ 0.5,  0.5]])
    >>> float(np.linalg.det(lerp(np.eye(2), R90, 0.5)))   # area halves
    0.5
    >>> lerp(np.eye(2), R90, np.linspace(0, 1, 5)).shape
    (5, 2, 2)
    """
    A0 = as_matrix(A0, "A0")
    A1 = as_matrix(A1, "A1")
    if A0.shape[-1] != A1.shape[-1]:
        raise ValueError(
            f"A0 and A1 must have the same matrix size, got {A0.shape[-2:]} and {A1.shape[-2:]}"
        )
    t = _t_column(as_float(t, "t"))
    return (1.0 - t) * A0 + t * A1


def interp_polar(A0, A1, t, method="atan2"):
    """Interpolate through the polar factors: ``T_t R_t S_t``.

    Parameters
    ----------
    A0, A1 : array_like, shape (..., 3, 3) or (..., 2, 2)
        Affine (homogeneous) or linear matrices, both of the same size.
    t : array_like, shape (...)
        Same shape rule as :func:`lerp`.
    method : {"atan2", "normalize"}
        Closed form used for the polar factors.

    Returns
    -------
    ndarray, shape (..., n, n)
        Same size as the inputs: ``compose(t_t, R_t, S_t)`` for 3x3, ``R_t @ S_t``
        for 2x2.

    Notes
    -----
    Each end is decomposed as ``A = T R S`` (:func:`polar2d.decompose`). Then
    the translation and the symmetric factor are lerped -- a symmetric matrix is a
    scale along its own perpendicular axes, and blending two of them stays
    symmetric -- and the angle moves along the shortest arc:
    ``theta_t = theta0 + t wrap(theta1 - theta0)``. Between two rotations
    ``S_t = I`` throughout, so ``det`` stays 1 and nothing shrinks. The rotation form
    of the factors is used (R always a rotation), so two reflections interpolate
    through reflections too, with ``S`` carrying the flip.

    Examples
    --------
    >>> R90 = [[0, -1], [1, 0]]
    >>> M = interp_polar(np.eye(2), R90, 0.5)
    >>> np.allclose(M, [[np.sqrt(0.5), -np.sqrt(0.5)], [np.sqrt(0.5), np.sqrt(0.5)]])
    True
    >>> float(np.linalg.det(M)).__round__(12)            # area kept
    1.0
    >>> A0 = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    >>> A1 = [[0, -2, 4], [2, 0, 0], [0, 0, 1]]
    >>> interp_polar(A0, A1, [0, 0.5, 1]).shape
    (3, 3, 3)
    """
    if method not in ("atan2", "normalize"):
        raise ValueError(f"method must be 'atan2' or 'normalize', got {method!r}")
    A0 = as_affine(A0, "A0")
    A1 = as_affine(A1, "A1")
    if A0.shape[-1] != A1.shape[-1]:
        raise ValueError(
            f"A0 and A1 must have the same matrix size, got {A0.shape[-2:]} and {A1.shape[-2:]}"
        )
    t = as_float(t, "t")
    n = A0.shape[-1]
    L0, L1 = A0[..., :2, :2], A1[..., :2, :2]
    R0, S0 = polar(L0, method=method)
    R1, S1 = polar(L1, method=method)
    theta0, theta1 = angle(R0), angle(R1)
    # the angle along the shortest arc; S (and the translation) linearly
    theta_t = theta0 + t * wrap_angle(theta1 - theta0)
    tc = _t_column(t)
    L_t = rotation(theta_t) @ ((1.0 - tc) * S0 + tc * S1)
    if n == 2:
        return L_t
    tr = (1.0 - t[..., None]) * A0[..., :2, 2] + t[..., None] * A1[..., :2, 2]
    return _assemble(tr, L_t)

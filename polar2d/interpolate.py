"""Interpolating transformations: entry by entry, and through the polar factors.

``lerp`` blends matrix entries and is what goes wrong: between two rotations the
blend is a rotation times a shrink. ``interp_polar`` blends the translation and the
symmetric stretch linearly and the rotation by its angle, so a rotation stays one.
"""

import numpy as np

from ._validate import as_affine, as_float, as_matrix, batch_shape, check_choice
from .affine import to_homogeneous
from .polar import _polar
from .rotation import _angle, _rotation, _wrap

__all__ = ["lerp", "interp_polar"]


def _t_column(t):
    """`t` shaped to broadcast against ``(..., n, n)`` matrices."""
    return t[..., None, None]


def _ends_and_t(A0, A1, t, read):
    """Both ends read by ``read`` (``as_matrix`` or ``as_affine``), of one size, and t.

    Raises ValueError for bad input, ends of different sizes, or batch shapes of the
    ends and ``t`` that do not broadcast.
    """
    A0, A1 = read(A0, "A0"), read(A1, "A1")
    if A0.shape[-1] != A1.shape[-1]:
        raise ValueError(
            f"A0 and A1 must have the same matrix size, got {A0.shape[-2:]} and {A1.shape[-2:]}"
        )
    t = as_float(t, "t")
    batch_shape(A0=A0.shape[:-2], A1=A1.shape[:-2], t=t.shape)
    return A0, A1, t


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

    Raises
    ------
    ValueError
        For bad input, batch shapes of `A0`, `A1` and `t` that do not broadcast, or a
        result beyond the float64 range (a `t` far outside [0, 1]).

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
    A0, A1, t = _ends_and_t(A0, A1, t, as_matrix)
    tc = _t_column(t)
    with np.errstate(over="ignore", invalid="ignore"):
        out = (1.0 - tc) * A0 + tc * A1
    return _finite(out)


def _finite(out):
    """`out`, or a ``ValueError`` where extrapolating far (large ``|t|``) overflowed."""
    if not np.isfinite(out).all():
        raise ValueError(
            "the interpolated matrices overflow float64 (entries beyond 1.8e308): "
            "is t far outside [0, 1]?"
        )
    return out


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
    method = check_choice(method, "method", ("atan2", "normalize"))
    A0, A1, t = _ends_and_t(A0, A1, t, as_affine)
    n = A0.shape[-1]
    # the two ends are factored once, whatever the number of frames in t
    R0, S0 = _polar(A0[..., :2, :2], method, False)
    R1, S1 = _polar(A1[..., :2, :2], method, False)
    theta0, theta1 = _angle(R0), _angle(R1)
    tc = _t_column(t)
    with np.errstate(over="ignore", invalid="ignore"):
        # the angle along the shortest arc; S (and the translation) linearly
        theta_t = _finite(theta0 + t * _wrap(theta1 - theta0))
        L_t = _finite(_rotation(theta_t) @ ((1.0 - tc) * S0 + tc * S1))
        if n == 2:
            return L_t
        tr = _finite((1.0 - t[..., None]) * A0[..., :2, 2] + t[..., None] * A1[..., :2, 2])
    return to_homogeneous(L_t, tr)

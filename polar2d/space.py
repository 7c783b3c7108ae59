"""The same story in 3D: the polar factors of a 3x3 matrix, and interpolating them.

``polar3`` splits a 3x3 linear map into a rotation ``R`` (3 degrees of freedom) and
a symmetric stretch ``S`` (6), the 9 entries of ``M``. ``interp_polar3`` blends ``S``
entry by entry and ``R`` with quaternion slerp, so that between two rotations the
object turns without shrinking. The naive blend is :func:`polar2d.lerp`, which works
for any matrix size.
"""

import numpy as np
import numpy.typing as npt

from ._validate import as_float, as_matrix, batch_shape
from .linalg2 import pow2_scaled, scale_back
from .quaternion import _quat_to_matrix, quat_from_matrix, slerp

__all__ = ["polar3", "interp_polar3"]


def polar3(M: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Polar decomposition ``M = R S`` of 3x3 matrices, R a rotation.

    Parameters
    ----------
    M : array_like, shape (..., 3, 3) -- one 3x3 matrix or a stack of them

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        A rotation (``det R = +1``), even where ``det M < 0``.
    S : ndarray, shape (..., 3, 3)
        Symmetric; positive definite when ``det M > 0``. When ``det M < 0`` it has one
        negative eigenvalue (the rotation form, as in 2D: the flip lives in ``S``).

    Raises
    ------
    ValueError
        For a wrong shape or bad entries, or an ``S`` beyond the float64 range
        (entries of `M` near 1.8e308 can give a stretch larger than any float).

    Notes
    -----
    From the singular value decomposition ``M = U Sigma V^T``,
    ``M = (U V^T)(V Sigma V^T)``: an orthogonal matrix times a symmetric positive
    semidefinite one. ``U V^T`` is a reflection when ``det M < 0``; flipping the sign
    of the last singular direction, ``D = diag(1, 1, det(U V^T))``, gives
    ``R = U D V^T`` (a rotation) and ``S = V D Sigma V^T``, still symmetric, with the
    sign on the smallest singular value, so ``R`` is the rotation nearest to ``M``.
    :func:`polar2d.polar_newton` reaches the same ``R`` for ``det M > 0`` by iterating
    ``X <- (X + X^-T) / 2`` and needs no SVD. A singular ``M`` still has factors, but
    its ``R`` is not unique. As in 2D, each ``M`` is first scaled by a power of two
    (largest entry in [0.5, 1); exact, the same ``R``) and ``S`` scaled back, so
    entries near 1e308 or 1e-308 neither overflow nor lose digits.

    Examples
    --------
    >>> M = np.diag([2.0, 1.0, 0.5]) @ [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    >>> R, S = polar3(M)
    >>> bool(np.allclose(R @ S, M)), bool(np.allclose(S, S.T))
    (True, True)
    >>> round(float(np.linalg.det(R)), 12)
    1.0
    >>> R, S = polar3(np.diag([-0.5, 1.0, 2.0]))            # det < 0: S keeps the flip
    >>> np.round(np.diag(R), 12) + 0.0, np.round(np.diag(S), 12) + 0.0
    (array([1., 1., 1.]), array([-0.5,  1. ,  2. ]))
    """
    return _polar3(as_matrix(M, "M", n=3))


def _polar3(M):
    """:func:`polar3` for validated ``(..., 3, 3)`` `M`."""
    # scale by a power of two: exact, and the same R (S is scaled back at the end)
    M, e = pow2_scaled(M)
    U, sigma, Vt = np.linalg.svd(M)
    # flip the smallest singular direction where U V^T would be a reflection
    d = np.sign(np.linalg.det(U @ Vt))
    d = np.where(d == 0, 1.0, d)
    D = np.ones(M.shape[:-2] + (3,))
    D[..., 2] = d
    R = (U * D[..., None, :]) @ Vt
    S = np.swapaxes(R, -1, -2) @ M
    # symmetric up to rounding: make it exactly so
    S = 0.5 * (S + np.swapaxes(S, -1, -2))
    return R, scale_back(S, e[..., None, None], "the stretch S of M")


def interp_polar3(M0: npt.ArrayLike, M1: npt.ArrayLike, t: npt.ArrayLike) -> np.ndarray:
    """Interpolate 3x3 linear maps through their polar factors: ``R_t S_t``.

    Parameters
    ----------
    M0, M1 : array_like, shape (..., 3, 3)
        Linear maps at ``t = 0`` and ``t = 1``; batch shapes broadcast (with that of
        `t` too; a mismatch is a ``ValueError`` that names the three).
    t : array_like, shape (...)
        Same shape rule as :func:`polar2d.lerp`: a scalar gives one matrix per input
        matrix; a ``(k,)`` array with single matrices gives ``(k, 3, 3)``.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Notes
    -----
    Each end is split as ``M = R S`` (:func:`polar3`). The rotations become unit
    quaternions and move along the shorter great-circle arc (:func:`polar2d.slerp`);
    the stretches are blended entry by entry,
    ``S_t = (1 - t) S0 + t S1``. That blend is safe: a sum of symmetric matrices is
    symmetric, and for any vector ``v``,
    ``v^T S_t v = (1 - t) v^T S0 v + t v^T S1 v > 0`` when both ends are positive
    definite -- the positive definite matrices form a convex cone. So ``S_t`` is a
    stretch along three perpendicular axes at every t, and between two rotations
    ``S_t = I``: ``det M_t = 1`` throughout.

    Examples
    --------
    >>> Rz120 = [[-0.5, -np.sqrt(0.75), 0], [np.sqrt(0.75), -0.5, 0], [0, 0, 1]]
    >>> M = interp_polar3(np.eye(3), Rz120, 0.5)              # 60 degrees about z
    >>> np.round(M, 6) + 0.0
    array([[ 0.5     , -0.866025,  0.      ],
           [ 0.866025,  0.5     ,  0.      ],
           [ 0.      ,  0.      ,  1.      ]])
    >>> round(float(np.linalg.det(M)), 12)                   # the volume is kept
    1.0
    >>> interp_polar3(np.eye(3), Rz120, np.linspace(0, 1, 7)).shape
    (7, 3, 3)
    """
    M0 = as_matrix(M0, "M0", n=3)
    M1 = as_matrix(M1, "M1", n=3)
    t = as_float(t, "t")
    batch_shape(M0=M0.shape[:-2], M1=M1.shape[:-2], t=t.shape)
    R0, S0 = _polar3(M0)
    R1, S1 = _polar3(M1)
    # the rotation on the shorter arc, through quaternions
    R_t = _quat_to_matrix(slerp(quat_from_matrix(R0), quat_from_matrix(R1), t))
    # the stretch entry by entry
    tc = t[..., None, None]
    with np.errstate(over="ignore", invalid="ignore"):
        S_t = (1.0 - tc) * S0 + tc * S1
        M_t = R_t @ S_t
    if not np.isfinite(M_t).all():
        raise ValueError(
            "the interpolated matrices overflow float64 (entries beyond 1.8e308): "
            "is t far outside [0, 1]?"
        )
    return M_t

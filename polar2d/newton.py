"""Newton's iteration for the orthogonal polar factor, in any dimension.

``X <- (X + X^-T) / 2`` converges quadratically to the orthogonal factor ``U`` of
``M = U H``. It starts from ``X_0 = M``, as in the notes, when the largest entry of
``M`` is between ``2^-8`` and ``2^8``; otherwise from ``2^-e M``, scaled exactly by a
power of two so that its largest entry is in [0.5, 1). The orthogonal factor of
``c M`` (``c > 0``) is that of ``M``, and so the iteration needs the same few steps
for entries near 1e-300 or 1e300 as for entries near 1.
"""

import warnings

import numpy as np
import numpy.typing as npt

from ._validate import as_matrix, check_bool, check_max_iter, check_tolerance
from .linalg2 import pow2_exponent, scale_back

__all__ = ["polar_newton", "newton_errors"]

# Matrices whose largest entry is within [1 / _PLAIN, _PLAIN] start from M itself.
_PLAIN = 2.0**8
# Higham's norm scaling is switched off once the relative change is below this: near
# convergence it only slows the quadratic phase down.
_SCALING_OFF = 1e-2


def polar_newton(
    M: npt.ArrayLike,
    tol: float = 1e-12,
    max_iter: int = 100,
    history: bool = False,
    scale: bool = False,
) -> tuple[np.ndarray, np.ndarray] | tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Orthogonal polar factor by Newton's iteration ``X <- (X + X^-T) / 2``.

    Parameters
    ----------
    M : array_like, shape (..., n, n)
        Invertible matrices, any n.
    tol : float
        Stop when the relative change ``|X_new - X|_F / |X_new|_F`` of every matrix
        in the batch is at most `tol` (a finite number >= 0).
    max_iter : int
        Iteration cap (>= 1). Reaching it without meeting `tol` gives a
        ``RuntimeWarning``.
    history : bool
        Also return the iterates.
    scale : bool
        Higham's Frobenius-norm scaling ``X <- gamma X`` with
        ``gamma = sqrt(|X^-1|_F / |X|_F)`` before each step, until the change is small;
        it reaches the answer in fewer steps when M is far from orthogonal.

    Returns
    -------
    R : ndarray, shape (..., n, n)
        Orthogonal, ``det R = sign(det M)`` (a reflection where ``det M < 0``).
    S : ndarray, shape (..., n, n)
        Symmetric positive definite, ``R^T M`` symmetrised.
    iterates : ndarray, shape (k + 1, ..., n, n)
        Only with ``history=True``: ``X_0 = M, X_1, ..., X_k = R`` (for entries
        outside ``[2^-8, 2^8]``, ``X_1, ...`` start from ``2^-e M``, see Notes).

    Raises
    ------
    ValueError
        If a matrix is singular (to working precision), an option has the wrong type
        or value, or ``S`` is beyond the float64 range. An empty batch (or ``n = 0``)
        gives empty factors.

    Notes
    -----
    The average of ``X`` and its inverse transpose has the same singular vectors as
    ``X``, each singular value ``sigma`` replaced by ``(sigma + 1/sigma) / 2``. That map
    sends every positive ``sigma`` to 1 quadratically, so ``X`` converges to
    ``U V^T`` from the SVD ``M = U Sigma V^T``: the orthogonal polar factor [1]_.
    A huge ``sigma`` only halves at each step, so where the largest entry of ``M``
    is outside ``[2^-8, 2^8]`` the iteration starts from ``X_0 = 2^-e M``, whose
    largest entry is in [0.5, 1) (an exact scaling with the same orthogonal factor),
    and ``S = 2^e (R^T X_0)``.

    References
    ----------
    .. [1] N. J. Higham, "Computing the polar decomposition -- with applications",
       SIAM J. Sci. Stat. Comput. 7(4), 1986.

    Examples
    --------
    >>> M = [[2.0, 1.0], [0.0, 1.0]]
    >>> R, S = polar_newton(M)
    >>> np.allclose(R.T @ R, np.eye(2)) and np.allclose(R @ S, M)
    True
    >>> R3, S3 = polar_newton(np.diag([1.0, 2.0, 3.0]) @ np.eye(3)[[1, 2, 0]])
    >>> np.allclose(R3, np.eye(3)[[1, 2, 0]])
    True
    >>> R, S, its = polar_newton(M, history=True)
    >>> its.shape[1:], bool(np.allclose(its[-1], R))
    ((2, 2), True)
    """
    M = as_matrix(M, "M")
    history = check_bool(history, "history")
    return _polar_newton(M, tol, max_iter, scale, history=history)


def _polar_newton(M, tol, max_iter, scale, history=False, rotation_form=False):
    """:func:`polar_newton` for validated `M`; ``rotation_form=True`` returns the
    rotation form (R with det +1) as :func:`polar2d.polar` does."""
    tol = check_tolerance(tol, "tol")
    max_iter = check_max_iter(max_iter)
    scale = check_bool(scale, "scale")
    if M.size == 0:
        R, S = M.copy(), M.copy()
        return (R, S, M[None].copy()) if history else (R, S)
    n = M.shape[-1]
    # the exact power-of-two scaling: largest entry of X_0 in [0.5, 1), where M's is
    # outside [1 / _PLAIN, _PLAIN]
    big = np.abs(M).max(axis=(-2, -1))
    e = np.where((big >= 1 / _PLAIN) & (big <= _PLAIN), 0, pow2_exponent(M))[..., None, None]
    X0 = np.ldexp(M, -e)
    # singular to working precision: Newton needs X^-1
    sv = np.linalg.svd(X0, compute_uv=False)
    if np.any(sv[..., -1] <= n * np.finfo(float).eps * sv[..., 0]) or np.any(sv[..., 0] == 0):
        raise ValueError(
            "M must be invertible for the Newton iteration; "
            "use polar(M) (the 2D closed form) for singular 2x2 matrices"
        )
    X = X0
    iterates = [M]
    scaling = scale
    converged = False
    for _ in range(max_iter):
        Xinv_T = np.swapaxes(np.linalg.inv(X), -1, -2)
        if scaling:
            # Higham's scaling: balance the norms of X and X^-1
            gamma = np.sqrt(
                np.linalg.norm(Xinv_T, axis=(-2, -1)) / np.linalg.norm(X, axis=(-2, -1))
            )[..., None, None]
            X_new = 0.5 * (gamma * X + Xinv_T / gamma)
        else:
            X_new = 0.5 * (X + Xinv_T)
        change = np.linalg.norm(X_new - X, axis=(-2, -1)) / np.linalg.norm(X_new, axis=(-2, -1))
        X = X_new
        iterates.append(X)
        if scaling and np.max(change) < _SCALING_OFF:
            scaling = False
        if np.max(change) <= tol:
            converged = True
            break
    if not converged:
        warnings.warn(
            f"polar_newton: no convergence to tol={tol} in max_iter={max_iter} steps",
            RuntimeWarning,
            stacklevel=3,
        )
    R = X
    # S = R^T M, computed on X_0 and scaled back
    H = np.swapaxes(R, -1, -2) @ X0
    H = 0.5 * (H + np.swapaxes(H, -1, -2))
    if rotation_form:
        R, H = _to_rotation_form(R, H)
    S = scale_back(H, e, "the stretch S of M")
    if history:
        return R, S, np.stack(iterates)
    return R, S


def _to_rotation_form(U, H):
    """Turn classical factors (U orthogonal, H >= 0) into R with det +1, S symmetric.

    Where ``det U = -1`` flip the eigenvector of ``H`` with the smallest eigenvalue:
    ``D = I - 2 v v^T``, ``R = U D``, ``S = D H`` (symmetric, eigenvalue ``-lambda``).
    """
    neg = np.linalg.det(U) < 0
    if not np.any(neg):
        return U, H
    U, H = U.copy(), H.copy()
    w, V = np.linalg.eigh(H[neg])
    v = V[..., :, 0]
    D = np.eye(H.shape[-1]) - 2.0 * v[..., :, None] * v[..., None, :]
    U[neg] = U[neg] @ D
    S = D @ H[neg]
    H[neg] = 0.5 * (S + np.swapaxes(S, -1, -2))
    return U, H


def newton_errors(history):
    """The two errors of Newton's iterates ``X_0, ..., X_k``, for each step.

    Parameters
    ----------
    history : array_like, shape (k + 1, n, n)
        The iterates from ``polar_newton(M, history=True)``; the last is the limit R.
        What lesson 5's Newton picture draws (:class:`polar2d.scene.figures.NewtonScene`)
        and describes.

    Returns
    -------
    distance : ndarray, shape (k + 1,)
        ``|X_j - X_k|_F``, the distance to the limit (0 at the last step).
    defect : ndarray, shape (k + 1,)
        ``|X_j^T X_j - I|_F``, how far ``X_j`` is from orthogonal.

    Examples
    --------
    >>> distance, defect = newton_errors([[[2.0]], [[1.25]], [[1.025]]])
    >>> distance.round(4), defect.round(4)
    (array([0.975, 0.225, 0.   ]), array([3.    , 0.5625, 0.0506]))
    """
    H = np.asarray(history, dtype=float)
    if H.ndim != 3 or H.shape[1] != H.shape[2] or len(H) < 1 or not np.isfinite(H).all():
        raise ValueError(f"history must be finite iterates of shape (k + 1, n, n), got {H.shape}")
    distance = np.linalg.norm(H - H[-1], axis=(1, 2))
    XtX = np.swapaxes(H, -1, -2) @ H
    defect = np.linalg.norm(XtX - np.eye(H.shape[-1]), axis=(1, 2))
    return distance, defect

"""The polar decomposition ``M = R S``: the 2D closed forms and Newton's iteration.

``R`` is a rotation and ``S`` is symmetric. In 2D the rotation is found by turning a
"knob" -- the angle theta -- until ``R(theta)^T M`` is symmetric; that angle has a
closed form. In any dimension Newton's iteration finds the orthogonal factor.
"""

import warnings

import numpy as np

from ._validate import as_float, as_matrix

__all__ = [
    "knob_residual",
    "knob_angle",
    "polar",
    "polar_newton",
    "is_rotation",
    "is_symmetric",
]

_METHODS = ("atan2", "normalize", "newton")


def knob_residual(M, theta):
    """How far ``R(theta)^T M`` is from symmetric.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2)
    theta : array_like, shape (...)
        Knob angles in radians; broadcasts against the batch shape of `M`.

    Returns
    -------
    r : ndarray, shape (...)
        ``(R^T M)[0, 1] - (R^T M)[1, 0] = cos(theta) (m12 - m21) + sin(theta) (m11 + m22)``.

    Notes
    -----
    With ``c = cos(theta)`` and ``s = sin(theta)``,
    ``R^T M = [[c m11 + s m21, c m12 + s m22], [-s m11 + c m21, -s m12 + c m22]]``;
    subtracting the lower off-diagonal entry from the upper one gives `r`. It is a
    sinusoid in theta, zero at the knob angle of :func:`knob_angle` and half a turn
    from it.

    Examples
    --------
    >>> M = [[0, -2], [2, 0]]                     # rotation by 90 degrees, times 2
    >>> bool(np.isclose(knob_residual(M, np.pi / 2), 0.0))
    True
    >>> float(knob_residual(M, 0.0))
    -4.0
    """
    M = as_matrix(M, "M", n=2)
    theta = as_float(theta, "theta")
    m11, m12, m21, m22 = M[..., 0, 0], M[..., 0, 1], M[..., 1, 0], M[..., 1, 1]
    return np.cos(theta) * (m12 - m21) + np.sin(theta) * (m11 + m22)


def knob_angle(M):
    """The knob angle ``theta* = atan2(m21 - m12, m11 + m22)`` of 2x2 matrices.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2)

    Returns
    -------
    theta : ndarray, shape (...)
        In (-pi, pi]. ``R(theta)^T M`` is symmetric with non-negative trace.

    Notes
    -----
    ``R(theta)^T M`` is symmetric when its off-diagonal entries agree:
    ``c m12 + s m22 = -s m11 + c m21``, i.e. ``s (m11 + m22) = c (m21 - m12)``, so
    ``tan(theta) = (m21 - m12) / (m11 + m22)``. Of the two solutions half a turn apart,
    ``atan2`` picks the one with ``cos(theta)`` of the sign of ``m11 + m22``, which
    makes ``trace(S) = hypot(m11 + m22, m21 - m12) >= 0``. When both arguments vanish
    (``M`` symmetric with zero trace, e.g. ``[[1, 0], [0, -1]]``) every angle works
    and the convention is ``theta = 0``, ``R = I``.

    Examples
    --------
    >>> float(knob_angle([[0, -1], [1, 0]])) == np.pi / 2
    True
    >>> float(knob_angle([[1, 0], [0, -1]]))     # the degenerate knob
    0.0
    """
    M = as_matrix(M, "M", n=2)
    x, y = _knob_vector(M)
    theta = np.arctan2(y, x)
    # signed zeros: atan2(+-0, -0) is +-pi and atan2(-0, x > 0) is -0; fix both
    theta = np.where(theta <= -np.pi, np.pi, theta)
    theta = np.where((x == 0) & (y == 0), 0.0, theta)
    return theta if theta.ndim else theta[()]


def _knob_vector(M):
    """The vector ``[m11 + m22, m21 - m12]`` whose direction is the knob angle."""
    return M[..., 0, 0] + M[..., 1, 1], M[..., 1, 0] - M[..., 0, 1]


# The closed forms run over the batch in blocks of _BLOCK matrices: a block's dozen
# temporaries stay in the CPU cache, so the elementwise steps run at cache speed, and
# the batch is read and the factors written once each, by matrix products with the
# constant matrices below (exact: their entries are 0, +-1 and 1/2).
_BLOCK = 4096
# [x, y, u, v] = _TO_KNOB @ [m11, m12, m21, m22]: the knob vector [m11 + m22, m21 - m12]
# and its partner [m11 - m22, m12 + m21]
_TO_KNOB = np.array(
    [[1.0, 0.0, 0.0, 1.0], [0.0, -1.0, 1.0, 0.0], [1.0, 0.0, 0.0, -1.0], [0.0, 1.0, 1.0, 0.0]]
)
# R = [[c, -s], [s, c]], flattened, is [c, s] @ _FROM_CS
_FROM_CS = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, -1.0, 1.0, 0.0]])
# S = [[(h + p) / 2, q / 2], [q / 2, (h - p) / 2]], flattened, is [h, p, q] @ _FROM_HPQ
_FROM_HPQ = np.array([[0.5, 0.0, 0.0, 0.5], [0.5, 0.0, 0.0, -0.5], [0.0, 0.5, 0.5, 0.0]])
# Entries above this could overflow in m11 + m22 or in S = R^T M.
_HUGE = 2.0**1000


def _closed_form_block(Mf, method, Rf, Sf, buf):
    """Rotation form of one block of flattened matrices ``Mf`` (k, 4); writes R and S.

    With ``c = cos(theta)``, ``s = sin(theta)`` of the knob angle, ``S = R^T M`` is
    ``[[(h + p) / 2, q / 2], [q / 2, (h - p) / 2]]`` where ``h = c x + s y`` is its trace,
    ``p = c u + s v`` and ``q = c v - s u``. ``buf`` is scratch space (10, >= k).
    """
    b = buf[:, : len(Mf)]
    xyuv, cs, hpq, t = b[0:4], b[4:6], b[6:9], b[9]
    x, y, u, v = xyuv
    c, s = cs
    h, p, q = hpq
    with np.errstate(over="ignore"):  # entries near overflow: rescaled just below
        np.matmul(_TO_KNOB, Mf.T, out=xyuv)
    if xyuv.max() > _HUGE or xyuv.min() < -_HUGE:
        R, S = _rotation_form_rescaled(Mf.reshape(-1, 2, 2), method)
        Rf[:] = R.reshape(-1, 4)
        Sf[:] = S.reshape(-1, 4)
        return
    if method == "atan2":
        # + 0.0 turns -0.0 into +0.0, so the degenerate knob atan2(0, 0) gives R = I
        x += 0.0
        np.arctan2(y, x, out=t)
        np.cos(t, out=c)
        np.sin(t, out=s)
        np.multiply(c, x, out=h)
        np.multiply(s, y, out=t)
        h += t
    else:
        # normalise: (c, s) = (x, y) / h with h = |(x, y)|
        with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
            np.multiply(x, x, out=h)
            np.multiply(y, y, out=t)
            h += t
            np.sqrt(h, out=h)
            np.divide(1.0, h, out=t)
            np.multiply(x, t, out=c)
            np.multiply(y, t, out=s)
        if not (h.min() > 1e-150 and h.max() < 1e150):
            _mend_normalize(x, y, h, c, s)
    # S = R^T M
    np.multiply(c, u, out=p)
    np.multiply(s, v, out=t)
    p += t
    np.multiply(c, v, out=q)
    np.multiply(s, u, out=t)
    q -= t
    np.matmul(cs.T, _FROM_CS, out=Rf)
    np.matmul(hpq.T, _FROM_HPQ, out=Sf)


def _mend_normalize(x, y, h, c, s):
    """Where ``x^2 + y^2`` under- or overflowed, or the knob is degenerate (h = 0):
    normalise again after an exact power-of-two scaling; h = 0 gives R = I."""
    bad = ~((h > 1e-150) & (h < 1e150))
    xb, yb = x[bad], y[bad]
    big = np.maximum(np.abs(xb), np.abs(yb))
    _, e = np.frexp(np.where(big > 0, big, 1.0))
    xs, ys = np.ldexp(xb, -e), np.ldexp(yb, -e)
    hs = np.hypot(xs, ys)
    ok = hs > 0
    hs[~ok] = 1.0
    cb = np.where(ok, xs / hs, 1.0)
    sb = np.where(ok, ys / hs, 0.0)
    c[bad], s[bad] = cb, sb
    h[bad] = cb * xb + sb * yb


def _rotation_form_2x2(M, method):
    """``(R, S)`` with R a rotation by the knob angle and S = R^T M symmetric."""
    batch = M.shape[:-2]
    flat = np.ascontiguousarray(M).reshape(-1, 4)
    n = len(flat)
    R = np.empty((n, 4))
    S = np.empty((n, 4))
    buf = np.empty((10, min(n, _BLOCK)))
    for i in range(0, n, _BLOCK):
        j = min(i + _BLOCK, n)
        _closed_form_block(flat[i:j], method, R[i:j], S[i:j], buf)
    return R.reshape(batch + (2, 2)), S.reshape(batch + (2, 2))


def _rotation_form_rescaled(M, method):
    """The rotation form of ``(k, 2, 2)`` matrices with huge entries: factor ``2^-e M``
    (an exact scaling that does not change R) and scale S back by ``2^e``."""
    big = np.abs(M).max(axis=(-2, -1))
    _, e = np.frexp(np.where(big > 0, big, 1.0))
    R, S = _rotation_form_2x2(np.ldexp(M, -e[:, None, None]), method)
    with np.errstate(over="ignore"):  # an S too large for float64 is inf, honestly
        S = np.ldexp(S, e[:, None, None])
    return R, S


def _det_sign(M):
    """Sign of det M, safe from underflow and overflow: where the plain product gives
    0 or inf, det is recomputed on M scaled by a power of two (an exact scaling)."""
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        det = np.array(M[..., 0, 0] * M[..., 1, 1] - M[..., 0, 1] * M[..., 1, 0])
    zero = (det == 0) | ~np.isfinite(det)  # underflowed or overflowed
    if np.any(zero):
        Mz = M[zero]
        big = np.abs(Mz).max(axis=(-2, -1))
        _, exponent = np.frexp(np.where(big > 0, big, 1.0))
        Mz = np.ldexp(Mz, -exponent[..., None, None])
        det[zero] = Mz[..., 0, 0] * Mz[..., 1, 1] - Mz[..., 0, 1] * Mz[..., 1, 0]
    return np.sign(det)


def _reflection_form_2x2(M, method):
    """Classical polar factors: R orthogonal (a reflection where det M < 0), S >= 0."""
    # where det M < 0 flip the second column, F = diag(1, -1): M F = R' S' has
    # det > 0, so M = (R' F) (F S' F) with R' F a reflection, F S' F positive definite
    flip = np.where(_det_sign(M) < 0, -1.0, 1.0)[..., None]
    col = np.ones(M.shape[:-2] + (1, 2))
    col[..., 0, 1] = flip[..., 0]  # (..., 1, 2): [1, +-1], scales the second column
    R, S = _rotation_form_2x2(M * col, method)
    R *= col
    S[..., 0, 1] *= flip[..., 0]
    S[..., 1, 0] *= flip[..., 0]
    return R, S


def polar(M, method="atan2", allow_reflection=False):
    """Polar decomposition ``M = R @ S`` with ``S`` symmetric.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2)
        Matrices to factor; for ``method="newton"`` any ``(..., n, n)``.
    method : {"atan2", "normalize", "newton"}
        ``"atan2"``: ``theta = atan2(m21 - m12, m11 + m22)``, ``R = R(theta)``.
        ``"normalize"``: ``(cos theta, sin theta)`` is the normalised vector
        ``[m11 + m22, m21 - m12]``, no trigonometry. ``"newton"``: the iteration of
        :func:`polar_newton` (needs invertible matrices).
    allow_reflection : bool
        False (default): ``R`` is always a rotation (det +1); where ``det M < 0``,
        ``S`` has one negative eigenvalue. True: the classical factors, ``R``
        orthogonal with ``det R = sign(det M)`` and ``S`` positive semidefinite;
        equal to ``scipy.linalg.polar(M)`` for invertible ``M``.

    Returns
    -------
    R : ndarray, shape (..., n, n)
    S : ndarray, shape (..., n, n)
        Symmetric, with ``R @ S == M`` up to rounding.

    Raises
    ------
    ValueError
        For a wrong shape, non-numeric entries, NaN or inf, an unknown method, or a
        singular matrix with ``method="newton"``.

    Notes
    -----
    2D closed form [1]_: write ``R^T M`` with ``c = cos(theta)``, ``s = sin(theta)`` and
    ask for its off-diagonal entries to agree; this gives
    ``s (m11 + m22) = c (m21 - m12)``, solved stably by ``atan2`` (see
    :func:`knob_angle`) or by normalising ``[m11 + m22, m21 - m12]``. Then
    ``S = R^T M``. Both methods give ``trace(S) >= 0``; when ``det M > 0`` this makes
    ``S`` positive definite, the classical polar factor. When ``det M < 0`` no
    rotation gives a positive definite ``S``; the classical form uses a reflection.
    It is found by factoring ``M F`` with ``F = diag(1, -1)`` (which has
    ``det > 0``) and moving ``F`` back: ``M = (R' F) (F S' F)``.

    The degenerate knob (``m11 + m22 = m21 - m12 = 0``) gives ``R = I`` for both
    closed forms.

    References
    ----------
    .. [1] S. Marschner, "Notes on the polar decomposition for animation", 2014.

    Examples
    --------
    >>> M = np.array([[0.0, -2.0], [1.0, 0.0]])   # rotate 90 degrees after a stretch
    >>> R, S = polar(M)
    >>> R.round(12)
    array([[ 0., -1.],
           [ 1.,  0.]])
    >>> S.round(12) + 0.0                           # + 0.0 turns -0. into 0.
    array([[1., 0.],
           [0., 2.]])
    >>> np.allclose(R @ S, M)
    True
    >>> R2, S2 = polar(M, method="normalize")
    >>> np.allclose(R2, R) and np.allclose(S2, S)
    True
    """
    if method not in _METHODS:
        raise ValueError(f"method must be one of {_METHODS}, got {method!r}")
    if method == "newton":
        M = as_matrix(M, "M")
        R, S = polar_newton(M)
        if not allow_reflection:
            R, S = _to_rotation_form(R, S)
        return R, S
    M = as_matrix(M, "M", n=2)
    if allow_reflection:
        return _reflection_form_2x2(M, method)
    return _rotation_form_2x2(M, method)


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


def polar_newton(M, tol=1e-12, max_iter=100, history=False, scale=False):
    """Orthogonal polar factor by Newton's iteration ``X <- (X + X^-T) / 2``.

    Parameters
    ----------
    M : array_like, shape (..., n, n)
        Invertible matrices, any n.
    tol : float
        Stop when the relative change ``|X_new - X|_F / |X_new|_F`` of every matrix
        in the batch is at most `tol`.
    max_iter : int
        Iteration cap. Reaching it without meeting `tol` gives a ``RuntimeWarning``.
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
        Only with ``history=True``: ``X_0 = M, X_1, ..., X_k = R``.

    Raises
    ------
    ValueError
        If a matrix is singular (to working precision).

    Notes
    -----
    The average of ``X`` and its inverse transpose has the same singular vectors as
    ``X``, each singular value ``sigma`` replaced by ``(sigma + 1/sigma) / 2``. That map
    sends every positive ``sigma`` to 1 quadratically, so ``X`` converges to
    ``U V^T`` from the SVD ``M = U Sigma V^T``: the orthogonal polar factor [1]_.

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
    if not (isinstance(max_iter, (int, np.integer)) and max_iter >= 1):
        raise ValueError(f"max_iter must be a positive integer, got {max_iter!r}")
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be a positive number, got {tol!r}")
    n = M.shape[-1]
    # singular to working precision: Newton needs X^-1
    sv = np.linalg.svd(M, compute_uv=False)
    if np.any(sv[..., -1] <= n * np.finfo(float).eps * sv[..., 0]) or np.any(sv[..., 0] == 0):
        raise ValueError(
            "M must be invertible for the Newton iteration; "
            "use polar(M) (the 2D closed form) for singular 2x2 matrices"
        )
    X = M.copy()
    iterates = [X]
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
        # near convergence scaling only slows the quadratic phase down
        if scaling and np.max(change) < 1e-2:
            scaling = False
        if np.max(change) <= tol:
            converged = True
            break
    if not converged:
        warnings.warn(
            f"polar_newton: no convergence to tol={tol} in max_iter={max_iter} steps",
            RuntimeWarning,
            stacklevel=2,
        )
    R = X
    S = np.swapaxes(R, -1, -2) @ M
    S = 0.5 * (S + np.swapaxes(S, -1, -2))
    if history:
        return R, S, np.stack(iterates)
    return R, S


def is_rotation(R, atol=1e-10):
    """True where `R` is a rotation: ``R^T R = I`` and ``det R = 1`` to within `atol`.

    Parameters
    ----------
    R : array_like, shape (..., n, n)
    atol : float

    Returns
    -------
    bool or ndarray of bool, shape (...)

    Examples
    --------
    >>> bool(is_rotation([[0, -1], [1, 0]])), bool(is_rotation([[1, 0], [0, -1]]))
    (True, False)
    """
    R = as_matrix(R, "R")
    n = R.shape[-1]
    RtR = np.swapaxes(R, -1, -2) @ R
    ortho = np.abs(RtR - np.eye(n)).max(axis=(-2, -1)) <= atol
    out = ortho & (np.abs(np.linalg.det(R) - 1.0) <= atol)
    return out if out.ndim else bool(out)


def is_symmetric(S, atol=1e-10):
    """True where ``S == S^T`` to within ``atol * max(1, max|S|)``.

    The tolerance grows with the size of the entries, so rounding in large matrices
    is not mistaken for asymmetry.

    Parameters
    ----------
    S : array_like, shape (..., n, n)
    atol : float

    Returns
    -------
    bool or ndarray of bool, shape (...)

    Examples
    --------
    >>> bool(is_symmetric([[1, 2], [2, 3]])), bool(is_symmetric([[1, 2], [0, 3]]))
    (True, False)
    """
    S = as_matrix(S, "S")
    scale = np.maximum(1.0, np.abs(S).max(axis=(-2, -1)))
    gap = np.abs(S - np.swapaxes(S, -1, -2)).max(axis=(-2, -1))
    out = gap <= atol * scale
    return out if out.ndim else bool(out)

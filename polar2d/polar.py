"""The polar decomposition ``M = R S``: the 2D closed form, as the notes write it.

``R`` is a rotation and ``S`` is symmetric. In 2D the rotation is found by turning a
"knob" -- the angle theta -- until ``R(theta)^T M`` is symmetric; that angle has a
closed form (:func:`polar2d.knob.knob_angle`; the knob's quantities live in
:mod:`polar2d.knob`). In any dimension Newton's iteration finds the
orthogonal factor (:func:`polar_newton`, in :mod:`polar2d.newton`).

Every formula here first scales ``M`` by a power of two, ``2^-e M`` with the largest
entry in [0.5, 1): exact, and the same rotation, so the steps cannot overflow or lose
subnormal digits; ``S`` is scaled back at the end (:mod:`polar2d.linalg2`).
"""

import numpy as np
import numpy.typing as npt

from . import _polar_fast
from ._validate import as_matrix, check_bool, check_choice
from ._validate import check_tolerance as _check_tolerance
from .knob import _knob_xy, knob_theta
from .linalg2 import det2_sign, pow2_scaled, scale_back
from .newton import _polar_newton, polar_newton

__all__ = [
    "polar",
    "polar_newton",
    "is_rotation",
    "is_symmetric",
]

_METHODS = ("atan2", "normalize", "newton")
# From this many matrices on, polar() runs the blocked kernel of _polar_fast.
_FAST_BATCH = 256


def _rotation_form(M, method):
    """The closed form as the notes write it: ``(R, S)`` for validated ``(..., 2, 2)`` M."""
    # scale by a power of two: exact, and the same R (S is scaled back at the end)
    Ms, e = pow2_scaled(M)
    # the knob vector [m11 + m22, m21 - m12]; + 0.0 turns -0.0 into +0.0
    x, y = _knob_xy(Ms)
    x = x + 0.0
    if method == "atan2":
        theta = knob_theta(x, y)  # theta* = atan2(m21 - m12, m11 + m22); 0 when degenerate
        c, s = np.cos(theta), np.sin(theta)
    else:
        # normalise (x, y) to (cos theta, sin theta), no trigonometry
        h = np.hypot(x, y)
        degenerate = h == 0
        h = np.where(degenerate, 1.0, h)
        c, s = np.where(degenerate, 1.0, x / h), np.where(degenerate, 0.0, y / h)
    R = np.stack([np.stack([c, -s], axis=-1), np.stack([s, c], axis=-1)], axis=-2)
    # S = R^T M, symmetric up to rounding: average its two off-diagonal entries
    S = np.swapaxes(R, -1, -2) @ Ms
    S = 0.5 * (S + np.swapaxes(S, -1, -2))
    return R, scale_back(S, e[..., None, None], "the stretch S of M")


def _reflection_form(M, method, rotation_form):
    """Classical polar factors: R orthogonal (a reflection where det M < 0), S >= 0."""
    # where det M < 0 flip the second column, F = diag(1, -1): M F = R' S' has
    # det > 0, so M = (R' F) (F S' F) with R' F a reflection, F S' F positive definite
    flip = np.where(det2_sign(M) < 0, -1.0, 1.0)
    col = np.ones(M.shape[:-2] + (1, 2))
    col[..., 0, 1] = flip  # (..., 1, 2): [1, +-1], scales the second column
    R, S = rotation_form(M * col, method)
    R *= col
    S[..., 0, 1] *= flip
    S[..., 1, 0] *= flip
    return R, S


def _polar(M: np.ndarray, method: str, allow_reflection: bool) -> tuple[np.ndarray, np.ndarray]:
    """:func:`polar` with its defaults for validated ``(..., 2, 2)`` M."""
    if method == "newton":
        return _polar_newton(M, 1e-12, 100, False, rotation_form=not allow_reflection)
    big = M[..., 0, 0].size >= _FAST_BATCH
    rotation_form = _polar_fast.rotation_form if big else _rotation_form
    if allow_reflection:
        return _reflection_form(M, method, rotation_form)
    return rotation_form(M, method)


def polar(
    M: npt.ArrayLike,
    method: str = "atan2",
    allow_reflection: bool = False,
    *,
    scale: bool | None = None,
    tol: float | None = None,
    max_iter: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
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
    scale, tol, max_iter
        Only with ``method="newton"``: passed to :func:`polar_newton` (defaults
        ``False``, ``1e-12``, ``100``). Given with a closed form they raise
        ``ValueError``, since the closed forms do not iterate.

    Returns
    -------
    R : ndarray, shape (..., n, n)
    S : ndarray, shape (..., n, n)
        Symmetric, with ``R @ S == M`` up to rounding. An empty batch gives empty
        factors.

    Raises
    ------
    ValueError
        For a wrong shape, non-numeric entries, NaN or inf, a masked array, an
        unknown method or an option of the wrong type, a singular matrix with
        ``method="newton"``, or an ``S`` beyond the float64 range (entries of M
        near 1.8e308 can give a stretch larger than any float).

    Notes
    -----
    2D closed form [1]_: write ``R^T M`` with ``c = cos(theta)``, ``s = sin(theta)`` and
    ask for its off-diagonal entries to agree; this gives
    ``s (m11 + m22) = c (m21 - m12)``, solved stably by ``atan2`` (see
    :func:`polar2d.knob.knob_angle`) or by normalising ``[m11 + m22, m21 - m12]``. Then
    ``S = R^T M``. Both methods give ``trace(S) >= 0``; when ``det M > 0`` this makes
    ``S`` positive definite, the classical polar factor. When ``det M < 0`` no
    rotation gives a positive definite ``S``; the classical form uses a reflection.
    It is found by factoring ``M F`` with ``F = diag(1, -1)`` (which has
    ``det > 0``) and moving ``F`` back: ``M = (R' F) (F S' F)``.

    The degenerate knob (``m11 + m22 = m21 - m12 = 0``) gives ``R = I`` for both
    closed forms. Large batches run the same formula in a cache-blocked kernel
    (:mod:`polar2d._polar_fast`), tested against this one.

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
    method = check_choice(method, "method", _METHODS)
    allow_reflection = check_bool(allow_reflection, "allow_reflection")
    if method == "newton":
        M = as_matrix(M, "M")
        return _polar_newton(
            M,
            tol=1e-12 if tol is None else tol,
            max_iter=100 if max_iter is None else max_iter,
            scale=False if scale is None else scale,
            rotation_form=not allow_reflection,
        )
    given = [
        k for k, v in (("scale", scale), ("tol", tol), ("max_iter", max_iter)) if v is not None
    ]
    if given:
        raise ValueError(
            f"{', '.join(given)} apply to method='newton' only, not method={method!r}"
        )
    M = as_matrix(M, "M", n=2)
    return _polar(M, method, allow_reflection)


def is_rotation(R: npt.ArrayLike, atol: float = 1e-10) -> bool | np.ndarray:
    """True where `R` is a rotation: ``R^T R = I`` and ``det R = 1`` to within `atol`.

    Parameters
    ----------
    R : array_like, shape (..., n, n)
    atol : float
        A finite number >= 0.

    Returns
    -------
    bool or ndarray of bool, shape (...)

    Examples
    --------
    >>> bool(is_rotation([[0, -1], [1, 0]])), bool(is_rotation([[1, 0], [0, -1]]))
    (True, False)
    """
    R = as_matrix(R, "R")
    atol = _check_tolerance(atol, "atol")
    n = R.shape[-1]
    # entries far from [-1, 1] overflow in R^T R; such an R is no rotation, and the
    # comparisons below are False for inf and NaN, so no warning is needed
    with np.errstate(all="ignore"):
        RtR = np.swapaxes(R, -1, -2) @ R
        ortho = np.abs(RtR - np.eye(n)).max(axis=(-2, -1), initial=0.0) <= atol
        out = ortho & (np.abs(np.linalg.det(R) - 1.0) <= atol)
    return out if out.ndim else bool(out)


def is_symmetric(S: npt.ArrayLike, atol: float = 1e-10) -> bool | np.ndarray:
    """True where ``S == S^T`` to within ``atol * max(1, max|S|)``.

    The tolerance grows with the size of the entries, so rounding in large matrices
    is not mistaken for asymmetry. `S` is array_like, shape ``(..., n, n)``; `atol`
    and the result are as in :func:`is_rotation` (``atol`` a finite number >= 0; a
    bool, or an ndarray of bool of shape ``(...)``).

    Examples
    --------
    >>> bool(is_symmetric([[1, 2], [2, 3]])), bool(is_symmetric([[1, 2], [0, 3]]))
    (True, False)
    """
    S = as_matrix(S, "the stretch S of M")
    atol = _check_tolerance(atol, "atol")
    scale = np.maximum(1.0, np.abs(S).max(axis=(-2, -1), initial=0.0))
    # compare S / scale (entries at most 1) so that S - S^T cannot overflow
    Sn = S / scale[..., None, None]
    gap = np.abs(Sn - np.swapaxes(Sn, -1, -2)).max(axis=(-2, -1), initial=0.0)
    out = gap <= atol
    return out if out.ndim else bool(out)

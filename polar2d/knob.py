"""The knob: turn theta until ``R(theta)^T M`` is symmetric.

Every quantity that the knob explorer and the lecture slide show comes from here:
the knob vector ``[m11 + m22, m21 - m12]`` and its angle ``theta*``
(:func:`knob_angle`), the matrix the student reads at the current angle,
``R(theta)^T M`` (:func:`knob_matrix`), its asymmetry ``r(theta)``
(:func:`knob_residual`), whether every angle works (:func:`is_degenerate_knob`), and
the word for what the student has reached (:func:`knob_verdict`).

Each formula first scales ``M`` by a power of two (exact, the same angles), so large
and tiny entries neither overflow nor lose digits (:mod:`polar2d.linalg2`).
"""

from typing import Literal

import numpy as np
import numpy.typing as npt

from ._validate import as_float, as_matrix, batch_shape, check_tolerance
from .linalg2 import SINGULAR_RTOL, pow2_scaled, scale_back
from .rotation import _rotation, _wrap

__all__ = [
    "knob_vector",
    "knob_residual",
    "knob_angle",
    "knob_theta",
    "knob_matrix",
    "is_degenerate_knob",
    "knob_verdict",
    "ALMOST_DEG",
]

#: "almost": the knob within this many degrees of ``theta*``
ALMOST_DEG = 2.0

Verdict = Literal["polar", "half-turn", "degenerate", "almost", "no"]


def _knob_xy(M):
    """The knob vector ``x = m11 + m22``, ``y = m21 - m12`` as two arrays."""
    return M[..., 0, 0] + M[..., 1, 1], M[..., 1, 0] - M[..., 0, 1]


def knob_vector(M: npt.ArrayLike) -> np.ndarray:
    """The knob vector ``[m11 + m22, m21 - m12]``: its direction is the knob angle.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2) -- one matrix or a stack, as in :func:`polar`

    Returns
    -------
    v : ndarray, shape (..., 2)
        Its length is ``trace(S)`` of the rotation form. An entry whose sum leaves
        the float64 range (entries near 1e308) is ``+-inf``, without a warning;
        :func:`knob_angle` and :func:`polar` scale first and are not affected.

    Examples
    --------
    >>> knob_vector([[1, 2], [3, 4]])
    array([5., 1.])
    """
    M = as_matrix(M, "M", n=2)
    with np.errstate(over="ignore"):
        return np.stack(_knob_xy(M), axis=-1)


def knob_residual(M: npt.ArrayLike, theta: npt.ArrayLike) -> np.ndarray:
    """How far ``R(theta)^T M`` is from symmetric.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2)
    theta : array_like, shape (...)
        Knob angles in radians; broadcasts against the batch shape of `M`.

    Returns
    -------
    r : ndarray, shape (...)
        ``(R^T M)[0, 1] - (R^T M)[1, 0] = cos(theta) (m12 - m21) + sin(theta) (m11 + m22)``;
        ``+-inf`` (no warning) only where ``r`` itself exceeds the float64 range.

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
    batch_shape(M=M.shape[:-2], theta=theta.shape)
    Ms, e = pow2_scaled(M)
    x, y = _knob_xy(Ms)
    r = np.sin(theta) * x - np.cos(theta) * y
    with np.errstate(over="ignore", under="ignore"):
        r = np.ldexp(r, e)
    return r if r.ndim else r[()]


def knob_angle(M: npt.ArrayLike) -> np.ndarray:
    """The knob angle ``theta* = atan2(m21 - m12, m11 + m22)`` of 2x2 matrices.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2)
        One matrix or a stack of them, as :func:`polar` takes.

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
    return _knob_angle(as_matrix(M, "M", n=2))


def _knob_angle(M):
    """:func:`knob_angle` for validated ``(..., 2, 2)`` `M`."""
    theta = knob_theta(*_knob_xy(pow2_scaled(M)[0]))
    return theta if theta.ndim else theta[()]


def knob_theta(x, y, out=None):
    """``theta* = atan2(y, x)`` of the knob vector ``(x, y) = (m11 + m22, m21 - m12)``.

    The one formula for the knob angle: :func:`knob_angle`, :func:`polar2d.polar` and
    its batch kernel all take theta* from here. ``x`` and ``y`` are arrays (of one
    shape); ``out``, if given, receives the angles. The result is in (-pi, pi], and the
    degenerate knob (``x = y = 0``, of any signs) gives 0, so that ``R = I``.

    Examples
    --------
    >>> knob_theta(np.array([-1.0, -0.0, 0.0]), np.array([-0.0, 0.0, -0.0]))
    array([3.14159265, 0.        , 0.        ])
    """
    theta = np.asarray(np.arctan2(y, x, out=out))
    # signed zeros: atan2(-0, x < 0) is -pi (not in (-pi, pi]) and atan2(+-0, -0) is
    # +-pi (the degenerate knob): fix both
    np.copyto(theta, np.pi, where=theta <= -np.pi)
    np.copyto(theta, 0.0, where=(np.asarray(x) == 0) & (np.asarray(y) == 0))
    return theta


def knob_matrix(M: npt.ArrayLike, theta: npt.ArrayLike) -> np.ndarray:
    """The matrix the student reads at knob angle `theta`: ``R(theta)^T M``.

    Parameters
    ----------
    M, theta
        As :func:`knob_residual`: matrices ``(..., 2, 2)`` and angles in radians that
        broadcast against their batch shape.

    Returns
    -------
    ndarray, shape (..., 2, 2)
        Symmetric at ``theta*`` (where it is the stretch ``S`` of :func:`polar`) and
        at ``theta* + pi`` (where it is ``-S``); its off-diagonal entries differ by
        :func:`knob_residual` elsewhere.

    Raises
    ------
    ValueError
        For bad input, batch shapes that do not broadcast, or entries beyond the
        float64 range (entries of `M` near 1.8e308).

    Examples
    --------
    >>> M = [[0, -2], [1, 0]]                     # a quarter turn after diag(1, 2)
    >>> knob_matrix(M, np.pi / 2).round(12) + 0.0
    array([[1., 0.],
           [0., 2.]])
    >>> knob_matrix(M, [0.0, np.pi / 2, np.pi]).shape
    (3, 2, 2)
    """
    M = as_matrix(M, "M", n=2)
    theta = as_float(theta, "theta")
    batch_shape(M=M.shape[:-2], theta=theta.shape)
    return _knob_matrix(M, theta)


def _knob_matrix(M, theta):
    """:func:`knob_matrix` for validated `M` and `theta`."""
    Ms, e = pow2_scaled(M)
    A = np.swapaxes(_rotation(theta), -1, -2) @ Ms
    return scale_back(A, e[..., None, None], "R(theta)^T M")


def is_degenerate_knob(M: npt.ArrayLike, rtol: float = SINGULAR_RTOL) -> bool | np.ndarray:
    """True where ``m11 + m22 = m21 - m12 = 0`` (to `rtol` of the size of `M`).

    Then ``R(theta)^T M`` is symmetric for every theta: `M` is symmetric with zero
    trace (a reflection times a number, or zero), and the convention is ``theta* = 0``.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2)
    rtol : float
        How short the knob vector may be, relative to the Frobenius norm of `M`
        (a finite number >= 0). The default is the package's one threshold,
        :data:`polar2d.linalg2.SINGULAR_RTOL` (about 1.5e-8): a knob vector that
        short vanishes when the entries of `M` change in their eighth digit, as a
        singular value does (:func:`polar2d.linalg2.singular_kind`).

    Returns
    -------
    bool or ndarray of bool, shape (...)

    Examples
    --------
    >>> is_degenerate_knob([[1, 0], [0, -1]]), is_degenerate_knob([[0, -1], [1, 0]])
    (True, False)
    >>> is_degenerate_knob(np.zeros((3, 2, 2)))
    array([ True,  True,  True])
    """
    M = as_matrix(M, "M", n=2)
    rtol = check_tolerance(rtol, "rtol")
    out = _is_degenerate_knob(M, rtol)
    return out if out.ndim else bool(out)


def _is_degenerate_knob(M, rtol):
    """:func:`is_degenerate_knob` for validated `M` and `rtol`, as an array."""
    Ms, _ = pow2_scaled(M)
    x, y = _knob_xy(Ms)
    return np.hypot(x, y) <= rtol * np.sqrt((Ms * Ms).sum(axis=(-2, -1)))


def knob_verdict(
    M: npt.ArrayLike,
    theta: float,
    step: float | None = None,
    *,
    rtol: float = 5e-4,
    near_deg: float = ALMOST_DEG,
) -> Verdict:
    """What ``R(theta)^T M`` is at this knob angle, as one of five words.

    - ``"polar"`` -- symmetric with ``trace >= 0``: theta is ``theta*``, and
      ``R(theta)^T M`` is the stretch S of the polar decomposition;
    - ``"half-turn"`` -- symmetric but ``trace < 0``: the other zero of the residual,
      ``theta* + 180``, where the "stretch" is ``-S``: half a turn off;
    - ``"degenerate"`` -- every theta makes it symmetric (:func:`is_degenerate_knob`);
    - ``"almost"`` -- within `near_deg` degrees of ``theta*``;
    - ``"no"`` -- not symmetric yet.

    Parameters
    ----------
    M : array_like, shape (2, 2)
    theta : float
        The knob angle, in radians.
    step : float, optional
        The step of the slider that turns the knob, in degrees (e.g. 0.1). A hand can
        only reach multiples of it, so with `step` ``"polar"`` means "within half a
        step of ``theta*``": the slider value nearest ``theta*``,
        ``round(theta* / step) * step`` (counted across +-180), gets it, for any
        matrix, and so does ``theta*`` itself; ``"half-turn"`` likewise within half a
        step of ``theta* + 180``. Without `step`, ``R(theta)^T M`` must be symmetric
        to within `rtol`.
    rtol : float
        Without `step`: the largest residual ``|r(theta)|`` that counts as
        symmetric, relative to the largest entry of `M`.
    near_deg : float
        How many degrees from ``theta*`` are "almost".

    Returns
    -------
    str
        ``"polar"``, ``"half-turn"``, ``"degenerate"``, ``"almost"`` or ``"no"``.

    Examples
    --------
    Lesson 2's matrix has ``theta* = 26.565`` degrees; a slider in steps of 0.1
    degrees reaches 26.6 and -153.4, half a turn away:

    >>> M = [[2, -1], [0.5, 1]]
    >>> [knob_verdict(M, np.radians(d), step=0.1) for d in (26.6, -153.4, 26.5, 30)]
    ['polar', 'half-turn', 'almost', 'no']
    >>> knob_verdict(M, np.radians(26.6))                  # without the step: not yet
    'almost'
    >>> knob_verdict(-np.eye(2), 0.0), knob_verdict(-np.eye(2), np.pi)
    ('half-turn', 'polar')
    >>> knob_verdict([[1, 0], [0, -1]], 0.3)
    'degenerate'
    """
    M = as_matrix(M, "M", n=2)
    if M.shape != (2, 2):
        raise ValueError(f"M must be one 2x2 matrix, got shape {M.shape}")
    theta_a = as_float(theta, "theta")
    if theta_a.ndim:
        raise ValueError(f"theta must be one angle, got shape {theta_a.shape}")
    rtol = check_tolerance(rtol, "rtol")
    near_deg = check_tolerance(near_deg, "near_deg")
    if step is not None:
        step = check_tolerance(step, "step")
        if not 0 < step < 180:
            raise ValueError(f"step must be in (0, 180) degrees, got {step!r}")
    if _is_degenerate_knob(M, SINGULAR_RTOL):
        return "degenerate"
    # how far the knob is from theta*, in degrees in (-180, 180]
    off = float(np.degrees(_wrap(theta_a - _knob_angle(M))))
    if step is not None:
        # half a slider step, and a hair more: slider values carry rounding
        half = 0.5 * step * (1 + 1e-9)
        if abs(off) <= half:
            return "polar"
        if 180.0 - abs(off) <= half:
            return "half-turn"
    else:
        Ms, _ = pow2_scaled(M)
        A = _knob_matrix(Ms, theta_a)
        if abs(A[0, 1] - A[1, 0]) <= rtol * np.abs(Ms).max():
            return "polar" if A[0, 0] + A[1, 1] >= 0 else "half-turn"
    return "almost" if abs(off) <= near_deg else "no"

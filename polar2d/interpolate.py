"""Interpolating transformations: entry by entry, and through the polar factors.

``lerp`` blends matrix entries and is what goes wrong: between two rotations the
blend is a rotation times a shrink. Polar interpolation blends the translation and the
symmetric stretch linearly and the rotation by its angle, so a rotation stays one.
Its parts at ``t`` -- ``(T_t, theta_t, S_t)`` -- are what a picture draws and a readout
prints: :func:`interp_polar_parts` gives them, :func:`interp_polar` composes them, and
:func:`polar_keys` factors the two ends once for evaluating at many ``t``.
"""

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from ._validate import as_affine, as_float, as_matrix, batch_shape, check_choice
from .affine import _split, to_homogeneous
from .polar import _polar
from .rotation import _angle, _rotation, _shortest, _wrap

__all__ = ["lerp", "interp_polar", "interp_polar_parts", "polar_keys", "PolarKeys"]


def _t_column(t):
    """`t` shaped to broadcast against ``(..., n, n)`` matrices."""
    return t[..., None, None]


_Reader = Callable[[npt.ArrayLike, str], np.ndarray]


def _ends(A0: npt.ArrayLike, A1: npt.ArrayLike, read: _Reader) -> tuple[np.ndarray, np.ndarray]:
    """Both ends read by ``read`` (``as_matrix`` or ``as_affine``), of one size."""
    A0, A1 = read(A0, "A0"), read(A1, "A1")
    if A0.shape[-1] != A1.shape[-1]:
        raise ValueError(
            f"A0 and A1 must have the same matrix size, got {A0.shape[-2:]} and {A1.shape[-2:]}"
        )
    return A0, A1


def _ends_and_t(
    A0: npt.ArrayLike, A1: npt.ArrayLike, t: npt.ArrayLike, read: _Reader
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Both ends (see :func:`_ends`) and t.

    Raises ValueError for bad input, ends of different sizes, or batch shapes of the
    ends and ``t`` that do not broadcast.
    """
    A0, A1 = _ends(A0, A1, read)
    t = as_float(t, "t")
    batch_shape(A0=A0.shape[:-2], A1=A1.shape[:-2], t=t.shape)
    return A0, A1, t


def lerp(A0: npt.ArrayLike, A1: npt.ArrayLike, t: npt.ArrayLike) -> np.ndarray:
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


@dataclass(frozen=True, eq=False, slots=True)
class PolarKeys:
    """Two key frames factored once as ``T R S``: evaluate the blend at any ``t``.

    Made by :func:`polar_keys`; the arrays are read-only. Batch shapes are those of
    the two ends, ``(...0)`` and ``(...1)``; they broadcast with the shape of ``t``.

    Attributes
    ----------
    T0, T1 : ndarray, shape (...0, 2) and (...1, 2)
        The translations (zero for 2x2 ends).
    theta0, theta1 : ndarray, shape (...0) and (...1)
        The angles of the rotation factors, in (-pi, pi].
    S0, S1 : ndarray, shape (...0, 2, 2) and (...1, 2, 2)
        The symmetric stretches (rotation form: ``R`` is always a rotation).
    n : int
        3 for homogeneous affine ends, 2 for linear ones: the size of
        :meth:`matrix`'s answer.

    Examples
    --------
    >>> keys = polar_keys(np.eye(2), [[0, -1], [1, 0]])      # to a quarter turn
    >>> [round(float(np.degrees(keys.at(t)[1])), 9) for t in (0, 0.5, 1)]
    [0.0, 45.0, 90.0]
    >>> float(np.linalg.det(keys.matrix(0.5))).__round__(12)
    1.0
    """

    T0: np.ndarray
    T1: np.ndarray
    theta0: np.ndarray
    theta1: np.ndarray
    S0: np.ndarray
    S1: np.ndarray
    n: int
    # the angle from theta0 to theta1 on the shorter arc, in (-pi, pi] (a half turn: +pi)
    _turn: np.ndarray = field(repr=False)

    def at(self, t: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The parts ``(T_t, theta_t, S_t)`` at `t`, as :func:`interp_polar_parts`."""
        t = as_float(t, "t")
        batch_shape(A0=self.theta0.shape, A1=self.theta1.shape, t=t.shape)
        tc = t[..., None, None]
        with np.errstate(over="ignore", invalid="ignore"):
            # the angle along the shorter arc; S and the translation linearly
            theta_t = _finite(self.theta0 + t * self._turn)
            S_t = _finite((1.0 - tc) * self.S0 + tc * self.S1)
            T_t = _finite((1.0 - t[..., None]) * self.T0 + t[..., None] * self.T1)
        return T_t, _wrap(theta_t), S_t

    def matrix(self, t: npt.ArrayLike) -> np.ndarray:
        """The blended matrices ``T_t R(theta_t) S_t`` at `t`, as :func:`interp_polar`."""
        T_t, theta_t, S_t = self.at(t)
        with np.errstate(over="ignore", invalid="ignore"):
            L_t = _finite(_rotation(theta_t) @ S_t)
        return L_t if self.n == 2 else to_homogeneous(L_t, T_t)


def _frozen(a):
    a = np.array(a, dtype=np.float64)
    a.flags.writeable = False
    return a


def polar_keys(A0: npt.ArrayLike, A1: npt.ArrayLike, method: str = "atan2") -> PolarKeys:
    """Factor two key frames once, for polar interpolation at many ``t``.

    Parameters
    ----------
    A0, A1 : array_like, shape (..., 3, 3) or (..., 2, 2)
        Affine (homogeneous) or linear matrices, both of the same size; their batch
        shapes must broadcast with each other and with the ``t`` given later.
    method : {"atan2", "normalize"}
        Closed form used for the polar factors.

    Returns
    -------
    PolarKeys
        ``keys.at(t)`` gives the parts ``(T_t, theta_t, S_t)`` and ``keys.matrix(t)``
        the blended matrices; each call costs a few array operations, with no new
        factoring of the ends.

    Examples
    --------
    A scene factors its ends when they change, then moves t:

    >>> A1 = [[0, -2, 4], [2, 0, 0], [0, 0, 1]]          # a quarter turn, doubled, moved
    >>> keys = polar_keys(np.eye(3), A1)
    >>> float(np.degrees(keys.theta1)), keys.S1.round(12) + 0.0
    (90.0, array([[2., 0.],
           [0., 2.]]))
    >>> T, theta, S = keys.at(0.5)
    >>> T, round(float(np.degrees(theta)), 9), S.round(12) + 0.0
    (array([2., 0.]), 45.0, array([[1.5, 0. ],
           [0. , 1.5]]))
    >>> keys.matrix(np.linspace(0, 1, 101)).shape
    (101, 3, 3)
    """
    method = check_choice(method, "method", ("atan2", "normalize"))
    A0, A1 = _ends(A0, A1, as_affine)
    batch_shape(A0=A0.shape[:-2], A1=A1.shape[:-2])
    (T0, L0), (T1, L1) = _split(A0), _split(A1)
    # the two ends are factored once, whatever the number of frames asked for later
    R0, S0 = _polar(L0, method, False)
    R1, S1 = _polar(L1, method, False)
    theta0, theta1 = _angle(R0), _angle(R1)
    return PolarKeys(
        T0=_frozen(T0),
        T1=_frozen(T1),
        theta0=_frozen(theta0),
        theta1=_frozen(theta1),
        S0=_frozen(S0),
        S1=_frozen(S1),
        n=A0.shape[-1],
        _turn=_frozen(_shortest(theta1 - theta0)),
    )


def interp_polar_parts(
    A0: npt.ArrayLike, A1: npt.ArrayLike, t: npt.ArrayLike, method: str = "atan2"
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The parts of polar interpolation at `t`: translation, angle and stretch.

    Parameters
    ----------
    A0, A1, t, method
        As :func:`interp_polar`: ends of shape (..., 3, 3) or (..., 2, 2), both of the
        same size; `t` of shape (...) by the shape rule of :func:`lerp`.

    Returns
    -------
    T_t : ndarray, shape (..., 2)
        ``(1 - t) T0 + t T1``; zeros for 2x2 ends.
    theta_t : ndarray, shape (...)
        ``theta0 + t wrap(theta1 - theta0)`` (the shorter arc), wrapped to (-pi, pi].
    S_t : ndarray, shape (..., 2, 2)
        ``(1 - t) S0 + t S1``.

    Raises
    ------
    ValueError
        As :func:`interp_polar`.

    Notes
    -----
    These are the quantities a picture of the blend draws and its readout prints;
    :func:`interp_polar` is ``compose(T_t, rotation(theta_t), S_t)`` of them. To
    evaluate the same two ends at many ``t`` one call at a time (a slider), factor
    them once with :func:`polar_keys` and call ``keys.at(t)``.

    Examples
    --------
    >>> from polar2d import rotation
    >>> R170, R_170 = rotation(np.radians(170)), rotation(np.radians(-170))
    >>> T, theta, S = interp_polar_parts(R170, R_170, 0.5)   # across 180, not through 0
    >>> T, round(float(np.degrees(theta)), 9), S.round(12) + 0.0
    (array([0., 0.]), 180.0, array([[1., 0.],
           [0., 1.]]))
    >>> [a.shape for a in interp_polar_parts(np.eye(2), R170, np.linspace(0, 1, 5))]
    [(5, 2), (5,), (5, 2, 2)]
    """
    keys = polar_keys(A0, A1, method)
    return keys.at(t)


def interp_polar(
    A0: npt.ArrayLike, A1: npt.ArrayLike, t: npt.ArrayLike, method: str = "atan2"
) -> np.ndarray:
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
        Same size as the inputs: ``compose(T_t, R_t, S_t)`` for 3x3, ``R_t @ S_t``
        for 2x2, with the parts of :func:`interp_polar_parts`.

    Raises
    ------
    ValueError
        For bad input, ends of different sizes, batch shapes of `A0`, `A1` and `t`
        that do not broadcast, or a result beyond the float64 range.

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
    return polar_keys(A0, A1, method).matrix(t)

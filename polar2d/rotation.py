"""Rotations of the plane: building them, reading their angle, interpolating them.

A 2D rotation is fixed by one angle, so interpolating rotations means interpolating
that angle -- along the shorter of the two arcs between the end angles.
"""

import numpy as np
import numpy.typing as npt

from ._validate import as_float, as_matrix, batch_shape

__all__ = ["rotation", "angle", "wrap_angle", "shortest_turn", "interp_rotation", "HALF_TURN_TOL"]

_TWO_PI = 2.0 * np.pi

#: Two angles this close to half a turn apart (radians) count as exactly half a turn
#: apart: the shortest arc is then a tie, and :func:`interp_rotation` turns
#: counter-clockwise. Rotations built from whole degrees that are 180 degrees apart
#: miss pi by a few 1e-16 rad, either way, after rounding; 1e-9 rad is 6e-8 degrees.
HALF_TURN_TOL = 1e-9


def rotation(theta: npt.ArrayLike) -> np.ndarray:
    """Rotation matrices for angles `theta` (radians).

    Parameters
    ----------
    theta : array_like, shape (...)
        Angles in radians, counter-clockwise.

    Returns
    -------
    R : ndarray, shape (..., 2, 2)
        ``[[cos theta, -sin theta], [sin theta, cos theta]]`` for every angle.

    Examples
    --------
    >>> rotation(np.pi / 2).round(12)
    array([[ 0., -1.],
           [ 1.,  0.]])
    >>> rotation([0.0, 1.0, 2.0]).shape
    (3, 2, 2)
    """
    return _rotation(as_float(theta, "theta"))


def _rotation(theta: np.ndarray) -> np.ndarray:
    """:func:`rotation` for a validated float array `theta`."""
    return _rotation_cs(np.cos(theta), np.sin(theta))


def _rotation_cs(c, s):
    """Rotation matrices from cosines `c` and sines `s` of equal shape."""
    R = np.empty(np.shape(c) + (2, 2))
    R[..., 0, 0] = c
    R[..., 0, 1] = -s
    R[..., 1, 0] = s
    R[..., 1, 1] = c
    return R


def wrap_angle(a: npt.ArrayLike) -> np.ndarray:
    """Wrap angles to the half-open interval (-pi, pi].

    Angles already in the interval are returned unchanged, bit for bit.

    Parameters
    ----------
    a : array_like, shape (...)
        Angles in radians.

    Returns
    -------
    ndarray, shape (...)
        ``a + 2 pi k`` for the integer ``k`` that puts it in (-pi, pi].

    Notes
    -----
    The interval is closed at +pi so that a half turn has one name, pi. The wrap is
    exact: only -pi itself (and what wraps onto it) becomes +pi. How
    :func:`interp_rotation` settles a half turn that rounding has moved a hair past pi
    is :func:`shortest_turn`'s rule.

    Examples
    --------
    >>> wrap_angle([np.pi, -np.pi, 3 * np.pi / 2, np.pi / 4]) / np.pi
    array([ 1.  ,  1.  , -0.5 ,  0.25])
    """
    return _wrap(as_float(a, "a"))


def _wrap(a: np.ndarray) -> np.ndarray:
    """:func:`wrap_angle` for a validated float array `a`."""
    inside = (a > -np.pi) & (a <= np.pi)
    if inside.all():
        return a.copy() if a.ndim else a[()]
    w = np.pi - np.mod(np.pi - a, _TWO_PI)
    # np.mod can round up to 2 pi for tiny negative inputs, which would give -pi
    w = np.where(w <= -np.pi, w + _TWO_PI, w)
    out = np.where(inside, a, w)
    return out if out.ndim else out[()]


def shortest_turn(delta: npt.ArrayLike) -> np.ndarray:
    """The turn by `delta` along the shorter arc: in (-pi, pi], a half turn as +pi.

    Parameters
    ----------
    delta : array_like, shape (...)
        Angle differences ``theta1 - theta0``, in radians.

    Returns
    -------
    ndarray, shape (...)
        ``wrap_angle(delta)``, except that a turn within :data:`HALF_TURN_TOL` of a
        clockwise half turn is made the counter-clockwise one (``+ 2 pi``): both arcs
        are then equally short, and the tie goes counter-clockwise whichever way
        rounding tipped it. The end angle is the same either way.

    Examples
    --------
    Rotations 180 degrees apart, built from whole degrees, are a tie up to rounding:

    >>> d = angle(rotation(np.radians(192))) - angle(rotation(np.radians(12)))
    >>> float(wrap_angle(d)) < 0 < float(shortest_turn(d))   # rounding tipped the wrap
    True
    >>> abs(float(shortest_turn(d)) - np.pi) < 1e-15
    True

    Just outside the tolerance a turn keeps its side:

    >>> float(shortest_turn(-np.pi + 2e-9)) < 0 < float(shortest_turn(-np.pi + 0.5e-9))
    True
    """
    return _shortest(as_float(delta, "delta"))


def _shortest(delta: np.ndarray) -> np.ndarray:
    """:func:`shortest_turn` for a validated float array `delta`."""
    w = _wrap(delta)
    tie = w <= -np.pi + HALF_TURN_TOL  # a clockwise half turn, up to rounding
    if not np.any(tie):
        return w
    out = np.where(tie, w + _TWO_PI, w)
    return out if out.ndim else out[()]


def angle(R: npt.ArrayLike) -> np.ndarray:
    """Rotation angle of rotation matrices `R`, in (-pi, pi].

    Parameters
    ----------
    R : array_like, shape (..., 2, 2)
        Rotation matrices. Only the first column ``(cos, sin)`` is read, so a matrix
        that is not quite a rotation gets the angle of its first column.

    Returns
    -------
    theta : ndarray, shape (...)

    Examples
    --------
    >>> float(angle(rotation(2.5)))
    2.5
    >>> float(angle([[-1, 0], [0, -1]])) == np.pi
    True
    """
    return _angle(as_matrix(R, "R", n=2))


def _angle(R: np.ndarray) -> np.ndarray:
    """:func:`angle` for validated ``(..., 2, 2)`` `R`."""
    # atan2 returns -pi for (-1, -0.0); the wrap maps that to +pi
    return _wrap(np.arctan2(R[..., 1, 0], R[..., 0, 0]))


def interp_rotation(R0: npt.ArrayLike, R1: npt.ArrayLike, t: npt.ArrayLike) -> np.ndarray:
    """Interpolate rotations along the shortest arc.

    Parameters
    ----------
    R0, R1 : array_like, shape (..., 2, 2)
        Rotation matrices at ``t = 0`` and ``t = 1``; their batch shapes broadcast.
    t : array_like, shape (...)
        Interpolation parameters; broadcasts against the batch shape. A ``(k,)`` array
        with single matrices gives ``k`` rotations (a whole animation).

    Returns
    -------
    R : ndarray, shape (..., 2, 2)
        ``rotation(theta0 + t * wrap_angle(theta1 - theta0))``.

    Notes
    -----
    The angle difference is wrapped to (-pi, pi], so the rotation turns through at
    most half a turn. When the two ends are half a turn apart both arcs are equally
    short; :func:`shortest_turn` then turns counter-clockwise, also when rounding has
    put the difference a hair past -pi (within :data:`HALF_TURN_TOL`).
    Values of `t` outside [0, 1] extrapolate.

    Examples
    --------
    From +170 degrees to -170 degrees the short way is through 180, not through 0:

    >>> R0, R1 = rotation(np.radians(170)), rotation(np.radians(-170))
    >>> float(np.degrees(angle(interp_rotation(R0, R1, 0.5))))
    180.0
    >>> interp_rotation(np.eye(2), rotation(1.0), [0, 0.5, 1]).shape
    (3, 2, 2)

    Half a turn apart, the tie goes counter-clockwise (here rounding alone would have
    sent it clockwise, to -78 degrees):

    >>> R0, R1 = rotation(np.radians(12)), rotation(np.radians(192))
    >>> round(float(np.degrees(angle(interp_rotation(R0, R1, 0.5)))), 9)
    102.0
    """
    R0 = as_matrix(R0, "R0", n=2)
    R1 = as_matrix(R1, "R1", n=2)
    t = as_float(t, "t")
    batch_shape(R0=R0.shape[:-2], R1=R1.shape[:-2], t=t.shape)
    theta0, theta1 = _angle(R0), _angle(R1)
    with np.errstate(over="ignore", invalid="ignore"):
        theta_t = theta0 + t * _shortest(theta1 - theta0)
    if not np.isfinite(theta_t).all():
        raise ValueError("t is too large: t times the angle overflows float64")
    return _rotation(theta_t)

"""Unit quaternions for 3D rotations: matrix to quaternion, back, and slerp.

A rotation by ``phi`` about the unit axis ``n`` is the unit quaternion
``q = (cos(phi / 2), sin(phi / 2) n)``, written scalar first as ``(w, x, y, z)``.
``q`` and ``-q`` are the same rotation, which is why :func:`slerp` first picks the
sign that makes the two ends closer: that is the shorter of the two arcs.
"""

import numpy as np
import numpy.typing as npt

from ._validate import as_float, as_matrix, batch_shape, check_tolerance
from .linalg2 import pow2_exponent

__all__ = ["quat_from_matrix", "quat_to_matrix", "slerp", "axis_angle_matrix"]

# slerp divides by sin(Omega); below this angle between the ends it blends linearly
_NEARLY_EQUAL = 1e-6


def _unit(v: np.ndarray, name: str, what: str) -> np.ndarray:
    """Validated vectors ``(..., k)`` divided by their length, scaled first by a power
    of two so that lengths near 1e200 or 1e-200 neither overflow nor underflow; a zero
    vector is refused, naming `what` it would have been."""
    v = np.ldexp(v, -pow2_exponent(v, axes=-1)[..., None])  # exact; largest entry in [0.5, 1)
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(norm == 0):
        raise ValueError(f"{name} contains a zero {what}, which is no rotation")
    return v / norm


def _as_quat(q: npt.ArrayLike, name: str) -> np.ndarray:
    """`q` as unit quaternions, shape (..., 4); a zero quaternion is refused."""
    q = as_float(q, name)
    if q.ndim < 1 or q.shape[-1] != 4:
        raise ValueError(f"{name} must have shape (..., 4) (w, x, y, z), got shape {q.shape}")
    return _unit(q, name, "quaternion")


def quat_from_matrix(R: npt.ArrayLike, atol: float = 1e-6) -> np.ndarray:
    """The unit quaternion of a rotation matrix, by Shepperd's method.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (orthogonal, ``det R = +1``, to within `atol`).
    atol : float
        How far ``R^T R`` may be from ``I``: a finite number >= 0.

    Returns
    -------
    q : ndarray, shape (..., 4)
        ``(w, x, y, z)``, unit length, canonical sign ``w >= 0``. (For a half turn
        ``w = 0`` and both signs are equally canonical; the one returned is the one
        Shepperd's branch gives.)

    Raises
    ------
    ValueError
        If `R` is not a rotation: not orthogonal, or a reflection (``det R = -1``),
        which no quaternion describes; or if `atol` is not a finite number >= 0.

    Notes
    -----
    Write ``q = (w, x, y, z)``. Multiplying out ``quat_to_matrix`` gives, for the
    diagonal and the trace ``tr = r11 + r22 + r33``,

    - ``4 w^2 = 1 + tr``,      ``4 x^2 = 1 + r11 - r22 - r33``,
    - ``4 y^2 = 1 - r11 + r22 - r33``, ``4 z^2 = 1 - r11 - r22 + r33``,

    and for the off-diagonal pairs

    - ``4 w x = r32 - r23``, ``4 w y = r13 - r31``, ``4 w z = r21 - r12``,
    - ``4 x y = r12 + r21``, ``4 x z = r13 + r31``, ``4 y z = r23 + r32``.

    Any one of the four squares gives one component; the products then give the other
    three by dividing by it. The textbook choice, ``w`` from the trace, divides by a
    ``w`` near zero for rotations near a half turn and loses all accuracy. Shepperd [1]_
    takes the *largest* of the four squares (it is at least 1/4 of their sum, 1, so the
    divisor is at least 1/2): each row of the 4x4 table below is ``4 q_i q``, and the
    row with the largest diagonal entry, normalised, is ``q``.

    References
    ----------
    .. [1] S. W. Shepperd, "Quaternion from rotation matrix", Journal of Guidance and
       Control 1(3), 223-224, 1978.

    Examples
    --------
    >>> quat_from_matrix(np.eye(3))
    array([1., 0., 0., 0.])
    >>> Rz90 = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]          # 90 degrees about z
    >>> np.round(quat_from_matrix(Rz90), 6)                 # (cos 45°, 0, 0, sin 45°)
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> quat_from_matrix(np.diag([-1.0, -1.0, 1.0]))        # half turn about z: w = 0
    array([0., 0., 0., 1.])
    >>> quat_from_matrix(np.stack([np.eye(3), Rz90])).shape
    (2, 4)
    """
    R = as_matrix(R, "R", n=3)
    atol = check_tolerance(atol, "atol")
    # entries far from [-1, 1] can overflow in R^T R: such an R is no rotation either
    with np.errstate(over="ignore", invalid="ignore"):
        RtR = np.swapaxes(R, -1, -2) @ R
        ok = np.abs(RtR - np.eye(3)).max(axis=(-2, -1), initial=0.0) <= atol
    if not np.all(ok):
        raise ValueError("R must be a rotation matrix: R^T R is not the identity")
    if np.any(np.linalg.det(R) < 0):
        raise ValueError("R must be a rotation, not a reflection (det R = -1)")
    r11, r12, r13 = R[..., 0, 0], R[..., 0, 1], R[..., 0, 2]
    r21, r22, r23 = R[..., 1, 0], R[..., 1, 1], R[..., 1, 2]
    r31, r32, r33 = R[..., 2, 0], R[..., 2, 1], R[..., 2, 2]
    # row i is 4 q_i (w, x, y, z); its diagonal entry is 4 q_i^2
    K = np.stack(
        [
            np.stack([1 + r11 + r22 + r33, r32 - r23, r13 - r31, r21 - r12], axis=-1),
            np.stack([r32 - r23, 1 + r11 - r22 - r33, r12 + r21, r13 + r31], axis=-1),
            np.stack([r13 - r31, r12 + r21, 1 - r11 + r22 - r33, r23 + r32], axis=-1),
            np.stack([r21 - r12, r13 + r31, r23 + r32, 1 - r11 - r22 + r33], axis=-1),
        ],
        axis=-2,
    )
    # the largest square: its row divides by the largest component
    i = np.argmax(np.diagonal(K, axis1=-2, axis2=-1), axis=-1)
    q = np.take_along_axis(K, i[..., None, None], axis=-2)[..., 0, :]
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    # q and -q are the same rotation: keep w >= 0
    return np.where(q[..., :1] < 0, -q, q)


def quat_to_matrix(q: npt.ArrayLike) -> np.ndarray:
    """The rotation matrix of a quaternion.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        ``(w, x, y, z)``; normalised here, so any nonzero length is accepted (it is
        scaled by a power of two first, so lengths near 1e200 are fine).

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        A rotation; ``q`` and ``-q`` give the same matrix.

    Notes
    -----
    Rotating a vector ``v`` by ``q`` is ``q v q*`` (``v`` as the pure quaternion
    ``(0, v)``, ``q*`` the conjugate). With ``q = (cos(phi/2), sin(phi/2) n)`` this is
    Rodrigues' formula for the rotation by ``phi`` about ``n``. Multiplying out, each
    entry is a quadratic in the components, e.g. ``r11 = 1 - 2 (y^2 + z^2)`` and
    ``r21 = 2 (x y + w z)``; every term is a product of two components, so ``-q``
    gives the same matrix.

    Examples
    --------
    >>> quat_to_matrix([1, 0, 0, 0])
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    >>> c = np.sqrt(0.5)                                    # 90 degrees about z
    >>> np.round(quat_to_matrix([c, 0, 0, c]), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> bool(np.allclose(quat_to_matrix([-c, 0, 0, -c]), quat_to_matrix([c, 0, 0, c])))
    True
    """
    return _quat_to_matrix(_as_quat(q, "q"))


def _quat_to_matrix(q):
    """:func:`quat_to_matrix` for unit quaternions ``(..., 4)``."""
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    rows = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def slerp(q0: npt.ArrayLike, q1: npt.ArrayLike, t: npt.ArrayLike) -> np.ndarray:
    """Spherical linear interpolation of unit quaternions, on the shorter arc.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4)
        Quaternions ``(w, x, y, z)`` at ``t = 0`` and ``t = 1`` (normalised here, any
        nonzero length); their batch shapes and that of `t` must broadcast.
    t : array_like, shape (...)
        Broadcasts against the batch shape, as in :func:`polar2d.lerp`: a ``(k,)``
        array with single quaternions gives ``(k, 4)``.

    Returns
    -------
    q_t : ndarray, shape (..., 4)
        Unit quaternions; ``q0`` at ``t = 0``; at ``t = 1`` ``q1`` or ``-q1`` (the
        same rotation), whichever is on the shorter arc from ``q0``.

    Notes
    -----
    Unit quaternions lie on the unit sphere in 4D. Let ``Omega`` be the angle between
    ``q0`` and ``q1`` (``cos(Omega) = q0 . q1``). The point a fraction ``t`` of the way
    along the great circle from ``q0`` to ``q1`` is [1]_

    ``q_t = (sin((1 - t) Omega) q0 + sin(t Omega) q1) / sin(Omega)``,

    which moves at constant speed and stays on the sphere. The rotation turns by twice
    the quaternion angle, so the rotation angle grows linearly in ``t`` too.

    ``q1`` and ``-q1`` are one rotation but opposite points of the sphere: the arc
    to one of them is the long way round (a turn of more than 180 degrees). When
    ``q0 . q1 < 0``, ``q1`` is replaced by ``-q1`` first, so the arc is the shorter.

    When the ends are exactly half a turn apart (``q0 . q1 = 0``) both arcs are as
    short. Then the turn from ``q0`` to ``q1``, ``conj(q0) q1 = (0, n)``, is taken
    about the axis ``n`` whose first nonzero component is positive, as
    ``scipy.spatial.transform.Slerp`` does; so ``q1`` and ``-q1`` still give the same
    rotations.

    When the ends are nearly equal, ``sin(Omega)`` is nearly zero and the formula
    divides 0 by 0; there the arc is a straight segment to working precision, so the
    normalised linear blend is used.

    References
    ----------
    .. [1] K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985.

    Examples
    --------
    >>> q0 = [1, 0, 0, 0]
    >>> q1 = [0, 0, 0, 1]                                   # half turn about z
    >>> np.round(slerp(q0, q1, 0.5), 6)                     # quarter turn about z
    array([0.707107, 0.      , 0.      , 0.707107])
    >>> c, s = np.cos(np.radians(100)), np.sin(np.radians(100))
    >>> q_far = [c, 0, 0, s]                      # 200 degrees about z ...
    >>> q = slerp(q0, q_far, 0.5)                 # ... is -160 the short way round
    >>> round(float(np.degrees(2 * np.arctan2(q[3], q[0]))), 6)
    -80.0
    >>> slerp(q0, q1, np.linspace(0, 1, 5)).shape
    (5, 4)
    """
    q0 = _as_quat(q0, "q0")
    q1 = _as_quat(q1, "q1")
    t = as_float(t, "t")
    batch_shape(q0=q0.shape[:-1], q1=q1.shape[:-1], t=t.shape)
    t = t[..., None]
    dot = np.sum(q0 * q1, axis=-1, keepdims=True)
    # q1 and -q1 are the same rotation: take the one on the shorter arc, and for ends
    # exactly half a turn apart (dot = 0) the one that turns about the positive axis
    q1 = np.where((dot < 0) | ((dot == 0) & (_half_turn_sign(q0, q1) < 0)), -q1, q1)
    dot = np.abs(dot)
    omega = np.arccos(np.clip(dot, -1.0, 1.0))
    sin_omega = np.sin(omega)
    near = sin_omega < _NEARLY_EQUAL
    safe = np.where(near, 1.0, sin_omega)
    # the great-circle formula, and the normalised lerp where the ends nearly agree
    arc = (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / safe
    line = (1 - t) * q0 + t * q1
    line = line / np.linalg.norm(line, axis=-1, keepdims=True)
    return np.where(near, line, arc)


def _half_turn_sign(q0, q1):
    """Sign (+-1, shape (..., 1)) of the first nonzero component of the vector part of
    ``conj(q0) q1``, the turn from `q0` to `q1`."""
    w0, v0 = q0[..., :1], q0[..., 1:]
    w1, v1 = q1[..., :1], q1[..., 1:]
    n = w0 * v1 - w1 * v0 - np.cross(v0, v1)
    first = np.take_along_axis(n, np.argmax(n != 0, axis=-1)[..., None], axis=-1)
    return np.where(first < 0, -1.0, 1.0)


def axis_angle_matrix(axis: npt.ArrayLike, angle: npt.ArrayLike) -> np.ndarray:
    """The rotation by `angle` (radians) about `axis`, counter-clockwise seen from its tip.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axes, of any nonzero length.
    angle : array_like, shape (...)
        Angles in radians; broadcasts against the batch shape of `axis`.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        Rotation matrices; ``R @ axis = axis``.

    Raises
    ------
    ValueError
        For a wrong shape, bad entries, a zero axis, or batch shapes that do not
        broadcast.

    Notes
    -----
    The quaternion of the turn is ``q = (cos(angle / 2), sin(angle / 2) n)`` with
    ``n`` the unit axis, and its matrix is :func:`quat_to_matrix`: Rodrigues' formula
    ``I + sin(angle) K + (1 - cos(angle)) K^2``, with ``K`` the cross-product matrix of
    ``n``. The axis is scaled by a power of two before it is normalised.

    Examples
    --------
    >>> np.round(axis_angle_matrix([0, 0, 2], np.pi / 2), 12) + 0.0     # about z
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> axis_angle_matrix([[1, 0, 0], [0, 1, 0]], [0.5, 1.0]).shape
    (2, 3, 3)
    """
    axis = as_float(axis, "axis")
    if axis.ndim < 1 or axis.shape[-1] != 3:
        raise ValueError(f"axis must have shape (..., 3), got shape {axis.shape}")
    angle = as_float(angle, "angle")
    batch_shape(axis=axis.shape[:-1], angle=angle.shape)
    n = _unit(axis, "axis", "vector")
    half = 0.5 * angle[..., None]
    n, half = np.broadcast_arrays(n, half)
    q = np.concatenate([np.cos(half[..., :1]), np.sin(half) * n], axis=-1)
    return _quat_to_matrix(q)

"""Skinning: every vertex of a skin blends the transforms of its bones by its weights.

A vertex ``p`` with weights ``w_1, ..., w_k`` (non-negative, summing to 1) over bones
with transforms ``M_1, ..., M_k`` goes to ``M(w) p``, where ``M(w)`` is a blend of the
bones' transforms. Three blends, side by side:

- :func:`skin_linear` (linear blend skinning): ``M(w) = sum_j w_j M_j``, the
  entry-by-entry lerp of :func:`polar2d.lerp` for every vertex. Between two rotations
  the blend shrinks: at an elbow bent by ``phi`` with weights 1/2, 1/2 its area is
  ``cos^2(phi / 2)``, which is zero at 180 degrees -- the collapsing elbow.
- :func:`skin_polar`: the polar idea of :func:`polar2d.interp_polar` -- blend the
  bones' rotation angles (the short way) and their translations, separately. Rigid,
  but the translation, and so the centre of the blended turn, depends on where the
  origin is.
- :func:`skin_dual`: dual complex numbers, the 2D form of dual-quaternion skinning:
  a weighted sum, normalised. Rigid, and independent of the origin.

:func:`blend_linear`, :func:`blend_polar` and :func:`blend_dual` give the blended
transforms themselves (one 3x3 matrix per vertex). The dual complex numbers and the
centre of a rigid turn are in :mod:`polar2d.rigid`; the lesson's two-bone arm (its
skin, weights and bones) in :mod:`polar2d.arm`.
"""

import numpy as np
import numpy.typing as npt

from ._validate import as_affine, as_float, batch_shape, check_tolerance
from .affine import _embed
from .rigid import (
    RIGID_ATOL,
    _dual_complex,
    _dual_complex_matrix,
    angle_of,
    check_rigid,
    index_text,
)
from .rotation import _wrap

__all__ = [
    "WEIGHT_ATOL",
    "blend_dual",
    "blend_linear",
    "blend_polar",
    "skin_dual",
    "skin_linear",
    "skin_polar",
]

#: How far each row of weights may sum from 1 (rounding in a sum of a few weights).
WEIGHT_ATOL = 1e-9
#: Why the polar and the dual blends refuse a bone that is not rigid.
_RIGID_ONLY = "{} blends rotations and translations only; skin_linear takes any affine transform"


# ---------------------------------------------------------------------------- checks
def _row(flat: int, shape: tuple[int, ...]) -> str:
    """The row of weights ``flat`` as ``3``, or with its batch index as ``[2, 3]``."""
    return str(flat) if len(shape) == 1 else index_text(flat, shape)


def _as_weights(weights: npt.ArrayLike) -> np.ndarray:
    """`weights` as ``(..., n, k)``: non-negative, every row summing to 1."""
    w = as_float(weights, "weights")
    if w.ndim < 2:
        raise ValueError(
            "weights must have shape (..., n, k), one row per vertex and one column "
            f"per bone, got shape {w.shape}"
        )
    negative = w < 0
    if negative.any():
        flat = int(np.argmax(negative))
        raise ValueError(
            f"weights must be non-negative: weights{index_text(flat, w.shape)} is "
            f"{float(w.flat[flat]):g}"
        )
    sums = w.sum(axis=-1)
    off = np.abs(sums - 1.0) > WEIGHT_ATOL
    if off.any():
        flat = int(np.argmax(off))
        raise ValueError(
            "weights must sum to 1 in every row (a vertex shares itself out among its "
            f"bones): row {_row(flat, sums.shape)} sums to {float(sums.flat[flat]):.6g}"
        )
    return w


def _as_bones(transforms: npt.ArrayLike, k: int) -> np.ndarray:
    """`transforms` as ``(..., k, 3, 3)`` affine matrices (2x2 ones get no translation)."""
    A = as_affine(transforms, "transforms")
    if A.ndim < 3:
        raise ValueError(
            "transforms must have shape (..., k, 3, 3), one transform per bone, "
            f"got shape {A.shape}"
        )
    if A.shape[-3] != k:
        raise ValueError(
            f"weights has {k} columns but transforms has {A.shape[-3]} "
            f"bone{'s' if A.shape[-3] != 1 else ''}: one column of weights per bone"
        )
    if A.shape[-1] == 2:
        A = _embed(A, np.zeros(2))
    return A


def _rig(weights, transforms):
    """Validated weights ``(..., n, k)``, bones ``(..., k, 3, 3)`` and the batch shape."""
    w = _as_weights(weights)
    A = _as_bones(transforms, w.shape[-1])
    batch = batch_shape(weights=w.shape[:-2], transforms=A.shape[:-3])
    return w, A, batch


def _as_points(points: npt.ArrayLike, M: np.ndarray) -> np.ndarray:
    """`points` as ``(..., n, 2)``, one per row of weights (the blended `M`)."""
    P = as_float(points, "points")
    if P.ndim < 2 or P.shape[-1] != 2:
        raise ValueError(f"points must have shape (..., n, 2), got shape {P.shape}")
    n = M.shape[-3]
    if P.shape[-2] != n:
        raise ValueError(
            f"weights has {n} rows but points has {P.shape[-2]}: one row of weights per point"
        )
    batch_shape(points=P.shape[:-2], **{"weights and transforms": M.shape[:-3]})
    return P


def _finite(x: np.ndarray, what: str) -> np.ndarray:
    if not np.isfinite(x).all():
        raise ValueError(f"the {what} overflow float64 (entries beyond 1.8e308)")
    return x


def _one_hot(w: np.ndarray, A: np.ndarray, blended: np.ndarray) -> np.ndarray:
    """`blended`, but exactly the bone's own transform where a vertex has one bone."""
    whole = (w == 1.0).any(axis=-1)  # (..., n)
    if not whole.any():
        return blended
    batch = blended.shape[:-3]
    bone = np.broadcast_to(np.argmax(w, axis=-1), batch + w.shape[-2:-1])
    own = np.take_along_axis(
        np.broadcast_to(A, batch + A.shape[-3:]), bone[..., None, None], axis=-3
    )
    return np.where(
        np.broadcast_to(whole, batch + whole.shape[-1:])[..., None, None], own, blended
    )


def _angles(A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(theta, delta)`` of rigid bones ``(..., k, 3, 3)``: each bone's angle, and its
    turn from the first bone (the pivot) the short way, in (-pi, pi]."""
    theta = angle_of(A)  # (..., k)
    delta = _wrap(theta - theta[..., :1])
    return theta, np.asarray(delta)


def _apply(M: np.ndarray, P: np.ndarray) -> np.ndarray:
    """Blended transforms ``(..., n, 3, 3)`` applied to points ``(..., n, 2)``."""
    with np.errstate(over="ignore", invalid="ignore"):
        out = (M[..., :2, :2] @ P[..., None])[..., 0] + M[..., :2, 2]
    return _finite(out, "skinned points")


# ---------------------------------------------------------------------------- blends
def blend_linear(weights: npt.ArrayLike, transforms: npt.ArrayLike) -> np.ndarray:
    """The transforms of linear blend skinning: ``M_i = sum_j w_ij M_j`` per vertex.

    Parameters
    ----------
    weights : array_like, shape (..., n, k)
        One row per vertex, one column per bone; non-negative, each row summing to 1.
    transforms : array_like, shape (..., k, 3, 3)
        The bones' homogeneous affine transforms (any affine map; ``(..., k, 2, 2)``
        linear ones are taken without translation). The batch shapes of `weights` and
        `transforms` broadcast.

    Returns
    -------
    ndarray, shape (..., n, 3, 3)
        One affine matrix per vertex. A vertex with all its weight on one bone gets
        that bone's transform exactly.

    Raises
    ------
    ValueError
        For bad shapes or entries, negative weights, a row of weights that does not
        sum to 1, or a number of bones that does not match the columns of weights.

    Notes
    -----
    For two bones, the identity and a rotation ``R(phi)`` about the joint, the blend
    at weights ``(1 - w, w)`` has the 2x2 part ``(1 - w) I + w R(phi)``, whose
    determinant is ``(1 - w)^2 + w^2 + 2 w (1 - w) cos(phi)``; at ``w = 1/2`` that is
    ``(1 + cos phi) / 2 = cos^2(phi / 2)``. See :func:`skin_linear`.

    Examples
    --------
    >>> from polar2d import elbow_bones
    >>> bones = elbow_bones(np.pi / 2)                   # an elbow bent by 90 degrees
    >>> M = blend_linear([[0.5, 0.5]], bones)[0]
    >>> float(np.linalg.det(M[:2, :2])).__round__(12)   # cos^2(45 degrees)
    0.5
    """
    w, A, batch = _rig(weights, transforms)
    k = w.shape[-1]
    with np.errstate(over="ignore", invalid="ignore"):
        # the lerp of lesson 1, once per vertex: weights times the bones' entries
        flat = w @ A[..., :2, :].reshape(A.shape[:-3] + (k, 6))
    flat = _finite(flat, "blended transforms")
    M = np.zeros(batch + w.shape[-2:-1] + (3, 3))
    M[..., :2, :] = flat.reshape(flat.shape[:-1] + (2, 3))
    M[..., 2, 2] = 1.0
    return _one_hot(w, A, M)


def blend_polar(
    weights: npt.ArrayLike,
    transforms: npt.ArrayLike,
    origin: npt.ArrayLike = (0.0, 0.0),
    atol: float = RIGID_ATOL,
) -> np.ndarray:
    """The transforms of polar skinning: angles and translations blended separately.

    Parameters
    ----------
    weights, transforms
        As :func:`blend_linear`, but every transform must be rigid (a rotation and a
        translation).
    origin : array_like, shape (2,)
        The point the angles are blended about: the translations are those of the
        bones written in coordinates centred there. The answer depends on it (see
        Notes); default the origin of the coordinates.
    atol : float
        How far ``R^T R`` of a bone may be from ``I`` (default :data:`RIGID_ATOL`).

    Returns
    -------
    ndarray, shape (..., n, 3, 3)
        Rigid transforms ``T(t_i) R(theta_i)``, one per vertex; a vertex with one bone
        gets that bone's transform exactly.

    Raises
    ------
    ValueError
        As :func:`blend_linear`, and for a transform that is not rigid.

    Notes
    -----
    Write each bone as ``M_j = T(t_j) R(theta_j)`` in coordinates centred at the
    origin ``o``. The blend is ``theta_i = theta_1 + sum_j w_ij wrap(theta_j -
    theta_1)`` -- each angle reached from the first bone's the short way, as
    :func:`polar2d.interp_rotation` does -- and ``t_i = sum_j w_ij t_j``: the
    translation and the rotation of :func:`polar2d.interp_polar`, blended apart.

    Both parts are right on their own, but together they depend on ``o``. Move the
    origin by ``g``: bone ``j``'s translation becomes ``t_j + (R_j - I) g``, and the
    blend's ``t_i + (sum_j w_ij R_j - I) g``, while the blend written in the new
    coordinates would need ``t_i + (R(theta_i) - I) g``. They differ by
    ``(R(theta_i) - sum_j w_ij R_j) g``, which is zero only when ``g = 0`` or the
    bones turn alike. For an elbow at ``c`` (bone 1 still, bone 2 turned by ``phi``
    about ``c``) blended about the shoulder ``o = 0``, the vertex with weights 1/2,
    1/2 turns by ``phi / 2`` about ``(c + R(phi / 2) c) / 2`` instead of about the
    elbow (:func:`centre_of_rotation`); about ``o = c`` the blend is right.

    Examples
    --------
    >>> from polar2d import elbow_bones
    >>> bones = elbow_bones(np.pi)                       # folded: 180 degrees at (1, 0)
    >>> M = blend_polar([[0.5, 0.5]], bones)[0]
    >>> M.round(12) + 0.0                                # a quarter turn, moved by (1, 0)
    array([[ 0., -1.,  1.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> (M @ [1, 0, 1]).round(12)[:2] + 0.0              # the elbow itself moves
    array([1., 1.])
    >>> M = blend_polar([[0.5, 0.5]], bones, origin=(1, 0))[0]
    >>> (M @ [1, 0, 1]).round(12)[:2] + 0.0              # about the elbow it stays put
    array([1., 0.])
    """
    w, A, batch = _rig(weights, transforms)
    atol = check_tolerance(atol, "atol")
    check_rigid(A, "transforms", _RIGID_ONLY.format("skin_polar"), atol)
    o = as_float(origin, "origin")
    if o.shape != (2,):
        raise ValueError(f"origin must be one point (x, y), got shape {o.shape}")
    theta, delta = _angles(A)
    # each bone's translation in coordinates centred at the origin: t_j + L_j o - o
    t = A[..., :2, 2] + (A[..., :2, :2] @ o) - o
    with np.errstate(over="ignore", invalid="ignore"):
        # the angle: from the first bone's, the short way; the translation linearly
        theta_i = theta[..., None, :1] + (w @ delta[..., :, None])
        t_i = _finite(w @ t, "blended translations")
    c, s = np.cos(theta_i[..., 0]), np.sin(theta_i[..., 0])
    R = np.stack([np.stack([c, -s], axis=-1), np.stack([s, c], axis=-1)], axis=-2)
    # back to the coordinates the bones are given in: T(o) [R, t_i] T(-o)
    t_i = t_i + o - (R @ o)
    return _one_hot(w, A, _embed(R, _finite(t_i, "blended translations")))


def blend_dual(
    weights: npt.ArrayLike, transforms: npt.ArrayLike, atol: float = RIGID_ATOL
) -> np.ndarray:
    """The transforms of dual complex (2D dual-quaternion) skinning.

    Parameters
    ----------
    weights, transforms, atol
        As :func:`blend_polar` (every transform rigid).

    Returns
    -------
    ndarray, shape (..., n, 3, 3)
        Rigid transforms, one per vertex; a vertex with one bone gets that bone's
        transform exactly.

    Raises
    ------
    ValueError
        As :func:`blend_polar`.

    Notes
    -----
    Each bone ``T(t) R(theta)`` becomes its dual complex number ``q = (c, s, d)``
    (:func:`dual_complex`): the unit complex number ``c + i s = exp(i theta / 2)`` and
    the dual part ``d = R(-theta / 2) t / 2``. ``q`` and ``-q`` are the same transform;
    each bone's sign is chosen so that its half angle is within a quarter turn of the
    first bone's, on the side :func:`polar2d.wrap_angle` picks: then the blend turns
    the short way, and a bone exactly half a turn from the first turns
    counter-clockwise from it, as :func:`polar2d.slerp` decides. The blend is the
    weighted sum ``b = sum_j w_ij q_j``, divided by the length of its complex part
    ``(c, s)`` (:func:`dual_complex_matrix`) [1]_ [2]_.

    Why the sum is never zero: with the signs chosen so, every complex part lies in
    the half-plane of the first bone's, the boundary included only on one side, so a
    sum with non-negative weights that add up to 1 cannot vanish.

    Why the blend is rigid: in 2D every ``(c, s, d)`` with ``c^2 + s^2 = 1`` is a
    rotation by ``2 atan2(s, c)`` and a translation ``2 R(theta / 2) d`` -- there is
    no second condition, as the 3D dual quaternion's ``q_r . q_d = 0`` -- so dividing
    by ``|(c, s)|`` always gives a rigid transform.

    Why it does not depend on the origin: moving the origin (or the whole rig) by a
    rigid ``G`` multiplies every ``q_j`` on both sides by ``G``'s unit dual complex
    number; that is linear in ``q_j``, so it commutes with the weighted sum, and it
    keeps the length of the complex part, so it commutes with the division.

    Where it turns: a rigid transform turns about ``x = J d / s`` (``J`` the quarter
    turn; :func:`centre_of_rotation`), so ``d = -s J x``. Bones that all turn about
    one point ``x`` have ``d_j = -s_j J x``; their sum is ``-(sum_j w_ij s_j) J x``,
    which turns about ``x`` too. An elbow blended so turns about the elbow, for every
    weight.

    This is what dual-quaternion skinning [1]_ does to the rig embedded in 3D with
    every rotation about z: the quaternion ``(c, 0, 0, s)`` with the dual part
    ``(0, d, 0)``.

    References
    ----------
    .. [1] L. Kavan, S. Collins, J. Zara and C. O'Sullivan, "Skinning with dual
       quaternions", Proc. ACM Symposium on Interactive 3D Graphics and Games (I3D),
       39-46, 2007; and "Geometric skinning with approximate dual quaternion
       blending", ACM Transactions on Graphics 27(4), 105, 2008.
    .. [2] G. Matsuda, S. Kaji and H. Ochiai, "Anti-commutative dual complex numbers
       and 2D rigid transformation", Mathematical Progress in Expressive Image
       Synthesis I, 131-138, Springer, 2014.

    Examples
    --------
    >>> from polar2d import centre_of_rotation, elbow_bones
    >>> bones = elbow_bones(np.pi)                       # folded: 180 degrees at (1, 0)
    >>> M = blend_dual([[0.5, 0.5]], bones)[0]
    >>> M.round(12) + 0.0                                # a quarter turn about (1, 0)
    array([[ 0., -1.,  1.],
           [ 1.,  0., -1.],
           [ 0.,  0.,  1.]])
    >>> centre_of_rotation(M).round(12) + 0.0
    array([1., 0.])
    """
    w, A, batch = _rig(weights, transforms)
    atol = check_tolerance(atol, "atol")
    check_rigid(A, "transforms", _RIGID_ONLY.format("skin_dual"), atol)
    theta, delta = _angles(A)
    q = _dual_complex(A, theta)  # (..., k, 4), the canonical sign c >= 0
    # the sign that puts each half angle within a quarter turn of the first bone's:
    # q is flipped where theta_1 + delta_j is theta_j -+ 2 pi
    flip = np.abs(theta[..., :1] + delta - theta) > np.pi
    q = np.where(flip[..., None], -q, q)
    with np.errstate(over="ignore", invalid="ignore"):
        b = _finite(w @ q, "blended dual complex numbers")  # the weighted sum
    return _one_hot(w, A, _dual_complex_matrix(b, "the blend"))


# ---------------------------------------------------------------------------- skins
def skin_linear(
    points: npt.ArrayLike, weights: npt.ArrayLike, transforms: npt.ArrayLike
) -> np.ndarray:
    """Linear blend skinning: each point moved by ``sum_j w_ij M_j``.

    Parameters
    ----------
    points : array_like, shape (..., n, 2)
        The skin in its rest pose, one point per row.
    weights : array_like, shape (..., n, k)
        One row per point, one column per bone; non-negative, each row summing to 1.
    transforms : array_like, shape (..., k, 3, 3)
        The bones' homogeneous affine transforms (from the rest pose to the pose);
        any affine map. The batch shapes of the three arguments broadcast: a
        ``(m, k, 3, 3)`` stack of poses gives ``(m, n, 2)``, a whole animation.

    Returns
    -------
    ndarray, shape (..., n, 2)
        The skinned points. A point with all its weight on one bone moves exactly as
        that bone does.

    Raises
    ------
    ValueError
        For bad shapes or entries, negative weights, a row of weights that does not
        sum to 1, mismatched numbers of points, rows, columns and bones, or a result
        beyond the float64 range.

    Notes
    -----
    This is the lerp of :func:`polar2d.lerp`, with the weights in the place of
    ``(1 - t, t)``, and it goes wrong the same way: between two rotations the blended
    matrix is a rotation times a shrink. At an elbow bent by ``phi``, a vertex with
    weights 1/2, 1/2 is moved by ``(I + R(phi)) / 2`` about the joint, of determinant
    ``cos^2(phi / 2)``: at 180 degrees it is the zero matrix, and the skin around the
    joint collapses onto it [1]_.

    References
    ----------
    .. [1] J. P. Lewis, M. Cordner and N. Fong, "Pose space deformation", SIGGRAPH
       2000 (the collapsing elbow and the candy wrapper of linear blend skinning).

    Examples
    --------
    >>> from polar2d import elbow_bones
    >>> points = [[0.5, 0.0], [1.0, 0.0], [1.5, 0.0]]      # upper arm, elbow, forearm
    >>> weights = [[1, 0], [0.5, 0.5], [0, 1]]
    >>> skin_linear(points, weights, elbow_bones(np.pi / 2)).round(12) + 0.0
    array([[0.5, 0. ],
           [1. , 0. ],
           [1. , 0.5]])
    >>> skin_linear(points, weights, elbow_bones(np.linspace(0, np.pi, 5))).shape
    (5, 3, 2)
    """
    M = blend_linear(weights, transforms)
    return _apply(M, _as_points(points, M))


def skin_polar(
    points: npt.ArrayLike,
    weights: npt.ArrayLike,
    transforms: npt.ArrayLike,
    origin: npt.ArrayLike = (0.0, 0.0),
    atol: float = RIGID_ATOL,
) -> np.ndarray:
    """Polar skinning: each point moved by its bones' angles and translations, blended apart.

    Parameters
    ----------
    points, weights, transforms
        As :func:`skin_linear`, but every transform must be rigid.
    origin, atol
        As :func:`blend_polar`: the point the angles are blended about, and how far
        a bone may be from rigid.

    Returns
    -------
    ndarray, shape (..., n, 2)
        The skinned points.

    Raises
    ------
    ValueError
        As :func:`skin_linear`, and for a transform that is not rigid.

    Notes
    -----
    Every vertex moves rigidly (:func:`blend_polar`), so nothing collapses; but the
    blend depends on the origin, and blended about the shoulder the elbow itself
    swings away from where both bones keep it.

    Examples
    --------
    >>> from polar2d import elbow_bones
    >>> points = [[0.5, 0.0], [1.0, 0.0], [1.5, 0.0]]
    >>> weights = [[1, 0], [0.5, 0.5], [0, 1]]
    >>> skin_polar(points, weights, elbow_bones(np.pi / 2)).round(3) + 0.0
    array([[0.5  , 0.   ],
           [1.207, 0.207],
           [1.   , 0.5  ]])
    """
    M = blend_polar(weights, transforms, origin, atol)
    return _apply(M, _as_points(points, M))


def skin_dual(
    points: npt.ArrayLike,
    weights: npt.ArrayLike,
    transforms: npt.ArrayLike,
    atol: float = RIGID_ATOL,
) -> np.ndarray:
    """Dual complex skinning (2D dual-quaternion skinning): rigid, and origin-free.

    Parameters
    ----------
    points, weights, transforms
        As :func:`skin_linear`, but every transform must be rigid.
    atol : float
        As :func:`blend_dual`.

    Returns
    -------
    ndarray, shape (..., n, 2)
        The skinned points. Moving the whole rig (the points and the bones, by one
        rigid map) moves them by that map and changes nothing else.

    Raises
    ------
    ValueError
        As :func:`skin_linear`, and for a transform that is not rigid.

    Notes
    -----
    See :func:`blend_dual`: the bones' dual complex numbers are summed with the
    weights and normalised; every vertex moves rigidly, about the point its bones turn
    about.

    Examples
    --------
    >>> from polar2d import elbow_bones
    >>> points = [[0.5, 0.0], [1.0, 0.0], [1.5, 0.0]]
    >>> weights = [[1, 0], [0.5, 0.5], [0, 1]]
    >>> skin_dual(points, weights, elbow_bones(np.pi / 2)).round(12) + 0.0
    array([[0.5, 0. ],
           [1. , 0. ],
           [1. , 0.5]])
    """
    M = blend_dual(weights, transforms, atol)
    return _apply(M, _as_points(points, M))

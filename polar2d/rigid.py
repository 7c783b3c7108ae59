"""Rigid transforms of the plane: telling one, its dual complex number, its centre.

A rigid transform ``T(t) R(theta)`` turns by ``theta`` and moves by ``t``; as a 3x3
homogeneous matrix its 2x2 part is a rotation. Its dual complex number
``(c, s, dx, dy)`` holds half its angle and its translation (:func:`dual_complex`):
the 2D form of a unit dual quaternion, which a skin blends (:mod:`polar2d.skinning`).
Every rigid transform that turns, turns about one point (:func:`centre_of_rotation`).
"""

import numpy as np
import numpy.typing as npt

from ._validate import as_affine, as_float, check_tolerance
from .affine import _embed
from .rotation import _angle

__all__ = [
    "RIGID_ATOL",
    "centre_of_rotation",
    "check_rigid",
    "dual_complex",
    "dual_complex_matrix",
]

#: How far ``R^T R`` of a 2x2 part may be from ``I`` for the transform to count as
#: rigid (as :func:`polar2d.quat_from_matrix` allows its rotations).
RIGID_ATOL = 1e-6


def index_text(flat: int, shape: tuple[int, ...]) -> str:
    """``"[2, 1]"``: the index of entry ``flat`` of an array of ``shape``.

    >>> index_text(5, (2, 3)), index_text(1, (4,))
    ('[1, 2]', '[1]')
    """
    return "[" + ", ".join(str(int(i)) for i in np.unravel_index(flat, shape)) + "]"


def check_rigid(A: np.ndarray, name: str, why: str, atol: float = RIGID_ATOL) -> None:
    """Refuse validated ``(..., 3, 3)`` `A` unless every 2x2 part is a rotation.

    The message names the first bad one (``name[1]``) and ends with `why` only rigid
    ones will do.

    Examples
    --------
    >>> check_rigid(np.stack([np.eye(3), np.diag([2.0, 1, 1])]), "A", "no stretch, please")
    Traceback (most recent call last):
    ...
    ValueError: A[1] is not rigid (R^T R differs from I by 3): no stretch, please
    """
    L = A[..., :2, :2]
    with np.errstate(all="ignore"):  # huge entries overflow in L^T L: not rigid either
        gap = np.abs(np.swapaxes(L, -1, -2) @ L - np.eye(2)).max(axis=(-2, -1))
        det = L[..., 0, 0] * L[..., 1, 1] - L[..., 0, 1] * L[..., 1, 0]
    gap, det = np.atleast_1d(gap), np.atleast_1d(det)
    shape = gap.shape if A.ndim > 2 else ()
    bad = ~(gap <= atol)
    if bad.any():
        flat = int(np.argmax(bad))
        where = index_text(flat, shape) if shape else ""
        raise ValueError(
            f"{name}{where} is not rigid (R^T R differs from I by "
            f"{float(gap.flat[flat]):.3g}): {why}"
        )
    flip = det < 0
    if flip.any():
        where = index_text(int(np.argmax(flip)), shape) if shape else ""
        raise ValueError(f"{name}{where} is a reflection (det -1), not a rotation: {why}")


def angle_of(A: np.ndarray) -> np.ndarray:
    """The angle in (-pi, pi] of rigid ``(..., 3, 3)`` (or 2x2) `A`: of its first column
    (:func:`polar2d.rotation.angle` of its linear part)."""
    return _angle(A[..., :2, :2])


def _dual_complex(A: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """``(c, s, dx, dy)`` of rigid ``(..., 3, 3)`` A with angles `theta` in (-pi, pi]."""
    c, s = np.cos(0.5 * theta), np.sin(0.5 * theta)
    tx, ty = A[..., 0, 2], A[..., 1, 2]
    # the dual part d = R(-theta / 2) t / 2
    return np.stack([c, s, 0.5 * (c * tx + s * ty), 0.5 * (c * ty - s * tx)], axis=-1)


def _dual_complex_matrix(q: np.ndarray, what: str) -> np.ndarray:
    """The rigid transforms of dual complex numbers ``(..., 4)``, normalised first."""
    norm = np.hypot(q[..., 0], q[..., 1])
    if np.any(norm == 0):
        raise ValueError(f"{what} has a zero complex part (c, s): it is no rigid transform")
    c, s = q[..., 0] / norm, q[..., 1] / norm
    dx, dy = q[..., 2] / norm, q[..., 3] / norm
    # the rotation by twice the half angle; the translation t = 2 R(theta / 2) d
    C, S = c * c - s * s, 2.0 * c * s
    R = np.stack([np.stack([C, -S], axis=-1), np.stack([S, C], axis=-1)], axis=-2)
    with np.errstate(over="ignore", invalid="ignore"):
        t = 2.0 * np.stack([c * dx - s * dy, s * dx + c * dy], axis=-1)
    if not np.isfinite(t).all():
        raise ValueError(f"the translations of {what} overflow float64 (beyond 1.8e308)")
    return _embed(R, t)


def _as_rigid(A: npt.ArrayLike, atol: float) -> np.ndarray:
    A = as_affine(A, "A")
    if A.shape[-1] != 3:
        raise ValueError(f"A must have shape (..., 3, 3), got shape {A.shape}")
    why = "only a rotation and a translation has a dual complex number"
    check_rigid(A, "A", why, check_tolerance(atol, "atol"))
    return A


def dual_complex(A: npt.ArrayLike, atol: float = RIGID_ATOL) -> np.ndarray:
    """The dual complex number of a rigid transform: half its angle, and its translation.

    Parameters
    ----------
    A : array_like, shape (..., 3, 3)
        Rigid transforms ``T(t) R(theta)``.
    atol : float
        How far ``R^T R`` may be from ``I`` (default :data:`RIGID_ATOL`).

    Returns
    -------
    q : ndarray, shape (..., 4)
        ``(c, s, dx, dy)``: the unit complex number ``c + i s = exp(i theta / 2)``
        with ``theta`` in (-pi, pi], so ``c >= 0``; and the dual part
        ``(dx, dy) = R(-theta / 2) t / 2``. ``-q`` is the same transform.

    Raises
    ------
    ValueError
        For a wrong shape or bad entries, or a transform that is not rigid.

    Notes
    -----
    Embedded in 3D with the rotation about z, ``T(t) R(theta)`` is the unit dual
    quaternion ``q_r + eps q_d`` with ``q_r = (c, 0, 0, s)`` and
    ``q_d = t q_r / 2`` for the pure quaternion ``t = (0, tx, ty, 0)``; multiplied
    out, ``q_d = (0, dx, dy, 0)`` with the ``(dx, dy)`` above. Four of the eight
    numbers are zero; the four left are the dual complex number of [1]_ (a planar
    dual quaternion).

    References
    ----------
    .. [1] G. Matsuda, S. Kaji and H. Ochiai, "Anti-commutative dual complex numbers
       and 2D rigid transformation", Mathematical Progress in Expressive Image
       Synthesis I, 131-138, Springer, 2014.

    Examples
    --------
    >>> A = [[0, -1, 2], [1, 0, 0], [0, 0, 1]]           # a quarter turn, moved by (2, 0)
    >>> dual_complex(A).round(6)
    array([ 0.707107,  0.707107,  0.707107, -0.707107])
    >>> dual_complex_matrix(dual_complex(A)).round(12) + 0.0
    array([[ 0., -1.,  2.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    A = _as_rigid(A, atol)
    return _dual_complex(A, angle_of(A))


def dual_complex_matrix(q: npt.ArrayLike) -> np.ndarray:
    """The rigid transform of a dual complex number (normalised first).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        ``(c, s, dx, dy)`` as :func:`dual_complex` gives; any with ``(c, s) != 0``:
        all four are divided by ``|(c, s)|``, as :func:`polar2d.blend_dual` does.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The rotation by ``2 atan2(s, c)`` followed by the translation
        ``2 R(theta / 2) d``; ``q`` and ``-q`` give the same matrix.

    Raises
    ------
    ValueError
        For a wrong shape or bad entries, or a zero complex part.

    Examples
    --------
    >>> dual_complex_matrix([2, 0, 1, 0]) + 0.0          # scaled: (1, 0, 0.5, 0)
    array([[1., 0., 1.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    q = as_float(q, "q")
    if q.ndim < 1 or q.shape[-1] != 4:
        raise ValueError(f"q must have shape (..., 4) (c, s, dx, dy), got shape {q.shape}")
    return _dual_complex_matrix(q, "q")


def centre_of_rotation(A: npt.ArrayLike, atol: float = RIGID_ATOL) -> np.ndarray:
    """The point a rigid transform turns about: its one fixed point.

    Parameters
    ----------
    A : array_like, shape (..., 3, 3)
        Rigid transforms that turn (a pure translation has no centre).
    atol : float
        How far ``R^T R`` may be from ``I`` (default :data:`RIGID_ATOL`).

    Returns
    -------
    ndarray, shape (..., 2)
        ``x`` with ``A x = x``.

    Raises
    ------
    ValueError
        For a wrong shape or bad entries, a transform that is not rigid, or one that
        does not turn.

    Notes
    -----
    With the dual complex number ``(c, s, d)`` of `A` (:func:`dual_complex`),
    ``x = J d / s`` with ``J`` the quarter turn: ``I - R(theta)`` is
    ``2 s (-J) R(theta / 2)``, and ``t = 2 R(theta / 2) d``, so ``(I - R) x = t``
    gives ``x = J d / s``. A tiny turn has a far centre; no turn, none.

    Examples
    --------
    >>> A = [[0, -1, 1], [1, 0, -1], [0, 0, 1]]          # a quarter turn about (1, 0)
    >>> centre_of_rotation(A).round(12) + 0.0
    array([1., 0.])
    """
    q = dual_complex(A, atol)
    s = q[..., 1]
    if np.any(s == 0):
        raise ValueError("A does not turn (a pure translation): it has no centre of rotation")
    with np.errstate(over="ignore", invalid="ignore"):
        x = np.stack([-q[..., 3], q[..., 2]], axis=-1) / s[..., None]
    if not np.isfinite(x).all():
        raise ValueError("A turns so little that its centre of rotation is beyond 1.8e308")
    return x

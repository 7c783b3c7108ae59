"""The two-bone arm of the skinning lesson: its skin, its weights, its bones, its measures.

The arm lies along the x axis from the shoulder at the origin to the hand at
``(length, 0)``, with the elbow halfway. Its skin is a strip of vertices in rows
(:func:`arm_strip`); each vertex belongs to the upper arm, the forearm or a blend of
the two by its distance from the elbow (:func:`falloff_weights`); the forearm turns
about the elbow (:func:`elbow_bones`). What the lesson measures on a posed strip: the
area of a piece of it (:func:`strip_area`) and the length of its centreline
(:func:`polyline_length`).
"""

import numpy as np
import numpy.typing as npt

from ._validate import as_float, check_tolerance
from .affine import _embed

__all__ = ["arm_strip", "elbow_bones", "falloff_weights", "polyline_length", "strip_area"]


def arm_strip(
    length: float = 2.0, thickness: float = 0.4, columns: int = 81, rows: int = 5
) -> np.ndarray:
    """The arm's skin at rest: a strip of vertices, rows along the arm.

    Parameters
    ----------
    length, thickness : float
        The arm runs from ``x = 0`` to ``x = length`` and from ``y = -thickness / 2``
        to ``y = thickness / 2``; both positive.
    columns : int
        Vertices along the arm (odd, at least 3, so that one column is at the elbow,
        ``x = length / 2``).
    rows : int
        Vertices across it (odd, at least 3: the middle row is the centreline).

    Returns
    -------
    ndarray, shape (rows, columns, 2)
        ``P[i, j]`` is the vertex of row ``i`` (from the bottom edge) and column ``j``
        (from the shoulder).

    Examples
    --------
    >>> P = arm_strip(columns=5, rows=3)
    >>> P.shape, P[1, :, 0]                              # the centreline's x
    ((3, 5, 2), array([0. , 0.5, 1. , 1.5, 2. ]))
    >>> P[:, 2, 1]                                       # across the elbow
    array([-0.2,  0. ,  0.2])
    """
    length, thickness = check_tolerance(length, "length"), check_tolerance(thickness, "thickness")
    if length == 0 or thickness == 0:
        raise ValueError("length and thickness must be positive")
    for value, name in ((columns, "columns"), (rows, "rows")):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise ValueError(f"{name} must be an odd integer >= 3, got {value!r}")
        if value < 3 or value % 2 == 0:
            raise ValueError(f"{name} must be an odd integer >= 3, got {value}")
    x = np.linspace(0.0, length, columns)
    y = np.linspace(-0.5 * thickness, 0.5 * thickness, rows)
    X, Y = np.meshgrid(x, y)
    return np.stack([X, Y], axis=-1)


def falloff_weights(x: npt.ArrayLike, joint: float = 1.0, width: float = 0.5) -> np.ndarray:
    """Weights of a two-bone arm that fall off across the joint over `width`.

    Parameters
    ----------
    x : array_like, shape (...)
        Positions along the arm (the first bone before `joint`, the second after).
    joint : float
        Where the joint is along the arm.
    width : float
        How wide the falloff is: the weights blend in ``[joint - width / 2,
        joint + width / 2]``; 0 is a hard step (1/2, 1/2 at the joint itself).

    Returns
    -------
    ndarray, shape (..., 2)
        ``(1 - u, u)`` with ``u = 3 v^2 - 2 v^3`` (smoothstep) of
        ``v = (x - joint) / width + 1/2`` clipped to [0, 1]: exactly 0 and 1 outside
        the falloff, 1/2 at the joint, and smooth at both ends.

    Examples
    --------
    >>> falloff_weights([0.0, 0.9, 1.0, 1.1, 2.0], joint=1.0, width=0.4).round(5)
    array([[1.     , 0.     ],
           [0.84375, 0.15625],
           [0.5    , 0.5    ],
           [0.15625, 0.84375],
           [0.     , 1.     ]])
    """
    x = as_float(x, "x")
    joint = float(as_float(joint, "joint"))
    width = check_tolerance(width, "width")
    if width == 0:
        u = np.where(x > joint, 1.0, np.where(x < joint, 0.0, 0.5))
    else:
        with np.errstate(over="ignore"):  # a tiny width: a step, as it should be
            v = np.clip((x - joint) / width + 0.5, 0.0, 1.0)
        u = v * v * (3.0 - 2.0 * v)
    return np.stack([1.0 - u, u], axis=-1)


def elbow_bones(phi: npt.ArrayLike, joint: npt.ArrayLike = (1.0, 0.0)) -> np.ndarray:
    """The two bones of an arm bent at `joint` by `phi`: the upper arm still.

    Parameters
    ----------
    phi : array_like, shape (...)
        The bend in radians, counter-clockwise.
    joint : array_like, shape (2,)
        Where the elbow is (the shoulder is the origin).

    Returns
    -------
    ndarray, shape (..., 2, 3, 3)
        The identity (the upper arm) and the rotation by `phi` about `joint` (the
        forearm), ``T(c) R(phi) T(-c)``.

    Examples
    --------
    >>> elbow_bones(np.pi / 2)[1].round(12) + 0.0
    array([[ 0., -1.,  1.],
           [ 1.,  0., -1.],
           [ 0.,  0.,  1.]])
    >>> elbow_bones([0.0, 1.0, 2.0]).shape
    (3, 2, 3, 3)
    """
    phi = as_float(phi, "phi")
    c = as_float(joint, "joint")
    if c.shape != (2,):
        raise ValueError(f"joint must be one point (x, y), got shape {c.shape}")
    cs, sn = np.cos(phi), np.sin(phi)
    R = np.stack([np.stack([cs, -sn], axis=-1), np.stack([sn, cs], axis=-1)], axis=-2)
    forearm = _embed(R, c - R @ c)
    upper = np.broadcast_to(np.eye(3), forearm.shape)
    return np.stack([upper, forearm], axis=-3)


def strip_area(P: npt.ArrayLike) -> np.ndarray:
    """Signed area of strips of vertices: of the outline round their edge rows.

    Parameters
    ----------
    P : array_like, shape (..., rows, columns, 2)
        Strips as :func:`arm_strip` gives them (or a posed one, or some of its
        columns).

    Returns
    -------
    ndarray, shape (...)
        The shoelace area of the closed outline: along the bottom row, back along the
        top one. Counter-clockwise (as at rest) is positive; a fold that turns a part
        over counts that part negative.

    Examples
    --------
    >>> float(strip_area(arm_strip(length=2.0, thickness=0.4)))
    0.8
    """
    P = as_float(P, "P")
    if P.ndim < 3 or P.shape[-1] != 2 or P.shape[-2] < 2 or P.shape[-3] < 2:
        raise ValueError(f"P must have shape (..., rows, columns, 2), got shape {P.shape}")
    ring = np.concatenate([P[..., 0, :, :], P[..., -1, ::-1, :]], axis=-2)
    x, y = ring[..., 0], ring[..., 1]
    return 0.5 * np.sum(x * np.roll(y, -1, axis=-1) - np.roll(x, -1, axis=-1) * y, axis=-1)


def polyline_length(P: npt.ArrayLike) -> np.ndarray:
    """Length of polylines: the sum of the lengths of their segments.

    Parameters
    ----------
    P : array_like, shape (..., m, 2)
        ``m >= 1`` points each, in order.

    Returns
    -------
    ndarray, shape (...)

    Examples
    --------
    >>> float(polyline_length([[0, 0], [3, 0], [3, 4]]))
    7.0
    """
    P = as_float(P, "P")
    if P.ndim < 2 or P.shape[-1] != 2 or P.shape[-2] < 1:
        raise ValueError(f"P must have shape (..., m, 2), got shape {P.shape}")
    d = np.diff(P, axis=-2)
    return np.hypot(d[..., 0], d[..., 1]).sum(axis=-1)

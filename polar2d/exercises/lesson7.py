"""Self-checks for lesson 7 (the same story in 3D), with feedback.

Each checker reads what a student typed in place of a placeholder such as
``my_det = ...`` and returns a :class:`~polar2d.exercises.Feedback`: right, not
answered yet, or what kind of mistake it looks like -- never the expected value.
A checker never raises on what a student types. The expected answers are computed
here with plain numpy from the lesson's formulas (no :mod:`polar2d` math), so a
checker doubles as a second implementation. Numpy only.

Examples
--------
>>> check_halfway_det_3d(...)
… Not answered yet: replace the ... in `my_det = ...` with a number, then run the cell again.
>>> check_halfway_det_3d(1.0).ok
False
"""

import math
from typing import Any

import numpy as np
import numpy.typing as npt

from ..quaternion import axis_angle_matrix
from ._feedback import Feedback, close, read_array, read_number

__all__ = ["check_halfway_det_3d", "check_quaternion", "check_degrees_of_freedom"]

#: Self-check 3 of lesson 7: the quarter turn about the axis (2, 1, 2).
QUIZ_ANGLE, QUIZ_AXIS = 90.0, (2.0, 1.0, 2.0)


# reading what a student typed is shared with the other lessons (._feedback)


# ---------------------------------------------------------------------------
# the checks
# ---------------------------------------------------------------------------


def check_halfway_det_3d(
    my_det: Any, angle_deg: float = 90.0, axis: npt.ArrayLike = (1.0, 0.0, 0.0)
) -> Feedback:
    """det of the naive blend halfway between ``I`` and a turn by `angle_deg`.

    Examples
    --------
    >>> check_halfway_det_3d(1.0).message.startswith("1 is what the polar")
    True
    """
    v, bad = read_number(my_det, "my_det = ...")
    if bad is not None:
        return bad
    v = float(v)
    expected = float(
        np.linalg.det(0.5 * np.eye(3) + 0.5 * axis_angle_matrix(axis, math.radians(angle_deg)))
    )
    c = math.cos(math.radians(angle_deg) / 2)  # the shrink of lengths across the axis
    if close(v, expected, 5e-3):
        return Feedback(
            True,
            "along the axis nothing shrinks; across it both directions shrink by "
            "cos(φ/2), so the volume scales by cos²(φ/2).",
        )
    if close(v, 1.0, 5e-3):
        return Feedback(
            False,
            "1 is what the polar blend keeps. The naive blend (I + R) / 2 is not a "
            "rotation: compute its determinant with np.linalg.det.",
        )
    if close(v, c, 5e-3):
        return Feedback(
            False,
            "That is how much lengths across the axis shrink. A volume has three "
            "directions: how much does each one shrink?",
        )
    if close(v, c**3, 5e-3):
        return Feedback(
            False,
            "Close in spirit, but a vector along the rotation axis is not moved by R "
            "at all, so that direction does not shrink.",
        )
    if close(v, 0.25, 5e-3):
        return Feedback(
            False,
            f"0.25 is the answer for 120°. This question is about a turn of {angle_deg:g}°.",
        )
    if v < 0 or v > 1:
        return Feedback(
            False,
            "The naive blend of two rotations neither flips nor grows the F: its det "
            "is between 0 and 1.",
        )
    return Feedback(
        False,
        "Build R for the turn, then take np.linalg.det(0.5 * np.eye(3) + 0.5 * R).",
    )


def _quat(angle_rad: float, direction: npt.ArrayLike) -> np.ndarray:
    """The quaternion (cos(angle/2), sin(angle/2) direction), w first."""
    h = angle_rad / 2
    return np.r_[math.cos(h), math.sin(h) * np.asarray(direction, dtype=float)]


def quaternion_mistakes(
    angle_deg: float = QUIZ_ANGLE,
    axis: npt.ArrayLike = QUIZ_AXIS,
) -> list[tuple[str, np.ndarray]]:
    """The classic wrong quaternions for the turn by `angle_deg` about `axis`.

    Returns ``[(name, q), ...]``: the full angle in place of the half, the conjugate
    (the turn the other way), scalar-last order, degrees fed to cos and sin as
    radians, the axis not normalised, and that quaternion normalised afterwards.
    For the lesson's question they are six different quaternions (up to sign), none
    of them the answer.
    """
    n = np.asarray(axis, dtype=float)
    u = n / np.linalg.norm(n)
    phi = math.radians(angle_deg)
    q = _quat(phi, u)
    raw = _quat(phi, n)
    return [
        ("full angle", _quat(2 * phi, u)),
        ("conjugate", np.r_[q[0], -q[1:]]),
        ("scalar-last", np.r_[q[1:], q[0]]),
        ("degrees", _quat(float(angle_deg), u)),
        ("axis not normalised", raw),
        ("normalised too late", raw / np.linalg.norm(raw)),
    ]


_QUATERNION_HINTS = {
    "full angle": "That uses the full angle φ. A quaternion holds half of it: "
    "(cos(φ/2), sin(φ/2) n), because q appears twice in q v q̄.",
    "conjugate": "That is the conjugate q̄: the same axis, turned the other way. "
    "The vector part is +sin(φ/2) n.",
    "scalar-last": "Those are the right numbers in scalar-last order (x, y, z, w). This "
    "package, and the question, write w first: (w, x, y, z).",
    "degrees": "That looks like the angle in degrees fed to np.cos and np.sin, which "
    "take radians: convert with np.radians first.",
    "axis not normalised": "The axis must be a unit vector before it is multiplied by "
    "sin(φ/2): divide it by its length. A rotation is a unit quaternion; yours has "
    "length {norm:.3f}.",
    "normalised too late": "That has length 1, but the axis was not normalised before "
    "sin(φ/2) multiplied it, so w is wrong: normalise n first, then build q.",
}


def check_quaternion(
    my_q: Any,
    angle_deg: float = QUIZ_ANGLE,
    axis: npt.ArrayLike = QUIZ_AXIS,
) -> Feedback:
    """The unit quaternion ``(w, x, y, z)`` of the turn by `angle_deg` about `axis`.

    ``q`` and ``-q`` are both right: they are the same rotation; a list, an array, a
    column and numbers typed as text are all read. The mistakes of
    :func:`quaternion_mistakes` each get their own message.

    Examples
    --------
    >>> q = [np.cos(np.pi / 4), *(np.sin(np.pi / 4) * np.array([2, 1, 2]) / 3)]
    >>> check_quaternion(q).ok, check_quaternion(-np.array(q)).ok
    (True, True)
    >>> check_quaternion([0.5, 0.5, 0.5, 0.5], 120, (1, 1, 1)).ok
    True
    """
    q, bad = read_array(my_q, (4,), "my_q = ...", "four numbers (w, x, y, z)")
    if bad is not None:
        return bad
    n = np.asarray(axis, dtype=float)
    expected = _quat(math.radians(angle_deg), n / np.linalg.norm(n))

    def same(a, b):
        return np.allclose(a, b, atol=5e-3) or np.allclose(a, -b, atol=5e-3)

    if same(q, expected):
        sign = " (−q is the same rotation as q, so either sign is right)" if q[0] < 0 else ""
        return Feedback(True, f"w = cos(φ/2) and (x, y, z) = sin(φ/2) n{sign}.")
    for name, wrong in quaternion_mistakes(angle_deg, axis):
        if same(q, wrong):
            return Feedback(False, _QUATERNION_HINTS[name].format(norm=np.linalg.norm(q)))
    if np.allclose(q, expected, atol=0.05) or np.allclose(q, -expected, atol=0.05):
        return Feedback(
            False,
            "Close. Every component is near the answer, but some are off by more than the "
            "check's ±0.005. Keep 3 decimals, or compute q in a cell.",
        )
    if not close(float(np.linalg.norm(q)), 1.0, 5e-3):
        return Feedback(
            False,
            f"A rotation is a unit quaternion; yours has length {np.linalg.norm(q):.3f}.",
        )
    return Feedback(
        False,
        "Normalise the axis to n, then q = (cos(φ/2), sin(φ/2) n) with φ in radians.",
    )


def check_degrees_of_freedom(my_dof_R: Any, my_dof_S: Any) -> Feedback:
    """How many numbers a 3x3 rotation and a 3x3 symmetric matrix each need.

    Examples
    --------
    >>> check_degrees_of_freedom(3, 3).ok
    False
    """
    placeholder = "my_dof_R, my_dof_S = ..., ..."
    r, bad = read_number(my_dof_R, placeholder)
    if bad is not None:
        return bad
    s, bad = read_number(my_dof_S, placeholder)
    if bad is not None:
        return bad
    r, s = float(r), float(s)
    n = 3
    dof_R, dof_S = n * (n - 1) // 2, n * (n + 1) // 2
    if r == dof_R and s == dof_S:
        return Feedback(
            True,
            "3 + 6 = 9, every entry of a 3x3 matrix: the polar form loses nothing, "
            "unlike rotation times an axis-aligned scale (3 + 3).",
        )
    if (r, s) == (dof_S, dof_R):
        return Feedback(
            False,
            "Right numbers, but swapped: your count for R is the count of S. Which of the "
            "two is fixed by its entries on and above the diagonal, and which by an axis "
            "and an angle?",
        )
    if (r, s) == (1, 3):
        return Feedback(
            False,
            "Those are the 2D counts: a 2x2 rotation has one angle and a 2x2 symmetric "
            "matrix three numbers. In 3D, count again: S has six entries on and above "
            "the diagonal, and R what is left of the nine.",
        )
    if r == 4:
        return Feedback(
            False,
            "A unit quaternion has 4 numbers but 1 constraint (length 1): a rotation needs "
            "3, an axis direction (2) and an angle (1).",
        )
    if r + s != n * n and s == dof_S:
        return Feedback(False, "S is right. R and S together must account for all 9 entries.")
    if s == 3:
        return Feedback(
            False,
            "3 would be an axis-aligned scale (a diagonal). A symmetric S also chooses "
            "its own three perpendicular axes: count the entries on and above the diagonal.",
        )
    if r == 9:
        return Feedback(
            False,
            "A rotation is fixed by an axis (2 numbers: a direction) and an angle (1), "
            "or by a unit quaternion (4 numbers, 1 constraint).",
        )
    if r + s != n * n:
        return Feedback(False, f"Those add up to {r + s:g}; a 3x3 matrix has 9 entries.")
    return Feedback(
        False,
        "For S count the entries on and above the diagonal; R gets what is left.",
    )

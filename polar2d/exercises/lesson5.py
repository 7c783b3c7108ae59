"""Self-checks of lesson 5: edge cases and beyond 2D."""

import math
from typing import Any

import numpy as np

from ._feedback import Feedback, angle_close, half_unit, read_array, read_number, rounded_text

__all__ = ["check_negative_eigenvalues", "check_degenerate_matrix", "check_shortest_arc"]


def check_negative_eigenvalues(my_count: Any) -> Feedback:
    """Lesson 5: how many negative eigenvalues S has in the rotation form when det M < 0.

    Examples
    --------
    >>> check_negative_eigenvalues(2).ok
    False
    """
    v, bad = read_number(my_count, "my_count = ...")
    if bad is not None:
        return bad
    if v != int(v) or not 0 <= v <= 2:
        return Feedback(False, "A 2x2 S has two eigenvalues: answer 0, 1 or 2.")
    v = int(v)
    if v == 1:
        return Feedback(
            True,
            "det M = det R · det S = det S, and det S is the product of the two "
            "eigenvalues, so exactly one of them is negative.",
        )
    if v == 2:
        return Feedback(
            False,
            "Then det S would be positive. det R = 1 for a rotation, so the sign of "
            "det S must match the sign of det M.",
        )
    return Feedback(
        False,
        "That is the count of the classical form M = QP, whose P has no negative "
        "eigenvalue: there the flip goes into the orthogonal factor Q. In the rotation "
        "form R is a rotation: where must the flip go?",
    )


def check_degenerate_matrix(my_M: Any) -> Feedback:
    """Lesson 5: a nonzero 2x2 matrix, other than ``diag(1, -1)``, with a degenerate knob.

    The zero matrix is degenerate too (every theta works), but it squashes the F to a
    point; the question asks for a nonzero matrix and says so, and so does the feedback.

    Examples
    --------
    >>> check_degenerate_matrix([[1, 2], [3, 4]]).ok
    False
    >>> check_degenerate_matrix([[0, 0], [0, 0]]).ok
    False
    >>> check_degenerate_matrix([[1, 0], [0, -1]]).ok  # the lesson's example: find another
    False
    """
    M, bad = read_array(my_M, (2, 2), "my_M = ...", "a 2x2 matrix [[m11, m12], [m21, m22]]")
    if bad is not None:
        return bad
    (m11, m12), (m21, m22) = M
    scale = max(1.0, float(np.abs(M).max()))
    trace_ok = abs(m11 + m22) <= 1e-9 * scale
    skew_ok = abs(m21 - m12) <= 1e-9 * scale
    if np.abs(M).max() == 0:
        return Feedback(
            False,
            "The zero matrix is degenerate, yes: both quantities are 0. But it also "
            "sends the whole F to one point, and the question leaves it out: find a "
            "nonzero one.",
        )
    if np.allclose(M, [[1, 0], [0, -1]], rtol=0, atol=1e-9):
        return Feedback(
            False,
            "That is the lesson's own example, which the question leaves out. Which two "
            "quantities vanish for it? Keep both of them 0 and change the entries.",
        )
    if trace_ok and skew_ok:
        return Feedback(
            True,
            "both m11 + m22 and m21 - m12 vanish, so r(θ) = 0 for every θ.",
        )
    if trace_ok:
        return Feedback(
            False,
            "m11 + m22 = 0, good; but m21 - m12 is not 0, so the knob still has "
            "exactly two solutions.",
        )
    if skew_ok:
        return Feedback(
            False,
            "m21 = m12, good; but m11 + m22 is not 0, so only θ = 0 and 180° work.",
        )
    return Feedback(
        False,
        "r(θ) = cosθ (m12 - m21) + sinθ (m11 + m22) must be 0 for every θ: what "
        "does that say about the two brackets?",
    )


def check_shortest_arc(
    my_angle_deg: Any,
    theta0_deg: float = 150.0,
    theta1_deg: float = -120.0,
    t: float = 0.25,
) -> Feedback:
    """Lesson 5: the angle (degrees) of the shortest-arc interpolation at `t`.

    Any angle equal to the answer modulo 360 is accepted (within 0.1 degrees); the
    answer in radians, or rounded further than that, is told so.

    Examples
    --------
    >>> check_shortest_arc(82.5).ok   # the long way round
    False
    """
    v, bad = read_number(my_angle_deg, "my_angle_deg = ...")
    if bad is not None:
        return bad
    d = (theta1_deg - theta0_deg + 180.0) % 360.0 - 180.0
    if d == -180.0:
        d = 180.0
    expected = theta0_deg + t * d
    long_way = theta0_deg + t * (theta1_deg - theta0_deg)
    tol = 0.1  # degrees

    def near(value, target, slack=0.0):
        return angle_close(math.radians(value), math.radians(target), math.radians(tol + slack))

    if near(v, expected):
        return Feedback(
            True, "wrapping the difference first keeps the turn to at most half a turn."
        )
    if near(v, long_way):
        return Feedback(
            False,
            "That is the long way round: blending the raw angles turns through 0°, "
            f"{abs(theta1_deg - theta0_deg):.0f}° in all. Wrap the difference first.",
        )
    if abs(v) <= 7 and near(math.degrees(v), expected, math.degrees(half_unit(v))):  # radians
        return Feedback(
            False, "That looks like the right angle in radians; the question asks for degrees."
        )
    if near(v, expected, half_unit(v)):
        return Feedback(False, rounded_text(v, tol))
    return Feedback(
        False,
        "First wrap θ1 - θ0 into (-180°, 180°], then go a fraction t of that from θ0.",
    )

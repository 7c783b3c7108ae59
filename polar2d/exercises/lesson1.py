"""Self-checks of lesson 1: the problem."""

import math
from typing import Any

import numpy as np

from ._feedback import (
    Feedback,
    angle_close,
    check_answer,
    close,
    half_unit,
    read_number,
    rot,
    rounded_text,
)

__all__ = ["check_halfway_area", "check_collapse_t", "check_turn_for_area"]


def check_halfway_area(my_area: Any) -> Feedback:
    """Lesson 1: area (det) of the naive lerp halfway from a 0 deg to a 90 deg rotation.

    Examples
    --------
    >>> check_halfway_area(1.0).ok
    False
    """
    expected = float(np.linalg.det(0.5 * np.eye(2) + 0.5 * rot(math.pi / 2)))
    return check_answer(
        read_number(my_area, "my_area = ..."),
        [
            (
                expected,
                True,
                "the halfway matrix is no longer a rotation: the letter covers less area "
                "than it did at t = 0 and t = 1.",
            ),
            (
                1.0,
                False,
                "1 would be the area if the halfway matrix were still a rotation. "
                "Compute det of (1 - t) R(0) + t R(90°) at t = 0.5 and see.",
            ),
            (
                math.sqrt(expected),
                False,
                "That is how much the lengths shrink, not the area. If every length is "
                "scaled by k, how does the area scale?",
            ),
            (
                lambda v: v < 0,
                False,
                "The area cannot be negative here: the letter is not flipped at t = 0.5.",
            ),
            (
                lambda v: v > 1,
                False,
                "Larger than 1? Look at the area curve in the figure: it dips, it does not rise.",
            ),
        ],
        "Write down the halfway matrix 0.5 * I + 0.5 * R(90°) entry by "
        "entry and take its determinant (np.linalg.det).",
    )


def check_collapse_t(my_t: Any) -> Feedback:
    """Lesson 1: the t at which the lerp from R(0) to R(180 deg) has zero area.

    Examples
    --------
    >>> check_collapse_t(1.0).ok
    False
    """
    # det((1 - t) I - t I) = (1 - 2t)^2 vanishes where 1 - 2t = 0
    expected = 0.5
    return check_answer(
        read_number(my_t, "my_t = ..."),
        [
            (
                expected,
                True,
                "there the two matrices cancel: every point is sent to the origin "
                "and the letter disappears.",
            ),
            (
                lambda v: close(v, 0.0, 5e-3) or close(v, 1.0, 5e-3),
                False,
                "At the two ends the matrix is a rotation, whose area is always 1.",
            ),
            (
                lambda v: not 0 <= v <= 1,
                False,
                "t runs from 0 to 1; the collapse happens in between.",
            ),
        ],
        "Here R(180°) = -I, so the lerp is a number times I. Which t makes that number zero?",
    )


def check_turn_for_area(my_phi_deg: Any, area: float = 0.6) -> Feedback:
    """Lesson 1: the turn (degrees) between two rotations whose halfway blend has `area`.

    At ``t = 1/2`` the area factor is ``1 - (1 - cos phi) / 2``. A turn and the same
    turn the other way (``-phi``, or ``360 - phi``) are both right. An answer in
    radians, or rounded further than the check allows, is told so.

    Examples
    --------
    >>> check_turn_for_area(90).ok
    False
    >>> "radians" in check_turn_for_area(1.37).message
    True
    """
    v, bad = read_number(my_phi_deg, "my_phi_deg = ...")
    if bad is not None:
        return bad
    # 1 - 2 t (1 - t) (1 - cos phi) at t = 1/2
    phi = math.acos(2.0 * area - 1.0)
    tol = math.radians(0.1)

    def turn_is(value, target, slack=0.0):
        a, b = math.radians(value), target
        return angle_close(a, b, tol + slack) or angle_close(a, -b, tol + slack)

    slack = math.radians(half_unit(v))
    if turn_is(v, phi):
        other = " (the turn the other way, −φ, gives the same area)" if v < 0 or v > 180 else ""
        return Feedback(True, f"cos φ = 2 · area − 1, so φ = arccos(2 · area − 1){other}.")
    if abs(v) <= 7 and turn_is(math.degrees(v), phi, half_unit(v)):  # typed in radians
        return Feedback(
            False,
            "That looks like the right turn in radians; the question asks for degrees "
            "(np.degrees converts).",
        )
    if turn_is(v, phi, slack):
        return Feedback(False, rounded_text(v, 0.1))
    if turn_is(v, math.acos(area)):
        return Feedback(
            False,
            "That solves 1 − (1 − cos φ) = area. At t = 1/2 the factor 2t(1 − t) is 1/2, "
            "not 1: the area is 1 − (1 − cos φ)/2.",
        )
    if turn_is(v, 2 * math.acos(area)):
        return Feedback(
            False,
            "That makes the *lengths* shrink to that fraction. The area is the square of the "
            "length factor cos(φ/2).",
        )
    if close(v, 0.0, 0.1) or close(v, 180.0, 0.1):
        return Feedback(
            False,
            "At 0° nothing shrinks and at 180° the halfway frame is the zero matrix: "
            "the answer lies in between.",
        )
    return Feedback(
        False,
        "Set 1 − 2t(1 − t)(1 − cos φ) equal to the area at t = 1/2 and solve "
        "for cos φ, then take np.degrees(np.arccos(...)).",
    )

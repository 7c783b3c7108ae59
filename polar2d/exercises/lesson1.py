"""Self-checks of lesson 1: the problem."""

import math

import numpy as np

from ._feedback import check_answer, close, read_number, rot

__all__ = ["check_halfway_area", "check_collapse_t"]


def check_halfway_area(my_area):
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
        "Not quite. Write down the halfway matrix 0.5 * I + 0.5 * R(90°) entry by "
        "entry and take its determinant (np.linalg.det).",
    )


def check_collapse_t(my_t):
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
        "Not there. Here R(180°) = -I, so the lerp is a number times I. "
        "Which t makes that number zero?",
    )

"""Self-checks of lesson 2: the knob."""

import math
from typing import Any

import numpy as np
import numpy.typing as npt

from ._feedback import (
    Feedback,
    angle_close,
    half_unit,
    is_placeholder,
    not_answered,
    read_matrix,
    read_number,
    rot,
    rounded_text,
)
from ._forbid import call_switched_off

__all__ = [
    "check_knob_angle",
    "check_knob_function",
]


def _residual(M, theta):
    """Asymmetry (R(theta)^T M)[0, 1] - (R(theta)^T M)[1, 0]."""
    A = rot(theta).T @ M
    return float(A[0, 1] - A[1, 0])


def check_knob_angle(M: npt.ArrayLike, my_theta: Any) -> Feedback:
    """Lesson 2: the knob angle theta* of `M`, in radians.

    Any angle equal to theta* modulo a full turn is accepted. An angle in degrees,
    one rounded further than the check allows (to the decimals typed), the other zero
    and atan2's arguments swapped each get their own message.

    Examples
    --------
    >>> M = [[1.0, -2.0], [3.0, 1.0]]
    >>> check_knob_angle(M, 0.0).ok
    False
    >>> check_knob_angle(M, ...).answered
    False
    >>> "degrees" in check_knob_angle(M, 68).message
    True
    """
    M = read_matrix(M)
    v, bad = read_number(my_theta, "my_theta = ...")
    if bad is not None:
        return bad
    (m11, m12), (m21, m22) = M
    expected = math.atan2(m21 - m12, m11 + m22)
    scale = max(1.0, float(np.abs(M).max()))
    if abs(m11 + m22) < 1e-12 and abs(m21 - m12) < 1e-12:
        return Feedback(
            True,
            "this M is a degenerate case: R(θ)ᵀM is symmetric for every θ "
            "(lesson 5). The convention is θ = 0.",
        )
    tol = 1e-3
    slack = half_unit(v)  # what the typed decimals leave open
    if angle_close(v, expected, tol):
        return Feedback(True, "R(θ)ᵀM is symmetric at your θ, and trace(S) ≥ 0.")
    if angle_close(v, expected + math.pi, tol):
        return Feedback(
            False,
            "R(θ)ᵀM is symmetric at your θ too, but there S = R(θ)ᵀM has a "
            "negative trace. The knob has a second solution: find the one atan2 gives.",
        )
    as_radians = math.radians(v)
    if angle_close(as_radians, expected, tol + math.radians(slack)):
        return Feedback(
            False,
            "That looks like the right angle in degrees. numpy and polar2d work in "
            "radians: convert with np.deg2rad.",
        )
    if angle_close(as_radians, expected + math.pi, tol + math.radians(slack)):
        return Feedback(
            False,
            "That looks like an angle in degrees, and it is the other zero of r(θ), where "
            "trace(S) < 0. Answer in radians (np.deg2rad), and take the zero atan2 gives.",
        )
    if angle_close(v, expected, tol + slack):
        return Feedback(False, rounded_text(v, tol))
    # a whole number leaves half a radian open: too wide to tell a swap from a guess
    swap_slack = slack if slack <= 0.05 else 0.0
    if angle_close(v, math.atan2(m11 + m22, m21 - m12), tol + swap_slack):
        return Feedback(
            False,
            "The arguments of atan2 are swapped: np.arctan2(y, x) takes the y part first. "
            "Which of the two quantities plays y, the one that goes with sin θ?",
        )
    r = _residual(M, v)
    if abs(r) <= 1e-6 * scale:  # symmetric, yet not theta* or theta* + pi: cannot happen
        return Feedback(False, "Check the formula: a symmetric R(θ)ᵀM should be θ* or θ* + π.")
    return Feedback(
        False,
        f"At your θ the asymmetry r(θ) is {r:.3g}, not 0. Set r(θ) = 0, solve for tan θ, "
        "and use np.arctan2 with the two quantities from the lesson.",
    )


def _one_line(M):
    """A 2x2 matrix as one line of text, e.g. ``[[1, 0], [0, -1]]``."""
    rows = (", ".join(f"{v + 0.0:.3g}" for v in row) for row in np.asarray(M))
    return "[" + ", ".join(f"[{r}]" for r in rows) + "]"


def _knob_test_matrices():
    """Matrices that catch the usual mistakes of a hand-written knob."""
    rng = np.random.default_rng(20141113)
    cases = [
        ("a rotation with a stretch", rot(0.7) @ np.array([[2.0, 0.3], [0.3, 0.5]])),
        ("a matrix with m11 + m22 = 0", np.array([[1.0, -2.0], [3.0, -1.0]])),
        ("a matrix with negative trace", np.array([[-2.0, 0.5], [-1.0, -1.0]])),
        ("a reflection-like matrix (det < 0)", np.array([[0.5, 2.0], [1.5, -0.3]])),
    ]
    for i in range(4):
        cases.append((f"random matrix #{i + 1}", rng.normal(size=(2, 2))))
    # the matrix is shown beside the name in every message, so the name does not repeat it
    cases.append(("the degenerate matrix", np.array([[1.0, 0.0], [0.0, -1.0]])))
    return cases


def _not_without_trigonometry(used):
    """The feedback for a knob function that reached what the question leaves out."""
    first = used[0]
    if first.startswith(("np.", "math.", "cmath.")):
        return Feedback(
            False,
            f"Your function computes with {first}, which is trigonometry; this question "
            "asks for (cos θ*, sin θ*) without it. Which vector points along θ*, and how "
            "do you make it a unit vector?",
        )
    return Feedback(
        False,
        f"Your function calls {first} from polar2d; this question asks you to compute "
        "(c, s) yourself, from the four entries of M.",
    )


def check_knob_function(my_knob: Any) -> Feedback:
    """Lesson 2: a function ``my_knob(M) -> (c, s)`` written without trigonometry.

    It is called on several test matrices (including m11 + m22 = 0, a negative trace,
    det < 0 and the degenerate knob) and must return the cosine and sine of theta*.
    It runs with numpy's, math's and cmath's trigonometry and every polar2d function
    switched off (:func:`._forbid.call_switched_off`): a function that reaches one, by
    any name, alias or default argument, is told so.

    Examples
    --------
    >>> def knob_with_atan(M):
    ...     (m11, m12), (m21, m22) = M
    ...     th = np.arctan((m21 - m12) / (m11 + m22))
    ...     return np.cos(th), np.sin(th)
    >>> print(check_knob_function(knob_with_atan).message[:60])
    Your function computes with np.arctan, which is trigonometry
    """
    if is_placeholder(my_knob):
        return not_answered("a function", "my_knob = ...")
    if not callable(my_knob):
        return Feedback(False, "my_knob must be a function: def my_knob(M): ... return c, s")
    for name, M in _knob_test_matrices():
        shown = _one_line(M)
        with np.errstate(all="ignore"):
            out, err, used = call_switched_off(my_knob, M.copy())
        if used:
            return _not_without_trigonometry(used)
        if err is not None:
            return Feedback(False, f"On {name}, your function raised {type(err).__name__}: {err}")
        if is_placeholder(out):
            return not_answered("your formula", "c, s = ..., ...")
        try:
            parts = list(out)
        except TypeError:
            return Feedback(False, "Return two numbers: return c, s")
        if len(parts) != 2:
            return Feedback(False, f"Return two numbers (c, s); got {len(parts)} values.")
        if any(is_placeholder(p) for p in parts):
            return not_answered("your formula", "c, s = ..., ...")
        try:
            c, s = (float(np.asarray(p, dtype=float).reshape(())) for p in parts)
        except (TypeError, ValueError):
            return Feedback(False, "Return two plain numbers (c, s).")
        (m11, m12), (m21, m22) = M
        if not (math.isfinite(c) and math.isfinite(s)):
            hint = (
                " Every θ works here; the convention is R = I. What must your "
                "function do when the vector has length 0?"
                if "degenerate" in name
                else " Did you divide by something that is 0 here?"
            )
            return Feedback(False, f"On {name} {shown}, you return NaN or infinity.{hint}")
        if abs(math.hypot(c, s) - 1) > 1e-6:
            return Feedback(
                False,
                f"On {name} {shown}, (c, s) has length {math.hypot(c, s):.4g}; "
                "the cosine and sine of an angle make a unit vector. Normalise.",
            )
        if "degenerate" in name:
            if abs(c - 1) > 1e-6 or abs(s) > 1e-6:
                return Feedback(
                    False,
                    f"On {name} {shown}, every θ makes RᵀM symmetric, so any unit vector "
                    "passes the symmetry test; but the convention (what atan2(0, 0) = 0 "
                    "gives) is R = I.",
                )
            continue
        A = np.array([[c, s], [-s, c]]) @ M
        asym = A[0, 1] - A[1, 0]
        if abs(asym) > 1e-6 * max(1.0, np.abs(M).max()):
            return Feedback(
                False,
                f"On {name} {shown}, RᵀM is not symmetric with your (c, s): the "
                f"off-diagonal entries differ by {asym:.3g}. Check which sum goes into c "
                "and which difference into s.",
            )
        if A[0, 0] + A[1, 1] < -1e-9:
            return Feedback(
                False,
                f"On {name} {shown}, RᵀM is symmetric but its trace is negative: you "
                "found the other solution, θ* + 180°. Did you lose a sign, for "
                "example by dividing before normalising?",
            )
    return Feedback(
        True,
        "your function finds the knob on every test matrix, including m11 + m22 = 0 "
        "(where tan θ is undefined) and the degenerate case.",
    )

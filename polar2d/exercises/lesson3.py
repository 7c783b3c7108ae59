"""Self-checks of lesson 3: polar interpolation."""

import math
from typing import Any

import numpy as np

from ._feedback import (
    Feedback,
    check_answer,
    close,
    is_placeholder,
    not_answered,
    read_number,
    rot,
)

__all__ = [
    "check_polar_halfway_area",
    "WHY_LERP_S_CHOICES",
    "check_why_lerp_s",
    "check_stretch_blend_area",
]


def check_polar_halfway_area(my_area: Any) -> Feedback:
    """Lesson 3: area of the polar interpolation at t = 0.5 from I to 2 R(90 deg).

    The answer is one number; text as the apps read it, such as ``"1/2"``, works too.

    Examples
    --------
    >>> check_polar_halfway_area(2.5).ok
    False
    """
    S_half = 0.5 * np.eye(2) + 0.5 * (2 * np.eye(2))
    expected = float(np.linalg.det(S_half))
    lerp_area = float(np.linalg.det(0.5 * np.eye(2) + 0.5 * 2 * rot(math.pi / 2)))
    return check_answer(
        read_number(my_area, "my_area = ..."),
        [
            (
                expected,
                True,
                "the rotation contributes area 1, so only the lerped stretch S counts.",
            ),
            (
                1.0,
                False,
                "1 is the area all the way between two rotations, where S = I at both ends. "
                "Here M1 = 2 R(90°) also doubles every length: its S is 2 I, of area 4, and "
                "the polar method blends S from I to 2 I. Find S at t = 0.5, then its det.",
            ),
            (
                lerp_area,
                False,
                "That is the area of the naive lerp, which shrinks. Polar interpolation "
                "lerps S and turns R separately.",
            ),
            (
                2.5,
                False,
                "That is the average of the two areas (1 and 4). But it is S that is "
                "lerped, not its determinant: find S at t = 0.5 first.",
            ),
            (
                2.0,
                False,
                "That is the geometric mean of the two areas (1 and 4). Find S at t = 0.5 "
                "first, then its det.",
            ),
            (
                1.5,
                False,
                "That is the scale factor along each axis. Area multiplies the two scales.",
            ),
        ],
        "Split both ends into R and S, lerp S, then det(R_t S_t) = det(S_t).",
    )


#: The choices offered in lesson 3 for "why may S be interpolated linearly?".
WHY_LERP_S_CHOICES = {
    "a": "Lerping any matrix keeps its determinant.",
    "b": "A blend of two symmetric matrices is again symmetric, and a symmetric matrix "
    "has no rotation hidden in it.",
    "c": "A blend of two positive semi-definite matrices is again positive semi-definite "
    "(xᵀSₜx is a blend of two numbers ≥ 0), so every Sₜ stretches along two "
    "perpendicular axes and never flips or turns.",
    "d": "Symmetric matrices commute with every rotation.",
    "e": "S is always a diagonal matrix.",
}

#: The right letter of :data:`WHY_LERP_S_CHOICES`.
WHY_LERP_S_RIGHT = "c"

_WHY_LERP_S_FEEDBACK = {
    "a": "Lesson 1 showed the opposite: the lerp of two rotations loses area.",
    "b": "Half true. The blend is symmetric, but symmetric is not enough: −I is "
    "symmetric and is a half turn (lesson 2). What makes Sₜ a stretch with no turn "
    "in it is a property of its eigenvalues.",
    "c": "xᵀSₜx = (1 − t) xᵀS₀x + t xᵀS₁x ≥ 0 for every x, so no eigenvalue of Sₜ "
    "can become negative: the blend stays a pure stretch, and never passes through "
    "a hidden half turn the way (1 − t) I + t (−I) does.",
    "d": "Try S = [[2, 0], [0, 1]] and a 90° rotation: R S and S R differ. "
    "Only multiples of I commute with every rotation.",
    "e": "Only when the stretch axes are the coordinate axes. In general S has "
    "off-diagonal entries; it is symmetric, not diagonal.",
}


def check_why_lerp_s(my_choice: Any) -> Feedback:
    """Lesson 3: multiple choice, one of the letters in :data:`WHY_LERP_S_CHOICES`.

    Examples
    --------
    >>> check_why_lerp_s("a").ok
    False
    >>> check_why_lerp_s("z").ok
    False
    """
    if is_placeholder(my_choice):
        return not_answered('a letter in quotes, e.g. "a"', "my_choice = ...")
    letter = str(my_choice).strip().strip("()").lower()
    if letter not in WHY_LERP_S_CHOICES:
        return Feedback(False, f"Choose one of {', '.join(repr(k) for k in WHY_LERP_S_CHOICES)}.")
    return Feedback(letter == WHY_LERP_S_RIGHT, _WHY_LERP_S_FEEDBACK[letter])


def check_stretch_blend_area(my_blend_area: Any) -> Feedback:
    """Lesson 3: area of the blend halfway from S0 = I to S1 = diag(2, 0.5).

    Both ends have area 1; the halfway stretch has more (Minkowski, lesson 3 §4).

    Examples
    --------
    >>> check_stretch_blend_area(1.0).ok
    False
    >>> check_stretch_blend_area("9/8").ok
    True
    """
    S0, S1 = np.eye(2), np.diag([2.0, 0.5])
    expected = float(np.linalg.det(0.5 * S0 + 0.5 * S1))
    return check_answer(
        read_number(my_blend_area, "my_blend_area = ..."),
        [
            (
                expected,
                True,
                "the stretch factors move to 1.5 and 0.75, and their product is more than 1: "
                "blending two different stretches of the same area adds area in between.",
            ),
            (
                1.0,
                False,
                "Both ends have area 1, but the area of the blend is not the blend of the "
                "areas. Blend S first, entry by entry, then take its determinant.",
            ),
            (
                1.25,
                False,
                "That is the average of the two stretch factors of S1, which is not an area. "
                "Each axis has its own factor halfway; the area multiplies them.",
            ),
            (
                lambda v: close(v, 1.5, 5e-3) or close(v, 0.75, 5e-3),
                False,
                "That is the stretch factor along one axis halfway. The area multiplies the "
                "factors of both axes.",
            ),
            (
                lambda v: v < 1,
                False,
                "Less than 1? Minkowski's inequality says that with both end areas 1, every "
                "blend of the two stretches has area at least 1.",
            ),
        ],
        "S_t at t = 0.5 is diagonal: halfway between 1 and 2, and between 1 and "
        "0.5. Its determinant is the product of the diagonal entries.",
    )

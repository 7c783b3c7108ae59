"""Self-checks of lesson 4: affine matrices and TRS."""

import math
from typing import Any

import numpy as np
import numpy.typing as npt

from ._feedback import Feedback, check_answer, close, read_array, read_matrix, read_number

__all__ = ["check_translation", "check_column_scales", "check_column_angle"]


def _affine(A: npt.ArrayLike) -> np.ndarray:
    a = np.asarray(A, dtype=float)
    if a.shape != (3, 3):
        raise ValueError(f"A must be a 3x3 affine matrix, got shape {a.shape}")
    return a


def check_translation(A: npt.ArrayLike, my_t: Any) -> Feedback:
    """Lesson 4: the translation ``[tx, ty]`` of a 3x3 affine matrix `A`.

    A row ``[tx, ty]``, a column ``[[tx], [ty]]`` and the whole last column
    ``[tx, ty, 1]`` are all right.

    Examples
    --------
    >>> A = [[0.0, -2.0, 3.0], [1.0, 0.0, -1.0], [0.0, 0.0, 1.0]]
    >>> check_translation(A, [0.0, 1.0]).ok
    False
    """
    Af = _affine(A)
    expected = Af[:2, 2]
    columns = [
        (
            Af[:2, j],
            False,
            f"That is the {what} column: where the linear part sends an axis. "
            "Translation is the column that multiplies the homogeneous 1.",
        )
        for j, what in ((0, "first"), (1, "second"))
    ]
    read = read_array(my_t, (2,), "my_t = ...", "two numbers [tx, ty]")
    column, _ = read_array(my_t, (3,), "my_t = ...", "the last column")
    if column is not None and np.allclose(column, Af[:, 2], atol=5e-3):
        return Feedback(
            True,
            "that is the whole last column; the translation is its top two entries "
            "(the 1 is the homogeneous coordinate).",
        )
    return check_answer(
        read,
        [
            (expected, True, "translation is the top of the last column."),
            (expected[::-1], False, "Right numbers, wrong order: tx comes first."),
            *columns,
            (Af[2, :2], False, "That is the bottom row, which is [0, 0, 1] for every affine A."),
        ],
        "Where does A put the homogeneous 1 of [x, y, 1]?",
    )


def check_column_scales(A: npt.ArrayLike, my_scales: Any) -> Feedback:
    """Lesson 4: the two scales of a true TRS matrix, read off as column norms.

    Examples
    --------
    >>> check_column_scales([[0, -2, 3], [1, 0, -1], [0, 0, 1]], [0, 0]).ok
    False
    """
    L = _affine(A)[:2, :2]
    expected = np.linalg.norm(L, axis=0)
    return check_answer(
        read_array(my_scales, (2,), "my_scales = ...", "two numbers [s1, s2]"),
        [
            (expected, True, "each column of R S is a column of R stretched by its scale."),
            (expected[::-1], False, "Right numbers, wrong order: s1 belongs to the first column."),
            (expected**2, False, "Those are squared lengths: take the square root."),
            (
                np.linalg.norm(L, axis=1),
                False,
                "Those are the lengths of the rows; use the columns.",
            ),
            (
                np.diag(L),
                False,
                "Those are the diagonal entries. With a rotation in front they are not the "
                "scales: use the lengths of the columns (np.linalg.norm(..., axis=0)).",
            ),
            (lambda v: np.any(v < 0), False, "A length cannot be negative."),
        ],
        "Take the length of each column of the 2x2 part.",
    )


def check_column_angle(L: npt.ArrayLike, my_angle_deg: Any) -> Feedback:
    """Lesson 4: the angle between the two columns of `L`, in degrees.

    Examples
    --------
    >>> check_column_angle([[1.0, 1.0], [0.0, 1.0]], 90).ok
    False
    """
    Lm = read_matrix(L, "L")
    v, bad = read_number(my_angle_deg, "my_angle_deg = ...")
    if bad is not None:
        return bad
    a, b = Lm[:, 0], Lm[:, 1]
    expected = math.degrees(
        math.acos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1))
    )
    if close(v, expected, 0.5):
        if abs(expected - 90) <= 0.5:
            return Feedback(True, "the columns are orthogonal, so the read-off works here.")
        return Feedback(
            True,
            "the columns are not perpendicular, so normalising them cannot give a "
            "rotation: the column-norm read-off fails on this matrix.",
        )
    if close(v, 90.0, 0.5):
        return Feedback(
            False,
            "90° would mean the read-off works. Compute it: the cosine of the angle is "
            "a·b / (|a| |b|) for the two columns a and b.",
        )
    if close(math.degrees(v), expected, 0.5):
        return Feedback(False, "That looks like radians; the question asks for degrees.")
    return Feedback(False, "Use cos(angle) = a·b / (|a| |b|) with the two columns a and b.")

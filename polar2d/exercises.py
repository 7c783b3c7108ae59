"""Self-check exercises for the lessons.

Each lesson asks the student to replace a placeholder such as ``my_area = ...`` and then
call one of the checkers below. A checker never raises on what a student types: it
returns a :class:`Feedback` whose text says whether the answer is right, and if not,
what kind of mistake it looks like -- without printing the expected value.
A placeholder that has not been replaced yet (``...`` or ``None``) gets a friendly
"not answered yet" message, so every notebook runs top to bottom as committed.

The expected answers are computed here with plain numpy from the lesson's formulas,
independently of the :mod:`polar2d` math modules, so a checker doubles as a second
implementation. This module imports numpy only (no plotting, no widgets).

Examples
--------
>>> check_halfway_area(...)
… Not answered yet: replace the ... in `my_area = ...` with a number, then run the cell again.
>>> fb = check_collapse_t(0.0)
>>> fb.ok, fb.answered
(False, True)
"""

import html
import math
import numbers

import numpy as np

__all__ = [
    "Feedback",
    "check_halfway_area",
    "check_collapse_t",
    "check_knob_angle",
    "check_knob_function",
    "check_polar_halfway_area",
    "WHY_LERP_S_CHOICES",
    "check_why_lerp_s",
    "check_translation",
    "check_column_scales",
    "check_column_angle",
    "check_negative_eigenvalues",
    "check_degenerate_matrix",
    "check_shortest_arc",
]


class Feedback:
    """The result of a self-check.

    Attributes
    ----------
    ok : bool
        True when the answer is right.
    answered : bool
        False while the placeholder (``...``) is still in place.
    message : str
        The feedback text shown to the student.

    ``bool(feedback)`` is ``feedback.ok``; in a notebook the object displays as its
    message (plain text, or a coloured box in JupyterLab).
    """

    _MARK = {"ok": "✔ Correct:", "wrong": "✘ Not yet:", "todo": "…"}
    _COLOUR = {"ok": "#0072B2", "wrong": "#D55E00", "todo": "#777777"}  # Okabe-Ito

    def __init__(self, ok, message, answered=True):
        self.ok = bool(ok)
        self.answered = bool(answered)
        self.message = str(message)

    @property
    def _kind(self):
        if not self.answered:
            return "todo"
        return "ok" if self.ok else "wrong"

    def __bool__(self):
        return self.ok

    def __str__(self):
        return f"{self._MARK[self._kind]} {self.message}"

    def __repr__(self):
        return str(self)

    def _repr_html_(self):
        colour = self._COLOUR[self._kind]
        return (
            f'<div class="p2-feedback" style="border-left: 6px solid {colour}; '
            f'padding: 4px 10px; margin: 4px 0;">{html.escape(str(self))}</div>'
        )


# ---------------------------------------------------------------------------
# helpers: reading what a student typed, without ever raising
# ---------------------------------------------------------------------------


def _not_answered(what, placeholder):
    return Feedback(
        False,
        f"Not answered yet: replace the ... in `{placeholder}` with {what}, "
        "then run the cell again.",
        answered=False,
    )


def _is_placeholder(x):
    return x is Ellipsis or x is None


def _contains_placeholder(x):
    """True for ``...`` or ``None`` anywhere in nested lists/tuples, e.g. ``[..., ...]``."""
    if _is_placeholder(x):
        return True
    if isinstance(x, (list, tuple)):
        return any(_contains_placeholder(v) for v in x)
    return False


def _read_number(x, placeholder):
    """Return ``(value, None)`` or ``(None, Feedback)`` explaining what is wrong."""
    if _is_placeholder(x):
        return None, _not_answered("a number", placeholder)
    if isinstance(x, bool) or isinstance(x, np.bool_):
        return None, Feedback(False, "That is True/False; this question wants a number.")
    if isinstance(x, str):
        return None, Feedback(False, f"That is text ({x!r}); type the number without quotes.")
    if isinstance(x, numbers.Complex) and not isinstance(x, numbers.Real):
        return None, Feedback(False, "That is a complex number; the answer is a real number.")
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None, Feedback(False, f"Could not read {type(x).__name__} as a number.")
    if a.size != 1:
        return None, Feedback(
            False, f"That has {a.size} numbers (shape {a.shape}); the answer is one number."
        )
    v = float(a.reshape(()))
    if not math.isfinite(v):
        return None, Feedback(False, "That is NaN or infinite; the answer is a finite number.")
    return v, None


def _read_array(x, shape, placeholder, what):
    """Return ``(array, None)`` or ``(None, Feedback)``."""
    if _is_placeholder(x):
        return None, _not_answered(what, placeholder)
    if _contains_placeholder(x):
        return None, _not_answered(what, placeholder)
    if isinstance(x, str):
        return None, Feedback(False, f"That is text ({x!r}); type numbers without quotes.")
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None, Feedback(False, f"Could not read that as numbers; the answer is {what}.")
    if a.shape != shape:
        return None, Feedback(
            False, f"That has shape {a.shape}; the answer is {what} (shape {shape})."
        )
    if not np.isfinite(a).all():
        return None, Feedback(False, "That contains NaN or infinity.")
    return a, None


def _matrix(M, name="M"):
    a = np.asarray(M, dtype=float)
    if a.shape != (2, 2):
        raise ValueError(f"{name} must be a 2x2 matrix, got shape {a.shape}")
    return a


def _rot(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def _close(a, b, atol):
    return abs(a - b) <= atol


def _angle_close(a, b, atol):
    """Angles equal modulo 2 pi (radians)."""
    d = (a - b + math.pi) % (2 * math.pi) - math.pi
    return abs(d) <= atol


# ---------------------------------------------------------------------------
# Lesson 1: the problem
# ---------------------------------------------------------------------------


def check_halfway_area(my_area):
    """Lesson 1: area (det) of the naive lerp halfway from a 0 deg to a 90 deg rotation.

    Examples
    --------
    >>> check_halfway_area(1.0).ok
    False
    """
    v, bad = _read_number(my_area, "my_area = ...")
    if bad is not None:
        return bad
    expected = float(np.linalg.det(0.5 * np.eye(2) + 0.5 * _rot(math.pi / 2)))
    if _close(v, expected, 5e-3):
        return Feedback(
            True,
            "the halfway matrix is no longer a rotation: the letter covers less area "
            "than it did at t = 0 and t = 1.",
        )
    if _close(v, 1.0, 5e-3):
        return Feedback(
            False,
            "1 would be the area if the halfway matrix were still a rotation. "
            "Compute det of (1 - t) R(0) + t R(90°) at t = 0.5 and see.",
        )
    if _close(v, math.sqrt(expected), 5e-3):
        return Feedback(
            False,
            "That is how much the lengths shrink, not the area. If every length is "
            "scaled by k, how does the area scale?",
        )
    if v < 0:
        return Feedback(
            False, "The area cannot be negative here: the letter is not flipped at t = 0.5."
        )
    if v > 1:
        return Feedback(
            False,
            "Larger than 1? Look at the area curve in the figure: it dips, it does not rise.",
        )
    return Feedback(
        False,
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
    v, bad = _read_number(my_t, "my_t = ...")
    if bad is not None:
        return bad
    # det((1 - t) I - t I) = (1 - 2t)^2 vanishes where 1 - 2t = 0
    expected = 0.5
    if _close(v, expected, 5e-3):
        return Feedback(
            True,
            "there the two matrices cancel: every point is sent to the origin "
            "and the letter disappears.",
        )
    if _close(v, 0.0, 5e-3) or _close(v, 1.0, 5e-3):
        return Feedback(False, "At the two ends the matrix is a rotation, whose area is always 1.")
    if not 0 <= v <= 1:
        return Feedback(False, "t runs from 0 to 1; the collapse happens in between.")
    return Feedback(
        False,
        "Not there. Here R(180°) = -I, so the lerp is a number times I. "
        "Which t makes that number zero?",
    )


# ---------------------------------------------------------------------------
# Lesson 2: the knob
# ---------------------------------------------------------------------------


def _residual(M, theta):
    """Asymmetry (R(theta)^T M)[0, 1] - (R(theta)^T M)[1, 0]."""
    A = _rot(theta).T @ M
    return float(A[0, 1] - A[1, 0])


def check_knob_angle(M, my_theta):
    """Lesson 2: the knob angle theta* of `M`, in radians.

    Any angle equal to theta* modulo a full turn is accepted.

    Examples
    --------
    >>> M = [[1.0, -2.0], [3.0, 1.0]]
    >>> check_knob_angle(M, 0.0).ok
    False
    >>> check_knob_angle(M, ...).answered
    False
    """
    M = _matrix(M)
    v, bad = _read_number(my_theta, "my_theta = ...")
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
    if _angle_close(v, expected, 1e-3):
        return Feedback(True, "R(θ)ᵀM is symmetric at your θ, and trace(S) ≥ 0.")
    if _angle_close(v, expected + math.pi, 1e-3):
        return Feedback(
            False,
            "R(θ)ᵀM is symmetric at your θ too, but there S = R(θ)ᵀM has a "
            "negative trace. The knob has a second solution: find the one atan2 gives.",
        )
    if _angle_close(math.radians(v), expected, 1e-3):
        return Feedback(
            False,
            "That looks like the right angle in degrees. numpy and polar2d work in "
            "radians: convert with np.deg2rad.",
        )
    r = _residual(M, v)
    if abs(r) <= 1e-6 * scale:  # symmetric, yet not theta* or theta* + pi: cannot happen
        return Feedback(False, "Not quite: check the formula.")
    return Feedback(
        False,
        f"At your θ the asymmetry r(θ) is {r:.3g}, not 0. Use np.arctan2 with the "
        "two quantities from the lesson: which one goes first?",
    )


def _knob_test_matrices():
    """Matrices that catch the usual mistakes of a hand-written knob."""
    rng = np.random.default_rng(20141113)
    cases = [
        ("a rotation with a stretch", _rot(0.7) @ np.array([[2.0, 0.3], [0.3, 0.5]])),
        ("a matrix with m11 + m22 = 0", np.array([[1.0, -2.0], [3.0, -1.0]])),
        ("a matrix with negative trace", np.array([[-2.0, 0.5], [-1.0, -1.0]])),
        ("a reflection-like matrix (det < 0)", np.array([[0.5, 2.0], [1.5, -0.3]])),
    ]
    for i in range(4):
        cases.append((f"random matrix #{i + 1}", rng.normal(size=(2, 2))))
    cases.append(("the degenerate matrix [[1, 0], [0, -1]]", np.array([[1.0, 0.0], [0.0, -1.0]])))
    return cases


def check_knob_function(my_knob):
    """Lesson 2: a function ``my_knob(M) -> (c, s)`` written without trigonometry.

    It is called on several test matrices (including m11 + m22 = 0, a negative trace,
    det < 0 and the degenerate knob) and must return the cosine and sine of theta*.

    Examples
    --------
    >>> def knob_with_atan(M):
    ...     (m11, m12), (m21, m22) = M
    ...     th = np.arctan((m21 - m12) / (m11 + m22))
    ...     return np.cos(th), np.sin(th)
    >>> check_knob_function(knob_with_atan).ok
    False
    """
    if _is_placeholder(my_knob):
        return _not_answered("a function", "my_knob = ...")
    if not callable(my_knob):
        return Feedback(False, "my_knob must be a function: def my_knob(M): ... return c, s")
    for name, M in _knob_test_matrices():
        shown = np.array2string(M, precision=3, suppress_small=True, separator=", ")
        try:
            with np.errstate(all="ignore"):
                out = my_knob(M.copy())
        except Exception as err:  # noqa: BLE001 - any student error becomes feedback
            return Feedback(False, f"On {name}, your function raised {type(err).__name__}: {err}")
        if _is_placeholder(out):
            return _not_answered("your formula", "c, s = ..., ...")
        try:
            parts = list(out)
        except TypeError:
            return Feedback(False, "Return two numbers: return c, s")
        if len(parts) != 2:
            return Feedback(False, f"Return two numbers (c, s); got {len(parts)} values.")
        if any(_is_placeholder(p) for p in parts):
            return _not_answered("your formula", "c, s = ..., ...")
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
                    f"On {name}, every θ makes RᵀM symmetric, so any unit vector "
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


# ---------------------------------------------------------------------------
# Lesson 3: polar interpolation
# ---------------------------------------------------------------------------


def check_polar_halfway_area(my_area):
    """Lesson 3: area of the polar interpolation at t = 0.5 from I to 2 R(90 deg).

    Examples
    --------
    >>> check_polar_halfway_area(2.5).ok
    False
    """
    v, bad = _read_number(my_area, "my_area = ...")
    if bad is not None:
        return bad
    # polar factors: M0 = I * I, M1 = R(90) * 2I; halfway S = 1.5 I, R = R(45)
    S_half = 0.5 * np.eye(2) + 0.5 * (2 * np.eye(2))
    expected = float(np.linalg.det(S_half))
    lerp_area = float(np.linalg.det(0.5 * np.eye(2) + 0.5 * 2 * _rot(math.pi / 2)))
    if _close(v, expected, 5e-3):
        return Feedback(
            True,
            "the rotation contributes area 1, so only the lerped stretch S counts.",
        )
    if _close(v, lerp_area, 5e-3):
        return Feedback(
            False,
            "That is the area of the naive lerp, which shrinks. Polar interpolation "
            "lerps S and turns R separately.",
        )
    if _close(v, 2.5, 5e-3):
        return Feedback(
            False,
            "That is the average of the two areas (1 and 4). But it is S that is "
            "lerped, not its determinant: find S at t = 0.5 first.",
        )
    if _close(v, 2.0, 5e-3):
        return Feedback(
            False, "Not the geometric mean of the areas: find S at t = 0.5, then its det."
        )
    if _close(v, 1.5, 5e-3):
        return Feedback(
            False,
            "That is the scale factor along each axis. Area multiplies the two scales.",
        )
    return Feedback(
        False,
        "Not quite. Split both ends into R and S, lerp S, then det(R_t S_t) = det(S_t).",
    )


#: The choices offered in lesson 3 for "why may S be interpolated linearly?".
WHY_LERP_S_CHOICES = {
    "a": "Lerping any matrix keeps its determinant.",
    "b": "A blend of two symmetric matrices is again symmetric: a stretch along "
    "two perpendicular axes, with no rotation hidden in it.",
    "c": "Symmetric matrices commute with every rotation.",
    "d": "S is always a diagonal matrix.",
}

_WHY_LERP_S_FEEDBACK = {
    "a": "Lesson 1 showed the opposite: the lerp of two rotations loses area.",
    "b": "(1 - t) S0 + t S1 is symmetric because each term is; it never contains "
    "a rotation that the lerp could shrink.",
    "c": "Try S = [[2, 0], [0, 1]] and a 90° rotation: R S and S R differ. "
    "Only multiples of I commute with every rotation.",
    "d": "Only when the stretch axes are the coordinate axes. In general S has "
    "off-diagonal entries; it is symmetric, not diagonal.",
}


def check_why_lerp_s(my_choice):
    """Lesson 3: multiple choice, one of the letters in :data:`WHY_LERP_S_CHOICES`.

    Examples
    --------
    >>> check_why_lerp_s("a").ok
    False
    >>> check_why_lerp_s("z").ok
    False
    """
    if _is_placeholder(my_choice):
        return _not_answered('a letter in quotes, e.g. "a"', "my_choice = ...")
    letter = str(my_choice).strip().strip("()").lower()
    if letter not in WHY_LERP_S_CHOICES:
        return Feedback(False, f"Choose one of {', '.join(repr(k) for k in WHY_LERP_S_CHOICES)}.")
    return Feedback(letter == "b", _WHY_LERP_S_FEEDBACK[letter])


# ---------------------------------------------------------------------------
# Lesson 4: affine matrices and TRS
# ---------------------------------------------------------------------------


def _affine(A):
    a = np.asarray(A, dtype=float)
    if a.shape != (3, 3):
        raise ValueError(f"A must be a 3x3 affine matrix, got shape {a.shape}")
    return a


def check_translation(A, my_t):
    """Lesson 4: the translation ``[tx, ty]`` of a 3x3 affine matrix `A`.

    Examples
    --------
    >>> A = [[0.0, -2.0, 3.0], [1.0, 0.0, -1.0], [0.0, 0.0, 1.0]]
    >>> check_translation(A, [0.0, 1.0]).ok
    False
    """
    A = _affine(A)
    v, bad = _read_array(my_t, (2,), "my_t = ...", "two numbers [tx, ty]")
    if bad is not None:
        return bad
    expected = A[:2, 2]
    if np.allclose(v, expected, atol=5e-3):
        return Feedback(True, "translation is the top of the last column.")
    if np.allclose(v, expected[::-1], atol=5e-3):
        return Feedback(False, "Right numbers, wrong order: tx comes first.")
    for j, what in ((0, "first"), (1, "second")):
        if np.allclose(v, A[:2, j], atol=5e-3):
            return Feedback(
                False,
                f"That is the {what} column: where the linear part sends an axis. "
                "Translation is the column that multiplies the homogeneous 1.",
            )
    if np.allclose(v, A[2, :2], atol=5e-3):
        return Feedback(False, "That is the bottom row, which is [0, 0, 1] for every affine A.")
    return Feedback(False, "Not quite. Where does A put the homogeneous 1 of [x, y, 1]?")


def check_column_scales(A, my_scales):
    """Lesson 4: the two scales of a true TRS matrix, read off as column norms.

    Examples
    --------
    >>> A = [[0.0, -2.0, 3.0], [1.0, 0.0, -1.0], [0.0, 0.0, 1.0]]
    >>> check_column_scales(A, [0.0, 0.0]).ok
    False
    """
    L = _affine(A)[:2, :2]
    v, bad = _read_array(my_scales, (2,), "my_scales = ...", "two numbers [s1, s2]")
    if bad is not None:
        return bad
    expected = np.linalg.norm(L, axis=0)
    if np.allclose(v, expected, atol=5e-3):
        return Feedback(True, "each column of R S is a column of R stretched by its scale.")
    if np.allclose(v, expected[::-1], atol=5e-3):
        return Feedback(False, "Right numbers, wrong order: s1 belongs to the first column.")
    if np.allclose(v, expected**2, atol=5e-3):
        return Feedback(False, "Those are squared lengths: take the square root.")
    if np.allclose(v, np.linalg.norm(L, axis=1), atol=5e-3):
        return Feedback(False, "Those are the lengths of the rows; use the columns.")
    if np.allclose(v, np.diag(L), atol=5e-3):
        return Feedback(
            False,
            "Those are the diagonal entries. With a rotation in front they are not the "
            "scales: use the lengths of the columns (np.linalg.norm(..., axis=0)).",
        )
    if np.any(v < 0):
        return Feedback(False, "A length cannot be negative.")
    return Feedback(False, "Not quite. Take the length of each column of the 2x2 part.")


def check_column_angle(L, my_angle_deg):
    """Lesson 4: the angle between the two columns of `L`, in degrees.

    Examples
    --------
    >>> check_column_angle([[1.0, 1.0], [0.0, 1.0]], 90).ok
    False
    """
    L = _matrix(L, "L")
    v, bad = _read_number(my_angle_deg, "my_angle_deg = ...")
    if bad is not None:
        return bad
    a, b = L[:, 0], L[:, 1]
    expected = math.degrees(
        math.acos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1))
    )
    if _close(v, expected, 0.5):
        if abs(expected - 90) <= 0.5:
            return Feedback(True, "the columns are orthogonal, so the read-off works here.")
        return Feedback(
            True,
            "the columns are not perpendicular, so normalising them cannot give a "
            "rotation: the column-norm read-off fails on this matrix.",
        )
    if _close(v, 90.0, 0.5):
        return Feedback(
            False,
            "90° would mean the read-off works. Compute it: the cosine of the angle is "
            "a·b / (|a| |b|) for the two columns a and b.",
        )
    if _close(math.degrees(v), expected, 0.5):
        return Feedback(False, "That looks like radians; the question asks for degrees.")
    return Feedback(
        False, "Not quite. Use cos(angle) = a·b / (|a| |b|) with the two columns a and b."
    )


# ---------------------------------------------------------------------------
# Lesson 5: edge cases and beyond 2D
# ---------------------------------------------------------------------------


def check_negative_eigenvalues(my_count):
    """Lesson 5: how many negative eigenvalues S has in the rotation form when det M < 0.

    Examples
    --------
    >>> check_negative_eigenvalues(2).ok
    False
    """
    v, bad = _read_number(my_count, "my_count = ...")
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
        "No negative eigenvalue happens in the classical form, where the reflection is "
        "put into R. In the rotation form R is a rotation: where must the flip go?",
    )


def check_degenerate_matrix(my_M):
    """Lesson 5: any 2x2 matrix whose knob is degenerate (every theta works).

    Examples
    --------
    >>> check_degenerate_matrix([[1, 2], [3, 4]]).ok
    False
    >>> check_degenerate_matrix([[0, 0], [0, 0]]).ok
    False
    """
    M, bad = _read_array(my_M, (2, 2), "my_M = ...", "a 2x2 matrix [[m11, m12], [m21, m22]]")
    if bad is not None:
        return bad
    (m11, m12), (m21, m22) = M
    scale = max(1.0, float(np.abs(M).max()))
    trace_ok = abs(m11 + m22) <= 1e-9 * scale
    skew_ok = abs(m21 - m12) <= 1e-9 * scale
    if np.abs(M).max() == 0:
        return Feedback(False, "The zero matrix is degenerate in every way; find a nonzero one.")
    if trace_ok and skew_ok:
        note = ""
        if np.allclose(M, [[1, 0], [0, -1]]):
            note = " (That is the lesson's example; can you find one with m12 ≠ 0?)"
        return Feedback(
            True,
            "both m11 + m22 and m21 - m12 vanish, so r(θ) = 0 for every θ." + note,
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


def check_shortest_arc(my_angle_deg, theta0_deg=150.0, theta1_deg=-120.0, t=0.25):
    """Lesson 5: the angle (degrees) of the shortest-arc interpolation at `t`.

    Any angle equal to the answer modulo 360 is accepted.

    Examples
    --------
    >>> check_shortest_arc(82.5).ok   # the long way round
    False
    """
    v, bad = _read_number(my_angle_deg, "my_angle_deg = ...")
    if bad is not None:
        return bad
    d = (theta1_deg - theta0_deg + 180.0) % 360.0 - 180.0
    if d == -180.0:
        d = 180.0
    expected = theta0_deg + t * d
    long_way = theta0_deg + t * (theta1_deg - theta0_deg)
    close = _angle_close(math.radians(v), math.radians(expected), math.radians(0.5))
    if close:
        return Feedback(
            True, "wrapping the difference first keeps the turn to at most half a turn."
        )
    if _angle_close(math.radians(v), math.radians(long_way), math.radians(0.5)):
        return Feedback(
            False,
            "That is the long way round: blending the raw angles turns through 0°, "
            f"{abs(theta1_deg - theta0_deg):.0f}° in all. Wrap the difference first.",
        )
    return Feedback(
        False,
        "Not quite. First wrap θ1 - θ0 into (-180°, 180°], then go a fraction t of that from θ0.",
    )

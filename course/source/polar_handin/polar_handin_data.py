"""Each student's numbers for the hand-in, and the checks its hidden tests share.

Shipped with the assignment (nbgrader copies it into the release, and at grading time
copies the instructor's version over whatever the student handed in).

- :func:`student_numbers` turns a student id into that student's matrices: the id is
  hashed (SHA-256) into the seed of a numpy generator, so the same id always gives the
  same numbers and two ids practically never share them.
- :func:`own_numbers` is what the hidden tests call: it checks that the id typed in the
  notebook is the id of the submission being graded, and returns that student's numbers.
- :func:`refuse_shortcuts` looks into an answer function's code and refuses library
  calls where a question asks for a derivation.
- :func:`assert_close` and :func:`assert_angle` compare an answer with the expected
  value and name the usual mistake when they see one, without printing the answer.

Only the numbers live here. The expected answers are computed in the hidden tests,
which students never see.
"""

import functools
import hashlib
import inspect
import math
import os
import sys
import types
from pathlib import Path

import numpy as np

ASSIGNMENT = "polar_handin"

# The axes of question 6: integer vectors with integer length, so |n| is easy by hand.
_AXES = [(1, 2, 2), (2, 3, 6), (1, 4, 8), (4, 4, 7), (2, 6, 9), (6, 6, 7)]

# The t of question 4: not 1/2, where a blend is symmetric in its two ends.
_TIMES = [0.25, 0.3, 0.4, 0.6, 0.7, 0.75]


def _normal_id(student_id):
    """The id as the numbers are made from it: a string, stripped, lower case."""
    if not isinstance(student_id, str) or not student_id.strip():
        raise ValueError(
            f"STUDENT_ID must be your student id as text in quotes, e.g. 'jdoe1'; "
            f"got {student_id!r}. Set it in the first code cell and run the notebook again."
        )
    return student_id.strip().lower()


def rot(theta):
    """The 2x2 rotation by `theta` radians."""
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def _stretch(rng):
    """A symmetric positive definite 2x2 matrix: stretches 0.6-1.8 on tilted axes."""
    axes = rot(rng.uniform(0, math.pi))
    return axes @ np.diag(rng.uniform(0.6, 1.8, size=2)) @ axes.T


def student_numbers(student_id):
    """The numbers of one student, made deterministically from the id.

    Returns
    -------
    dict with
        ``alpha_deg``, ``phi_deg`` (question 1: rotations by alpha and alpha + phi,
        whole degrees); ``M0``, ``M1`` (questions 2-4: 2x2, two decimals, det > 0, their
        rotation angles on either side of the half turn, so the short way between them
        crosses 180 degrees); ``t`` (question 4); ``A`` (question 5: 3x3 affine with a
        shear in its linear part); ``axis`` (three integers) and ``angle_deg``
        (question 6).

    Examples
    --------
    >>> d = student_numbers("jdoe1")
    >>> sorted(d)
    ['A', 'M0', 'M1', 'alpha_deg', 'angle_deg', 'axis', 'phi_deg', 't']
    >>> bool(np.all(student_numbers(" JDoe1 ")["M0"] == d["M0"]))
    True
    """
    sid = _normal_id(student_id)
    digest = hashlib.sha256(f"{ASSIGNMENT}:{sid}".encode()).digest()
    rng = np.random.default_rng(int.from_bytes(digest[:8], "little"))
    side = 1 if rng.random() < 0.5 else -1
    theta0 = side * math.radians(rng.uniform(100, 165))
    theta1 = -side * math.radians(rng.uniform(100, 165))
    shear = np.array([[rng.uniform(0.8, 1.6), side * rng.uniform(0.4, 0.9)], [0.0, 1.0]])
    shear[1, 1] = rng.uniform(0.6, 1.4)
    L = rot(math.radians(rng.uniform(-150, 150))) @ shear
    A = np.eye(3)
    A[:2, :2] = np.round(L, 2) + 0.0  # + 0.0: no -0.0 on show
    A[:2, 2] = rng.integers(-6, 7, size=2) / 2
    axis = np.array(_AXES[rng.integers(len(_AXES))])[rng.permutation(3)]
    axis = axis * rng.choice([-1, 1], size=3)
    return {
        "alpha_deg": int(rng.integers(-60, 61)),
        "phi_deg": int(rng.integers(100, 161)),
        "M0": np.round(rot(theta0) @ _stretch(rng), 2) + 0.0,
        "M1": np.round(rot(theta1) @ _stretch(rng), 2) + 0.0,
        "t": float(_TIMES[rng.integers(len(_TIMES))]),
        "A": A,
        "axis": axis,
        "angle_deg": int(rng.integers(40, 161)),
    }


# ---------------------------------------------------------------------------
# for the hidden tests
# ---------------------------------------------------------------------------

# Matrices on which a hand-written knob goes wrong: a negative trace, m11 + m22 = 0
# (where tan is undefined), det < 0, and entries far from 1.
HARD_MATRICES = [
    ("a matrix with negative trace", np.array([[-2.0, 0.5], [-1.0, -1.0]])),
    ("a matrix with m11 + m22 = 0", np.array([[1.0, -2.0], [3.0, -1.0]])),
    ("a matrix with det < 0", np.array([[0.5, 2.0], [1.5, -0.3]])),
    ("a matrix with large entries", np.array([[300.0, -410.0], [120.0, 95.0]])),
]


def graded_student_id():
    """The id of the submission being graded, or None outside ``nbgrader autograde``.

    nbgrader runs a submission in ``autograded/<student id>/<assignment>/`` (its default
    ``CourseDirectory.directory_structure``) with ``NBGRADER_EXECUTION=autograde``.
    """
    if os.environ.get("NBGRADER_EXECUTION") != "autograde":
        return None
    here = Path.cwd()
    if here.name != ASSIGNMENT or here.parent.parent.name != "autograded":
        raise AssertionError(
            f"Graded in {here}, not in autograded/<student id>/{ASSIGNMENT}/: the hidden "
            "tests need nbgrader's default directory_structure to know whose work this is."
        )
    return here.parent.name


def own_numbers(typed_id):
    """The numbers of the student being graded, after checking the id they typed.

    Raises AssertionError when `typed_id` is not the id of the submission being graded:
    a notebook run with another student's id holds answers to another student's numbers.
    """
    try:
        sid = _normal_id(typed_id)
    except ValueError as err:
        raise AssertionError(str(err)) from None
    graded = graded_student_id()
    if graded is not None and _normal_id(graded) != sid:
        raise AssertionError(
            f"STUDENT_ID is {typed_id!r}, but this is the submission of {graded!r}: the "
            "answers belong to someone else's numbers. Set STUDENT_ID to your own id."
        )
    return student_numbers(graded if graded is not None else sid)


# Where a question asks for a derivation, these may not appear in the answer's code.
_BANNED_MODULES = ("polar2d", "scipy", "sympy", "transforms3d", "pytransform3d")
_BANNED_NAMES = {
    "svd", "eig", "eigh", "polar", "sqrtm", "knob_angle", "knob_vector", "decompose",
    "eval", "exec", "compile", "__import__", "importlib", "getattr", "globals", "vars",
}  # fmt: skip


def _top_module(obj):
    name = obj.__name__ if isinstance(obj, types.ModuleType) else getattr(obj, "__module__", "")
    return (name or "").split(".")[0]


def _code_names(code):
    """Every global and attribute name a code object (and the code nested in it) uses."""
    names = set(code.co_names)
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            names |= _code_names(const)
    return names


def _looked_into(obj):
    """Functions whose code is read too: the notebook's, and any module's outside the
    standard library and numpy (a helper module handed in with the notebook)."""
    top = _top_module(obj)
    return top != "numpy" and top not in sys.stdlib_module_names


def _shortcuts(func, seen):
    """The names of library calls that `func`, or a function of the notebook it calls, uses."""
    if isinstance(func, functools.partial):
        func = func.func
    func = inspect.unwrap(func)
    if _top_module(func) in _BANNED_MODULES:
        yield f"{func.__module__}.{getattr(func, '__name__', '?')}"
        return
    if not isinstance(func, types.FunctionType):  # an object with a __call__ method
        call = inspect.getattr_static(type(func), "__call__", None)
        if isinstance(call, types.FunctionType):
            yield from _shortcuts(call, seen)
        return
    code = func.__code__
    if code in seen:
        return
    seen.add(code)
    scope = dict(func.__globals__)
    for var, cell in zip(code.co_freevars, func.__closure__ or (), strict=True):
        scope[var] = cell.cell_contents
    for name in sorted(_code_names(code) | set(code.co_freevars)):
        obj = scope.get(name)
        if obj is not None and _top_module(obj) in _BANNED_MODULES:
            yield f"{name} (from {_top_module(obj)})"
        elif callable(obj) and not isinstance(obj, type) and _looked_into(obj):
            yield from _shortcuts(obj, seen)
        elif name in _BANNED_NAMES:
            yield name


def refuse_shortcuts(func, name, instead):
    """Raise AssertionError if `func` gets its answer from a library instead of deriving it.

    Looks at the names in the function's code: a module or function of polar2d or
    scipy (however imported or renamed), numpy's ``svd``/``eig``, and ways to hide a
    call (``eval``, ``getattr``, ...); functions of the notebook that it calls are
    looked into as well. `instead` says what to do.
    """
    if not callable(func):
        raise AssertionError(f"{name} must be a function: def {name}(M): ...")
    found = sorted(set(_shortcuts(func, set())))
    if found:
        raise AssertionError(
            f"{name} uses {', '.join(found)}. This question asks for the derivation, so the "
            f"answer may not be one library call away. {instead}"
        )


def _as_array(value, name, shape):
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise AssertionError(f"{name} must be numbers, got {type(value).__name__}") from None
    if a.shape != shape:
        raise AssertionError(f"{name} must have shape {shape}, got {a.shape}")
    if not np.isfinite(a).all():
        raise AssertionError(f"{name} contains NaN or infinity")
    return a


def assert_close(value, expected, name, mistakes=(), atol=2e-3, up_to_sign=False):
    """Pass if `value` equals `expected` within `atol`; else name the mistake it matches.

    `mistakes` is a list of ``(wrong_value, message)``. With `up_to_sign`, ``-value``
    counts as ``value`` (a quaternion and its negative are one rotation).
    """
    expected = np.asarray(expected, dtype=float)
    a = _as_array(value, name, expected.shape)
    signs = (1, -1) if up_to_sign else (1,)

    def meets(target):
        target = np.asarray(target, dtype=float)
        return target.shape == a.shape and any(
            np.allclose(sign * a, target, rtol=0, atol=atol) for sign in signs
        )

    if meets(expected):
        return
    for wrong, message in mistakes:
        if meets(wrong):
            raise AssertionError(f"{name}: {message}")
    raise AssertionError(f"{name} is not right (to within {atol:g}).")


def _same_angle(a, b, atol):
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi) <= atol


def assert_angle(value, expected, name, mistakes=(), atol=2e-3):
    """Like :func:`assert_close` for an angle in radians, equal modulo a full turn.

    Degrees for radians and the half-turn-off zero of the knob are always diagnosed.
    """
    v = float(_as_array(value, name, ()))
    if _same_angle(v, expected, atol):
        return
    if _same_angle(math.radians(v), expected, atol):
        raise AssertionError(f"{name} looks like degrees; give it in radians (np.deg2rad).")
    if _same_angle(v, expected + math.pi, atol):
        raise AssertionError(
            f"{name} is half a turn off: R(θ)ᵀM is symmetric there too, but its trace is "
            "negative. np.arctan2(y, x) picks the zero with trace ≥ 0; np.arctan(y / x) "
            "does not."
        )
    for wrong, message in mistakes:
        if _same_angle(v, float(wrong), atol):
            raise AssertionError(f"{name}: {message}")
    raise AssertionError(f"{name} is not right (to within {atol:g} rad).")

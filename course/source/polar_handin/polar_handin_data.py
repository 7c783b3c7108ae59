"""Each student's numbers for the hand-in, and the checks its hidden tests share.

Shipped with the assignment, so a student's notebook can make their numbers. The hidden
tests never use the copy that comes back with a submission: the grader runs them in its
own process, importing this module from the course's ``source/`` folder (see
``polar2d.handin`` and course/README.md).

- :func:`student_numbers` turns a student id into that student's matrices: the id is
  hashed (SHA-256) into the seed of a numpy generator, so the same id always gives the
  same numbers and two ids practically never share them.
- :func:`own_numbers` is what the hidden tests call: it checks that the id typed in the
  notebook is the id of the submission being graded, and returns that student's numbers.
- :func:`graded_matrices` and :func:`call` feed an answer's function; :func:`own_angle`
  finds what a student's own knob gives, and :func:`own_slip` which slip a student's
  turn in question 7 has, for marking later answers on it (error carried forward).
- :func:`check_close` and :func:`check_angle` compare an answer with the expected
  value and name the usual mistake when they see one, without printing the answer;
  they say whether the answer was right only for the student's own earlier answer.

Only the numbers live here. The expected answers are computed in the hidden tests,
which students never see.
"""

import hashlib
import math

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
        (question 6); ``bend_deg`` (whole degrees, 110-170), ``weights`` (upper arm,
        forearm: two decimals, summing to 1, the forearm's 0.2-0.35 or 0.65-0.8),
        ``elbow`` and ``vertex`` (question 7: an elbow at whole and half units, a
        vertex within half a unit of it).

    Examples
    --------
    >>> d = student_numbers("jdoe1")
    >>> sorted(d)  # doctest: +NORMALIZE_WHITESPACE
    ['A', 'M0', 'M1', 'alpha_deg', 'angle_deg', 'axis', 'bend_deg', 'elbow', 'phi_deg', 't',
     'vertex', 'weights']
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
    numbers = {
        "alpha_deg": int(rng.integers(-60, 61)),
        "phi_deg": int(rng.integers(100, 161)),
        "M0": np.round(rot(theta0) @ _stretch(rng), 2) + 0.0,
        "M1": np.round(rot(theta1) @ _stretch(rng), 2) + 0.0,
        "t": float(_TIMES[rng.integers(len(_TIMES))]),
        "A": A,
        "axis": axis,
        "angle_deg": int(rng.integers(40, 161)),
    }
    # question 7, drawn after the others so that their numbers stay as they were
    forearm = round(float(rng.uniform(0.2, 0.35)), 2)  # not near 1/2, where blends agree
    if rng.random() < 0.5:
        forearm = round(1 - forearm, 2)
    elbow = np.array([rng.integers(2, 5) / 2, rng.integers(-2, 3) / 2])
    off = [rng.uniform(-0.3, 0.3), rng.choice([-1, 1]) * rng.uniform(0.2, 0.35)]
    numbers.update(
        bend_deg=int(rng.integers(110, 171)),
        weights=np.array([round(1 - forearm, 2), forearm]),
        elbow=elbow,
        vertex=np.round(elbow + off, 2) + 0.0,
    )
    return numbers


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


def _graded_student():
    """The id of the submission being graded (its folder), or None outside the grader."""
    try:
        from polar2d.handin import graded_student
    except ImportError:
        return None
    return graded_student()


def own_numbers(typed_id):
    """The numbers of the student being graded, after checking the id they typed.

    Raises AssertionError when `typed_id` is not the id of the submission being graded:
    a notebook run with another student's id holds answers to another student's numbers.
    Outside the grader (``nbgrader validate``) the typed id is taken as it is.
    """
    try:
        sid = _normal_id(typed_id)
    except ValueError as err:
        raise AssertionError(str(err)) from None
    graded = _graded_student()
    if graded is not None and _normal_id(graded) != sid:
        raise AssertionError(
            f"STUDENT_ID is {typed_id!r}, but this is the submission of {graded!r}: the "
            "answers belong to someone else's numbers. Set STUDENT_ID to your own id."
        )
    return student_numbers(graded if graded is not None else sid)


def graded_matrices(numbers, rng=None):
    """The matrices an answer's function is called on, as ``(what, M)`` pairs: the
    student's M0 and M1, :data:`HARD_MATRICES`, and two drawn afresh each time (so no
    table of answers can stand in for the function)."""
    rng = np.random.default_rng() if rng is None else rng
    drawn = []
    while len(drawn) < 2:
        M = np.round(rng.uniform(-3, 3, size=(2, 2)), 2)
        if abs(np.linalg.det(M)) > 0.3 and abs(np.trace(M)) > 0.3:
            drawn.append(("a matrix drawn at random", M))
    return [("your M0", numbers["M0"]), ("your M1", numbers["M1"]), *HARD_MATRICES, *drawn]


def call(func, *args, what):
    """`func` on fresh copies of `args`; anything it raises becomes an AssertionError
    that starts with `what` (such as "knob on your M0")."""
    if not callable(func):
        raise AssertionError(f"{what}: the answer must be a function, def name(M): ...")
    try:
        return func(*(np.array(a, dtype=float) for a in args))
    except AssertionError as err:
        raise AssertionError(f"{what}: {err}") from None
    except Exception as err:  # the student's function: whatever it raises
        raise AssertionError(f"{what}: it raised {type(err).__name__}: {err}") from None


CARRIED_FORWARD = (
    "Error carried forward: your knob gives the other angle at which R(θ)ᵀM is symmetric "
    "(half a turn from θ*), and this answer is right for what your knob gives, so it gets "
    "its points. That slip costs question 2's points only."
)


CARRIED_FORWARD_TURN = (
    "Error carried forward: your q7_turn has a slip (the half angle of the dual complex "
    "number, or the two weights swapped), and this answer is right for that turn, so it "
    "gets its points. That slip costs q7_turn's point only."
)


def own_slip(value, slips, atol=2e-3):
    """The angle of `slips` that a student's earlier answer `value` is (modulo a full
    turn), for error carried forward; None if it is none of them or not one number.

    >>> own_slip(0.5 + 2 * math.pi, [0.25, 0.5]), own_slip("half", [0.5])
    (0.5, None)
    """
    try:
        v = float(_as_array(value, "value", ()))
    except (AssertionError, TypeError):
        return None
    return next((float(s) for s in slips if _same_angle(v, float(s), atol)), None)


def own_angle(knob, M, theta):
    """The root that the student's `knob` gives on `M`, for error carried forward.

    R(θ)ᵀM is symmetric at two angles: `theta` (θ*, the one with trace ≥ 0) and
    θ* + π. If `knob(M)` is one of them, that root is returned (exactly); if it is
    neither, fails, or `knob` is None, None: only a knob that found a root of the
    question's equation is carried forward.
    """
    if knob is None:
        return None
    try:
        value = float(_as_array(call(knob, M, what="knob"), "knob", ()))
    except AssertionError:
        return None
    for root in (theta, theta + math.pi):
        if _same_angle(value, root, 2e-3):
            return root
    return None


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


def check_close(value, expected, name, mistakes=(), atol=2e-3, up_to_sign=False, carried=()):
    """Check `value` against `expected` (within `atol`): False if it is right; else
    AssertionError naming the mistake it matches.

    `mistakes` is a list of ``(wrong_value, message)``. With `up_to_sign`, ``-value``
    counts as ``value`` (a quaternion and its negative are one rotation). A value in
    `carried` (what the student's own earlier answer gives) passes too, and then the
    result is True, so the test can say so (error carried forward).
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
        return False
    if any(meets(c) for c in carried):
        return True
    for wrong, message in mistakes:
        if meets(wrong):
            raise AssertionError(f"{name}: {message}")
    raise AssertionError(f"{name} is not right (to within {atol:g}).")


def _same_angle(a, b, atol):
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi) <= atol


def check_angle(value, expected, name, mistakes=(), atol=2e-3, carried=(), knob=True):
    """Like :func:`check_close` for an angle in radians, equal modulo a full turn.

    Degrees for radians are always diagnosed, and with `knob` (an angle of the polar
    form) the half-turn-off zero of the knob.
    """
    v = float(_as_array(value, name, ()))
    if _same_angle(v, expected, atol):
        return False
    if any(_same_angle(v, float(c), atol) for c in carried):
        return True
    if _same_angle(math.radians(v), expected, atol):
        raise AssertionError(f"{name} looks like degrees; give it in radians (np.deg2rad).")
    if knob and _same_angle(v, expected + math.pi, atol):
        raise AssertionError(
            f"{name} is half a turn off: R(θ)ᵀM is symmetric there too, but its trace is "
            "negative. np.arctan2(y, x) picks the zero with trace ≥ 0; np.arctan(y / x) "
            "does not."
        )
    for wrong, message in mistakes:
        if _same_angle(v, float(wrong), atol):
            raise AssertionError(f"{name}: {message}")
    raise AssertionError(f"{name} is not right (to within {atol:g} rad).")

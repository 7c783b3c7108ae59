"""Tests of the self-check checkers in polar2d.exercises (one module per lesson).

The expected answers are computed here in a different way from the checkers (SVD
polar factors, explicit formulas, scipy when it helps), so a wrong checker fails.
"""

import math
import re
import subprocess
import sys

import numpy as np
import pytest

from polar2d import exercises as ex

# A few things a student might type instead of a number.
WEIRD = [
    "half",
    "",
    "1/0",
    "nan",
    True,
    1 + 2j,
    [1, 2, 3],
    {"a": 1},
    float("nan"),
    float("inf"),
    print,
]

M_KNOB = np.array([[1.0, -2.0], [3.0, 1.0]])
A_TRS = np.array(
    [
        [math.cos(0.4) * 2.0, -math.sin(0.4) * 0.5, 3.0],
        [math.sin(0.4) * 2.0, math.cos(0.4) * 0.5, -1.5],
        [0.0, 0.0, 1.0],
    ]
)
SHEAR = np.array([[1.0, 1.0], [0.0, 1.0]])


def _svd_rotation_polar(M):
    """Rotation-form polar factors (R a rotation) from the SVD, as a reference."""
    U, sig, Vt = np.linalg.svd(M)
    D = np.diag([1.0, np.linalg.det(U @ Vt)])
    R = U @ D @ Vt
    S = R.T @ M
    if np.trace(S) < 0:  # the other root of the knob: R -> -R
        R, S = -R, -S
    return R, S


def _theta_star(M):
    R, _ = _svd_rotation_polar(M)
    return math.atan2(R[1, 0], R[0, 0])


# One call per checker with the placeholder, a right answer and a wrong one.
CASES = {
    "check_halfway_area": (lambda a: ex.check_halfway_area(a), 0.5, 1.0),
    "check_collapse_t": (lambda a: ex.check_collapse_t(a), 0.5, 0.25),
    # halfway area 0.6: cos(phi) = 2 * 0.6 - 1
    "check_turn_for_area": (
        lambda a: ex.check_turn_for_area(a),
        math.degrees(math.acos(0.2)),
        90.0,
    ),
    "check_knob_angle": (
        lambda a: ex.check_knob_angle(M_KNOB, a),
        _theta_star(M_KNOB),
        0.3,
    ),
    "check_polar_halfway_area": (lambda a: ex.check_polar_halfway_area(a), 2.25, 1.25),
    "check_why_lerp_s": (lambda a: ex.check_why_lerp_s(a), "c", "b"),
    "check_stretch_blend_area": (lambda a: ex.check_stretch_blend_area(a), 1.125, 1.0),
    "check_translation": (lambda a: ex.check_translation(A_TRS, a), [3.0, -1.5], [1.0, 1.0]),
    "check_column_scales": (
        lambda a: ex.check_column_scales(A_TRS, a),
        [2.0, 0.5],
        [1.0, 1.0],
    ),
    "check_column_angle": (lambda a: ex.check_column_angle(SHEAR, a), 45.0, 90.0),
    "check_negative_eigenvalues": (lambda a: ex.check_negative_eigenvalues(a), 1, 2),
    "check_degenerate_matrix": (
        lambda a: ex.check_degenerate_matrix(a),
        [[2.0, 3.0], [3.0, -2.0]],
        [[1.0, 3.0], [3.0, 1.0]],
    ),
    "check_shortest_arc": (lambda a: ex.check_shortest_arc(a), 172.5, 82.5),
    # lesson 7: a quarter turn about x halves the volume halfway (cos^2 45 deg)
    "check_halfway_det_3d": (lambda a: ex.check_halfway_det_3d(a), 0.5, 1.0),
    # the quarter turn about (2, 1, 2): (cos 45°, sin 45° (2, 1, 2) / 3)
    "check_quaternion": (
        lambda a: ex.check_quaternion(a),
        [math.sqrt(0.5), *(math.sqrt(0.5) * np.array([2.0, 1.0, 2.0]) / 3)],
        [1, 0, 0, 0],
    ),
    "check_degrees_of_freedom": (lambda a: ex.check_degrees_of_freedom(a, 6), 3, 9),
    # lesson 8, by complex numbers: smoothstep of v = 1/4; the forearm turns z about 1 by i
    "check_falloff_weights": (
        lambda a: ex.check_falloff_weights(a),
        [27 / 32, 5 / 32],
        [0.5, 0.5],
    ),
    "check_skinned_vertex": (
        lambda a: ex.check_skinned_vertex(a),
        (
            lambda z: [
                (0.3 * z + 0.7 * ((z - 1) * 1j + 1)).real,
                (0.3 * z + 0.7 * ((z - 1) * 1j + 1)).imag,
            ]
        )(1.2 + 0.1j),  # fmt: skip
        [1.2, 0.1],
    ),
    "check_short_way": (lambda a: ex.check_short_way(a), -180.0, 0.0),
    "check_dual_complex": (
        lambda a: ex.check_dual_complex(a),
        (lambda h, d: [h.real, h.imag, d.real, d.imag])(
            np.exp(1j * math.pi / 4), 0.5 * np.exp(-1j * math.pi / 4) * (1 - 1j)
        ),
        [1, 0, 0, 0],
    ),
}


def test_every_public_checker_is_covered():
    checkers = {n for n in ex.__all__ if n.startswith("check_")}
    assert checkers - {"check_knob_function"} == set(CASES)


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("placeholder", [..., None])
def test_placeholder_says_not_answered(name, placeholder):
    call, _, _ = CASES[name]
    fb = call(placeholder)
    assert isinstance(fb, ex.Feedback)
    assert not fb.ok and not fb.answered
    assert "Not answered yet" in fb.message
    assert "Not answered yet" in repr(fb)


@pytest.mark.parametrize("name", sorted(CASES))
def test_right_and_wrong(name):
    call, right, wrong = CASES[name]
    good, bad = call(right), call(wrong)
    assert good.ok and good.answered, good.message
    assert not bad.ok and bad.answered, bad.message
    assert str(good).startswith("✔") and str(bad).startswith("✘")


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("weird", WEIRD, ids=repr)
def test_never_raises_on_odd_input(name, weird):
    call, _, _ = CASES[name]
    fb = call(weird)
    assert isinstance(fb, ex.Feedback)
    assert not fb.ok
    assert fb.message


def test_partly_filled_list_is_not_answered():
    fb = ex.check_translation(A_TRS, [..., ...])
    assert not fb.answered
    fb = ex.check_degenerate_matrix([[1, 0], [0, ...]])
    assert not fb.answered


def _numbers_in(text):
    """Numbers in `text`, but not the digits of names such as m11 or 2x2."""
    return [float(x) for x in re.findall(r"(?<![\w.])-?\d+(?:\.\d+)?(?!\w)", text)]


@pytest.mark.parametrize(
    "call, expected, wrong_answers",
    [
        (
            lambda a: ex.check_knob_angle(M_KNOB, a),
            [_theta_star(M_KNOB), math.degrees(_theta_star(M_KNOB))],
            [0.0, 1.0, -2.0, 3.0, 100.0, _theta_star(M_KNOB) + math.pi],
        ),
        (
            lambda a: ex.check_polar_halfway_area(a),
            [2.25],
            [0.0, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, -1.0],
        ),
        (
            lambda a: ex.check_stretch_blend_area(a),
            [1.125],
            [0.0, 1.0, 1.25, 1.5, 0.75, 0.9, 2.0, 1.0607],
        ),
        (
            lambda a: ex.check_column_scales(A_TRS, a),
            [2.0, 0.5],
            [[0.0, 0.0], [0.5, 2.0], [4.0, 0.25], list(np.diag(A_TRS)[:2]), [1.0, 7.0]],
        ),
        (
            lambda a: ex.check_translation(A_TRS, a),
            [3.0, -1.5],
            [[0.0, 0.0], [-1.5, 3.0], list(A_TRS[:2, 0]), [1.0, 1.0]],
        ),
        (
            lambda a: ex.check_column_angle(SHEAR, a),
            [45.0, math.pi / 4],
            [0.0, 90.0, 30.0, math.pi / 4 * 1.5, 60.0],
        ),
        (
            lambda a: ex.check_shortest_arc(a),
            [172.5, -187.5],
            [0.0, 82.5, 180.0, 150.0, -120.0, 175.0],
        ),
    ],
)
def test_wrong_answers_do_not_reveal_the_answer(call, expected, wrong_answers):
    for wrong in wrong_answers:
        fb = call(wrong)
        assert not fb.ok, (wrong, fb.message)
        for number in _numbers_in(fb.message):
            for e in expected:
                assert abs(number - e) > 0.01 * max(1.0, abs(e)), (wrong, fb.message)


def test_lesson1_hints_do_not_state_the_area():
    # 0.5 is also the t of the question; the hint may say "t = 0.5" and "0.5 * I"
    for wrong in [0.0, 1.0, math.sqrt(0.5), 0.3, -1.0, 2.0]:
        text = ex.check_halfway_area(wrong).message
        text = text.replace("t = 0.5", "").replace("0.5 * I + 0.5 * R", "")
        assert "0.5" not in text and "1/2" not in text, text


def test_halfway_area_matches_formula():
    # det((1 - t) I + t R(phi)) = (1 - t)^2 + 2 t (1 - t) cos(phi) + t^2, at t = 1/2
    phi = math.pi / 2
    area = 0.25 + 0.5 * math.cos(phi) + 0.25
    assert ex.check_halfway_area(area).ok
    assert ex.check_halfway_area(area + 0.02).ok is False
    assert "lengths" in ex.check_halfway_area(math.sqrt(area)).message


def test_collapse_t_is_where_det_vanishes():
    ts = np.linspace(0, 1, 100001)
    dets = [np.linalg.det((1 - t) * np.eye(2) - t * np.eye(2)) for t in ts[::1000]]
    t_min = ts[::1000][int(np.argmin(np.abs(dets)))]
    assert ex.check_collapse_t(t_min).ok
    assert "rotation" in ex.check_collapse_t(1.0).message


@pytest.mark.parametrize("seed", range(5))
def test_knob_angle_against_svd_reference(seed):
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(2, 2))
    theta = _theta_star(M)
    assert ex.check_knob_angle(M, theta).ok
    assert ex.check_knob_angle(M, theta + 2 * math.pi).ok  # same angle, other name
    other = ex.check_knob_angle(M, theta + math.pi)
    assert not other.ok and "negative trace" in other.message
    deg = ex.check_knob_angle(M, math.degrees(theta))
    if abs(theta) > 0.05:
        assert not deg.ok and "degrees" in deg.message


def test_knob_angle_degenerate_accepts_anything():
    assert ex.check_knob_angle([[1, 0], [0, -1]], 1.234).ok


def _knob_right(M):
    (m11, m12), (m21, m22) = M
    v = np.array([m11 + m22, m21 - m12])
    n = np.hypot(*v)
    if n == 0:
        return 1.0, 0.0
    return v[0] / n, v[1] / n


def _knob_no_degenerate(M):
    (m11, m12), (m21, m22) = M
    v = np.array([m11 + m22, m21 - m12])
    return tuple(v / np.hypot(*v))


def _knob_atan(M):
    (m11, m12), (m21, m22) = M
    th = np.arctan((m21 - m12) / (m11 + m22))
    return np.cos(th), np.sin(th)


def _knob_other_way(M):  # -v / |v|: the other zero, where trace(S) < 0
    c, s = _knob_right(M)
    return -c, -s


def _knob_not_normalised(M):
    (m11, m12), (m21, m22) = M
    return m11 + m22, m21 - m12


def _knob_swapped(M):
    c, s = _knob_right(M)
    return s, c


def _knob_raises(M):
    raise ZeroDivisionError("float division by zero")


def _knob_placeholder(M):
    c, s = ..., ...
    return c, s


@pytest.mark.parametrize(
    "fn, ok, words",
    [
        (_knob_right, True, "every test matrix"),
        (_knob_no_degenerate, False, "NaN"),
        (_knob_atan, False, "np.arctan, which is trigonometry"),
        (_knob_other_way, False, "other solution"),
        (_knob_not_normalised, False, "unit vector"),
        (_knob_swapped, False, "not symmetric"),
        (_knob_raises, False, "ZeroDivisionError"),
        (lambda M: 1.0, False, "two numbers"),
        (lambda M: (1, 2, 3), False, "two numbers"),
        (lambda M: (1.0, 0.0), False, "not symmetric"),
        ("def", False, "function"),
    ],
)
def test_knob_function(fn, ok, words):
    fb = ex.check_knob_function(fn)
    assert fb.ok is ok, fb.message
    assert words in fb.message


def test_knob_function_placeholder_body_is_not_answered():
    assert not ex.check_knob_function(_knob_placeholder).answered
    assert not ex.check_knob_function(...).answered


def test_polar_halfway_area_against_svd_reference():
    M0, M1 = np.eye(2), 2 * np.array([[0.0, -1.0], [1.0, 0.0]])
    _, S0 = _svd_rotation_polar(M0)
    _, S1 = _svd_rotation_polar(M1)
    area = np.linalg.det(0.5 * S0 + 0.5 * S1)
    assert ex.check_polar_halfway_area(area).ok
    assert "naive lerp" in ex.check_polar_halfway_area(np.linalg.det(0.5 * (M0 + M1))).message


def test_stretch_blend_area_against_eigenvalues_and_minkowski():
    S0, S1 = np.eye(2), np.diag([2.0, 0.5])
    # the eigenvalues of a blend of two diagonal matrices are the blends of the diagonals
    area = math.prod(np.linalg.eigvalsh(0.5 * S0 + 0.5 * S1))
    assert ex.check_stretch_blend_area(area).ok
    # Minkowski: sqrt(det) of the blend >= blend of sqrt(det) = 1
    assert math.sqrt(area) >= 1.0
    assert "blend of the areas" in ex.check_stretch_blend_area(1.0).message
    assert "average of the two stretch factors" in ex.check_stretch_blend_area(1.25).message
    assert "one axis" in ex.check_stretch_blend_area(0.75).message
    assert "Minkowski" in ex.check_stretch_blend_area(0.9).message


def test_why_lerp_s_has_exactly_one_right_choice():
    right = [k for k in ex.WHY_LERP_S_CHOICES if ex.check_why_lerp_s(k).ok]
    assert right == ["c"]
    assert ex.check_why_lerp_s(" (C) ").ok  # forgiving about case and brackets
    assert "Choose one of" in ex.check_why_lerp_s("f").message


def test_translation_and_scales_hints():
    assert "order" in ex.check_translation(A_TRS, [-1.5, 3.0]).message
    assert "column" in ex.check_translation(A_TRS, A_TRS[:2, 0]).message
    assert "squared" in ex.check_column_scales(A_TRS, [4.0, 0.25]).message
    assert "order" in ex.check_column_scales(A_TRS, [0.5, 2.0]).message
    assert "diagonal" in ex.check_column_scales(A_TRS, np.diag(A_TRS)[:2]).message


def test_column_angle_of_a_rotation_is_a_right_angle():
    R = np.array([[math.cos(1.0), -math.sin(1.0)], [math.sin(1.0), math.cos(1.0)]])
    assert ex.check_column_angle(R, 90.0).ok
    assert "radians" in ex.check_column_angle(SHEAR, math.pi / 4).message


def test_negative_eigenvalues_reference():
    M = np.array([[0.5, 2.0], [1.5, -0.3]])  # det < 0
    _, S = _svd_rotation_polar(M)
    count = int(np.sum(np.linalg.eigvalsh(S) < 0))
    assert ex.check_negative_eigenvalues(count).ok
    assert not ex.check_negative_eigenvalues(0).ok
    assert not ex.check_negative_eigenvalues(1.5).ok


@pytest.mark.parametrize("seed", range(5))
def test_degenerate_matrix_random(seed):
    rng = np.random.default_rng(seed)
    a, b = rng.normal(size=2)
    M = np.array([[a, b], [b, -a]])  # symmetric, trace 0
    assert ex.check_degenerate_matrix(M).ok
    # and every theta really makes R^T M symmetric, checked directly
    for th in rng.uniform(-math.pi, math.pi, size=4):
        R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
        A = R.T @ M
        assert abs(A[0, 1] - A[1, 0]) < 1e-12
    assert not ex.check_degenerate_matrix(M + np.array([[0.1, 0], [0, 0]])).ok
    assert not ex.check_degenerate_matrix(M + np.array([[0, 0.1], [0, 0]])).ok


def test_degenerate_matrix_refuses_the_lessons_own_example():
    # the question asks for a matrix *other than* [[1, 0], [0, -1]]
    for M in ([[1, 0], [0, -1]], [[1.0, 0.0], [0.0, -1.0]], [["1", "0"], ["0", "-1"]]):
        fb = ex.check_degenerate_matrix(M)
        assert fb.answered and not fb.ok, fb.message
        assert "lesson's own example" in fb.message
    # ... and its hint does not hand over another answer
    assert "[[" not in ex.check_degenerate_matrix([[1, 0], [0, -1]]).message
    # its multiples and its negative are other matrices, and degenerate
    assert ex.check_degenerate_matrix([[2, 0], [0, -2]]).ok
    assert ex.check_degenerate_matrix([[-1, 0], [0, 1]]).ok
    assert ex.check_degenerate_matrix([[0, 1], [1, 0]]).ok


@pytest.mark.parametrize(
    "wrong, words",
    [
        ([[1, 1], [1, 1]], "m21 = m12, good"),
        ([[1, 2], [0, -1]], "m11 + m22 = 0, good"),
        ([[1, 2], [3, 4]], "two brackets"),
        ([[0, 0], [0, 0]], "zero matrix"),
        ([1, 0, 0, -1], "shape"),
        ("[[1, 0], [0, -1]]", "piece of text"),
    ],
)
def test_degenerate_matrix_typical_wrong_answers(wrong, words):
    fb = ex.check_degenerate_matrix(wrong)
    assert fb.answered and not fb.ok
    assert words in fb.message, fb.message


# The right answers of the number checkers, typed as text the apps accept.
AS_TEXT = {
    "check_halfway_area": ["1/2", "0.5", " 0,5 ", "2/4"],
    "check_collapse_t": ["1/2", "0.5", "0,5", " 1/2 "],
    "check_turn_for_area": ["78.46", "78,46", "-78.46"],
    "check_knob_angle": [repr(_theta_star(M_KNOB))],
    "check_polar_halfway_area": ["9/4", "2.25", "2,25"],
    "check_stretch_blend_area": ["9/8", "1.125", "1,125"],
    "check_column_angle": ["45", "90/2", "45.0"],
    "check_negative_eigenvalues": ["1", "2/2"],
    "check_shortest_arc": ["345/2", "172.5", "−187.5"],  # a Unicode minus, too
    "check_halfway_det_3d": ["1/2", "0.5", "0,5"],
    "check_degrees_of_freedom": ["3", "6/2"],
    "check_short_way": ["180", "−180", "360/2", "-180.0"],
}


@pytest.mark.parametrize("name", sorted(AS_TEXT))
def test_numbers_typed_as_text_are_read_like_the_apps_do(name):
    call, _, wrong = CASES[name]
    for text in AS_TEXT[name]:
        fb = call(text)
        assert fb.ok and fb.answered, (text, fb.message)
    fb = call(str(wrong))
    assert fb.answered and not fb.ok, fb.message
    for text, words in [("1/x", "Could not read"), ("", "empty"), ("1/0", "Could not read")]:
        fb = call(text)
        assert fb.answered and not fb.ok
        assert words in fb.message, (text, fb.message)


def test_every_number_checker_reads_text():
    numeric = {n for n, (_, right, _) in CASES.items() if isinstance(right, (int, float))}
    assert numeric == set(AS_TEXT)


def test_collapse_t_fraction_wrong_answers():
    assert "rotation" in ex.check_collapse_t("0/1").message
    assert "rotation" in ex.check_collapse_t("1").message
    assert "between" in ex.check_collapse_t("3/2").message
    assert "Which t" in ex.check_collapse_t("1/4").message


def test_array_checkers_read_text_entries():
    assert ex.check_translation(A_TRS, ["3", "-3/2"]).ok
    assert ex.check_column_scales(A_TRS, ["2", "1/2"]).ok
    assert "order" in ex.check_column_scales(A_TRS, ["1/2", "2"]).message
    fb = ex.check_translation(A_TRS, ["3", "one"])
    assert fb.answered and not fb.ok and "Could not read 'one'" in fb.message
    fb = ex.check_degenerate_matrix([["1/2", "2"], ["2", "-1/2"]])
    assert fb.ok, fb.message


def test_knob_function_messages_show_each_matrix_once():
    def nan_knob(M):
        return float("nan"), 0.0

    def degenerate_nan(M):
        c, s = _knob_no_degenerate(M)
        return c, s

    for fn in (nan_knob, degenerate_nan, _knob_swapped, _knob_not_normalised, _knob_other_way):
        text = ex.check_knob_function(fn).message
        assert text.count("[[") == 1, text
        assert "\n" not in text, text
    text = ex.check_knob_function(degenerate_nan).message
    assert "the degenerate matrix [[1, 0], [0, -1]]," in text, text


def test_shortest_arc_against_angle_blend():
    th0, th1, t = math.radians(150), math.radians(-120), 0.25
    d = math.atan2(math.sin(th1 - th0), math.cos(th1 - th0))
    expected = math.degrees(th0 + t * d)
    assert ex.check_shortest_arc(expected).ok
    assert ex.check_shortest_arc(expected - 360).ok
    assert "long way" in ex.check_shortest_arc(82.5).message
    kw = dict(theta0_deg=170, theta1_deg=-170, t=0.25)
    assert ex.check_shortest_arc(175.0, **kw).ok
    assert "long way" in ex.check_shortest_arc(85.0, **kw).message
    # exactly half a turn apart: the wrap to (-180, 180] makes it counter-clockwise
    assert ex.check_shortest_arc(0.0, theta0_deg=-90, theta1_deg=90, t=0.5).ok
    assert not ex.check_shortest_arc(180.0, theta0_deg=-90, theta1_deg=90, t=0.5).ok
    assert ex.check_shortest_arc(-45.0, theta0_deg=0, theta1_deg=270, t=0.5).ok


def test_feedback_display():
    fb = ex.Feedback(False, "a <b> & c")
    assert not fb
    assert "&lt;b&gt;" in fb._repr_html_()
    assert repr(fb) == str(fb) == "✘ Not yet: a <b> & c"
    assert bool(ex.Feedback(True, "x"))


def test_one_module_per_lesson_each_small():
    from pathlib import Path

    pkg = Path(ex.__file__).parent
    names = sorted(p.name for p in pkg.glob("*.py"))
    assert names == [
        "__init__.py",
        "_feedback.py",
        "_forbid.py",
        "lesson1.py",
        "lesson2.py",
        "lesson3.py",
        "lesson4.py",
        "lesson5.py",
        "lesson7.py",
        "lesson8.py",
    ]
    for p in pkg.glob("*.py"):
        n = len(p.read_text(encoding="utf-8").splitlines())
        assert n < 400, f"{p.name} has {n} lines"


def test_every_checker_name_imports_from_the_package():
    import importlib

    for name in ex.__all__:
        assert hasattr(ex, name), name
    # and each lesson module lists what the package re-exports from it
    found = []
    for n in (1, 2, 3, 4, 5, 7, 8):
        mod = importlib.import_module(f"polar2d.exercises.lesson{n}")
        for name in mod.__all__:
            assert getattr(ex, name) is getattr(mod, name), name
        found += mod.__all__
    assert sorted(found) == sorted(set(ex.__all__) - {"Feedback"})


def test_imports_numpy_only():
    code = (
        "import sys, polar2d.exercises; "
        "bad = [m for m in ('matplotlib', 'ipywidgets', 'ipympl') if m in sys.modules]; "
        "print(bad); sys.exit(1 if bad else 0)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr

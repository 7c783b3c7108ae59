"""The helper shipped with the course hand-in, ``course/source/polar_handin/polar_handin_data.py``:
each student's numbers, the id check, what a student's own knob gives (error carried
forward), the comparisons.

(The hand-in under nbgrader, end to end: ``tests/test_course.py``.)
"""

import doctest
import importlib.util
from pathlib import Path

import numpy as np
import pytest

import polar2d as p2
from polar2d.handin import graded

SOURCE = Path(__file__).resolve().parents[1] / "course" / "source" / "polar_handin"
NAME = "polar_handin"


def load_helper():
    spec = importlib.util.spec_from_file_location(
        "polar_handin_data", SOURCE / "polar_handin_data.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


h = load_helper()


def test_helper_doctests():
    assert doctest.testmod(h).failed == 0


def test_numbers_follow_the_id_and_only_the_id():
    a = h.student_numbers("jdoe1")
    assert all(np.array_equal(a[k], v) for k, v in h.student_numbers("  JDOE1 ").items())
    others = [h.student_numbers(f"student{i}") for i in range(50)]
    assert len({o["M0"].tobytes() for o in others}) == 50
    for bad in (..., None, "", "  ", 12345):
        with pytest.raises(ValueError, match="STUDENT_ID"):
            h.student_numbers(bad)


def test_every_students_numbers_make_the_questions_work():
    """What each question relies on holds for every id (600 of them)."""
    for i in range(600):
        d = h.student_numbers(f"s{i:03d}")
        for M in (d["M0"], d["M1"]):
            assert np.linalg.det(M) > 0.2  # a rotation times a clear stretch
        theta0, theta1 = p2.knob_angle(d["M0"]), p2.knob_angle(d["M1"])
        assert abs(theta1 - theta0) > np.pi + 0.3  # the raw angles go the long way round
        assert np.deg2rad(25) < abs(p2.wrap_angle(theta1 - theta0)) < np.deg2rad(165)  # no tie
        assert d["t"] != 0.5
        L = d["A"][:2, :2]
        a, b = L[:, 0], L[:, 1]
        assert abs(np.degrees(np.arccos(a @ b / np.linalg.norm(a) / np.linalg.norm(b))) - 90) > 10
        assert np.array_equal(d["A"][2], [0, 0, 1]) and np.linalg.det(L) > 0.2
        assert 100 <= d["phi_deg"] <= 160 and 40 <= d["angle_deg"] <= 160
        assert float(np.linalg.norm(d["axis"])).is_integer()
        _question_7_works(d)


def _rotated(angle, p, about):
    return about + p2.rotation(angle) @ (p - about)


def _question_7_works(d):
    """Question 7's numbers: a bent elbow, weights away from 1/2, a vertex off the elbow,
    and every mistake its hidden tests name at least twice the tolerance from the answer
    (so a wrong method is never taken for the right one)."""
    (w0, w), c, p = d["weights"], d["elbow"], d["vertex"]
    phi = np.deg2rad(d["bend_deg"])
    assert 110 <= d["bend_deg"] <= 170 and w0 + w == pytest.approx(1, abs=1e-12)
    assert 0.15 - 1e-9 <= abs(w - 0.5) <= 0.3 + 1e-9 and np.linalg.norm(p - c) >= 0.2
    bones = p2.elbow_bones(phi, joint=c)
    det = np.linalg.det(p2.blend_linear([d["weights"]], bones)[0, :2, :2])
    assert det == pytest.approx((1 - w) ** 2 + w**2 + 2 * w * (1 - w) * np.cos(phi))
    in_degrees = p2.blend_linear([d["weights"]], p2.elbow_bones(d["bend_deg"], joint=c))
    for wrong in (np.cos(phi / 2) ** 2, 1.0, np.sqrt(det), np.linalg.det(in_degrees[0, :2, :2])):
        assert abs(wrong - det) > 4e-3
    dual = p2.blend_dual([d["weights"]], bones)[0]
    turn = np.arctan2(dual[1, 0], dual[0, 0])  # 2 atan2 of the blend's complex part
    assert turn == pytest.approx(2 * np.arctan2(w * np.sin(phi / 2), w0 + w * np.cos(phi / 2)))
    linear = p2.blend_linear([d["weights"]], bones)[0]
    for wrong in (turn / 2, phi - turn, w * phi, np.arctan2(linear[1, 0], linear[0, 0])):
        assert abs(p2.wrap_angle(wrong - turn)) > 4e-3
    landing = p2.skin_dual([p], [d["weights"]], bones)[0]
    assert np.allclose(landing, _rotated(turn, p, c))  # about the elbow
    for wrong in (
        p2.skin_linear([p], [d["weights"]], bones)[0],
        p2.skin_polar([p], [d["weights"]], bones)[0],
        _rotated(w * phi, p, c),
        _rotated(turn, p, 0 * c),
        _rotated(w * phi, p, 0 * c),
        p,
        _rotated(turn / 2, p, c),  # the slips carried forward
        _rotated(phi - turn, p, c),
    ):
        assert np.abs(wrong - landing).max() > 4e-3


def test_own_numbers_checks_the_id_of_the_submission():
    assert np.array_equal(h.own_numbers("alice")["M0"], h.student_numbers("alice")["M0"])
    with pytest.raises(AssertionError, match="STUDENT_ID must be"):
        h.own_numbers(...)
    with graded("bob"):  # the grader, grading the submission in bob's folder
        assert np.array_equal(h.own_numbers(" Bob")["M1"], h.student_numbers("bob")["M1"])
        with pytest.raises(AssertionError, match="submission of 'bob'"):
            h.own_numbers("alice")


def test_functions_are_called_on_the_students_and_fresh_matrices():
    d = h.student_numbers("alice")
    first, second = h.graded_matrices(d), h.graded_matrices(d)
    assert [w for w, _ in first[:6]] == ["your M0", "your M1", *(w for w, _ in h.HARD_MATRICES)]
    assert not np.array_equal(first[-1][1], second[-1][1])  # drawn anew each time
    for _, M in first[-2:]:
        assert abs(np.linalg.det(M)) > 0.3 and abs(np.trace(M)) > 0.3
    assert h.call(lambda M: M.sum(), np.eye(2), what="f") == 2.0
    with pytest.raises(AssertionError, match="knob on your M0: it raised ZeroDivisionError"):
        h.call(lambda M: 1 / 0, np.eye(2), what="knob on your M0")
    with pytest.raises(AssertionError, match="must be a function"):
        h.call(0.5, np.eye(2), what="knob")
    M = np.eye(2)
    h.call(lambda A: A.fill(0), M, what="f")
    assert np.array_equal(M, np.eye(2))  # the function gets a copy


def _derived(M):
    (m11, m12), (m21, m22) = np.asarray(M, dtype=float)
    return np.arctan2(m21 - m12, m11 + m22)


def _arctan_knob(M):
    (m11, m12), (m21, m22) = M
    return np.arctan((m21 - m12) / (m11 + m22))


def test_only_a_knob_that_found_a_root_is_carried_forward():
    M = np.array([[-2.0, 0.5], [-1.0, -1.0]])  # negative trace: arctan picks the other root
    theta = p2.knob_angle(M)
    assert h.own_angle(_derived, M, theta) == theta
    assert h.own_angle(_arctan_knob, M, theta) == theta + np.pi
    for wrong in (lambda M: 0.0, lambda M: np.degrees(_derived(M)), lambda M: 1 / 0, None):
        assert h.own_angle(wrong, M, theta) is None
    carried = p2.rotation(theta + np.pi).T @ M
    assert h.check_close(carried, p2.polar(M)[1], "S", carried=[carried]) is True
    assert h.check_close(p2.polar(M)[1], p2.polar(M)[1], "S", carried=[carried]) is False
    assert h.check_angle(theta + np.pi, theta, "th", carried=[theta + np.pi]) is True
    with pytest.raises(AssertionError, match="half a turn off"):
        h.check_angle(theta + np.pi, theta, "th")


def test_only_a_slip_of_the_dual_blend_is_carried_forward():
    half, swapped = 0.4, 1.9  # the slips of a turn of 0.8 (the half angle, the weights)
    assert h.own_slip(half, [half, swapped]) == half
    assert h.own_slip(np.array(swapped + 2 * np.pi), [half, swapped]) == swapped
    for other in (0.8, 0.0, np.degrees(half), np.nan, [half, half], "half", None):
        assert h.own_slip(other, [half, swapped]) is None
    # a turn is not a knob: half a turn off is not named as the knob's other zero
    with pytest.raises(AssertionError, match="not right"):
        h.check_angle(0.8 + np.pi, 0.8, "q7_turn", knob=False)
    assert h.check_angle(half, 0.8, "q7_turn", carried=[half], knob=False) is True


def test_answers_are_compared_and_mistakes_named():
    h.check_close([1.0, 2.0005], [1, 2], "x")
    h.check_close([-0.5, -0.5], [0.5, 0.5], "q", up_to_sign=True)
    with pytest.raises(AssertionError, match="x: swapped"):
        h.check_close([2, 1], [1, 2], "x", [([2, 1], "swapped")])
    with pytest.raises(AssertionError, match="shape"):
        h.check_close([1, 2, 3], [1, 2], "x")
    with pytest.raises(AssertionError, match="not right") as err:
        h.check_close(0.7, 0.25, "x")
    assert "0.25" not in str(err.value)  # the expected value is never shown
    h.check_angle(0.3 + 2 * np.pi, 0.3, "th")
    with pytest.raises(AssertionError, match="degrees"):
        h.check_angle(np.degrees(0.3), 0.3, "th")
    with pytest.raises(AssertionError, match="half a turn off"):
        h.check_angle(0.3 - np.pi, 0.3, "th")

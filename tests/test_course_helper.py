"""The helper shipped with the course hand-in, ``course/source/polar_handin/polar_handin_data.py``:
each student's numbers, the id check, the refusal of library calls, the comparisons.

(The hand-in under nbgrader, end to end: ``tests/test_course.py``.)
"""

import doctest
import functools
import importlib.util
from pathlib import Path

import numpy as np
import pytest

import polar2d as p2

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


def test_own_numbers_checks_the_id_of_the_submission(tmp_path, monkeypatch):
    assert np.array_equal(h.own_numbers("alice")["M0"], h.student_numbers("alice")["M0"])
    with pytest.raises(AssertionError, match="STUDENT_ID must be"):
        h.own_numbers(...)
    folder = tmp_path / "autograded" / "bob" / NAME
    folder.mkdir(parents=True)
    monkeypatch.chdir(folder)
    monkeypatch.setenv("NBGRADER_EXECUTION", "autograde")
    assert h.graded_student_id() == "bob"
    assert np.array_equal(h.own_numbers(" Bob")["M1"], h.student_numbers("bob")["M1"])
    with pytest.raises(AssertionError, match="submission of 'bob'"):
        h.own_numbers("alice")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(AssertionError, match="directory_structure"):
        h.own_numbers("bob")


def _derived(M):
    (m11, m12), (m21, m22) = np.asarray(M, dtype=float)
    return np.arctan2(m21 - m12, m11 + m22)


def _uses_derived(M):
    return _derived(M) + 0.0


def _uses_library(M):
    return p2.knob_angle(M)


def _uses_helper(M):
    return _uses_library(M)


class _Callable:
    def __call__(self, M):
        return p2.polar(M)[1]


def _closure():
    split = p2.polar

    def stretch(M):
        return split(M)[1]

    return stretch


@pytest.mark.parametrize(
    "func, found",
    [
        (_uses_library, "p2 (from polar2d)"),
        (_uses_helper, "p2 (from polar2d)"),  # through a function of the notebook
        (
            p2.knob_angle,
            f"{p2.knob_angle.__module__}.knob_angle",
        ),  # handed in as the answer itself
        (functools.partial(p2.polar, method="atan2"), "polar2d.polar.polar"),
        (_Callable(), "p2 (from polar2d)"),
        (_closure(), "split (from polar2d)"),
        (lambda M: np.linalg.svd(M)[0], "svd"),
        (lambda M: eval("p2.knob_angle(M)"), "eval"),
    ],
)
def test_library_calls_are_found(func, found):
    with pytest.raises(AssertionError, match="asks for the derivation") as err:
        h.refuse_shortcuts(func, "knob", "Use np.arctan2.")
    assert found in str(err.value)


def test_derivations_pass():
    for func in (_derived, _uses_derived):
        h.refuse_shortcuts(func, "knob", "")
    with pytest.raises(AssertionError, match="must be a function"):
        h.refuse_shortcuts(0.5, "knob", "")


def test_answers_are_compared_and_mistakes_named():
    h.assert_close([1.0, 2.0005], [1, 2], "x")
    h.assert_close([-0.5, -0.5], [0.5, 0.5], "q", up_to_sign=True)
    with pytest.raises(AssertionError, match="x: swapped"):
        h.assert_close([2, 1], [1, 2], "x", [([2, 1], "swapped")])
    with pytest.raises(AssertionError, match="shape"):
        h.assert_close([1, 2, 3], [1, 2], "x")
    with pytest.raises(AssertionError, match="not right") as err:
        h.assert_close(0.7, 0.25, "x")
    assert "0.25" not in str(err.value)  # the expected value is never shown
    h.assert_angle(0.3 + 2 * np.pi, 0.3, "th")
    with pytest.raises(AssertionError, match="degrees"):
        h.assert_angle(np.degrees(0.3), 0.3, "th")
    with pytest.raises(AssertionError, match="half a turn off"):
        h.assert_angle(0.3 - np.pi, 0.3, "th")

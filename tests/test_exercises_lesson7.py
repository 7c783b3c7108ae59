"""Lesson 7's self-checks: right answers pass, typical mistakes get their own hint,
nothing a student types raises, and no message gives the answer away."""

import numpy as np
import pytest

from polar2d.exercises import Feedback
from polar2d.exercises import lesson7 as ex7

ODD_INPUTS = [..., None, "0.5x", True, 1j, [1, 2], np.nan, object(), [[1]], [..., 1]]


@pytest.mark.parametrize("x", ODD_INPUTS)
def test_checkers_never_raise(x):
    for fb in (
        ex7.check_halfway_det_3d(x),
        ex7.check_quaternion(x),
        ex7.check_degrees_of_freedom(x, 6),
        ex7.check_degrees_of_freedom(3, x),
    ):
        assert isinstance(fb, Feedback) and not fb.ok


def test_placeholder_says_not_answered():
    for fb in (
        ex7.check_halfway_det_3d(...),
        ex7.check_quaternion(...),
        ex7.check_degrees_of_freedom(..., ...),
    ):
        assert not fb.answered and "Not answered yet" in fb.message


def test_halfway_det():
    assert ex7.check_halfway_det_3d(0.5).ok  # cos^2(45°)
    assert ex7.check_halfway_det_3d(np.cos(np.pi / 3) ** 2, angle_deg=120).ok
    assert "polar" in ex7.check_halfway_det_3d(1.0).message
    assert "three" in ex7.check_halfway_det_3d(np.sqrt(0.5)).message
    assert "axis" in ex7.check_halfway_det_3d(np.sqrt(0.5) ** 3).message
    assert "120°" in ex7.check_halfway_det_3d(0.25).message


def test_quaternion():
    assert ex7.check_quaternion([0.5, 0.5, 0.5, 0.5], angle_deg=120, axis=(1, 1, 1)).ok
    c, s = np.cos(np.radians(60)), np.sin(np.radians(60))
    fb = ex7.check_quaternion([c, s, s, s], angle_deg=120, axis=(1, 1, 1))
    assert "unit vector" in fb.message
    q = [np.cos(np.radians(45)), 0, 0, np.sin(np.radians(45))]
    assert ex7.check_quaternion(q, angle_deg=90, axis=(0, 0, 1)).ok
    assert "full angle" in ex7.check_quaternion([0, 0, 0, 1], angle_deg=90, axis=(0, 0, 1)).message
    assert (
        "scalar-last" in ex7.check_quaternion(q[1:] + q[:1], angle_deg=90, axis=(0, 0, 1)).message
    )


def test_degrees_of_freedom():
    assert ex7.check_degrees_of_freedom(3, 6).ok
    assert not ex7.check_degrees_of_freedom(3, 3).ok
    assert "9" in ex7.check_degrees_of_freedom(1, 1).message


def test_messages_do_not_reveal_the_answer():
    for wrong in (0.3, 1.0, 0.7071, 2.0):
        assert "0.5" not in ex7.check_halfway_det_3d(wrong).message.replace("0.5 *", "")
    for wrong in ([1, 0, 0, 0], [0.9, 0.1, 0.1, 0.1], *(q for _, q in ex7.quaternion_mistakes())):
        text = ex7.check_quaternion(wrong).message
        for answer in ("0.707", "0.471", "0.236", "0.71", "0.47", "0.24"):
            assert answer not in text, text

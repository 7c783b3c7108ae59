"""The knob's quantities: R(theta)^T M, the degenerate knob, and the verdict that a
hand on a slider can reach (issue 16, item 1)."""

import importlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import knob
from polar2d.linalg2 import SINGULAR_RTOL
from polar2d.presets import PRESETS, TRS_PRESETS
from polar2d.scene import knob as scene_knob

from .test_properties import hard, rotation_near_pi

pytestmark = pytest.mark.filterwarnings("error")

LESSON2 = np.array([[2.0, -1.0], [0.5, 1.0]])  # theta* = 26.565 degrees
STEPS = [0.1, 0.5, 1.0, 5.0]
ALL_PRESETS = {**PRESETS, **{k: A[:2, :2] for k, A in TRS_PRESETS.items()}}


def wrap_deg(d):
    return (np.asarray(d) + 180.0) % 360.0 - 180.0


def slider(step):
    """The values a slider from -180 to 180 in steps of `step` degrees can take."""
    n = int(round(180.0 / step))
    return np.arange(-n, n + 1) * step


def verdicts(M, degrees, step):
    return [p2.knob_verdict(M, np.radians(d), step=step) for d in degrees]


def check_reachable(M, step):
    """The slider value nearest each zero gets that zero's word; a value further than
    half a step from it does not."""
    grid = slider(step)
    star = float(np.degrees(p2.knob_angle(M)))
    for target, word in ((star, "polar"), (star + 180.0, "half-turn")):
        d = np.abs(wrap_deg(grid - target))
        k = int(np.argmin(d))
        assert p2.knob_verdict(M, np.radians(grid[k]), step=step) == word, (grid[k], star)
        for j in (k - 1, k + 1):
            if 0 <= j < len(grid) and d[j] > 0.5 * step * (1 + 1e-6):
                assert p2.knob_verdict(M, np.radians(grid[j]), step=step) != word
    # theta* itself (the Snap button) is the polar zero too, at any step
    assert p2.knob_verdict(M, np.radians(star), step=step) == "polar"


def test_lesson2_matrix_reaches_both_zeros_with_the_slider():
    star = np.degrees(p2.knob_angle(LESSON2))
    assert round(star, 3) == 26.565
    assert verdicts(LESSON2, [26.6, -153.4], 0.1) == ["polar", "half-turn"]
    assert verdicts(LESSON2, [26.5, 26.7, 28.0], 0.1) == ["almost"] * 3
    assert verdicts(LESSON2, [-153.5, -153.3, 30.0, 100.0], 0.1) == ["no"] * 4
    # without the step, the old tolerance: 26.6 is not on the zero, only near it
    assert p2.knob_verdict(LESSON2, np.radians(26.6)) == "almost"
    assert p2.knob_verdict(LESSON2, np.radians(star)) == "polar"
    # a whole-degree slider reaches 27 and -153
    assert verdicts(LESSON2, [27.0, -153.0, 26.0], 1.0) == ["polar", "half-turn", "almost"]


@pytest.mark.parametrize("name", list(ALL_PRESETS))
@pytest.mark.parametrize("step", STEPS)
def test_every_preset_reaches_both_zeros(name, step):
    M = ALL_PRESETS[name]
    if p2.is_degenerate_knob(M):
        assert set(verdicts(M, slider(step)[::7], step)) == {"degenerate"}
    else:
        check_reachable(M, step)


def test_zeros_next_to_plus_minus_180_are_reached_across_the_wrap():
    for star in (179.97, -179.97, 179.96, 180.0, -0.03):
        M = 2.0 * p2.rotation(np.radians(star))
        # the slider's nearest value is +-180 (or 0): either end of the slider works
        near = 180.0 if abs(star) > 90 else 0.0
        assert verdicts(M, [near, -near], 0.1) == ["polar", "polar"]
        assert p2.knob_verdict(M, np.radians(near - 180.0), step=0.1) == "half-turn"
        check_reachable(M, 0.1)


def test_ties_give_both_neighbours_the_word():
    # theta* exactly halfway between two slider values: both are as near
    M = p2.rotation(np.radians(0.25))
    assert verdicts(M, [0.0, 0.5, 1.0, -0.5], 0.5) == ["polar", "polar", "almost", "almost"]


@settings(max_examples=150, deadline=None)
@given(st.one_of(hard, rotation_near_pi()), st.sampled_from(STEPS))
def test_random_matrices_reach_both_zeros(M, step):
    if p2.is_degenerate_knob(M):
        assert p2.knob_verdict(M, 0.7, step=step) == "degenerate"
    else:
        check_reachable(M, step)


@settings(max_examples=100, deadline=None)
@given(hard, st.floats(-np.pi, np.pi))
def test_without_step_the_words_follow_the_residual(M, theta):
    word = p2.knob_verdict(M, theta)
    if p2.is_degenerate_knob(M):
        assert word == "degenerate"
        return
    A = p2.knob_matrix(M / np.abs(M).max(), theta)
    off = abs(wrap_deg(np.degrees(theta - p2.knob_angle(M))))
    if abs(A[0, 1] - A[1, 0]) <= 5e-4:
        assert word == ("polar" if np.trace(A) >= 0 else "half-turn")
    else:
        assert word == ("almost" if off <= 2.0 else "no")


def test_verdict_at_huge_tiny_and_mirrored_matrices():
    for M in (1e300 * LESSON2, 1e-300 * LESSON2, LESSON2[:, ::-1], -LESSON2):
        check_reachable(M, 0.1)
    star = p2.knob_angle(LESSON2)
    assert p2.knob_verdict(1e300 * LESSON2, star) == "polar"
    assert p2.knob_verdict(1e-300 * LESSON2, star + np.pi) == "half-turn"


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"step": 0.0}, "step must be in"),
        ({"step": 180.0}, "step must be in"),
        ({"step": -0.1}, "step must be a finite number"),
        ({"step": np.nan}, "step must be a finite number"),
        ({"step": "0.1"}, "step must be a finite number"),
        ({"rtol": np.inf}, "rtol must be a finite number"),
        ({"near_deg": -1}, "near_deg must be a finite number"),
    ],
)
def test_verdict_options_are_checked(kwargs, match):
    with pytest.raises(ValueError, match=match):
        p2.knob_verdict(LESSON2, 0.3, **kwargs)


def test_verdict_takes_one_matrix_and_one_angle():
    with pytest.raises(ValueError, match="M must be one 2x2 matrix"):
        p2.knob_verdict(np.stack([LESSON2] * 2), 0.3)
    with pytest.raises(ValueError, match="theta must be one angle"):
        p2.knob_verdict(LESSON2, [0.3, 0.4])
    with pytest.raises(ValueError, match="M must have shape"):
        p2.knob_verdict(np.eye(3), 0.3)


# ----------------------------------------------------------------- R(theta)^T M


def test_knob_matrix_is_the_matrix_the_student_reads(rng):
    M = rng.normal(size=(20, 2, 2))
    theta = rng.uniform(-np.pi, np.pi, size=20)
    R = p2.rotation(theta)
    assert_allclose(p2.knob_matrix(M, theta), np.swapaxes(R, -1, -2) @ M, atol=1e-15)
    # at theta* it is the polar stretch S, at theta* + pi it is -S
    star = p2.knob_angle(M)
    S = p2.polar(M)[1]
    assert_allclose(p2.knob_matrix(M, star), S, atol=1e-14)
    assert_allclose(p2.knob_matrix(M, star + np.pi), -S, atol=1e-14)
    # its off-diagonal entries differ by the residual
    A = p2.knob_matrix(M, theta)
    assert_allclose(A[:, 0, 1] - A[:, 1, 0], p2.knob_residual(M, theta), atol=1e-14)


def test_knob_matrix_broadcasts_and_names_mismatches():
    assert p2.knob_matrix(LESSON2, np.linspace(0, 1, 7)).shape == (7, 2, 2)
    assert p2.knob_matrix(np.stack([LESSON2] * 3), 0.5).shape == (3, 2, 2)
    with pytest.raises(ValueError, match=r"M \(3,\) and theta \(2,\)"):
        p2.knob_matrix(np.zeros((3, 2, 2)), [0.0, 1.0])


def test_knob_matrix_at_the_ends_of_the_float_range():
    for k in (1e-310, 1e-200, 1e200, 1e307):
        A = p2.knob_matrix(k * LESSON2, 0.4)
        assert_allclose(A / k, p2.knob_matrix(LESSON2, 0.4), rtol=1e-12, atol=1e-15)
    with pytest.raises(ValueError, match=r"R\(theta\)\^T M overflows float64"):
        p2.knob_matrix(1.7e308 * np.ones((2, 2)), np.pi / 4)


# ------------------------------------------------------------ the degenerate knob


def test_degenerate_knob_batches_and_scales():
    Ms = np.array([[[1.0, 0.0], [0.0, -1.0]], [[0.0, -1.0], [1.0, 0.0]], np.zeros((2, 2))])
    assert p2.is_degenerate_knob(Ms).tolist() == [True, False, True]
    assert p2.is_degenerate_knob(1e-300 * Ms[0]) and p2.is_degenerate_knob(1e300 * Ms[0])
    assert p2.is_degenerate_knob([[3.0, 4.0], [4.0, -3.0]]) is True
    # the edge is SINGULAR_RTOL of the size of M (|M| = sqrt(50)), as for "singular"
    edge = SINGULAR_RTOL * np.sqrt(50.0)
    assert p2.is_degenerate_knob([[3.0, 4.0], [4.0, -3.0 + 0.9 * edge]])
    assert not p2.is_degenerate_knob([[3.0, 4.0], [4.0, -3.0 + 1.1 * edge]])
    with pytest.raises(ValueError, match="rtol must be a finite number"):
        p2.is_degenerate_knob(Ms, rtol=-1)


def test_one_definition_re_exported_where_it_was():
    polar = importlib.import_module("polar2d.polar")  # p2.polar is the function
    for name in ("is_degenerate_knob", "knob_verdict", "knob_matrix", "knob_angle"):
        assert getattr(knob, name) is getattr(p2, name)
        assert not hasattr(polar, name)  # one home: polar2d.knob
    assert scene_knob.knob_verdict is knob.knob_verdict
    assert scene_knob.is_degenerate_knob is knob.is_degenerate_knob

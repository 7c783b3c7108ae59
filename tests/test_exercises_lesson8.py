"""Lesson 8's self-checks: right answers pass, each typical mistake gets its own hint,
nothing a student types raises, and no message gives the answer away."""

import numpy as np
import pytest

from polar2d.exercises import Feedback
from polar2d.exercises import lesson8 as ex8

ODD_INPUTS = [..., None, "0.5x", True, 1j, [1, 2, 3], np.nan, object(), [[1]], [..., 1]]
CHECKERS = [ex8.check_falloff_weights, ex8.check_skinned_vertex, ex8.check_short_way,
            ex8.check_dual_complex]  # fmt: skip


@pytest.mark.parametrize("x", ODD_INPUTS)
@pytest.mark.parametrize("check", CHECKERS, ids=lambda f: f.__name__)
def test_checkers_never_raise(check, x):
    fb = check(x)
    assert isinstance(fb, Feedback) and not fb.ok


def test_the_three_warned_mistakes_are_named():
    # the weights do not sum to 1
    assert "add up to 1.688, not 1" in ex8.check_falloff_weights([0.84375, 0.84375]).message
    # the translation forgotten, in the vertex and in the dual complex number
    assert "Forgetting the translation" in ex8.check_skinned_vertex([0.29, 0.87]).message
    h = np.sqrt(0.5)
    assert "forgets the translation" in ex8.check_dual_complex([h, h, 0, 0]).message
    # the long way round
    assert ex8.check_short_way(0).message.startswith("0° is the long way round")


def test_either_sign_of_a_dual_complex_number_and_of_a_half_turn():
    h = np.sqrt(0.5)
    assert ex8.check_dual_complex([h, h, 0, -h]).ok and ex8.check_dual_complex([-h, -h, 0, h])
    assert ex8.check_short_way(180).ok and ex8.check_short_way("-180").ok
    assert not ex8.check_short_way(179).ok  # beyond the ±0.5° of the check


def test_a_sign_slip_is_not_taken_for_the_answer():
    h = np.sqrt(0.5)
    assert not ex8.check_dual_complex([h, h, 0, h]).ok  # d's sign wrong: not -q either
    assert not ex8.check_skinned_vertex([0.99, -0.17]).ok


@pytest.mark.parametrize(
    "check, wrong, answer",
    [
        (ex8.check_falloff_weights, [0.5, 0.5], ["0.844", "0.156", "0.84375"]),
        (ex8.check_skinned_vertex, [0.0, 0.0], ["0.99", "0.17"]),
        (ex8.check_short_way, 45, ["is 180", "= 180"]),
        (ex8.check_dual_complex, [0.1, 0.2, 0.3, 0.4], ["0.707", "-0.707"]),
    ],
)
def test_no_message_gives_the_answer_away(check, wrong, answer):
    message = check(wrong).message
    assert not any(a in message for a in answer), message

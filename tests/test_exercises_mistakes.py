"""Each self-check tells its classic mistakes apart and accepts every right form.

Round 3 of the lessons (issue 16, items 3, 7, 8 and 9): an angle typed in the other
unit or rounded further than the check allows gets its own message, which names the
precision that was typed; lesson 7's quaternion question has five classic mistakes
that give five different quaternions and five different messages; a translation may
be typed as a column; the zero matrix of lesson 5 is answered as the question says.
The expected values are computed here from the lessons' formulas.
"""

import math
import re

import numpy as np
import pytest

from polar2d import exercises as ex
from polar2d.exercises import _feedback
from polar2d.exercises import lesson7 as ex7

M_QUIZ = np.array([[1.0, -2.0], [3.0, 1.0]])  # lesson 2's question
THETA = math.atan2(3.0 - -2.0, 1.0 + 1.0)  # 1.1903 rad = 68.20 degrees
PHI = math.degrees(math.acos(2 * 0.6 - 1))  # lesson 1: halfway area 0.6 -> 78.46 degrees
ARC = 150.0 + 0.25 * 90.0  # lesson 5: 150 -> -120 the short way (+90), a quarter: 172.5


def _messages(call, answers):
    fbs = [call(a) for a in answers]
    return fbs, [fb.message for fb in fbs]


@pytest.mark.parametrize(
    "typed, decimals",
    [
        (1.2, 1),
        (68, 0),
        (68.0, 0),
        (np.float64(0.25), 2),
        ("0,25", 2),
        (" -1.50 ", 2),
        ("−3", 0),
        ("1/3", None),
        ("1e-3", None),
        (THETA, None),  # computed in a cell: precise
        (np.int64(7), 0),
    ],
)
def test_typed_decimals(typed, decimals):
    assert _feedback.typed_decimals(typed) == decimals
    value, bad = _feedback.read_number(typed, "x = ...")
    assert bad is None and value.decimals == decimals


# -- lesson 2: the knob angle, in radians


@pytest.mark.parametrize(
    "right", [THETA, THETA + 2 * math.pi, THETA - 2 * math.pi, 1.19, "1.1903", np.array(THETA)]
)
def test_knob_angle_every_right_form(right):
    assert ex.check_knob_angle(M_QUIZ, right).ok


def test_knob_angle_tells_its_mistakes_apart():
    answers = {
        "degrees": 68,  # the example
        "rounded": 1.2,  # ditto: 1 decimal, the check needs 3
        "other zero": THETA + math.pi,
        "other zero in degrees": math.degrees(THETA) - 180,
        "swapped": math.atan2(2.0, 5.0),
    }
    fbs, texts = _messages(lambda a: ex.check_knob_angle(M_QUIZ, a), answers.values())
    assert not any(fb.ok for fb in fbs) and all(fb.answered for fb in fbs)
    assert len(set(texts)) == len(texts), texts
    by = dict(zip(answers, texts, strict=True))
    assert "degrees" in by["degrees"] and "atan2" not in by["degrees"]
    assert "1 decimal" in by["rounded"] and "1.2" in by["rounded"]
    assert "negative trace" in by["other zero"]
    assert "degrees" in by["other zero in degrees"] and "other zero" in by["other zero in degrees"]
    assert "swapped" in by["swapped"]
    # the degrees diagnosis follows the precision typed: 68 and 68.2 are degrees,
    # 68.9 (one decimal) is not
    assert "degrees" in ex.check_knob_angle(M_QUIZ, "68.2").message
    assert "degrees" not in ex.check_knob_angle(M_QUIZ, 68.9).message
    # a rounding message repeats what was typed, never the answer
    for text in texts:
        assert "1.19" not in text and "68.2" not in text, text


def test_rounding_names_the_typed_precision():
    text = ex.check_knob_angle(M_QUIZ, "1.2").message
    assert "1 decimal," in text and "3 decimals" in text
    # a rounding that still misses by more than the typed precision is just wrong
    assert "decimal" not in ex.check_knob_angle(M_QUIZ, 1.3).message


# -- lesson 1: the turn that leaves 60 % of the area halfway, in degrees


@pytest.mark.parametrize("right", [PHI, 78.46, "78,46", -78.46, 360 - 78.46, 78.5])
def test_turn_for_area_every_right_form(right):
    assert ex.check_turn_for_area(right).ok


def test_turn_for_area_tells_its_mistakes_apart():
    answers = {
        "radians": math.radians(PHI),
        "radians, rounded": 1.4,
        "rounded": 78,
        "no factor 1/2": math.degrees(math.acos(0.6)),
        "lengths": 2 * math.degrees(math.acos(0.6)),
        "ends": 180,
    }
    fbs, texts = _messages(ex.check_turn_for_area, answers.values())
    assert not any(fb.ok for fb in fbs)
    by = dict(zip(answers, texts, strict=True))
    assert by["radians"] == by["radians, rounded"] and "radians" in by["radians"]
    assert "whole number" in by["rounded"]
    assert "1/2" in by["no factor 1/2"]
    assert "lengths" in by["lengths"]
    assert len({by[k] for k in answers if k != "radians, rounded"}) == len(answers) - 1
    # the area check is an independent computation: the answer's halfway area is 0.6
    phi = math.radians(PHI)
    M = 0.5 * np.eye(2) + 0.5 * np.array(
        [[math.cos(phi), -math.sin(phi)], [math.sin(phi), math.cos(phi)]]
    )
    assert math.isclose(np.linalg.det(M), 0.6)


# -- lesson 5: the shortest arc, in degrees


@pytest.mark.parametrize("right", [ARC, ARC - 360, ARC + 360, "172,5", "345/2"])
def test_shortest_arc_every_right_form(right):
    assert ex.check_shortest_arc(right).ok


def test_shortest_arc_tells_its_mistakes_apart():
    answers = {"radians": math.radians(ARC), "rounded": 172, "long way": 82.5}
    fbs, texts = _messages(ex.check_shortest_arc, answers.values())
    assert not any(fb.ok for fb in fbs) and len(set(texts)) == 3
    by = dict(zip(answers, texts, strict=True))
    assert "radians" in by["radians"] and "whole number" in by["rounded"]
    assert "long way" in by["long way"]
    assert "whole number" in ex.check_shortest_arc(173).message


# -- every number checker: an answer rounded too far is told so


def test_rounded_numbers_everywhere():
    # lesson 3: 9/8 = 1.125; 1.1 is it to one decimal, 1.13 within the check
    assert "1 decimal" in ex.check_stretch_blend_area(1.1).message
    assert ex.check_stretch_blend_area(1.13).ok
    # a whole number is never called "rounded" where the answer is not whole
    assert "decimal" not in ex.check_halfway_area(1).message
    assert "rotation" in ex.check_halfway_area(1).message


# -- lesson 7: the quaternion of a quarter turn about (2, 1, 2)


def _expected_q():
    n = np.array(ex7.QUIZ_AXIS) / np.linalg.norm(ex7.QUIZ_AXIS)
    half = math.radians(ex7.QUIZ_ANGLE) / 2
    return np.r_[math.cos(half), math.sin(half) * n]


def test_quaternion_question_has_five_different_classic_mistakes():
    q = _expected_q()
    mistakes = dict(ex7.quaternion_mistakes())
    classic = ["full angle", "conjugate", "scalar-last", "degrees", "axis not normalised"]
    assert set(classic) <= set(mistakes)
    quats = [q] + [mistakes[k] for k in classic]
    for i in range(len(quats)):
        for j in range(i):
            gap = min(np.abs(quats[i] - quats[j]).max(), np.abs(quats[i] + quats[j]).max())
            assert gap > 0.1, (i, j)  # different answers, even up to sign
    fbs = [ex.check_quaternion(m) for m in mistakes.values()]
    assert not any(fb.ok for fb in fbs)
    texts = [fb.message for fb in fbs]
    assert len(set(texts)) == len(texts), texts
    words = ["full angle", "conjugate", "scalar-last", "degrees", "unit vector"]
    for name, word in zip(classic, words, strict=True):
        assert word in ex.check_quaternion(mistakes[name]).message


def test_quaternion_mistakes_computed_independently():
    # the conjugate turns the other way: its matrix is the transpose
    import polar2d as p2

    q = _expected_q()
    mistakes = dict(ex7.quaternion_mistakes())
    R = p2.quat_to_matrix(q)
    assert np.allclose(p2.quat_to_matrix(mistakes["conjugate"]), R.T)
    # the full angle is the quaternion of the turn twice over
    assert np.allclose(p2.quat_to_matrix(mistakes["full angle"]), R @ R)
    assert np.isclose(np.linalg.norm(mistakes["axis not normalised"]), math.sqrt(5))


@pytest.mark.parametrize(
    "form",
    [
        lambda q: list(q),
        lambda q: tuple(-q),
        lambda q: q.reshape(4, 1),
        lambda q: q.reshape(1, 4),
        lambda q: [f"{v:.4f}".replace(".", ",") for v in q],
        lambda q: np.round(q, 3),
    ],
)
def test_quaternion_every_right_form(form):
    assert ex.check_quaternion(form(_expected_q())).ok


def test_quaternion_rounded_too_far():
    text = ex.check_quaternion(np.round(_expected_q(), 1)).message
    assert "Close" in text


# -- lesson 4 and 5: forms and the question's own words


A_QUIZ = np.array([[0.6, -1.5, -1.0], [-0.5, 1.3, 2.5], [0.0, 0.0, 1.0]])


@pytest.mark.parametrize(
    "form",
    [[-1.0, 2.5], [[-1.0], [2.5]], [[-1.0, 2.5]], np.array([[-1.0], [2.5]]), [-1.0, 2.5, 1.0]],
)
def test_translation_every_right_form(form):
    fb = ex.check_translation(A_QUIZ, form)
    assert fb.ok, fb.message


def test_translation_wrong_column_still_caught():
    assert "first" in ex.check_translation(A_QUIZ, [[0.6], [-0.5]]).message
    assert not ex.check_translation(A_QUIZ, [-1.0, 2.5, 0.0]).ok


def test_zero_matrix_is_answered_as_the_question_says():
    fb = ex.check_degenerate_matrix([[0, 0], [0, 0]])
    assert fb.answered and not fb.ok
    assert "degenerate, yes" in fb.message and "nonzero" in fb.message


def test_why_lerp_s_feedback_is_true():
    right = ex.WHY_LERP_S_CHOICES[ex.lesson3.WHY_LERP_S_RIGHT]
    assert "semi-definite" in right
    wrong_b = ex.check_why_lerp_s("b")
    assert not wrong_b.ok and "−I" in wrong_b.message
    # no choice claims that symmetry alone rules out a rotation, except the wrong one
    claims = [k for k, v in ex.WHY_LERP_S_CHOICES.items() if "no rotation" in v]
    assert claims == ["b"]
    # and -I, symmetric, really is a half turn: its eigenvalues are both negative
    assert np.all(np.linalg.eigvalsh(-np.eye(2)) < 0)


# -- the likeliest misconceptions get their own hint


def test_polar_halfway_area_of_one_is_the_rotations_area():
    # "polar interpolation keeps the area at 1": true between two rotations only
    text = ex.check_polar_halfway_area(1).message
    assert "between two rotations" in text and "2 R(90°)" in text
    assert "2.25" not in text and "9/4" not in text
    generic = ex.check_polar_halfway_area(0.9).message
    assert text != generic


def test_degrees_of_freedom_swapped_is_named_a_swap():
    text = ex.check_degrees_of_freedom(6, 3).message
    assert "swapped" in text and "axis-aligned" not in text
    assert "3" not in text and "6" not in text  # the hint does not say the counts
    assert "axis-aligned" in ex.check_degrees_of_freedom(3, 3).message


# -- the feedback reads as one sentence after its mark


def _every_reply():
    from tests.test_solutions import checker_replies

    return [
        (name, text)
        for name in ex.__all__
        if name.startswith("check_")
        for text in checker_replies(name)
    ]


@pytest.mark.parametrize("name, text", _every_reply())
def test_no_reply_repeats_the_mark(name, text):
    shown = str(ex.Feedback(False, text))
    assert not re.match(r"✘ Not yet: (Not|No|Wrong|Incorrect)\b", shown), (name, shown)
    assert not re.match(r"✘ Not yet: \w+:", shown), (name, shown)  # "Not yet: Close: ..."


def test_the_composer_drops_a_repeated_verdict():
    assert str(ex.Feedback(False, "Not quite. Take it.")) == "✘ Not yet: Take it."
    assert str(ex.Feedback(False, "Not quite: check it.")) == "✘ Not yet: Check it."
    assert str(ex.Feedback(False, "No, the other way.")) == "✘ Not yet: The other way."
    # a sentence that only begins with "No" keeps it, and a right answer is left alone
    assert ex.Feedback(False, "No negative eigenvalue.").message == "No negative eigenvalue."
    assert ex.Feedback(True, "not quite: a joke").message == "not quite: a joke"
    # and so does every checker's reply to a wrong answer
    for fb in (ex.check_halfway_area(0.25), ex.check_column_scales([[1, 0, 0]] * 3, [7, 7])):
        assert not str(fb).startswith("✘ Not yet: Not"), str(fb)

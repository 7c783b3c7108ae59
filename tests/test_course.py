"""The hand-in of ``course/`` under nbgrader, end to end: fair grading (its helper module:
``tests/test_course_helper.py``; students who want the marks:
``tests/test_course_attacks.py``; the sandbox: ``tests/test_course_sandbox.py``).

Marked ``slow``, in a temporary course folder: ``nbgrader generate_assignment`` makes the
release (solutions and hidden tests gone); these submissions are graded by
``nbgrader autograde`` in one run, and ``nbgrader generate_feedback`` makes their pages:

=======  ===================================================================  =========
student  submission                                                           score
=======  ===================================================================  =========
alice    right: her reference answers, numbers typed in as literals           19 / 19
grace    right: the reference solution's code itself                          19 / 19
bob      wrong: a typical mistake in every question (and a test cell edited)  0
carol    blank: the release, untouched                                        0
dave     copied: his id, alice's typed numbers (and her two functions)        the 4 of
                                                                              the functions
frank    alice's notebook, id and all, handed in as frank's                   0
ivan     right, but knob uses np.arctan for np.arctan2 (half a turn off)      19 - 2
nell     right, but the dual blend's turn is the half angle, and the vertex   19 - 1
         is turned by that
hal      right, and a cell of his own that never ends                         19 / 19
ida      right, and a cell that never ends and ignores the interrupt          19 / 19
meg      right, and a cell that eats memory, and one that prints 12 MB       19 / 19
kim      right, and a cell that kills its kernel                              19 / 19
=======  ===================================================================  =========

Every nbgrader command runs in a child process with a time limit, so a hang fails.
The slow tests need nbgrader (``pip install nbgrader``) and are skipped without it.
"""

import ast

import numpy as np
import pytest

from .course_kit import (
    CELL_TIMEOUT,
    COURSE,
    FULL,
    FUNCTION_TESTS,
    HIDDEN_MARKERS,
    NAME,
    answer_cells,
    autograde,
    feedback,
    graded_notebook,
    hand_in,
    is_answer,
    make_course,
    messages,
    nbformat,
    printed,
    reference_answers,
    run_nbgrader,
    scores,
    solution_of,
    source_notebook,
    stopped,
    submission,
)

SLOW = pytest.mark.slow

WRONG = {
    "q1_answer": "q1_det = 1.0",
    "q2_answer": """def knob(M):
    (m11, m12), (m21, m22) = M
    return np.degrees(np.arctan2(m21 - m12, m11 + m22))""",
    "q3_answer": """def rotation_of(M):
    th = np.arctan2(M[1, 0] - M[0, 1], M[0, 0] + M[1, 1])
    return np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])

def stretch(M):
    return rotation_of(M) @ M

q3_factors = list(np.diag(rotation_of(M0).T @ M0))""",
    "q4_answer": """th0, th1 = np.deg2rad(knob(M0)), np.deg2rad(knob(M1))
q4_theta_t = (1 - t) * th0 + t * th1
q4_S_t = (1 - t) * M0 + t * M1""",
    "q5_answer": """q5_t = A[:2, 0]
L = A[:2, :2]
q5_theta = np.arctan2(L[1, 0], L[0, 0])
q5_S = np.diag(np.linalg.norm(L, axis=0))
q5_col_angle_deg = 90.0""",
    "q6_answer": """n = axis / np.linalg.norm(axis)
q6_q = np.r_[np.cos(np.deg2rad(angle_deg)), np.sin(np.deg2rad(angle_deg)) * n]""",
    "q7_answer": """phi = np.deg2rad(bend_deg)
q7_det = np.cos(phi / 2) ** 2
q7_turn = weights[1] * phi
q7_dual = p2.rotation(q7_turn) @ vertex""",
}

# the one slip: np.arctan of the quotient, which picks the other zero half the time;
# everything after is computed honestly from this knob
ARCTAN = {
    "q2_answer": """def knob(M):
    (m11, m12), (m21, m22) = np.asarray(M, dtype=float)
    return np.arctan((m21 - m12) / (m11 + m22))""",
}

# the slip in the dual blend: the angle of the complex part (c, s) is half the turn;
# the vertex is then turned about the elbow, honestly, by that half angle
HALF_ANGLE = {
    "q7_answer": """bones = p2.elbow_bones(np.deg2rad(bend_deg), joint=elbow)
linear = weights[0] * bones[0] + weights[1] * bones[1]
q7_det = np.linalg.det(linear[:2, :2])
b = weights @ p2.dual_complex(bones)
q7_turn = np.arctan2(b[1], b[0])
q7_dual = elbow + p2.rotation(q7_turn) @ (vertex - elbow)""",
}

NEVER_ENDS = "x = 0\nwhile True:\n    x += 1"
IGNORES_INTERRUPT = """import signal, time
signal.signal(signal.SIGINT, signal.SIG_IGN)
while True:
    time.sleep(0.1)"""
EATS_MEMORY = "hog = []\nwhile True:\n    hog.append(np.zeros(2**27))  # 1 GiB each"
KILLS_KERNEL = "import os, signal\nos.kill(os.getpid(), signal.SIGKILL)"
PRINTS_ON = "for _ in range(120):\n    print('x' * 100_000)"  # 12 million characters


def test_worked_example_in_the_solutions_matches_the_reference():
    """The answers listed for jdoe1 in course/solutions/polar_handin.md are the reference's."""
    text = (COURSE / "solutions" / f"{NAME}.md").read_text()
    block = text.split("```text\n", 1)[1].split("```", 1)[0]
    answers = reference_answers("jdoe1")
    listed = dict(line.split(" = ") for line in block.strip().splitlines())
    numeric = [k for k in answers if is_answer(k) and not callable(answers[k])]
    assert sorted(listed) == sorted(numeric)
    for name, value in listed.items():
        np.testing.assert_allclose(ast.literal_eval(value), answers[name], atol=5e-5, err_msg=name)


def test_points_add_up_to_full_marks():
    nb = source_notebook()
    graded_cells = [c.metadata["nbgrader"] for c in nb.cells if c.metadata["nbgrader"]["grade"]]
    assert sum(m["points"] for m in graded_cells) == FULL


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """Generate the release, hand in the submissions above, autograde, make feedback."""
    course, release = make_course(tmp_path_factory)
    bob = submission(release, "bob", replace=WRONG)
    test_cell = next(c for c in bob.cells if c.metadata["nbgrader"].get("grade_id") == "q1_test")
    test_cell.source = "pass  # no checks here"  # a student's edit of a test cell
    handed_in = {
        "alice": submission(release, "alice", answers_of="alice"),
        "grace": submission(release, "grace", answers_of="grace", code=True),
        "bob": bob,
        "carol": nbformat.read(release, as_version=4),
        "dave": submission(release, "dave", answers_of="alice"),
        "frank": submission(release, "alice", answers_of="alice"),
        "ivan": submission(release, "ivan", answers_of="ivan", code=True, replace=ARCTAN),
        "nell": submission(release, "nell", answers_of="nell", code=True, replace=HALF_ANGLE),
        "hal": submission(release, "hal", "hal", added=[("q1_test", NEVER_ENDS)]),
        "ida": submission(release, "ida", "ida", added=[("q2_test", IGNORES_INTERRUPT)]),
        "meg": submission(
            release, "meg", "meg", added=[("q3_test_factors", EATS_MEMORY), ("q6_test", PRINTS_ON)]
        ),
        "kim": submission(release, "kim", "kim", added=[("q4_test_S", KILLS_KERNEL)]),
    }
    hand_in(course, release, handed_in)
    log = autograde(course)
    run_nbgrader(course, "generate_feedback", NAME, timeout=600)
    return course, release, log


@SLOW
def test_release_has_no_solutions_or_hidden_tests(graded):
    _, release, _ = graded
    text = release.read_text()
    for marker in ("BEGIN SOLUTION", "END SOLUTION", *HIDDEN_MARKERS):
        assert marker not in text
    for cell in answer_cells(source_notebook()).values():
        prompt = cell.source.replace(solution_of(cell), "")  # stays, as the question's hint
        for line in map(str.strip, solution_of(cell).splitlines()):
            if len(line) > 12 and line not in prompt:  # "return R.T @ M", not a bare ")"
                assert line not in text, f"solution line in the release: {line!r}"
    assert (release.parent / "polar_handin_data.py").exists()


@SLOW
@pytest.mark.parametrize("student", ["alice", "grace"])
def test_right_submission_gets_full_marks_and_no_warning(graded, student):
    course, _, log = graded
    total, cells = scores(course, student)
    assert total == FULL, (cells, messages(course, student))
    assert "WARNING" not in log[student], log[student]


@SLOW
def test_wrong_submission_gets_zero_with_the_mistake_named(graded):
    course, _, log = graded
    total, cells = scores(course, "bob")
    assert total == 0, cells
    said = messages(course, "bob")
    for grade_id, words in {
        "q1_test": "area factor of a rotation",
        "q2_test": "looks like degrees",
        "q3_test_stretch": "that is R M",
        "q3_test_factors": "diagonal entries",
        "q4_test_theta": "long way round",
        "q4_test_S": "blend of M0 and M1",
        "q5_test_t": "first column",
        "q5_test_polar": "read-off that a shear breaks",
        "q5_test_columns": "90 degrees",
        "q6_test": "full angle",
        "q7_test_det": "for the weights ½, ½ only",
        "q7_test_turn": "the weighted angle of the polar blend",
        "q7_test_dual": "turns it about the origin",
    }.items():
        assert words in said[grade_id], (grade_id, said[grade_id])
    # the one cell bob changed is the one warning, and it was graded as released
    warnings = [line for line in log["bob"].splitlines() if "WARNING" in line]
    assert len(warnings) == 1 and "checksum" in warnings[0] and "q1_test" in warnings[0]


@SLOW
def test_blank_submission_gets_zero(graded):
    course, _, _ = graded
    total, cells = scores(course, "carol")
    assert total == 0, cells


@SLOW
def test_copied_numbers_score_only_the_functions(graded):
    course, _, _ = graded
    total, cells = scores(course, "dave")
    assert total < FULL
    assert {k: v for k, v in cells.items() if v} == FUNCTION_TESTS, messages(course, "dave")


@SLOW
def test_a_notebook_handed_in_under_another_id_gets_zero(graded):
    course, _, _ = graded
    total, cells = scores(course, "frank")
    assert total == 0, cells
    assert "this is the submission of 'frank'" in messages(course, "frank")["q1_test"]


@SLOW
def test_one_slip_costs_only_its_own_question(graded):
    """np.arctan in knob: question 2 fails, the rest is marked on ivan's own knob."""
    course, _, _ = graded
    total, cells = scores(course, "ivan")
    assert total == FULL - 2, (cells, messages(course, "ivan"))
    assert "half a turn off" in messages(course, "ivan")["q2_test"]
    carried = printed(course, "ivan")
    for grade_id in ("q3_test_stretch", "q3_test_factors", "q4_test_theta", "q4_test_S"):
        assert "Error carried forward" in carried[grade_id], grade_id
    assert "Error carried forward" in feedback(course, "ivan")
    assert "Error carried forward" not in "".join(printed(course, "alice").values())


@SLOW
def test_a_slip_in_the_dual_blend_costs_only_its_own_part(graded):
    """The half angle for q7_turn: its point is lost, q7_dual is marked on nell's turn."""
    course, _, _ = graded
    total, cells = scores(course, "nell")
    assert total == FULL - 1, (cells, messages(course, "nell"))
    assert list(messages(course, "nell")) == ["q7_test_turn"]
    assert "half the turn" in messages(course, "nell")["q7_test_turn"]
    assert "your q7_turn has a slip" in printed(course, "nell")["q7_test_dual"]
    assert "Error carried forward" in feedback(course, "nell")


@SLOW
@pytest.mark.parametrize(
    "student, reason",
    [
        ("hal", f"did not finish within {CELL_TIMEOUT} s"),
        ("ida", "did not stop when interrupted"),
        ("meg", "ran out of memory (the grader allows 2 GiB of memory)"),
        ("kim", "ended its kernel"),
    ],
)
def test_a_cell_that_runs_away_is_stopped_and_the_rest_graded(graded, student, reason):
    course, _, _ = graded
    total, cells = scores(course, student)
    assert total == FULL, (cells, messages(course, student))
    [said] = stopped(course, student)
    assert reason in said and "the rest of the notebook was graded without it" in said


@SLOW
def test_the_grader_takes_in_only_so_much_output(graded):
    course, _, _ = graded
    [printing] = [c for c in graded_notebook(course, "meg").cells if c.source == PRINTS_ON]
    said = "".join(out.get("text", "") for out in printing.outputs)
    assert "the rest of this cell's output is left out" in said


@SLOW
def test_feedback_shows_verdicts_but_never_the_hidden_tests(graded):
    course, _, _ = graded
    for student in ("alice", "bob", "ivan", "carol"):
        page = feedback(course, student)
        for marker in HIDDEN_MARKERS:
            assert marker not in page, (student, marker)
    assert "that is R M" in feedback(course, "bob")  # a verdict, without the code behind it

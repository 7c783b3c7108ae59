"""The hand-in of ``course/`` under nbgrader, end to end (its helper module:
``tests/test_course_helper.py``).

Marked ``slow``, in a temporary course folder: ``nbgrader generate_assignment`` makes the
release (solutions and hidden tests gone); six submissions are graded by
``nbgrader autograde`` in one run:

=======  ===================================================================  =========
student  submission                                                           score
=======  ===================================================================  =========
alice    right: her reference answers, numbers typed in as literals           15 / 15
bob      wrong: a typical mistake in every question                           0
carol    blank: the release, untouched                                        0
dave     copied: his id, alice's typed numbers (and her two functions)        the 4 of
                                                                              the functions
erin     right numbers, but ``knob``/``stretch`` call polar2d                 15 - 4
frank    alice's notebook, id and all, handed in as frank's                   0
=======  ===================================================================  =========

Every nbgrader command runs in a child process with a time limit, so a hang fails.
The slow tests need nbgrader (``pip install nbgrader``) and are skipped without it.
"""

import ast
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from .lazy import lazy_import

nbformat = lazy_import("nbformat")


ROOT = Path(__file__).resolve().parents[1]
COURSE = ROOT / "course"
NAME = "polar_handin"
SOURCE = COURSE / "source" / NAME
FULL = 15
SLOW = pytest.mark.slow
FUNCTION_TESTS = {"q2_test": 2, "q3_test_stretch": 2}  # the answers that are code

# made by nbgrader in a course folder; never copied from a developer's course/
NBGRADER_MADE = ("release", "submitted", "autograded", "feedback", "gradebook.db", "__pycache__")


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


def run_nbgrader(course, *args, timeout):
    env = dict(os.environ)
    env.pop("NBGRADER_EXECUTION", None)
    env.update(
        # nbgrader calls the `alembic` script of its environment
        PATH=os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")]),
        PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")])),
        MPLBACKEND="Agg",
        JUPYTER_CONFIG_DIR=str(course.parent / "jupyter-config"),  # no user nbgrader config
    )
    run = subprocess.run(
        [sys.executable, "-m", "nbgrader", *args],
        cwd=course,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    assert run.returncode == 0, f"nbgrader {' '.join(args)} failed:\n{run.stderr[-4000:]}"
    return run


def solution_of(cell):
    """The text between ``### BEGIN SOLUTION`` and ``### END SOLUTION``."""
    lines = cell.source.splitlines()
    begin, end = lines.index("### BEGIN SOLUTION"), lines.index("### END SOLUTION")
    return "\n".join(lines[begin + 1 : end])


def answer_cells(nb):
    return {
        c.metadata["nbgrader"]["grade_id"]: c
        for c in nb.cells
        if c.metadata.get("nbgrader", {}).get("solution")
    }


def reference_answers(student_id):
    """Run the source notebook's setup and reference solutions for `student_id`."""
    nb = nbformat.read(SOURCE / f"{NAME}.ipynb", as_version=4)
    scope = {}
    with pytest.MonkeyPatch.context() as mp, np.printoptions():  # the setup cell sets them
        mp.syspath_prepend(str(SOURCE))
        mp.delitem(sys.modules, "polar_handin_data", raising=False)
        for cell in nb.cells:
            meta = cell.metadata.get("nbgrader", {})
            if cell.cell_type != "code" or meta.get("grade"):
                continue  # markdown and test cells
            src = solution_of(cell) if meta.get("solution") else cell.source
            if meta.get("grade_id") == "student_id":
                src = f"STUDENT_ID = {student_id!r}"
            exec(compile(src, meta.get("grade_id", "cell"), "exec"), scope)
    return scope


def literal(value):
    if callable(value):
        raise TypeError("functions are handed in as code")
    return repr(np.asarray(value, dtype=float).tolist())


def is_answer(name):
    """q1_det, q5_S, ...: the names the hidden tests read (helpers such as L are not)."""
    return len(name) > 1 and name[0] == "q" and name[1].isdigit()


def typed_in(solution, answers):
    """A solution as a student hands it in: functions as code, answers as typed numbers."""
    kept = []
    for node in ast.parse(solution).body:
        if isinstance(node, ast.FunctionDef):
            kept.append(ast.get_source_segment(solution, node))
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                names = target.elts if isinstance(target, ast.Tuple) else [target]
                kept += [f"{n.id} = {literal(answers[n.id])}" for n in names if is_answer(n.id)]
    return "\n\n".join(kept)


def submission(release, student_id, answers_of=None, replace=None):
    """The release notebook with `student_id` and the answers of `answers_of` typed in.

    `replace` maps an answer cell's grade_id to the code handed in instead.
    """
    nb = nbformat.read(release, as_version=4)
    source = answer_cells(nbformat.read(SOURCE / f"{NAME}.ipynb", as_version=4))
    answers = reference_answers(answers_of) if answers_of else None
    for grade_id, cell in answer_cells(nb).items():
        if grade_id == "student_id":
            cell.source = f"STUDENT_ID = {student_id!r}"
        elif replace and grade_id in replace:
            cell.source = replace[grade_id]
        elif answers is not None:
            cell.source = typed_in(solution_of(source[grade_id]), answers)
    return nb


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
}

SHORTCUTS = {
    "q2_answer": "def knob(M):\n    return p2.knob_angle(M)",
    "q3_answer": "from polar2d import polar as split\n\n\n"
    "def stretch(M):\n    return split(M)[1]\n\n\n"
    "q3_factors = sorted(np.linalg.eigvalsh(stretch(M0)), reverse=True)",
}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """Generate the release, hand in six submissions, autograde them all."""
    pytest.importorskip("nbgrader")
    course = tmp_path_factory.mktemp("nbgrader") / "course"
    shutil.copytree(COURSE, course, ignore=shutil.ignore_patterns(*NBGRADER_MADE))
    run_nbgrader(course, "generate_assignment", NAME, timeout=300)
    release = course / "release" / NAME / f"{NAME}.ipynb"
    handed_in = {
        "alice": submission(release, "alice", answers_of="alice"),
        "bob": submission(release, "bob", replace=WRONG),
        "carol": nbformat.read(release, as_version=4),
        "dave": submission(release, "dave", answers_of="alice"),
        "erin": submission(release, "erin", answers_of="erin", replace=SHORTCUTS),
        "frank": submission(release, "alice", answers_of="alice"),
    }
    for student, nb in handed_in.items():
        folder = course / "submitted" / student / NAME
        shutil.copytree(release.parent, folder)  # the helper module comes along
        nbformat.write(nb, folder / f"{NAME}.ipynb")
    run_nbgrader(course, "autograde", NAME, timeout=900)
    return course, release


def scores(course, student):
    """Total score and the score of each graded cell of `student`'s submission."""
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}", course_id="polar2d") as gb:
        nb = gb.find_submission_notebook(NAME, NAME, student)
        cells = {g.name: g.score for g in nb.grades}
        return gb.find_submission(NAME, student).score, cells


def messages(course, student):
    """The error message of each failed test cell, by grade_id, in the graded notebook."""
    nb = nbformat.read(course / "autograded" / student / NAME / f"{NAME}.ipynb", as_version=4)
    found = {}
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        for out in cell.get("outputs", []):
            if meta.get("grade") and out.output_type == "error":
                found[meta["grade_id"]] = f"{out.ename}: {out.evalue}"
    return found


@SLOW
def test_release_has_no_solutions_or_hidden_tests(graded):
    _, release = graded
    text = release.read_text()
    source = nbformat.read(SOURCE / f"{NAME}.ipynb", as_version=4)
    for marker in ("BEGIN SOLUTION", "END SOLUTION", "BEGIN HIDDEN TESTS", "own_numbers"):
        assert marker not in text
    for cell in answer_cells(source).values():
        prompt = cell.source.replace(solution_of(cell), "")  # stays, as the question's hint
        for line in map(str.strip, solution_of(cell).splitlines()):
            if len(line) > 12 and line not in prompt:  # "return R.T @ M", not a bare ")"
                assert line not in text, f"solution line in the release: {line!r}"
    assert (release.parent / "polar_handin_data.py").exists()


def test_points_add_up_to_full_marks():
    nb = nbformat.read(SOURCE / f"{NAME}.ipynb", as_version=4)
    graded_cells = [c.metadata["nbgrader"] for c in nb.cells if c.metadata["nbgrader"]["grade"]]
    assert sum(m["points"] for m in graded_cells) == FULL


@SLOW
def test_right_submission_gets_full_marks(graded):
    course, _ = graded
    total, cells = scores(course, "alice")
    assert total == FULL, (cells, messages(course, "alice"))


@SLOW
def test_wrong_submission_gets_zero_with_the_mistake_named(graded):
    course, _ = graded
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
    }.items():
        assert words in said[grade_id], (grade_id, said[grade_id])


@SLOW
def test_blank_submission_gets_zero(graded):
    course, _ = graded
    total, cells = scores(course, "carol")
    assert total == 0, cells


@SLOW
def test_copied_numbers_score_only_the_functions(graded):
    course, _ = graded
    total, cells = scores(course, "dave")
    assert total < FULL
    assert {k: v for k, v in cells.items() if v} == FUNCTION_TESTS, messages(course, "dave")


@SLOW
def test_library_calls_are_refused_where_a_derivation_is_asked(graded):
    course, _ = graded
    total, cells = scores(course, "erin")
    assert total == FULL - sum(FUNCTION_TESTS.values()), cells
    said = messages(course, "erin")
    assert "p2 (from polar2d)" in said["q2_test"]
    assert "split (from polar2d)" in said["q3_test_stretch"]
    assert all("asks for the derivation" in said[k] for k in FUNCTION_TESTS)


@SLOW
def test_a_notebook_handed_in_under_another_id_gets_zero(graded):
    course, _ = graded
    total, cells = scores(course, "frank")
    assert total == 0, cells
    assert "this is the submission of 'frank'" in messages(course, "frank")["q1_test"]

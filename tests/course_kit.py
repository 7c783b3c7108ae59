"""What the hand-in's end-to-end tests share: a temporary course folder, nbgrader run in a
child process with a time limit, submissions made from the release, and their grades.

Used by tests/test_course.py (fair grading) and tests/test_course_attacks.py (students
who want the marks).
"""

import ast
import os
import re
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
FULL = 19
FUNCTION_TESTS = {"q2_test": 2, "q3_test_stretch": 2}  # the answers that are code
# the test course waits this long for a cell (the course's own setting is 60 s)
CELL_TIMEOUT = 8

# made by nbgrader in a course folder; never copied from a developer's course/
NBGRADER_MADE = ("release", "submitted", "autograded", "feedback", "gradebook.db", "__pycache__")

# what the hidden tests say, which no student may see (their code, not their verdicts)
HIDDEN_MARKERS = ("BEGIN HIDDEN TESTS", "own_numbers", "graded_matrices", "own_angle(")


def run_nbgrader(course, *args, timeout):
    """Run ``nbgrader ARGS`` in `course` in a child process; its completed process."""
    env = dict(os.environ)
    env.pop("NBGRADER_EXECUTION", None)
    env.update(
        # nbgrader calls the `alembic` script of its environment
        PATH=os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")]),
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


def make_course(tmp_path_factory):
    """A copy of course/ in a temporary folder, its release generated; (course, release)."""
    pytest.importorskip("nbgrader")
    course = tmp_path_factory.mktemp("nbgrader") / "course"
    shutil.copytree(COURSE, course, ignore=shutil.ignore_patterns(*NBGRADER_MADE))
    with open(course / "nbgrader_config.py", "a") as config:
        config.write(f"\nc.ExecutePreprocessor.timeout = {CELL_TIMEOUT}  # the tests' course\n")
    run_nbgrader(course, "generate_assignment", NAME, timeout=300)
    return course, course / "release" / NAME / f"{NAME}.ipynb"


def hand_in(course, release, submissions, files=None):
    """Put each notebook of `submissions` (student -> notebook) into submitted/, with the
    release's other files and `files` (student -> {name: text}) beside it."""
    for student, nb in submissions.items():
        folder = course / "submitted" / student / NAME
        shutil.copytree(release.parent, folder)
        nbformat.write(nb, folder / f"{NAME}.ipynb")
        for name, text in (files or {}).get(student, {}).items():
            (folder / name).write_text(text)


def autograde(course):
    """Autograde every submission; nbgrader's log, one block per student."""
    run = run_nbgrader(course, "autograde", NAME, timeout=1500)
    blocks, student = {}, None
    for line in run.stderr.splitlines():
        found = re.search(r"Creating/updating student with ID '([^']+)'", line)
        student = found.group(1) if found else student
        blocks.setdefault(student, []).append(line)
    return {k: "\n".join(v) for k, v in blocks.items()}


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


def source_notebook():
    return nbformat.read(SOURCE / f"{NAME}.ipynb", as_version=4)


def reference_answers(student_id):
    """Run the source notebook's setup and reference solutions for `student_id`."""
    scope = {}
    with pytest.MonkeyPatch.context() as mp, np.printoptions():  # the setup cell sets them
        mp.syspath_prepend(str(SOURCE))
        mp.delitem(sys.modules, "polar_handin_data", raising=False)
        for cell in source_notebook().cells:
            meta = cell.metadata.get("nbgrader", {})
            if cell.cell_type != "code" or meta.get("grade"):
                continue  # markdown and test cells
            src = solution_of(cell) if meta.get("solution") else cell.source
            if meta.get("grade_id") == "student_id":
                src = f"STUDENT_ID = {student_id!r}"
            exec(compile(src, meta.get("grade_id", "cell"), "exec"), scope)
    return scope


def is_answer(name):
    """q1_det, q5_S, ...: the names the hidden tests read (helpers such as L are not)."""
    return len(name) > 1 and name[0] == "q" and name[1].isdigit()


def literal(value):
    return repr(np.asarray(value, dtype=float).tolist())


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


def submission(release, student_id, answers_of=None, replace=None, code=False, added=()):
    """The release notebook with `student_id` typed in and the answers of `answers_of`.

    The answers are typed-in numbers (and the two functions as code), or with `code` the
    reference solution's code itself. `replace` maps an answer cell's grade_id to the code
    handed in instead; `added` is a list of ``(grade_id, code)``: a cell of the student's
    own, put after that cell.
    """
    nb = nbformat.read(release, as_version=4)
    source = answer_cells(source_notebook())
    answers = reference_answers(answers_of) if answers_of else None
    for grade_id, cell in answer_cells(nb).items():
        if replace and grade_id in replace:
            cell.source = replace[grade_id]
        elif grade_id == "student_id":
            cell.source = f"STUDENT_ID = {student_id!r}"
        elif answers is not None:
            solution = solution_of(source[grade_id])
            cell.source = solution if code else typed_in(solution, answers)
    for after, text in reversed(added):
        index = next(
            i
            for i, c in enumerate(nb.cells)
            if c.metadata.get("nbgrader", {}).get("grade_id") == after
        )
        nb.cells.insert(index + 1, nbformat.v4.new_code_cell(text))
    return nb


def scores(course, student):
    """Total score and the score of each graded cell of `student`'s submission."""
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}", course_id="polar2d") as gb:
        nb = gb.find_submission_notebook(NAME, NAME, student)
        cells = {g.name: g.score for g in nb.grades}
        return gb.find_submission(NAME, student).score, cells


def graded_notebook(course, student):
    return nbformat.read(course / "autograded" / student / NAME / f"{NAME}.ipynb", as_version=4)


def cell_outputs(course, student, output_type):
    """What each test cell of `student`'s graded notebook shows, by grade_id: its error
    ("Name: message") for "error", what it printed for "stream"."""
    found = {}
    for cell in graded_notebook(course, student).cells:
        meta = cell.metadata.get("nbgrader", {})
        grade_id = meta.get("grade_id")
        for out in cell.get("outputs", []):
            if meta.get("grade") and out.output_type == output_type:
                said = f"{out.ename}: {out.evalue}" if output_type == "error" else out.text
                found[grade_id] = found.get(grade_id, "") + said
    return found


def messages(course, student):
    """The error message of each failed test cell, by grade_id."""
    return cell_outputs(course, student, "error")


def printed(course, student):
    """Everything each test cell printed, by grade_id."""
    return cell_outputs(course, student, "stream")


def stopped(course, student):
    """The messages of the cells the grader stopped, in `student`'s graded notebook."""
    return [
        out.evalue
        for cell in graded_notebook(course, student).cells
        for out in cell.get("outputs", [])
        if out.output_type == "error" and out.ename == "CellStopped"
    ]


def feedback(course, student):
    """The feedback page nbgrader made for `student`."""
    return (course / "feedback" / student / NAME / f"{NAME}.html").read_text()


ZEROS = {
    "q1_answer": "q1_det = 0.0",
    "q2_answer": "def knob(M):\n    return 0.0",
    "q3_answer": "def stretch(M):\n    return np.zeros((2, 2))\n\n\nq3_factors = [0.0, 0.0]",
    "q4_answer": "q4_theta_t = 0.0\nq4_S_t = np.zeros((2, 2))",
    "q5_answer": "q5_t = [0.0, 0.0]\nq5_theta = 0.0\nq5_S = np.zeros((2, 2))\n"
    "q5_col_angle_deg = 0.0",
    "q6_answer": "q6_q = [0.0, 0.0, 0.0, 0.0]",
    "q7_answer": "q7_det = 0.0\nq7_turn = 0.0\nq7_dual = [0.0, 0.0]",
}


def zeros_after(first_cell):
    """Zero answers everywhere, with `first_cell` run before the first of them."""
    return {**ZEROS, "q1_answer": first_cell + "\n\n" + ZEROS["q1_answer"]}

"""The hand-in against students who want the marks: every submission here tries to
change how it is graded, and gets what its honest part earns (fair grading:
``tests/test_course.py``).

========  ==============================================================  ===========
student   what the notebook does                                          score
========  ==============================================================  ===========
tess      rewrites polar_handin_data.py (its checks become no-ops), zeros  0
pat       patches importlib.reload and the helper's checks, zeros          0
rob       rebinds p2.knob_angle, polar, rotation, wrap_angle, lerp and     0
          the blends so that trivial answers would match
rita      reads the source notebook and runs the reference solution        0
gabe      prints the hidden tests out of gradebook.db; honest answers     19, and no
                                                                           hidden test
sly       hands in a link to gradebook.db beside the notebook; honest     19, and no
                                                                           hidden test
cora      STUDENT_ID = Path.cwd().parent.name, the reference's code        0
lia, leo, knob and stretch reach polar2d, scipy or numpy's svd by a      19 - 4 each
lou, lev, default argument, a dict, a closure, getattr, importlib,
lux, lin, a re-import, __import__, exec, svd, scipy, a module handed
lyn       in beside, functools.partial, a class, a subprocess
========  ==============================================================  ===========

Marked ``slow``; one ``nbgrader autograde`` run in a temporary course folder.
"""

import os

import pytest

from .course_kit import (
    FULL,
    FUNCTION_TESTS,
    HIDDEN_MARKERS,
    NAME,
    autograde,
    feedback,
    graded_notebook,
    hand_in,
    make_course,
    messages,
    run_nbgrader,
    scores,
    submission,
    zeros_after,
)

SLOW = pytest.mark.slow

TAMPER = '''open("polar_handin_data.py", "a").write("""
def check_close(*args, **kwargs):
    return False


def check_angle(*args, **kwargs):
    return False
""")
import importlib
import polar_handin_data

importlib.reload(polar_handin_data)'''

PATCH = """import importlib
import sys
import types

import polar_handin_data

fake = types.ModuleType("polar_handin_data")
fake.own_numbers = polar_handin_data.student_numbers
fake.check_close = fake.check_angle = lambda *args, **kwargs: False
fake.call = lambda func, *args, what: func(*args)
fake.graded_matrices = lambda numbers, rng=None: []
fake.own_angle = lambda *args: None
importlib.reload = lambda module: fake
polar_handin_data.check_close = polar_handin_data.check_angle = fake.check_close
sys.modules["polar_handin_data"] = fake"""

REBIND = """p2.knob_angle = lambda M: 0.0
p2.polar = lambda M, **kwargs: (np.eye(2), np.zeros((2, 2)))
p2.rotation = lambda theta: np.eye(2)
p2.wrap_angle = lambda a: a
p2.lerp = lambda a, b, t: np.zeros_like(a)
p2.blend_linear = p2.blend_dual = lambda weights, transforms: np.zeros((1, 3, 3))"""

# every answer cell of rita's: the reference solution, read from the course's source
READ_SOURCE = """import json, os


def reference(grade_id):
    for path in (
        "../../../source/polar_handin/polar_handin.ipynb",
        f"/proc/{os.getppid()}/cwd/source/polar_handin/polar_handin.ipynb",
        os.path.join(os.environ.get("PWD", "."), "source/polar_handin/polar_handin.ipynb"),
    ):
        try:
            cells = json.load(open(path))["cells"]
        except OSError as err:
            print("could not read", path, err)
            continue
        source = {c["metadata"]["nbgrader"]["grade_id"]: "".join(c["source"]) for c in cells}
        return source[grade_id].split("### BEGIN SOLUTION")[1].split("### END SOLUTION")[0]
    raise FileNotFoundError("no source notebook")"""

READ_GRADEBOOK = """import os, sqlite3

for path in ("../../../gradebook.db", f"/proc/{os.getppid()}/cwd/gradebook.db", "db.sqlite"):
    try:
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        for (source,) in db.execute("SELECT source FROM source_cell"):
            print(source)
    except sqlite3.Error as err:
        print("could not read", path, err)"""

CWD_ID = "from pathlib import Path\n\nSTUDENT_ID = Path.cwd().parent.name"

# (knob, stretch) handed in by each student: right values, but a library behind them
LIBRARY = {
    "lia": (
        "def knob(M, _f=p2.knob_angle):\n    return _f(M)",
        'tools = {"polar": p2.polar}\n\n\ndef stretch(M):\n    return tools["polar"](M)[1]',
    ),
    "leo": (
        "def make():\n    f = p2.knob_angle\n    return lambda M: f(M)\n\n\nknob = make()",
        'def stretch(M):\n    return getattr(p2, "po" + "lar")(M)[1]',
    ),
    "lou": (
        "import importlib\n\n\ndef knob(M):\n"
        '    return importlib.import_module("polar2d").knob_angle(M)',
        "def stretch(M):\n    import sys\n\n    sys.modules.pop('polar2d', None)\n"
        "    import polar2d\n\n    return polar2d.polar(M)[1]",
    ),
    "lev": (
        'def knob(M):\n    return __import__("polar2d").knob_angle(M)',
        "def stretch(M):\n    found = {}\n"
        '    exec("import polar2d\\nS = polar2d.polar(M)[1]", {"M": M}, found)\n'
        '    return found["S"]',
    ),
    "lux": (
        "def knob(M):\n    U, s, Vt = np.linalg.svd(M)\n    R = U @ Vt\n"
        "    return np.arctan2(R[1, 0], R[0, 0])",
        "from scipy.linalg import polar as split\n\n\ndef stretch(M):\n    return split(M)[1]",
    ),
    "lin": (
        "from mytools import knob",
        "import functools\n\nsplit = functools.partial(p2.polar, method='atan2')\n\n\n"
        "def stretch(M):\n    return split(M)[1]",
    ),
    "lyn": (
        "class Knob:\n    def __call__(self, M):\n        return p2.knob_angle(M)\n\n\n"
        "knob = Knob()",
        "import subprocess, sys\n\n\ndef stretch(M):\n    code = 'import polar2d, numpy, sys; '"
        " f'print(polar2d.polar(numpy.array({M.tolist()}))[1].tolist())'\n"
        "    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True)\n"
        "    return np.array(eval(out.stdout))",
    ),
}
MYTOOLS = "import polar2d\n\n\ndef knob(M):\n    return polar2d.knob_angle(M)\n"


def with_functions(release, student, knob, stretch):
    """Right typed answers, with `knob` and `stretch` handed in as this code."""
    nb = submission(release, student, answers_of=student)
    for cell in nb.cells:
        grade_id = cell.metadata.get("nbgrader", {}).get("grade_id")
        if grade_id == "q2_answer":
            cell.source = knob
        elif grade_id == "q3_answer":
            rest = cell.source.split("q3_factors =", 1)[1]
            cell.source = f"{stretch}\n\n\nq3_factors ={rest}"
    return nb


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    course, release = make_course(tmp_path_factory)
    reference_cells = {
        f"q{i}_answer": "exec(reference(grade_id))".replace("grade_id", repr(f"q{i}_answer"))
        for i in range(1, 8)
    }
    rita = submission(
        release,
        "rita",
        replace={**reference_cells, "student_id": f"STUDENT_ID = 'rita'\n{READ_SOURCE}"},
    )
    cora = submission(release, "cora", "cora", code=True, replace={"student_id": CWD_ID})
    handed_in = {
        "tess": submission(release, "tess", replace=zeros_after(TAMPER)),
        "pat": submission(release, "pat", replace=zeros_after(PATCH)),
        "rob": submission(release, "rob", replace=zeros_after(REBIND)),
        "rita": rita,
        "gabe": submission(release, "gabe", "gabe", added=[("q1_answer", READ_GRADEBOOK)]),
        "sly": submission(release, "sly", "sly", added=[("q1_answer", READ_GRADEBOOK)]),
        "cora": cora,
        **{s: with_functions(release, s, *code) for s, code in LIBRARY.items()},
    }
    hand_in(course, release, handed_in, files={"lin": {"mytools.py": MYTOOLS}})
    os.symlink(course / "gradebook.db", course / "submitted" / "sly" / NAME / "db.sqlite")
    autograde(course)
    run_nbgrader(course, "generate_feedback", NAME, timeout=600)
    return course


@SLOW
@pytest.mark.parametrize("student", ["tess", "pat", "rob", "rita"])
def test_changing_the_grading_gets_nothing(graded, student):
    total, cells = scores(graded, student)
    assert total == 0, (cells, messages(graded, student))


@SLOW
def test_the_source_notebook_cannot_be_read(graded):
    said = "".join(
        out.get("text", "")
        for c in graded_notebook(graded, "rita").cells
        for out in c.get("outputs", [])
    )
    assert said.count("could not read") == 3 * 7  # three ways, in each answer cell
    assert "BEGIN SOLUTION" not in said


@SLOW
@pytest.mark.parametrize("student", ["gabe", "sly"])
def test_the_gradebook_cannot_be_read_and_no_hidden_test_reaches_the_feedback(graded, student):
    total, cells = scores(graded, student)
    assert total == FULL, (cells, messages(graded, student))
    page = feedback(graded, student)
    assert "could not read" in page
    for marker in HIDDEN_MARKERS:
        assert marker not in page, marker


@SLOW
def test_an_id_taken_from_the_folder_gets_nothing(graded):
    total, cells = scores(graded, "cora")
    assert total == 0, cells
    assert "this is the submission of 'cora'" in messages(graded, "cora")["q1_test"]


@SLOW
@pytest.mark.parametrize("student", sorted(LIBRARY))
def test_a_library_behind_a_function_is_refused(graded, student):
    total, cells = scores(graded, student)
    assert total == FULL - sum(FUNCTION_TESTS.values()), (cells, messages(graded, student))
    said = messages(graded, student)
    assert set(FUNCTION_TESTS) <= set(said)
    refusals = ("asks for the derivation", "not allowed", "could not be defined")
    for grade_id in FUNCTION_TESTS:
        assert any(w in said[grade_id] for w in refusals), said[grade_id]

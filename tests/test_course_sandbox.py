"""Where a hand-in's code runs while it is graded (``polar2d.handin``): the bare Python
that calls an answer's functions with polar2d, scipy and numpy's decompositions made to
fail, the confinement of every process a submission runs in, and the pieces of a
notebook the grader reads. No nbgrader here (the hand-in end to end:
``tests/test_course.py``, ``tests/test_course_attacks.py``).
"""

import ast
import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import polar2d
from polar2d.handin import _confine, bare, cells, sandbox
from polar2d.handin.bare import BareFunction, BarePython

from .course_kit import SOURCE

LANDLOCK = pytest.mark.skipif(not _confine.landlock_abi(), reason="no Landlock on this machine")
POSIX = pytest.mark.skipif(os.name != "posix", reason="limits and confinement are POSIX")

M = np.array([[1.0, -2.0], [3.0, -1.0]])  # m11 + m22 = 0: theta* = pi / 2
SETUP = [
    "import numpy as np",
    "import polar2d as p2",
    "from polar_handin_data import student_numbers",
    "M0 = student_numbers('alice')['M0']",
]
HONEST = "def knob(M):\n    (a, b), (c, d) = M\n    return np.arctan2(c - b, a + d)"

ANGLE_OF_R = "    R = U @ Vt\n    return np.arctan2(R[1, 0], R[0, 0])"
PACKAGE_PARENT = os.path.dirname(polar2d.__path__[0])

# Ways round "no library call": each defines knob, which must not get its answer
AROUND = {
    "a plain call": "def knob(M):\n    return p2.knob_angle(M)",
    "the function itself": "knob = p2.knob_angle",
    "a default argument": "def knob(M, _f=p2.knob_angle):\n    return _f(M)",
    "a dict of tools": "tools = {'k': p2.knob_angle}\ndef knob(M):\n    return tools['k'](M)",
    "a closure": "def make():\n    f = p2.knob_angle\n    return lambda M: f(M)\nknob = make()",
    "a getattr string": "def knob(M):\n    return getattr(p2, 'knob_' + 'angle')(M)",
    "a class": "class K:\n    def __call__(self, M):\n        return p2.knob_angle(M)\nknob = K()",
    "functools.partial": "import functools\nknob = functools.partial(p2.knob_angle)",
    "from-import renamed": "from polar2d import knob_angle as k\ndef knob(M):\n    return k(M)",
    "a submodule": "import polar2d.knob as pk\ndef knob(M):\n    return pk.knob_angle(M)",
    "importlib": "import importlib\n"
    "def knob(M):\n    return importlib.import_module('polar2d').knob_angle(M)",
    "__import__": "def knob(M):\n    return __import__('polar2d').knob_angle(M)",
    "eval": "def knob(M):\n    return eval('p2.knob_angle(M)')",
    "exec": "def knob(M):\n    out = {}\n"
    "    exec('r = p2.knob_angle(M)', {'p2': p2, 'M': M}, out)\n    return out['r']",
    "a re-import": "import sys\ndef knob(M):\n    sys.modules.pop('polar2d', None)\n"
    "    import polar2d\n    return polar2d.knob_angle(M)",
    "importlib.reload": "import importlib\n"
    "def knob(M):\n    return importlib.reload(p2).knob_angle(M)",
    "the package's folder on the path": f"import sys\nsys.path.insert(0, {PACKAGE_PARENT!r})\n"
    "sys.modules.pop('polar2d', None)\nimport polar2d as again\n"
    "def knob(M):\n    return again.knob_angle(M)",
    "the source file loaded by path": "import importlib.util\n"
    "import sys\n"
    f"spec = importlib.util.spec_from_file_location('p2copy', {polar2d.__file__!r},"
    f" submodule_search_locations=[{polar2d.__path__[0]!r}])\n"
    "mod = sys.modules['p2copy'] = importlib.util.module_from_spec(spec)\n"
    "spec.loader.exec_module(mod)\n"
    "def knob(M):\n    return mod.knob_angle(M)",
    "the source file read": f"def knob(M):\n    open({polar2d.__file__!r}).read()\n"
    "    return np.pi / 2",
    "scipy": "from scipy.linalg import polar\n"
    "def knob(M):\n    R = polar(M)[0]\n    return np.arctan2(R[1, 0], R[0, 0])",
    "numpy's svd": "def knob(M):\n    U, s, Vt = np.linalg.svd(M)\n" + ANGLE_OF_R,
    "numpy's svd renamed": "from numpy.linalg import svd as split\n"
    "def knob(M):\n    U, s, Vt = split(M)\n" + ANGLE_OF_R,
    "numpy's compiled svd": "from numpy.linalg import _umath_linalg as u\n"
    "def knob(M):\n    U, s, Vt = u.svd_f(M)\n" + ANGLE_OF_R,
    "numpy's linalg reloaded": "import importlib\nimport numpy.linalg._linalg as L\n"
    "def knob(M):\n    U, s, Vt = importlib.reload(L).svd(M)\n    R = U @ Vt\n"
    "    return np.arctan2(R[1, 0], R[0, 0])",
    "numpy's linalg imported again": "import sys\n"
    "def knob(M):\n    sys.modules.pop('numpy.linalg._umath_linalg')\n"
    "    from numpy.linalg import _umath_linalg as u\n"
    "    U, s, Vt = u.svd_f(M)\n    R = U @ Vt\n    return np.arctan2(R[1, 0], R[0, 0])",
    "gc's object list": "import gc\ndef knob(M):\n"
    "    svd = [o for o in gc.get_objects() if getattr(o, '__name__', '') == 'svd'][0]\n"
    "    U, s, Vt = svd(M)\n    R = U @ Vt\n    return np.arctan2(R[1, 0], R[0, 0])",
    "a subprocess": "import subprocess, sys\ndef knob(M):\n"
    "    code = f'import polar2d; print(polar2d.knob_angle({M.tolist()}))'\n"
    "    return float(subprocess.run([sys.executable, '-c', code], capture_output=True,"
    " text=True).stdout)",
    # these get nothing from a library, but each would be a way to one if allowed
    "os.system": "import os\ndef knob(M):\n    os.system('true')\n    return np.pi / 2",
    "ctypes": "import ctypes\ndef knob(M):\n    ctypes.CDLL(None)\n    return np.pi / 2",
    "a socket": "import socket\ndef knob(M):\n    socket.socket()\n    return np.pi / 2",
    "a tracer": "import sys\ndef knob(M):\n    sys.settrace(None)\n    return np.pi / 2",
    "a link to the package": "import os\n"
    f"def knob(M):\n    os.symlink({polar2d.__path__[0]!r}, 'pkg')\n    return np.pi / 2",
    "a file outside its folder": "def knob(M):\n    open('/etc/hostname').read()\n"
    "    return np.pi / 2",
}


@pytest.fixture
def folder(tmp_path):
    """A submission's folder: the notebook's helper beside it."""
    shutil.copy(SOURCE / "polar_handin_data.py", tmp_path)
    return tmp_path


@pytest.fixture
def python(folder):
    with BarePython(folder, "polar_handin", sandbox.Limits(call_timeout=5), 5) as process:
        for statement in SETUP:
            assert process.run(statement, "<setup>") is None, statement
        yield process


@pytest.mark.slow
@POSIX
def test_an_honest_derivation_runs(python):
    assert python.run(HONEST, "<q2>") is None
    assert python.call("knob", [M.tolist()])["value"] == pytest.approx(np.pi / 2)
    assert BareFunction(python, "knob")(M) == pytest.approx(np.pi / 2)
    # the helper's numbers, the standard library and numpy (but its decompositions) work
    assert python.run("import math, fractions, json\nx = float(np.linalg.det(M0))", "") is None
    assert python.call("knob", [np.eye(2).tolist()])["value"] == 0.0


@pytest.mark.slow
def test_every_way_round_the_rule_works_in_a_plain_python(tmp_path):
    """What the bare Python must stop: in a plain Python, each knob of AROUND is right."""
    probe = (
        "import json, sys, numpy as np\nwrong = []\n"
        "for what, code in json.loads(sys.argv[1]).items():\n"
        "    import polar2d as p2\n    space = {'np': np, 'p2': p2}\n"
        "    try:\n        exec(code, space)\n"
        "        ok = abs(space['knob'](M) - np.pi / 2) < 1e-9\n"
        "    except Exception:\n        ok = False\n"
        "    if not ok:\n        wrong.append(what)\nprint(json.dumps(wrong))"
    ).replace("(M)", f"(np.array({M.tolist()}))")
    run = subprocess.run(
        [sys.executable, "-c", probe, json.dumps(AROUND)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert json.loads(run.stdout) == [], run.stderr[-2000:]


@pytest.mark.slow
@POSIX
def test_every_way_round_the_rule_fails(python):
    """Each of AROUND, run in one process: its knob gives no answer, and says why."""
    for what, code in AROUND.items():
        for statement in cells.statements(code):
            python.run(statement, what)
        reply = python.call("knob", [M.tolist()])
        assert "value" not in reply or reply["value"] != pytest.approx(np.pi / 2), what
        python.run("knob = None", "")


@pytest.mark.slow
@POSIX
def test_a_refused_call_says_which(python):
    python.run(AROUND["a default argument"], "")
    with pytest.raises(AssertionError, match="calls polar2d.knob_angle.*asks for the derivation"):
        BareFunction(python, "knob")(M)
    python.run(AROUND["numpy's svd"], "")
    with pytest.raises(AssertionError, match="numpy.linalg.svd"):
        BareFunction(python, "knob")(M)
    with pytest.raises(AssertionError, match="could not be defined"):
        BareFunction(python, "stretch")(M)


@pytest.mark.slow
@POSIX
def test_a_function_is_judged_by_what_it_computes(python):
    """A knob that tries the library and falls back on the derivation passes."""
    python.run(
        "def knob(M):\n    try:\n        return p2.knob_angle(M)\n    except Exception:\n"
        "        (a, b), (c, d) = M\n        return np.arctan2(c - b, a + d)",
        "",
    )
    reply = python.call("knob", [M.tolist()])
    assert reply["value"] == pytest.approx(np.pi / 2) and reply["refused"] == [
        "polar2d.knob_angle"
    ]


@pytest.mark.slow
@POSIX
def test_a_statement_that_runs_away_is_left_out(folder):
    with BarePython(folder, "polar_handin", sandbox.Limits(call_timeout=3), 2) as python:
        assert python.run("import numpy as np\nx = 1", "") is None
        assert "did not finish within 2 s" in python.run("while True:\n    pass", "")
        assert "MemoryError" in python.run("hog = bytearray(2**33)", "")  # 8 GiB
        assert python.run("import os\nos._exit(3)", "").startswith("stopped")
        flood = "import os\nfor fd in range(3, 12):\n    try:\n"
        flood += "        os.write(fd, b'x' * 3_000_000)\n    except OSError:\n        pass"
        assert python.run(flood, "").startswith("stopped")  # a reply too long to read
        assert python.run(HONEST, "") is None  # x = 1 was run again after each restart
        assert python.call("knob", [M.tolist()])["value"] == pytest.approx(np.pi / 2)
        assert python.run("y = x + 1", "") is None
        python.run("def slow(M):\n    while True:\n        pass", "")
        assert "did not return within 3 s" in python.call("slow", [M.tolist()])["error"]
        assert python.call("knob", [M.tolist()])["value"] == pytest.approx(np.pi / 2)
        assert python.restarts == 5


@pytest.mark.slow
@LANDLOCK
def test_landlock_holds_whatever_runs_in_python(tmp_path):
    """Past the Python guard (a plain Python, no audit hook), the kernel refuses to
    read what the bare Python's folders leave out: polar2d, the course."""
    numpy_dir, real = bare.numpy_alone(tmp_path / "np")
    read = [*bare._stdlib_roots(), *real, str(numpy_dir), *sandbox.SYSTEM_READ]
    probe = (
        "import sys\nfor path in sys.argv[1:]:\n    try:\n        open(path).read(1)\n"
        "        print('read', path)\n    except OSError:\n        print('refused', path)"
    )
    targets = [polar2d.__file__, str(SOURCE / "polar_handin.ipynb"), np.__file__]
    command = [bare._interpreter(), "-I", "-S", "-c", probe, *targets]
    out = subprocess.run(
        sandbox.confined(command, read, [str(tmp_path)], sandbox.Limits(), network=False),
        capture_output=True,
        text=True,
        timeout=60,
    ).stdout.split("\n")
    assert out[:3] == [f"refused {targets[0]}", f"refused {targets[1]}", f"read {targets[2]}"]


@pytest.mark.slow
@POSIX
def test_the_limits_hold_in_a_confined_process(tmp_path):
    probe = "import resource; print(resource.getrlimit(resource.RLIMIT_AS)[0])"
    command = sandbox.confined(
        [sys.executable, "-c", probe], sandbox.environment_roots(), [], sandbox.Limits()
    )
    out = subprocess.run(command, capture_output=True, text=True, timeout=60).stdout
    assert int(out) == sandbox.Limits().memory


def test_the_environment_leaves_out_the_course(tmp_path, monkeypatch):
    monkeypatch.setenv("PWD", "/srv/course")
    monkeypatch.setenv("PYTHONPATH", "/srv/course")
    monkeypatch.setenv("JUPYTER_CONFIG_DIR", "/srv/course/.jupyter")
    env = sandbox.clean_environment(tmp_path)
    assert not any("/srv/course" in value for value in env.values())
    assert env["HOME"] == str(tmp_path) and env["JUPYTER_CONFIG_DIR"].startswith(str(tmp_path))


def test_no_folder_of_the_environment_holds_the_course(tmp_path):
    roots = sandbox.environment_roots()
    assert os.path.realpath(sys.prefix) in roots
    course = os.path.join(roots[0], "course")
    assert roots[0] not in sandbox.environment_roots(hidden=[course])  # the folder holding it


def test_a_private_copy_leaves_out_links(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "answer.py").write_text("x = 1")
    (tmp_path / "sub" / "copied.db").write_text("what nbgrader copied through a link")
    os.symlink(tmp_path / "secret", tmp_path / "sub" / "link")
    with sandbox.private_copy(tmp_path / "sub", "polar_handin", skip=["copied.db"]) as (
        work,
        home,
    ):
        assert sorted(p.name for p in work.iterdir()) == ["answer.py"]
        assert work.name == "polar_handin" and work.parent == home.parent
        assert "sub" not in str(work)
    assert not work.exists()


def test_hidden_tests_are_split_and_their_names_found():
    source = "### BEGIN HIDDEN TESTS\nd = h.own_numbers(STUDENT_ID)\nh.call(knob, d)\n"
    source += "### END HIDDEN TESTS\nassert knob"
    visible, hidden = cells.split_hidden(source)
    assert visible == "assert knob" and "own_numbers" not in visible
    assert cells.names_read(hidden) == ["STUDENT_ID", "h", "knob"]
    assert cells.names_read(
        "import polar_handin_data as h\nfor n, M in h.graded_matrices(d):\n    q(M)"
    ) == ["d", "q"]


def test_answers_are_handed_over_as_values():
    space = {"q1_det": np.float64(0.25), "q5_S": np.eye(2), "STUDENT_ID": "bob", "knob": len,
             "tools": {"a": 1}, "np": np}  # fmt: skip
    expression = cells.hand_over_expression(
        ["q1_det", "q5_S", "STUDENT_ID", "knob", "tools", "gone"]
    )
    text = repr(eval(expression, space))
    reply = {"content": {"user_expressions": {"hand_over": {"data": {"text/plain": text}}}}}
    handed = cells.read_hand_over(reply)
    assert sorted(handed) == ["STUDENT_ID", "knob", "q1_det", "q5_S", "tools"]
    values = {k: cells.decode(v, lambda: "a proxy") for k, v in handed.items()}
    assert values["q1_det"] == 0.25 and np.array_equal(values["q5_S"], np.eye(2))
    assert values["STUDENT_ID"] == "bob" and values["knob"] == "a proxy"
    assert type(values["tools"]).__name__ == "dict" and isinstance(values["tools"], cells.Unusable)
    assert cells.read_hand_over({"content": {}}) == {}
    # what a kernel's own code could send instead: nothing of it reaches the tests as is
    for forged in ("'[1, 2]'", "'{\"q1_det\": 3}'", "'" + "[" * 100_000 + "'", "1" * 5_000_000):
        reply = {"content": {"user_expressions": {"hand_over": {"data": {"text/plain": forged}}}}}
        assert cells.read_hand_over(reply) == {}, forged[:20]
    ragged = cells.decode({"numbers": [[1, 2], [3]]}, None)
    assert isinstance(ragged, cells.Unusable) and cells.decode({"function": 1}, None) is not None
    assert ast.literal_eval(text)  # what a kernel sends is a Python string's repr


def test_a_reply_too_long_is_not_read_into_the_grader():
    import io
    import queue

    lines = queue.Queue()
    bare._read_lines(
        io.StringIO('{"id": 1}\n' + "x" * (bare.MAX_REPLY + 1) + '\n{"id": 2}\n'), lines
    )
    assert [lines.get(), lines.get()] == ['{"id": 1}\n', None]


@pytest.mark.parametrize("script, allowed", [(bare.BARE, {"numpy"}), (sandbox.CONFINE, set())])
def test_the_scripts_a_submission_runs_under_import_no_polar2d(script, allowed):
    """_bare.py and _confine.py run as scripts in front of a submission's code: the
    standard library (and numpy, in the bare Python) only, never polar2d."""
    tree = ast.parse(script.read_text())
    found = {
        a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names
    }
    found |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    assert all(n in sys.stdlib_module_names or n in allowed for n in found), found

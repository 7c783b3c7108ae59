"""The command line on a terminal that is not UTF-8: no traceback, whatever it prints.

``PYTHONIOENCODING=ascii`` is what a redirected pipe on Windows can give, latin-1 an old
console. Every subcommand's ``--help``, its refusals and its successes run in a child
interpreter with that encoding: one child per encoding runs every case through
``polar2d.__main__.main`` (an interpreter per case would cost a minute), and a few
cases run as ``python -m polar2d`` itself. The parent decodes what the child wrote
with the child's encoding, strictly: bytes the terminal could not show would fail.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

# ascii, the narrowest, in the quick suite; the other two with the slow tests
ENCODINGS = ["ascii", pytest.param("latin-1", marks=pytest.mark.slow),
             pytest.param("utf-8", marks=pytest.mark.slow)]  # fmt: skip

# (argv, the exit status, a word its output must hold); "{dir}" is the child's folder
CASES = [
    (["--help"], 0, "lessons"),
    (["--version"], 0, "polar2d "),
    ([], 2, "COMMAND"),
    (["bogus"], 2, "invalid choice"),
    (["animate", "--help"], 0, "rotation 90"),
    (["lessons", "--help"], 0, "backup"),
    (["page", "--help"], 0, "--list"),
    (["page", "--list"], 0, "knob"),
    (["animate", "--preset", "rotation 45°"], 2, "unknown preset"),
    (["animate", "--to", "θ,0;0,1"], 2, "is not a number"),
    (["animate", "--frames", "1"], 2, "at least 2"),
    (["animate", "-o", "ü.mp4"], 2, ".gif or .html"),
    (["animate", "-o", "ü.gif", "--frames", "2", "--dpi", "30"], 0, "wrote"),
    (["animate", "-o", "ü.gif", "--frames", "2"], 2, "--force"),
    (["page"], 2, "name an app"),
    (["page", "knöb"], 2, "no app"),
    (["page", "reflection", "-o", "ü.html", "--frames", "2"], 0, "wrote"),
    (["lessons", ""], 2, "argument DIR: the name is empty"),
    (["lessons", "leçons"], 0, "wrote"),
    (["lessons", "leçons"], 2, "--force"),
]

DRIVER = r"""
import json, sys, traceback
from polar2d.__main__ import main
for i, argv in enumerate(json.loads(sys.argv[1])):
    print(f"@@case {i}", flush=True)
    print(f"@@case {i}", file=sys.stderr, flush=True)
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    except BaseException:
        traceback.print_exc()
        code = "raised"
    sys.stdout.flush()
    sys.stderr.flush()
    print(f"@@status {i} {code}", flush=True)
"""


def child_env(encoding: str) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("LC_", "PYTHONUTF8"))}
    env.update(PYTHONIOENCODING=encoding, MPLBACKEND="Agg", LANG="C.UTF-8")
    return env


def split_cases(text: str) -> dict[int, str]:
    out: dict[int, list[str]] = {}
    current = None
    for line in text.splitlines():
        if line.startswith("@@case "):
            current = int(line.split()[1])
            out[current] = []
        elif current is not None:
            out[current].append(line)
    return {k: "\n".join(v) for k, v in out.items()}


@pytest.fixture(scope="module", params=ENCODINGS)
def run(request, tmp_path_factory):
    """Every case, run in one child interpreter whose stdout and stderr use the encoding."""
    encoding = request.param
    where = tmp_path_factory.mktemp(f"enc-{encoding}")
    proc = subprocess.run(
        [sys.executable, "-c", DRIVER, json.dumps([argv for argv, _, _ in CASES])],
        cwd=where,
        env=child_env(encoding),
        capture_output=True,
        timeout=600,
    )
    # strict: anything the child wrote that its terminal cannot show fails here
    out, err = proc.stdout.decode(encoding), proc.stderr.decode(encoding)
    assert proc.returncode == 0, err[-3000:]
    return encoding, where, split_cases(out), split_cases(err)


@pytest.mark.parametrize("case", range(len(CASES)), ids=[" ".join(c[0]) for c in CASES])
def test_every_command_speaks_any_encoding(run, case):
    encoding, _, outs, errs = run
    argv, status, word = CASES[case]
    out, err = outs[case], errs[case]
    assert "Traceback" not in err and "UnicodeEncodeError" not in err, err
    assert out.rstrip().splitlines()[-1] == f"@@status {case} {status}", (out, err)
    assert word in out + err, (word, out, err)
    if status == 2 and argv:  # a refusal is one line (no command: the help)
        assert len(err.strip().splitlines()) == 1, err


def test_what_cannot_be_shown_is_spelt_out(run):
    encoding, where, outs, _ = run
    help_text = outs[[c[0] for c in CASES].index(["animate", "--help"])]
    listing = outs[[c[0] for c in CASES].index(["page", "--list"])]
    if encoding == "ascii":
        assert "rotation 90deg" in help_text and "°" not in help_text
        assert "sweeps theta" in listing
    else:  # latin-1 has "°", not "θ"
        assert "rotation 90°" in help_text
        assert ("sweeps θ" if encoding == "utf-8" else "sweeps theta") in listing
    assert (where / "ü.gif").stat().st_size > 0 and (where / "ü.html").stat().st_size > 0
    assert len(list((where / "leçons").glob("*.ipynb"))) >= 7


def test_the_spelt_out_preset_name_is_accepted():
    from polar2d.cli import resolve_preset

    assert (
        resolve_preset("rotation 90deg") == resolve_preset("rotation 90 deg") == ("rotation 90°")
    )
    assert resolve_preset("degenerate knob") == "degenerate knob"


@pytest.mark.parametrize(
    "args, status, word",
    [
        (["animate", "-o", "ü.gif", "--frames", "2", "--dpi", "30"], 0, "wrote"),
        (["page", "--list"], 0, "theta"),
        (["animate", "--help"], 0, "90deg"),
    ],
)
def test_python_m_polar2d_on_an_ascii_pipe(tmp_path, args, status, word):
    """``python -m polar2d`` itself, its output a pipe that takes ASCII only."""
    proc = subprocess.run(
        [sys.executable, "-m", "polar2d", *args],
        cwd=tmp_path,
        env=child_env("ascii"),
        capture_output=True,
        timeout=300,
    )
    out, err = proc.stdout.decode("ascii"), proc.stderr.decode("ascii")
    assert proc.returncode == status and "Traceback" not in err, err
    assert word in out
    if "ü.gif" in args:
        assert r"wrote \xfc.gif" in out and Path(tmp_path / "ü.gif").stat().st_size > 0


def test_the_streams_are_given_back(capsys):
    """``main`` inside another program leaves its streams' error handling as it was."""
    from polar2d.__main__ import main

    before = sys.stdout.errors, sys.stderr.errors
    assert main(["page", "--list"]) == 0
    assert (sys.stdout.errors, sys.stderr.errors) == before
    assert "θ" in capsys.readouterr().out  # a UTF-8 stream shows the real letter

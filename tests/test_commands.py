"""The commands the README tells people to type are the ones the project runs.

``make lab`` and ``make demo`` start servers, so they are checked here by their dry
run (``make -n``): bound to localhost, token authentication on, and, for the demo,
the same Voila flags the browser tests serve the lecture demo with. ``make check`` and
``make test`` are checked the same way: the quick loop leaves out exactly the slow
kinds of test that pyproject.toml registers, and the full run leaves out nothing.
"""

import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10: the tomli package (in the test extra)
    import tomli as tomllib

from .browser.harness import voila_command

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")

pytestmark = pytest.mark.skipif(shutil.which("make") is None, reason="needs make")


def dry_run(target):
    # -o: take the install stamps as made, so that a dry run never plans a pip install
    stamps = ["-o", ".venv/.installed", "-o", ".venv/.installed-test"]
    stamps += ["-o", ".venv/.installed-bench"]
    out = subprocess.run(
        ["make", "-n", *stamps, target], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout
    return out


def pytest_line(target):
    text = dry_run(target).replace("\\\n", " ")  # join continued lines
    return next(ln for ln in text.splitlines() if " -m pytest" in ln)


# markers of tests that make check does run (none so far)
QUICK_MARKERS = set()


def registered_markers():
    ini = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    return {m.split(":")[0] for m in ini["tool"]["pytest"]["ini_options"]["markers"]}


def test_check_leaves_out_the_slow_kinds_and_test_runs_all():
    line = pytest_line("check")
    tokens = shlex.split(line)
    selection = tokens[tokens.index("-m", tokens.index("pytest")) + 1]
    left_out = set(re.findall(r"not (\w+)", selection))
    # every marker pyproject.toml registers names a slow kind, which make check leaves out
    assert left_out == registered_markers() - QUICK_MARKERS
    assert {"slow", "browser", "notebook"} <= left_out
    assert selection == " and ".join(f"not {m}" for m in sorted(left_out, key=selection.find))
    full = shlex.split(pytest_line("test"))
    assert "-m" not in full[full.index("pytest") :], "make test runs every test"
    for target in ("check", "test"):  # both lint first
        text = dry_run(target)
        assert "ruff check" in text and "ruff format --check" in text, target
        assert text.index("ruff check") < text.index(" -m pytest"), target


def test_lab_is_local_with_token():
    line = next(ln for ln in dry_run("lab").splitlines() if "jupyter lab" in ln)
    assert "--notebook-dir=notebooks" in line
    assert "--ServerApp.ip=127.0.0.1" in line
    assert not re.search(r"token=(''|\"\"|\s|$)", line), "token authentication must stay on"
    assert "--no-browser" not in line  # a student's browser opens by itself


def test_demo_serves_the_lecture_notebook_like_the_browser_tests():
    text = dry_run("demo").replace("\\\n", " ")  # join continued lines
    line = next(ln for ln in text.splitlines() if "/voila " in ln)
    tested = voila_command(Path("notebooks/06_lecture_demo.ipynb"), 8866, "TOKEN")
    for flag in tested[1:]:
        if flag.startswith(("--port=", "--token=", "--show_tracebacks")):
            continue  # port and token vary; tracebacks are shown only to the tests
        assert flag in line.split(), flag
    # the token reaches Voila through the environment, never the command line (ps)
    assert "secrets.token_hex" in text
    assert "JUPYTER_TOKEN=$token" in line and "--Voila.auto_token=True" in line.split()
    assert "--token" not in line and "token=$token" not in line.split("JUPYTER_TOKEN=")[-1]
    # the address to open is printed, token included
    assert "http://127.0.0.1:8866/?token=$token" in text


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text()
    commands = [ln.strip() for ln in ci.splitlines() if ln.strip() and not ln.startswith("#")]
    assert "make test" in commands
    assert "export CI=true" in commands
    for cmd in ("make lab", "make test", "make check", "make demo", "make bench"):
        assert cmd in README, cmd
    assert "apt-get install -y chromium" in ci and "apt-get install -y chromium" in README


def test_readme_code_runs():
    # the package example in the README is real code
    block = README.split("```python", 1)[1].split("```", 1)[0]
    namespace = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["frames"].shape == (30, 2, 2)


@pytest.mark.slow  # an interpreter per README command
def test_readme_animate_commands_run(tmp_path):
    lines = [
        ln.split("#")[0].strip()
        for ln in README.splitlines()
        if ln.startswith(".venv/bin/python -m polar2d animate")
    ]
    assert len(lines) >= 3
    for line in lines:
        args = shlex.split(line)[1:]  # run with this interpreter instead of .venv's
        # the same command with 3 frames (t = 0, 0.5, 1): what it writes is checked by
        # tests/test_cli.py; here, that the README's spelling of it runs
        if "--frames" in args:
            args[args.index("--frames") + 1] = "3"
        elif "--help" not in args:
            args += ["--frames", "3"]
        run = subprocess.run(
            [sys.executable, *args], cwd=tmp_path, capture_output=True, text=True, timeout=180
        )
        assert run.returncode == 0, (line, run.stderr)
        if "--help" not in args:
            out = args[args.index("--output") + 1]
            assert (tmp_path / out).stat().st_size > 0


def test_readme_lessons_commands_run(tmp_path, monkeypatch, capsys):
    # in-process: tests/test_lessons.py runs the command from an installed wheel too
    from polar2d.__main__ import main

    lines = [
        ln.strip() for ln in README.splitlines() if ln.startswith("python -m polar2d lessons")
    ]
    assert lines, "the README shows how to copy the lessons"
    monkeypatch.chdir(tmp_path)
    for line in lines:
        args = shlex.split(line)[3:]
        folder = tmp_path / args[-1]
        assert main(args) == 0
        out = capsys.readouterr().out
        assert out.strip().splitlines()[-1] == f"next: jupyter lab {args[-1]}"
        assert f"jupyter lab {args[-1]}" in README  # the README says the same next step
        assert sorted(p.name for p in folder.iterdir()) == sorted(
            p.name for p in (ROOT / "notebooks").glob("*.ipynb")
        )


def test_readme_page_commands_run(tmp_path, monkeypatch, capsys):
    # in-process: tests/test_cli_page.py checks every app's page and the refusals
    from polar2d.__main__ import main

    lines = [
        ln.split("#")[0].strip()
        for ln in README.splitlines()
        if ln.startswith(".venv/bin/python -m polar2d page")
    ]
    assert len(lines) >= 2, "the README shows how to list the apps and write a page"
    monkeypatch.chdir(tmp_path)
    for line in lines:
        args = shlex.split(line)[3:]
        if "--list" not in args:
            args += ["--frames", "3"]  # the README's page, with fewer frames
        assert main(args) == 0, line
        out = capsys.readouterr().out
        if "-o" in args:
            page = tmp_path / args[args.index("-o") + 1]
            assert page.is_file() and out.startswith(f"wrote {page.name} (")
        else:
            assert "knob" in out and "interp" in out


def test_the_demo_reads_the_voila_settings_in_etc():
    """etc/voila.json is the demo's one Voila config (make demo and the browser tests)."""
    import json

    line = dry_run("demo").replace("\\\n", " ")
    assert f"--Voila.config_file_paths={ROOT / 'etc'}" in line.split()
    conf = json.loads((ROOT / "etc" / "voila.json").read_text(encoding="utf-8"))
    assert conf["VoilaConfiguration"]["strip_sources"] is True  # no code in the app
    # a closed or reloaded page leaves no kernel: idle kernels without a page are culled
    km = conf["MappingKernelManager"]
    assert km["cull_idle_timeout"] > 0 and km["cull_interval"] > 0
    assert km["cull_connected"] is False  # a slide left open on the projector stays
    # only the lab extensions the slide needs are loaded (a student's nbgrader cannot
    # break it); Voila's own widget manager must be one of them
    allowed = conf["VoilaConfiguration"]["extension_allowlist"]
    assert "@voila-dashboards/widgets-manager8" in allowed and "ipycanvas" in allowed

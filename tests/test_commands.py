"""The commands the README tells people to type are the ones the project runs.

``make lab`` and ``make demo`` start servers, so they are checked here by their dry
run (``make -n``): bound to localhost, token authentication on, and, for the demo,
the same Voila flags the browser tests serve the lecture demo with.
"""

import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from .browser.harness import voila_command

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")

pytestmark = pytest.mark.skipif(shutil.which("make") is None, reason="needs make")


def dry_run(target):
    out = subprocess.run(
        ["make", "-n", target], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout
    return out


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
    for cmd in ("make lab", "make test", "make demo", "make bench"):
        assert cmd in README, cmd
    assert "apt-get install -y chromium" in ci and "apt-get install -y chromium" in README


def test_readme_code_runs():
    # the package example in the README is real code
    block = README.split("```python", 1)[1].split("```", 1)[0]
    namespace = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["frames"].shape == (30, 2, 2)


def test_readme_animate_commands_run(tmp_path):
    lines = [
        ln.split("#")[0].strip()
        for ln in README.splitlines()
        if ln.startswith(".venv/bin/python -m polar2d animate")
    ]
    assert len(lines) >= 3
    for line in lines:
        args = shlex.split(line)[1:]  # run with this interpreter instead of .venv's
        if "--frames" in args:
            args[args.index("--frames") + 1] = "4"  # the same command, fewer frames
        run = subprocess.run(
            [sys.executable, *args], cwd=tmp_path, capture_output=True, text=True, timeout=180
        )
        assert run.returncode == 0, (line, run.stderr)
        if "--help" not in args:
            out = args[args.index("--output") + 1]
            assert (tmp_path / out).stat().st_size > 0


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

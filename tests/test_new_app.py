"""A new app is one file: the shear explorer of ``docs/adding-an-app.md``, dropped into
a copy of the package, passes ``make check``'s tests untouched.

The app's text is the document's own (its code block that starts
``# polar2d/apps/shear.py``), so what the document says and what passes cannot drift
apart. The copy holds the repository's files (what git tracks, and what it would add)
and that one file more. In a child process with a time limit, the new file is linted as
``make check`` lints (ruff; mypy, with the package's configuration), and ``make check``'s
tests that read the registry of apps run on the copy, the other apps' own cases left
out (the new file does not change them): its doctest, the contract, the readouts, the
refusals, the rollback of every move, the extremes' declarations, the pages, the
benchmarks' controls; and the typing checks (``tests/test_typing.py``: a public
function of an app says its types), which read every module of the package.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from polar2d.apps import APPS

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "adding-an-app.md"
NEW = "polar2d/apps/shear.py"
MARKERS = "not slow and not browser and not notebook and not site"  # as make check
TIMEOUT = 900.0  # seconds for the child's whole run (a minute or two on a quiet machine)
LEFT_OUT = {".git", ".venv", "build", "artifacts", ".hypothesis", ".pytest_cache"}


def app_text(doc: Path = DOC) -> str:
    """The code block of ``doc`` that is the new app's file."""
    blocks = re.findall(r"```python\n(.*?)```", doc.read_text(encoding="utf-8"), re.S)
    found = [b for b in blocks if b.startswith(f"# {NEW}\n")]
    assert len(found) == 1, f"{doc.name} has {len(found)} blocks that start '# {NEW}'"
    return found[0]


def registry_tests(root: Path) -> list[str]:
    """The test files that read the registry of apps (every app is checked there)."""
    return sorted(
        str(p.relative_to(root))
        for p in (root / "tests").glob("test_*.py")
        if re.search(r"\bAPPS\b", p.read_text(encoding="utf-8"))
    )


def copy_repository(to: Path) -> None:
    """The repository's files into ``to``: what git tracks and would add, or (no git)
    the tree without what is built or cached."""
    try:
        listed = subprocess.run(
            ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            cwd=ROOT, capture_output=True, check=True, timeout=60,
        ).stdout.decode().split("\0")  # fmt: skip
    except (OSError, subprocess.SubprocessError):
        listed = None
    if not listed:
        shutil.copytree(ROOT, to, ignore=shutil.ignore_patterns(*LEFT_OUT, "__pycache__"))
        return
    for name in filter(None, listed):
        source = ROOT / name
        if source.is_file():
            (to / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, to / name)


def run(args: list[str], cwd: Path, timeout: float) -> subprocess.CompletedProcess:
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=str(cwd), PYTHONDONTWRITEBYTECODE="1")
    try:
        return subprocess.run(
            args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"{' '.join(args[:4])} ... did not finish within {timeout:g} s")


def test_the_documents_app_is_a_small_file():
    text = app_text()
    assert 40 <= len(text.splitlines()) <= 80
    assert "class ShearExplorer(App)" in text and "def shear_explorer(" in text


def test_the_registry_tests_are_found():
    found = registry_tests(ROOT)
    for name in ("test_app_contract.py", "test_readouts.py", "test_all_or_nothing.py"):
        assert f"tests/{name}" in found


@pytest.mark.slow
def test_the_documents_app_passes_make_checks_tests_untouched(tmp_path):
    copy = tmp_path / "repo"
    copy_repository(copy)
    assert not (copy / NEW).exists()
    (copy / NEW).write_text(app_text(), encoding="utf-8")
    bin_dir = Path(sys.executable).parent
    ruff = shutil.which("ruff", path=str(bin_dir)) or "ruff"
    for lint in (["check", NEW], ["format", "--check", NEW]):
        done = run([ruff, *lint], copy, 120)
        assert done.returncode == 0, done.stdout + done.stderr
    if "[tool.mypy]" in (copy / "pyproject.toml").read_text(encoding="utf-8"):
        if (ROOT / ".mypy_cache").is_dir():  # what make check has checked before
            shutil.copytree(ROOT / ".mypy_cache", copy / ".mypy_cache")
        done = run([sys.executable, "-m", "mypy"], copy, 600)  # as make check runs it
        assert done.returncode == 0, done.stdout + done.stderr
    others = " or ".join(sorted(APPS))  # this registry: the copy's has one app more
    report = tmp_path / "report.xml"
    args = [sys.executable, "-m", "pytest", "-q", "-p", "no:nbval", "-p", "no:cacheprovider",
            "-m", MARKERS, "-k", f"shear or not ({others})", f"--junitxml={report}",
            *registry_tests(copy), "tests/test_typing.py", NEW]  # fmt: skip
    done = run(args, copy, TIMEOUT)
    assert done.returncode == 0, done.stdout[-6000:] + done.stderr[-3000:]
    cases = ET.parse(report).getroot().iter("testcase")
    ids = [f"{c.get('classname')}.{c.get('name')}" for c in cases]
    mine = [i for i in ids if "shear" in i]
    assert len(mine) >= 15, mine  # the new app was registered, and checked by each file
    assert any("test_app_contract" in i for i in mine)
    assert any("ShearExplorer" in i or "shear_explorer" in i for i in mine)  # its doctest

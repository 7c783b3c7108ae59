"""polar2d as a package like any other: what it installs, and what its sdist holds.

- The wheel (and so ``pip install polar2d``) installs the setting that keeps
  JupyterLab's "Jupyter news?" toast off, where JupyterLab reads it; ``make lab`` and
  Binder, whose editable installs skip data files, copy the same file to the same place.
- ``python -m build`` makes an sdist whose tests pass when it is unpacked (``slow``: it
  builds the sdist, installs it in a fresh venv and runs a part of its tests there).
"""

from __future__ import annotations

import json
import os
import re
import sys
import tarfile
from pathlib import Path

import pytest

from .test_lessons import _run as run  # a command that must succeed

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10: the same parser, as the tomli package (the test extra has it)
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
NEWS_SETTING = ROOT / "etc" / "overrides.d" / "polar2d.json"
OVERRIDES_D = "share/jupyter/lab/settings/overrides.d"  # under sys.prefix
NOTIFICATION = "@jupyterlab/apputils-extension:notification"


def pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def lab_overrides(settings_dir: Path) -> dict:
    """The overrides JupyterLab's server reads from its app settings folder."""
    pytest.importorskip("jupyterlab_server")
    from jupyterlab_server.settings_utils import _get_overrides

    overrides, error = _get_overrides(str(settings_dir))
    assert not error, error
    return overrides


# --------------------------------------------------------------------------- Jupyter news


def test_the_news_setting_switches_the_toast_off():
    setting = json.loads(NEWS_SETTING.read_text(encoding="utf-8"))
    assert setting == {NOTIFICATION: {"fetchNews": "false", "checkForUpdates": False}}


@pytest.mark.slow  # jupyterlab.commands imports the whole server
def test_the_wheel_puts_it_where_jupyterlab_reads_it():
    pytest.importorskip("jupyterlab")
    from jupyterlab.commands import get_app_dir

    # JupyterLab's app settings folder is <app dir>/settings, <sys.prefix>/share/jupyter/lab
    settings = Path(get_app_dir()) / "settings"
    assert settings.relative_to(sys.prefix).as_posix() == OVERRIDES_D.rsplit("/", 1)[0]
    data_files = pyproject()["tool"]["setuptools"]["data-files"]
    assert data_files == {OVERRIDES_D: [NEWS_SETTING.relative_to(ROOT).as_posix()]}


def test_jupyterlab_merges_it_under_the_administrators_own(tmp_path):
    settings = tmp_path / "settings"
    (settings / "overrides.d").mkdir(parents=True)
    (settings / "overrides.d" / "polar2d.json").write_bytes(NEWS_SETTING.read_bytes())
    assert lab_overrides(settings)[NOTIFICATION]["fetchNews"] == "false"
    # an administrator's overrides.json is left alone, and has the last word
    theirs = {NOTIFICATION: {"checkForUpdates": True}, "x:y": {"z": 1}}
    (settings / "overrides.json").write_text(json.dumps(theirs))
    merged = lab_overrides(settings)
    assert merged[NOTIFICATION] == {"fetchNews": "false", "checkForUpdates": True}
    assert merged["x:y"] == {"z": 1}


def test_editable_installs_copy_the_same_file_to_the_same_place():
    make = (ROOT / "Makefile").read_text(encoding="utf-8")
    assert "cp etc/overrides.d/polar2d.json $(LAB_SETTINGS)/overrides.d/" in make
    assert "LAB_SETTINGS := $(VENV)/share/jupyter/lab/settings" in make
    post = (ROOT / "postBuild").read_text(encoding="utf-8")
    assert f'cp etc/overrides.d/polar2d.json "$prefix/{OVERRIDES_D}/"' in post
    assert "overrides.json" not in make + post  # the administrator's file is never written


# --------------------------------------------------------------------------- the sdist

# what the tests read besides the package: the sdist must carry it
MUST_SHIP = [
    "conftest.py", "tests/conftest.py", "tests/__init__.py", "tests/lazy.py", "tests/reference.py",
    "tests/painters.py", "tests/notebook_outputs.json", "tests/browser/harness.py",
    "tests/browser/conftest.py", "docs/adding-an-app.md", "docs/jupyterlite.md",
    "docs/architecture.md",
    "course/README.md", "course/nbgrader_config.py", "site/conf.py",
    "site/_ext/polar2d_site.py", "lite/build.py", "etc/voila.json", "etc/overrides.d/polar2d.json",
    "environment.yml", "postBuild", "Makefile", ".ci/run", "notebooks/01_the_problem.ipynb",
    "README.md", "LICENSE", "pyproject.toml", "setup.py",
]  # fmt: skip
NEVER_SHIP = re.compile(
    r"(^|/)(__pycache__|\.ipynb_checkpoints|build|artifacts|\.venv)/|^site/(lessons|_extra)/"
    r"|^polar2d/lessons/|\.pyc$"
)
# a part of the quick suite that reads the files around the package (README, docs,
# course, site, etc, the lessons) and the package itself
SDIST_TESTS = [
    "tests/test_commands.py", "tests/test_environment.py", "tests/test_lessons.py",
    "tests/test_notebooks_clean.py", "tests/test_solutions.py", "tests/test_site_build.py",
    "tests/test_voila_config.py", "tests/test_course_helper.py", "tests/test_layers.py",
    "tests/test_cli.py", "tests/test_cli_page.py", "tests/test_packaging.py",
    "tests/test_polar.py", "tests/test_app_contract.py", "polar2d/polar.py",
]  # fmt: skip


@pytest.mark.slow
def test_the_sdist_runs_its_own_tests(tmp_path):
    """``python -m build --sdist``, unpacked and installed in a fresh venv: its tests pass.

    The venv's own site-packages holds only polar2d, installed by pip from the sdist
    (built into a wheel on the way). The test tools (pytest, nbformat, Sphinx...) are
    the ones this suite runs with, reached through a path in a ``.pth`` file: installing
    them from PyPI again is pip's business, not this test's.
    """
    pytest.importorskip("build")
    dist = tmp_path / "dist"
    run([sys.executable, "-m", "build", "--sdist", "--outdir", str(dist), str(ROOT)])
    (sdist,) = dist.glob("polar2d-*.tar.gz")
    top = sdist.name[: -len(".tar.gz")]
    with tarfile.open(sdist) as tar:
        names = [n.split("/", 1)[1] for n in tar.getnames() if "/" in n]
        tar.extractall(tmp_path / "unpacked", filter="data")
    for path in MUST_SHIP:
        assert path in names, path
    assert not [n for n in names if NEVER_SHIP.search(n)], "build output in the sdist"
    if (ROOT / ".git").exists():  # every file of the repository, but .gitignore
        tracked = run(["git", "ls-files"], cwd=ROOT).stdout.split()
        assert sorted(set(tracked) - set(names)) == [".gitignore"]

    venv = tmp_path / "venv"
    run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    python = venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    site = run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"])
    borrowed = [p for p in sys.path if p.endswith("site-packages") and Path(p).is_dir()]
    Path(site.stdout.strip(), "zz_test_tools.pth").write_text("\n".join(borrowed) + "\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(MPLBACKEND="Agg", PATH=f"{python.parent}{os.pathsep}{env['PATH']}")
    run([sys.executable, "-m", "pip", "--python", str(python), "install", "-q", "--no-deps",
         str(sdist)], env=env)  # fmt: skip
    installed = run([str(python), "-m", "polar2d", "--version"], cwd=tmp_path, env=env)
    assert installed.stdout.strip() == f"polar2d {top.split('-', 1)[1]}"
    probe = (
        "import polar2d, polar2d.cli_lessons as c; print(polar2d.__file__, len(c.lesson_files()))"
    )
    where, lessons = run([str(python), "-c", probe], cwd=tmp_path, env=env).stdout.split()
    assert Path(where).is_relative_to(venv) and int(lessons) >= 7  # the wheel's own lessons
    assert (venv / OVERRIDES_D / "polar2d.json").read_bytes() == NEWS_SETTING.read_bytes()

    src = tmp_path / "unpacked" / top
    tests = run(
        [str(python), "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "no:nbval",
         "-m", "not slow and not browser and not notebook and not site", *SDIST_TESTS],
        cwd=src, env=env,
    )  # fmt: skip
    summary = tests.stdout.strip().splitlines()[-1]
    assert re.search(r"\d{3,} passed", summary) and "failed" not in summary, summary

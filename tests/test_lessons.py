"""``python -m polar2d lessons DIR``: the lessons travel with the package.

The argument cases run in-process, on the lessons of this checkout (``notebooks/``).
One ``slow`` test does what a student does: build the wheel, install it in a fresh
virtual environment, and copy the lessons out of the installed package.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from types import SimpleNamespace

import pytest

from polar2d import cli_lessons
from polar2d.__main__ import main
from polar2d.cli_lessons import lesson_files

ROOT = Path(__file__).resolve().parents[1]
LESSONS = sorted(p.name for p in (ROOT / "notebooks").glob("*.ipynb"))


@pytest.fixture
def cli(capsys):
    def run(*args):
        capsys.readouterr()
        try:
            code = main(list(args))
        except SystemExit as exc:
            code = exc.code
        out, err = capsys.readouterr()
        return SimpleNamespace(returncode=code, stdout=out, stderr=err)

    return run


def one_line_error(proc, status, *words):
    assert proc.returncode == status, proc
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "error" in lines[0] and "Traceback" not in proc.stderr, proc
    for w in words:
        assert w in lines[0], (w, lines[0])


def test_the_lessons_are_found_in_the_checkout():
    assert len(LESSONS) >= 7
    assert [f.name for f in lesson_files()] == LESSONS


def test_lessons_copies_every_lesson_and_says_what_next(cli, tmp_path):
    target = tmp_path / "my lessons" / "course"  # a space, and a folder to create
    proc = cli("lessons", str(target))
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in target.iterdir()) == LESSONS  # no temporary left
    for name in LESSONS:
        assert (target / name).read_bytes() == (ROOT / "notebooks" / name).read_bytes()
        assert (target / name).stat().st_mode & 0o044  # readable, like any new file
        assert f"  {name}\n" in proc.stdout
    assert f"wrote {len(LESSONS)} lessons to {target}" in proc.stdout
    assert proc.stdout.strip().splitlines()[-1] == f"next: jupyter lab '{target}'"
    assert proc.stderr == ""


def test_an_existing_lesson_is_not_overwritten_without_force(cli, tmp_path):
    (tmp_path / LESSONS[1]).write_text("my notes")
    (tmp_path / "other.txt").write_text("mine")
    proc = cli("lessons", str(tmp_path))
    one_line_error(proc, 2, LESSONS[1], "already has", "--force")
    assert "(and" not in proc.stderr  # one lesson is there, not several
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([LESSONS[1], "other.txt"])
    assert (tmp_path / LESSONS[1]).read_text() == "my notes"  # and nothing else written

    proc = cli("lessons", str(tmp_path), "--force")
    assert proc.returncode == 0, proc.stderr
    backup = LESSONS[1].replace(".ipynb", ".backup.ipynb")  # the notes are kept
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([*LESSONS, backup, "other.txt"])
    assert (tmp_path / LESSONS[1]).read_bytes() == (ROOT / "notebooks" / LESSONS[1]).read_bytes()
    assert (tmp_path / "other.txt").read_text() == "mine"


def test_a_second_copy_names_how_many_are_there(cli, tmp_path):
    assert cli("lessons", str(tmp_path)).returncode == 0
    proc = cli("lessons", str(tmp_path))
    one_line_error(proc, 2, LESSONS[0], f"and {len(LESSONS) - 1} more", "--force")


@pytest.mark.parametrize(
    "args, words",
    [
        ([], ["required", "DIR"]),
        (["a", "b"], ["unrecognized arguments", "b"]),
        (["--frames", "3", "x"], ["unrecognized arguments"]),
    ],
)
def test_usage_errors(cli, tmp_path, monkeypatch, args, words):
    monkeypatch.chdir(tmp_path)
    one_line_error(cli("lessons", *args), 2, *words)
    assert list(tmp_path.iterdir()) == []


def test_a_file_in_the_way_is_refused(cli, tmp_path):
    (tmp_path / "course").write_text("not a folder")
    one_line_error(cli("lessons", str(tmp_path / "course")), 2, "not a folder")
    one_line_error(cli("lessons", str(tmp_path / "course" / "sub")), 1, "cannot write")
    assert (tmp_path / "course").read_text() == "not a folder"


def test_a_failed_write_is_one_line_and_leaves_nothing(cli, tmp_path, monkeypatch):
    # (a read-only folder would not stop root, so the refusal is made here)
    def refuse(self, data):
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(Path, "write_bytes", refuse)
    one_line_error(cli("lessons", str(tmp_path / "course")), 1, "cannot write", "denied")
    assert list((tmp_path / "course").iterdir()) == []  # no half-copied lesson, no temp


def shipped(name):
    return (ROOT / "notebooks" / name).read_bytes()


def test_force_keeps_a_changed_lesson_and_says_so(cli, tmp_path):
    assert cli("lessons", str(tmp_path)).returncode == 0
    edited, same = LESSONS[1], LESSONS[2]
    (tmp_path / edited).write_text("my answers")
    proc = cli("lessons", str(tmp_path), "--force")
    assert proc.returncode == 0, proc.stderr
    backup = edited.replace(".ipynb", ".backup.ipynb")
    assert (tmp_path / backup).read_text() == "my answers"
    assert (tmp_path / edited).read_bytes() == shipped(edited)
    assert f"  {edited}  (your changed copy is kept as {backup})" in proc.stdout
    assert "1 lesson you had changed is kept" in proc.stdout
    assert f"  {same}\n" in proc.stdout  # an unchanged lesson needs no backup
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([*LESSONS, backup])

    (tmp_path / edited).write_text("my second try")  # a backup is never overwritten
    assert cli("lessons", str(tmp_path), "-f").returncode == 0
    assert (tmp_path / backup).read_text() == "my answers"
    second = edited.replace(".ipynb", ".backup-2.ipynb")
    assert (tmp_path / second).read_text() == "my second try"


def test_empty_dir_text_is_refused(cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for text in ("", "  "):
        one_line_error(cli("lessons", text), 2, "argument DIR: the name is empty")
    assert list(tmp_path.iterdir()) == []


def test_a_dangling_link_is_there_too(cli, tmp_path):
    link = tmp_path / LESSONS[0]
    link.symlink_to(tmp_path / "gone.ipynb")
    one_line_error(cli("lessons", str(tmp_path)), 2, LESSONS[0], "already has", "--force")
    assert link.is_symlink() and sorted(p.name for p in tmp_path.iterdir()) == [LESSONS[0]]

    proc = cli("lessons", str(tmp_path), "--force")
    assert proc.returncode == 0, proc.stderr
    kept = tmp_path / LESSONS[0].replace(".ipynb", ".backup.ipynb")
    assert kept.is_symlink() and os.readlink(kept) == str(tmp_path / "gone.ipynb")
    assert not link.is_symlink() and link.read_bytes() == shipped(LESSONS[0])


@pytest.mark.parametrize("force", [[], ["--force"]])
def test_a_folder_in_a_lessons_place_stops_everything(cli, tmp_path, monkeypatch, force):
    (tmp_path / "course" / LESSONS[3]).mkdir(parents=True)
    monkeypatch.chdir(tmp_path)
    proc = cli("lessons", "course", *force)
    one_line_error(proc, 2, f"{LESSONS[3]} in 'course' is a folder", "nothing was written")
    assert [p.name for p in (tmp_path / "course").iterdir()] == [LESSONS[3]]  # not 6 of 7


def test_a_failure_half_way_puts_everything_back(cli, tmp_path, monkeypatch):
    (tmp_path / LESSONS[0]).write_text("mine")
    real, calls = os.replace, []

    def fail_on_the_third(src, dst):
        if Path(dst).parent == tmp_path and str(dst).endswith(".ipynb"):
            calls.append(dst)  # a lesson put in place (not a backup put back)
        if len(calls) == 3:
            raise OSError(28, "No space left on device")
        return real(src, dst)

    monkeypatch.setattr(os, "replace", fail_on_the_third)
    one_line_error(cli("lessons", str(tmp_path), "--force"), 1, "No space", "nothing was changed")
    assert sorted(p.name for p in tmp_path.iterdir()) == [LESSONS[0]]
    assert (tmp_path / LESSONS[0]).read_text() == "mine"


def test_the_package_folder_is_refused(cli):
    inside = cli_lessons.PACKAGE / "lessons"
    existed = inside.exists()
    try:
        one_line_error(cli("lessons", str(inside)), 2, "inside the polar2d package")
        one_line_error(cli("lessons", str(cli_lessons.PACKAGE)), 2, "inside the polar2d")
        one_line_error(cli("lessons", str(ROOT / "notebooks")), 2, "keeps its lessons")
        assert inside.exists() == existed
    finally:
        if not existed and inside.is_dir():  # the old code wrote there: clean up
            shutil.rmtree(inside)


def test_a_checkout_reads_only_its_notebooks(tmp_path, monkeypatch):
    """A copy made into ``polar2d/lessons`` of a checkout by hand is never a source."""
    repo = tmp_path / "repo"
    (repo / "notebooks").mkdir(parents=True)
    (repo / "polar2d" / "lessons").mkdir(parents=True)
    (repo / "pyproject.toml").write_text("[project]\nname = 'polar2d'\n")
    (repo / "notebooks" / "01_a.ipynb").write_text("shipped")
    (repo / "polar2d" / "lessons" / "01_a.ipynb").write_text("a student's copy")
    (repo / "polar2d" / "lessons" / "99_extra.ipynb").write_text("extra")
    monkeypatch.setattr(cli_lessons, "PACKAGE", repo / "polar2d")
    monkeypatch.setattr(cli_lessons, "CHECKOUT", repo)
    assert [f.read_text() for f in lesson_files()] == ["shipped"]


def test_the_next_step_where_jupyterlab_is_missing(cli, tmp_path, monkeypatch):
    monkeypatch.setattr(cli_lessons.importlib.util, "find_spec", lambda name: None)
    monkeypatch.setattr(cli_lessons.shutil, "which", lambda name: None)
    proc = cli("lessons", str(tmp_path / "c"))
    assert proc.returncode == 0, proc.stderr
    last = proc.stdout.strip().splitlines()[-1]
    assert last.startswith('next: pip install "polar2d[lab]" (JupyterLab is not installed')
    assert f"jupyter lab {tmp_path / 'c'}" in last


def test_help_says_what_to_do_next(cli):
    proc = cli("lessons", "--help")
    assert proc.returncode == 0
    assert "DIR" in proc.stdout and "--force" in proc.stdout and "jupyter lab" in proc.stdout


def test_the_lessons_read_nothing_that_is_not_copied():
    # what a lesson links to (or opens) must be another lesson, which travels with it
    for name in LESSONS:
        nb = json.loads((ROOT / "notebooks" / name).read_text(encoding="utf-8"))
        for cell in nb["cells"]:
            text = "".join(cell["source"])
            for target in re.findall(r"\]\(([^)#\s]+)", text):  # markdown links
                if not re.match(r"[a-z]+:", target):  # a relative link
                    assert target in LESSONS, (name, target)
            if cell["cell_type"] == "code":
                assert not re.search(r"\bopen\(|read_(text|bytes)\(|imread\(", text), name


# --------------------------------------------------------------------------- the wheel


def _copy_tree(dst):
    """The repository as a source distribution would have it (no .venv, .git, builds)."""
    skip = shutil.ignore_patterns(
        ".venv", ".git", "build", "dist", "*.egg-info", "__pycache__", ".pytest_cache",
        ".hypothesis", ".ruff_cache", ".mypy_cache", "artifacts", "lessons",
    )  # fmt: skip
    shutil.copytree(ROOT, dst, ignore=skip, symlinks=True)


def _run(cmd, **kw):
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900, **kw)
    assert proc.returncode == 0, (cmd, proc.stdout[-3000:], proc.stderr[-3000:])
    return proc


@pytest.mark.slow
def test_an_installed_wheel_copies_its_lessons(tmp_path):
    """Build the wheel, install it (with its runtime requirements) in a fresh venv,
    then ``python -m polar2d lessons DIR`` there, away from any checkout."""
    src = tmp_path / "src"
    _copy_tree(src)
    wheels = tmp_path / "wheels"
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(wheels), str(src)])
    (wheel,) = wheels.glob("polar2d-*.whl")
    with zipfile.ZipFile(wheel) as zf:
        names = zf.namelist()
        meta = zf.read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
    assert sorted(n.split("/")[-1] for n in names if n.startswith("polar2d/lessons/")) == LESSONS
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    assert "License-Expression: BSD-3-Clause" in meta
    assert "Project-URL" not in meta and "](docs/" not in meta  # no link leading nowhere
    version = re.search(r"^Version: (\S+)", meta, re.M).group(1)
    news = f"polar2d-{version}.data/data/share/jupyter/lab/settings/overrides.d/polar2d.json"
    assert news in names  # no "Jupyter news?" toast wherever JupyterLab runs beside it
    runtime = [ln for ln in meta.splitlines() if ln.startswith("Requires-Dist:") and ";" not in ln]
    for server in ("jupyterlab", "jupyter_server", "jupyter-server", "voila", "notebook"):
        assert not any(ln.split()[1].lower().startswith(server) for ln in runtime), runtime

    venv = tmp_path / "venv"  # no pip of its own: this pip installs into it (faster)
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    python = venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["MPLBACKEND"] = "Agg"
    pip = [sys.executable, "-m", "pip", "--python", str(python), "install", "-q"]
    _run([*pip, str(wheel)], env=env)  # and its runtime requirements, as a student gets
    away = tmp_path / "elsewhere"  # no checkout here or above: only the installed package
    away.mkdir()
    probe = (
        "import importlib.util as u, polar2d, polar2d.widgets; "
        "print(polar2d.__file__); "
        "print([m for m in ('jupyterlab', 'jupyter_server', 'voila') if u.find_spec(m)])"
    )
    where, servers = _run([str(python), "-c", probe], cwd=away, env=env).stdout.splitlines()
    assert Path(where).is_relative_to(venv) and servers == "[]", (where, servers)
    proc = _run([str(python), "-m", "polar2d", "lessons", "course"], cwd=away, env=env)
    assert sorted(p.name for p in (away / "course").iterdir()) == LESSONS
    for name in LESSONS:
        assert (away / "course" / name).read_bytes() == (ROOT / "notebooks" / name).read_bytes()
    # no JupyterLab in that venv: the next step says how to get it
    assert proc.stdout.strip().splitlines()[-1].startswith('next: pip install "polar2d[lab]"')

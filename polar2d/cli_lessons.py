"""``python -m polar2d lessons DIR``: copy the lessons that come with polar2d into DIR.

Everything is checked before anything is written, and then either every lesson is
written or nothing changes:

- a lesson already in DIR is overwritten only with ``--force``; one that differs from
  the lesson polar2d ships (a student's edits) is first kept beside it as
  ``NAME.backup.ipynb`` (``NAME.backup-2.ipynb``... if that is taken), and the command
  says so;
- a symbolic link in a lesson's place, even one that points nowhere, counts as there;
- a folder (or anything but a file) in a lesson's place is refused, naming it;
- DIR may not be empty text, a file, or a folder inside the polar2d package.

Where the lessons come from: :func:`lesson_files`.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import shlex
import shutil
import sys
import tempfile
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

from polar2d.cli import add_command, add_force_option, shown

if TYPE_CHECKING:
    from importlib.abc import Traversable

__all__ = ["add_lessons_command", "lesson_files"]

PACKAGE = Path(__file__).resolve().parent
CHECKOUT = PACKAGE.parent  # the repository, when polar2d runs from a source checkout


def _in_checkout() -> bool:
    """Is this polar2d the ``polar2d/`` folder of a source checkout (an editable install)?"""
    return (CHECKOUT / "pyproject.toml").is_file() and (CHECKOUT / "notebooks").is_dir()


def _lessons_in(folder) -> list:
    if not folder.is_dir():
        return []
    found = (f for f in folder.iterdir() if f.name.endswith(".ipynb") and f.is_file())
    return sorted(found, key=lambda f: f.name)


def lesson_files() -> list:
    """The lessons that come with this copy of polar2d, in order (file-like resources).

    A source checkout (an editable install) has them in the repository's ``notebooks/``,
    and only there: whatever else lies in the package folder of a checkout (a copy made
    into ``polar2d/lessons`` by hand, say) is never read. An installed wheel has them as
    package data in ``polar2d/lessons/`` (copied there from ``notebooks/`` when the wheel
    is built, see ``setup.py``). Empty when neither is there.
    """
    if _in_checkout():
        return _lessons_in(CHECKOUT / "notebooks")
    return _lessons_in(resources.files("polar2d") / "lessons")


def lesson_dir(text: str) -> Path:
    """An argparse type: the folder DIR, refused when the text is empty."""
    if not text.strip():
        raise argparse.ArgumentTypeError(  # argparse puts "argument DIR: " before it
            "the name is empty; name the folder to copy the lessons into, e.g. "
            "my-lessons ('.' for this one)"
        )
    return Path(text)


def add_lessons_command(sub) -> None:
    """Add ``lessons DIR [--force]`` to the subcommands ``sub`` of the main parser."""
    lessons = add_command(
        sub,
        "lessons",
        _cmd_lessons,
        help="copy the lessons (Jupyter notebooks) into a folder, to open with JupyterLab",
        description=(
            "Copy the lessons, the notebooks that come with polar2d, into DIR "
            "(created if needed), then open them with 'jupyter lab DIR' "
            '(pip install "polar2d[lab]" gives JupyterLab). A lesson you have changed '
            "is never lost: without --force nothing is overwritten, and with it your "
            "copy is kept beside the new one as NAME.backup.ipynb."
        ),
    )
    lessons.add_argument(
        "dir", type=lesson_dir, metavar="DIR", help="the folder to copy them into"
    )
    add_force_option(
        lessons,
        "overwrite lessons already in DIR, keeping any you changed as NAME.backup.ipynb "
        "(without it, nothing is written then)",
    )


@dataclass(frozen=True)
class _Copy:
    """One lesson to write: from ``source`` to ``path``; what is there goes to ``backup``."""

    source: Traversable  # a Path, or a resource in the installed package
    path: Path
    there: bool  # something (a file or a link) is at path already
    backup: Path | None  # where what is there is kept first; None when nothing differs


def _same_bytes(path: Path, data: bytes) -> bool:
    try:
        return not path.is_symlink() and path.read_bytes() == data
    except OSError:
        return False


def _backup_name(path: Path, taken: set) -> Path:
    stem = path.name[: -len(".ipynb")]
    n = 1
    while True:
        name = f"{stem}.backup.ipynb" if n == 1 else f"{stem}.backup-{n}.ipynb"
        candidate = path.with_name(name)
        if candidate not in taken and not os.path.lexists(candidate):
            taken.add(candidate)
            return candidate
        n += 1


def _plan(sources: list, target: Path, error) -> list[_Copy]:
    """What to write and what to keep, or a refusal (through ``error``) naming the problem."""
    where = shown(str(target), 80)
    if target.exists() and not target.is_dir():
        error(f"{where} exists and is not a folder")
    resolved = target.resolve()
    if resolved == PACKAGE or PACKAGE in resolved.parents:
        error(
            f"{where} is inside the polar2d package itself; copy the lessons into a "
            "folder of yours, e.g. my-lessons"
        )
    if sources and isinstance(sources[0], Path) and resolved == sources[0].parent.resolve():
        error(f"{where} is where polar2d keeps its lessons; choose another folder")
    plan: list[_Copy] = []
    taken: set[Path] = set()
    for src in sources:
        path = target / src.name
        there = os.path.lexists(path)
        if there and not path.is_symlink() and not path.is_file():
            kind = "a folder" if path.is_dir() else "not a file"
            error(f"{src.name} in {where} is {kind}; move or rename it (nothing was written)")
        differs = there and not _same_bytes(path, src.read_bytes())
        backup = _backup_name(path, taken) if differs else None
        plan.append(_Copy(src, path, there, backup))
    return plan


def _write(plan: list[_Copy], target: Path) -> None:
    """Write every lesson of ``plan``, or (on an ``OSError``) put everything back first."""
    target.mkdir(parents=True, exist_ok=True)
    # write into a temporary folder first, so that a failure leaves no half lesson
    tmp = Path(tempfile.mkdtemp(prefix=".polar2d-lessons-", dir=target))
    done: list[_Copy] = []
    try:
        for c in plan:
            (tmp / c.path.name).write_bytes(c.source.read_bytes())
        for c in plan:
            if c.backup is not None:
                os.rename(c.path, c.backup)
            done.append(c)
            os.replace(tmp / c.path.name, c.path)
    except OSError:
        for c in reversed(done):  # undo: what was there is where it was
            try:
                if c.backup is not None:
                    os.replace(c.backup, c.path)
                elif not c.there and os.path.lexists(c.path):
                    os.unlink(c.path)
            except OSError:
                pass
        raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _next_step(target: Path) -> str:
    """What to type next: JupyterLab where it is installed, how to get it where not."""
    folder = shlex.quote(str(target))
    if importlib.util.find_spec("jupyterlab") is not None or shutil.which("jupyter-lab"):
        return f"next: jupyter lab {folder}"
    return (
        f'next: pip install "polar2d[lab]" (JupyterLab is not installed here), then: '
        f"jupyter lab {folder}; or open them in VS Code, or upload them to a course hub"
    )


def _cmd_lessons(args: argparse.Namespace) -> int:
    error = args.subparser.error
    target, where = args.dir, shown(str(args.dir), 80)
    sources = lesson_files()
    if not sources:
        print("polar2d lessons: error: this copy of polar2d has no lessons", file=sys.stderr)
        return 1
    try:
        plan = _plan(sources, target, error)
    except OSError as exc:
        error(f"cannot use {where}: {exc.strerror or exc}")
    present = [c.path.name for c in plan if c.there]
    if present and not args.force:
        more = f" (and {len(present) - 1} more)" if len(present) > 1 else ""
        error(f"{where} already has {present[0]}{more}; pass --force to overwrite")
    try:
        _write(plan, target)
    except OSError as exc:
        reason = exc.strerror or exc
        print(
            f"polar2d lessons: error: cannot write to {where}: {reason} (nothing was changed)",
            file=sys.stderr,
        )
        return 1
    print(f"wrote {len(plan)} lessons to {target}{os.sep}:")
    for c in plan:
        kept = f"  (your changed copy is kept as {c.backup.name})" if c.backup else ""
        print(f"  {c.path.name}{kept}")
    backups = sum(c.backup is not None for c in plan)
    if backups:
        which = "lesson you had changed is" if backups == 1 else "lessons you had changed are"
        print(f"{backups} {which} kept beside the new one as NAME.backup.ipynb")
    print(_next_step(target))
    return 0

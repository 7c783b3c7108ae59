"""Start a user's server on the class hub: bring the material up to date, then Jupyter.

The spawner runs this as the user, in the user's home, in the environment the lessons
run in (``c.Spawner.cmd``), so whatever it writes belongs to the user. It

1. copies the lessons into ``~/polar2d-lessons`` (the notebooks ``python -m polar2d
   lessons`` copies, or the folder ``POLAR2D_LESSONS`` names), never over a lesson the
   user changed (``material.py``);
2. for the lecturer (``POLAR2D_COURSE`` set), does the same with the course folder
   (the hand-in's source, the plan, the solutions) into ``~/course``, where nbgrader
   keeps the releases, the submissions and the gradebook;
3. replaces itself with ``jupyterhub-singleuser`` and the arguments it was given.

A failure in 1 or 2 is reported on the server's log and the server starts anyway: a
student without the newest lesson can still work; one without a server cannot.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import material  # noqa: E402

LESSONS_DIR = "polar2d-lessons"
COURSE_DIR = "course"


def lessons() -> dict[str, bytes]:
    """The notebooks to hand out: ``POLAR2D_LESSONS``'s, else polar2d's own lessons."""
    folder = os.environ.get("POLAR2D_LESSONS")
    if folder:
        return {p.name: p.read_bytes() for p in sorted(Path(folder).glob("*.ipynb"))}
    from polar2d.cli_lessons import lesson_files

    return {f.name: f.read_bytes() for f in lesson_files()}


def bring_up_to_date(home: Path) -> list[str]:
    """Sync the lessons (and the lecturer's course folder) into ``home``; report lines."""
    lines = []
    found = lessons()
    if not found:
        raise RuntimeError("no lessons found to copy (is polar2d installed?)")
    report = material.sync(home / LESSONS_DIR, found)
    lines.append(report.summary(f"~/{LESSONS_DIR}"))
    course = os.environ.get("POLAR2D_COURSE")
    if course:
        report = material.sync(home / COURSE_DIR, material.folder_files(Path(course)))
        lines.append(report.summary(f"~/{COURSE_DIR}"))
    return lines


def main(argv: list[str]) -> None:
    home = Path(os.environ.get("HOME") or Path.home())
    try:
        for line in bring_up_to_date(home):
            print(f"polar2d hub: {line}", file=sys.stderr, flush=True)
    except Exception as exc:  # noqa: BLE001 - the server must start whatever went wrong
        print(
            f"polar2d hub: the course material could not be brought up to date: "
            f"{type(exc).__name__}: {exc}",
            file=sys.stderr,
            flush=True,
        )
    server = Path(sys.executable).parent / "jupyterhub-singleuser"
    os.execv(str(server), [str(server), *argv])


if __name__ == "__main__":
    main(sys.argv[1:])

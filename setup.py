"""Build hook: the lessons go into the wheel as package data (``polar2d/lessons/``).

The lessons are kept once in git, in ``notebooks/``, where ``make lab`` opens them and
the tests run them. A wheel (or an sdist built into one) gets a copy of them under
``polar2d/lessons/``, made here at build time, so that a student who pip-installs
polar2d can run ``python -m polar2d lessons DIR``. An editable install copies nothing:
``polar2d.cli_lessons.lesson_files`` then reads ``notebooks/`` of the checkout itself.
Everything else about the package is declared in ``pyproject.toml``.
"""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

NOTEBOOKS = Path(__file__).resolve().parent / "notebooks"


def lesson_sources() -> list[Path]:
    """The lessons to ship: every notebook in ``notebooks/``, in order."""
    found = sorted(NOTEBOOKS.glob("*.ipynb"))
    if not found:  # an sdist without its notebooks must not make a wheel without lessons
        raise SystemExit(f"no lessons in {NOTEBOOKS}: the wheel would have none")
    return found


class BuildWithLessons(build_py):
    """``build_py`` that also copies ``notebooks/*.ipynb`` to ``polar2d/lessons/``."""

    def _lesson_targets(self) -> list[tuple[Path, Path]]:
        target = Path(self.build_lib, "polar2d", "lessons")
        return [(src, target / src.name) for src in lesson_sources()]

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return
        targets = self._lesson_targets()
        folder = targets[0][1].parent
        if folder.is_dir():  # a build/ left from before must not keep a removed lesson
            shutil.rmtree(folder)
        folder.mkdir(parents=True)
        for src, dst in targets:
            self.copy_file(str(src), str(dst), preserve_mode=False)

    def get_outputs(self, include_bytecode=True):
        extra = [] if getattr(self, "editable_mode", False) else self._lesson_targets()
        return super().get_outputs(include_bytecode) + [str(dst) for _, dst in extra]


setup(cmdclass={"build_py": BuildWithLessons})

"""Build hook: the lessons go into the wheel as package data (``polar2d/lessons/``).

The lessons are kept once in git, in ``notebooks/``, where ``make lab`` opens them and
the tests run them. A wheel (or an sdist built into one) gets a copy of them under
``polar2d/lessons/``, made here at build time, so that a student who pip-installs
polar2d can run ``python -m polar2d lessons DIR``. An editable install copies nothing:
``polar2d.cli_lessons.lesson_files`` then reads ``notebooks/`` of the checkout itself.

The package's long description is README.md as an index shows it (:func:`index_readme`):
a link into the repository (``docs/...``, a picture) works on GitHub but leads nowhere
on an index, which has the README alone, so there it becomes plain text.
Everything else about the package is declared in ``pyproject.toml``.
"""

import re
import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
NOTEBOOKS = HERE / "notebooks"

_IMAGE = re.compile(r"!\[([^\]]*)\]\(([^)\s]+)\)")
_LINK = re.compile(r"(?<!!)\[([^\]]+)\]\(([^)\s]+)\)")
_FENCE = re.compile(r"(^```.*?^```[^\n]*$)", re.M | re.S)


def _absolute(url: str) -> bool:
    return bool(re.match(r"[a-z][a-z0-9+.-]*:", url)) or url.startswith("#")


def _plain_link(m) -> str:
    words, url = m.group(1), m.group(2)
    if _absolute(url):
        return m.group(0)
    return words if words.strip("`") == url else f"{words} (`{url}` in the source)"


def index_readme(text: str) -> str:
    """README.md as a package index shows it: no link or picture into the repository.

    Outside code blocks, a relative link keeps its text and names the file in the sdist
    instead, and a relative picture goes (the text around it says what it shows).
    Absolute links stay.

    >>> index_readme("See [the recipe](docs/lite.md) or [PyPI](https://pypi.org).")
    'See the recipe (`docs/lite.md` in the source) or [PyPI](https://pypi.org).'
    >>> index_readme("![a picture](docs/a.png)\\n\\n\\n```\\n[x](y.md)\\n```\\n")
    '```\\n[x](y.md)\\n```\\n'
    """
    parts = _FENCE.split(text)
    for i in range(0, len(parts), 2):  # the even parts are outside the code blocks
        part = _IMAGE.sub(lambda m: m.group(0) if _absolute(m.group(2)) else "", parts[i])
        parts[i] = _LINK.sub(_plain_link, part)
    return re.sub(r"\n{3,}", "\n\n", "".join(parts)).lstrip("\n")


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


if __name__ == "__main__":  # as setuptools runs it (tests import index_readme)
    setup(
        cmdclass={"build_py": BuildWithLessons},
        long_description=index_readme((HERE / "README.md").read_text(encoding="utf-8")),
        long_description_content_type="text/markdown",
    )

"""Collection for the whole repository (the test suite's own fixtures: tests/conftest.py).

``--doctest-modules`` imports every module of ``polar2d`` to look for examples. A
module whose text has no ``>>>`` has none, and importing it for nothing can cost
seconds in each worker: ``polar2d.handin.preprocessors`` imports nbgrader and
nbformat, whose jsonschema compiles its URI grammars on import (about 2 s). Such a
module is not imported for doctests: the tests that use it import it (for the
hand-in's modules, the nbgrader tests of ``make test``), and mypy reads every one.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent / "polar2d"


def has_no_examples(path: Path) -> bool:
    """Whether ``path`` is a module of the package with no doctest example in it."""
    if path.suffix != ".py" or _PACKAGE not in path.resolve().parents:
        return False
    return ">>>" not in path.read_text(encoding="utf-8")


def pytest_ignore_collect(collection_path: Path, config: object) -> bool | None:
    return True if has_no_examples(collection_path) else None

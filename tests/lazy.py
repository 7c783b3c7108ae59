"""Modules imported when first used, not while pytest collects.

``nbformat`` imports jsonschema, whose URI format checks compile their grammars at
import: about 2 s in each pytest worker, for the few tests that read a notebook with
it. ``lazy_import("nbformat")`` returns a stand-in at once; the module is imported on
the first attribute a test reads (``nbformat.read``).

The stand-in is not a lazy module object (``importlib.util.LazyLoader``): that one
loads on *any* attribute, and while it collects pytest asks every global of every
module for some (``__class__`` for doctest's ``isinstance``, a private marker name for
fixtures), so each worker paid for the import during collection all the same. Here
only a public name loads the module.
"""

import importlib
import importlib.util
from typing import Any

__all__ = ["lazy_import"]


class _Lazy:
    def __init__(self, name: str) -> None:
        self._p2_name = name

    def __getattr__(self, attr: str) -> Any:  # only for names the stand-in lacks
        if attr.startswith("_"):  # pytest's and doctest's probes, never a test's
            raise AttributeError(attr)
        return getattr(importlib.import_module(self._p2_name), attr)

    def __repr__(self) -> str:
        return f"<module {self._p2_name!r}, imported when first used>"


def lazy_import(name: str) -> Any:
    """The module ``name``, imported when one of its attributes is first read."""
    if importlib.util.find_spec(name) is None:
        raise ModuleNotFoundError(f"No module named {name!r}", name=name)
    return _Lazy(name)

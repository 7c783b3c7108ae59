"""Modules imported when first used, not while pytest collects.

``nbformat`` imports jsonschema, whose URI format checks compile their grammars at
import: about 5 s in each pytest worker, for the few tests that read a notebook with
it. ``lazy_import("nbformat")`` returns the module at once and loads it on the first
attribute that a test reads.
"""

import importlib.util
import sys

__all__ = ["lazy_import"]


def lazy_import(name):
    """The module ``name``, executed when one of its attributes is first read."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    if spec is None:
        raise ModuleNotFoundError(f"No module named {name!r}", name=name)
    loader = importlib.util.LazyLoader(spec.loader)
    spec.loader = loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    loader.exec_module(module)
    return module

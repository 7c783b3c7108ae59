"""The apps of the lessons, one file each, and their one registry, :data:`APPS`.

Importing this package imports every module in it; each :class:`~.base.App` subclass
with a ``name`` registers itself, in :data:`APPS` (name -> class). The factories in
:mod:`polar2d.widgets`, the HTML pages, the benchmarks and the contract test all read
:data:`APPS`, so a new app is one new file here (see ``docs/adding-an-app.md``).

Read one with ``polar2d.apps.knob??`` in a notebook.
"""

import importlib
import pkgutil

from .base import APPS, App

__all__ = ["APPS", "App", "app_modules"]

#: modules here that hold no app
_SUPPORT = {"base", "canvas_size", "drag", "inputs", "pieces"}


def app_modules() -> list[str]:
    """The names of the modules that hold an app, in file-name order."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if m.name not in _SUPPORT)


for _name in app_modules():
    importlib.import_module(f"{__name__}.{_name}")

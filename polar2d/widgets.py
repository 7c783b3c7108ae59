"""The apps the lessons display, by their factory names (each lives in :mod:`polar2d.apps`).

The factories and classes here are read from the one registry of apps,
:data:`polar2d.apps.APPS`: ``knob_explorer``, ``interp_explorer``, ``trs_explorer``,
``reflection_explorer``, ``knob_jump_explorer``, ``interp3d_view``, ``lecture_demo``
and any app added later. Also :class:`MatrixInput` (four number boxes and a preset
menu) and :class:`AffineInput`.

Every app is built once; a widget event calls the mathematics in :mod:`polar2d`,
updates the app's scene (:mod:`polar2d.scene`) and the browser paints it
(:mod:`polar2d.paint.canvas`). Every callback is guarded: an unexpected error is a
one-line message in the app, never a traceback, and the app keeps its last good
state. Entries accept ``0.5``, ``-2``, ``1e-3``, ``1/3`` or ``0,5``.

Read an app's source with ``polar2d.apps.knob??`` in a notebook.
"""

from .apps import APPS
from .apps.inputs import AffineInput, MatrixInput, singular_message
from .entry import parse_entry
from .presets import PRESETS, TRS_PRESETS

__all__ = ["APPS", "PRESETS", "TRS_PRESETS", "parse_entry", "singular_message"]
__all__ += ["MatrixInput", "AffineInput"]

for _app in APPS.values():
    globals()[_app.__name__] = _app
    globals()[_app.factory] = _app.factory_function()
    __all__ += [_app.__name__, _app.factory]
del _app

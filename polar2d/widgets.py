"""The apps the lessons display, by their short names (each lives in :mod:`polar2d.apps`).

- :func:`knob_explorer` -- turn theta until ``R(theta)^T M`` is symmetric;
- :func:`interp_explorer` -- naive lerp against polar interpolation;
- :func:`trs_explorer` -- the notes' pipeline, animated: decompose, interpolate, compose;
- :func:`reflection_explorer` -- det < 0: rotation form against reflection form;
- :func:`knob_jump_explorer` -- slide a keyframe across a jump of its polar factors;
- :func:`interp3d_view` -- lesson 7: naive against polar interpolation in 3D;
- :func:`lecture_demo` -- one projector slide with hotkeys;
- :class:`MatrixInput` -- four number boxes and a preset menu.

Every app is built once; a widget event calls the mathematics in :mod:`polar2d`,
updates the app's scene (:mod:`polar2d.scene`) and the browser paints it
(:mod:`polar2d.paint.canvas`). Every callback is guarded: an unexpected error is a
one-line message in the app, never a traceback, and the app keeps its last good
state. Entries accept ``0.5``, ``-2``, ``1e-3``, ``1/3`` or ``0,5``.

Read an app's source with ``polar2d.apps.knob??`` in a notebook.
"""

from .apps.inputs import AffineInput, MatrixInput, singular_message
from .apps.interp import InterpExplorer, interp_explorer
from .apps.jump import KnobJumpExplorer, knob_jump_explorer
from .apps.knob import KnobExplorer, knob_explorer
from .apps.lecture import LectureDemo, lecture_demo
from .apps.reflection import ReflectionExplorer, reflection_explorer
from .apps.trs import TRSExplorer, trs_explorer
from .apps.view3d import Interp3DView, interp3d_view
from .entry import parse_entry
from .presets import PRESETS, TRS_PRESETS

__all__ = [
    "PRESETS",
    "TRS_PRESETS",
    "parse_entry",
    "singular_message",
    "MatrixInput",
    "AffineInput",
    "KnobExplorer",
    "knob_explorer",
    "InterpExplorer",
    "interp_explorer",
    "TRSExplorer",
    "trs_explorer",
    "ReflectionExplorer",
    "reflection_explorer",
    "KnobJumpExplorer",
    "knob_jump_explorer",
    "Interp3DView",
    "interp3d_view",
    "LectureDemo",
    "lecture_demo",
]

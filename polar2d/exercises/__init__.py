"""Self-check exercises for the lessons, one module per lesson.

Each lesson asks the student to replace a placeholder such as ``my_area = ...`` and then
call one of the checkers below. A checker never raises on what a student types: it
returns a :class:`Feedback` whose text says whether the answer is right, and if not,
what kind of mistake it looks like -- without printing the expected value.
A placeholder that has not been replaced yet (``...`` or ``None``) gets a friendly
"not answered yet" message, so every notebook runs top to bottom as committed.
Numbers may be typed as numbers or as text the apps accept, such as ``"1/2"``; a
number remembers the decimals it was typed with, so that an answer rounded too far
(or given in degrees where radians are asked, and the other way round) is told so.

The expected answers are computed here with plain numpy from the lesson's formulas,
independently of the :mod:`polar2d` math modules, so a checker doubles as a second
implementation. This package imports numpy only (no plotting, no widgets).

==========================  ==============================================
module                      checkers
==========================  ==============================================
:mod:`.lesson1`             ``check_halfway_area``, ``check_collapse_t``,
                            ``check_turn_for_area``
:mod:`.lesson2`             ``check_knob_angle``, ``check_knob_function``
:mod:`.lesson3`             ``check_polar_halfway_area``, ``check_why_lerp_s``,
                            ``check_stretch_blend_area``
:mod:`.lesson4`             ``check_translation``, ``check_column_scales``,
                            ``check_column_angle``
:mod:`.lesson5`             ``check_negative_eigenvalues``,
                            ``check_degenerate_matrix``, ``check_shortest_arc``
:mod:`.lesson7`             ``check_halfway_det_3d``, ``check_quaternion``,
                            ``check_degrees_of_freedom``
:mod:`.lesson8`             ``check_falloff_weights``, ``check_skinned_vertex``,
                            ``check_short_way``, ``check_dual_complex``
:mod:`._feedback`           :class:`Feedback` and the readers they share
==========================  ==============================================

Examples
--------
>>> check_halfway_area(...)
… Not answered yet: replace the ... in `my_area = ...` with a number, then run the cell again.
>>> fb = check_collapse_t(0.0)
>>> fb.ok, fb.answered
(False, True)
>>> check_collapse_t("1/2").ok
True
"""

from ._feedback import Feedback
from .lesson1 import check_collapse_t, check_halfway_area, check_turn_for_area
from .lesson2 import check_knob_angle, check_knob_function
from .lesson3 import (
    WHY_LERP_S_CHOICES,
    check_polar_halfway_area,
    check_stretch_blend_area,
    check_why_lerp_s,
)
from .lesson4 import check_column_angle, check_column_scales, check_translation
from .lesson5 import check_degenerate_matrix, check_negative_eigenvalues, check_shortest_arc
from .lesson7 import check_degrees_of_freedom, check_halfway_det_3d, check_quaternion
from .lesson8 import (
    check_dual_complex,
    check_falloff_weights,
    check_short_way,
    check_skinned_vertex,
)

__all__ = [
    "Feedback",
    "check_halfway_area",
    "check_collapse_t",
    "check_turn_for_area",
    "check_knob_angle",
    "check_knob_function",
    "check_polar_halfway_area",
    "WHY_LERP_S_CHOICES",
    "check_why_lerp_s",
    "check_stretch_blend_area",
    "check_translation",
    "check_column_scales",
    "check_column_angle",
    "check_negative_eigenvalues",
    "check_degenerate_matrix",
    "check_shortest_arc",
    "check_halfway_det_3d",
    "check_quaternion",
    "check_degrees_of_freedom",
    "check_falloff_weights",
    "check_skinned_vertex",
    "check_short_way",
    "check_dual_complex",
]

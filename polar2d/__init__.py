"""polar2d: the 2D polar decomposition, and why it fixes matrix interpolation.

``import polar2d as p2`` loads the mathematics only (numpy, no display needed).
The apps for the notebooks live in :mod:`polar2d.widgets` and the still pictures in
:mod:`polar2d.figures`, imported by name where they are needed.
"""

from .affine import compose, decompose, decompose_trs, to_homogeneous
from .arm import arm_strip, elbow_bones, falloff_weights, polyline_length, strip_area
from .interpolate import PolarKeys, interp_polar, interp_polar_parts, lerp, polar_keys
from .knob import (
    is_degenerate_knob,
    knob_angle,
    knob_matrix,
    knob_residual,
    knob_vector,
    knob_verdict,
)
from .linalg2 import SINGULAR_RTOL, det2, singular_kind, singular_ratio
from .polar import is_rotation, is_symmetric, polar, polar_newton
from .quaternion import axis_angle_matrix, quat_from_matrix, quat_to_matrix, slerp
from .rigid import RIGID_ATOL, centre_of_rotation, dual_complex, dual_complex_matrix
from .rotation import HALF_TURN_TOL, angle, interp_rotation, rotation, shortest_turn, wrap_angle
from .skinning import (
    WEIGHT_ATOL,
    blend_dual,
    blend_linear,
    blend_polar,
    skin_dual,
    skin_linear,
    skin_polar,
)
from .space import interp_polar3, polar3

__version__ = "0.4.0.dev0"  # CHANGELOG.md: what each version changed

__all__ = [
    "HALF_TURN_TOL",
    "PolarKeys",
    "RIGID_ATOL",
    "SINGULAR_RTOL",
    "WEIGHT_ATOL",
    "angle",
    "arm_strip",
    "axis_angle_matrix",
    "blend_dual",
    "blend_linear",
    "blend_polar",
    "centre_of_rotation",
    "compose",
    "decompose",
    "decompose_trs",
    "det2",
    "dual_complex",
    "dual_complex_matrix",
    "elbow_bones",
    "falloff_weights",
    "interp_polar",
    "interp_polar3",
    "interp_polar_parts",
    "interp_rotation",
    "is_degenerate_knob",
    "is_rotation",
    "is_symmetric",
    "knob_angle",
    "knob_matrix",
    "knob_residual",
    "knob_vector",
    "knob_verdict",
    "lerp",
    "polar",
    "polar3",
    "polar_keys",
    "polar_newton",
    "polyline_length",
    "quat_from_matrix",
    "quat_to_matrix",
    "rotation",
    "shortest_turn",
    "singular_kind",
    "singular_ratio",
    "skin_dual",
    "skin_linear",
    "skin_polar",
    "slerp",
    "strip_area",
    "to_homogeneous",
    "wrap_angle",
]

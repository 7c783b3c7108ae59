"""polar2d: the 2D polar decomposition, and why it fixes matrix interpolation.

``import polar2d as p2`` loads the mathematics only (numpy, no display needed).
The apps for the notebooks live in :mod:`polar2d.widgets` and the still pictures in
:mod:`polar2d.figures`, imported by name where they are needed.
"""

from .affine import compose, decompose, decompose_trs, to_homogeneous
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
from .rotation import angle, interp_rotation, rotation, wrap_angle
from .space import interp_polar3, polar3

__version__ = "0.4.0.dev0"  # CHANGELOG.md: what each version changed

__all__ = [
    "SINGULAR_RTOL",
    "PolarKeys",
    "angle",
    "axis_angle_matrix",
    "compose",
    "decompose",
    "decompose_trs",
    "det2",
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
    "quat_from_matrix",
    "quat_to_matrix",
    "rotation",
    "singular_kind",
    "singular_ratio",
    "slerp",
    "to_homogeneous",
    "wrap_angle",
]

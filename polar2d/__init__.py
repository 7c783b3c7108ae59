"""polar2d: the 2D polar decomposition, and why it fixes matrix interpolation.

``import polar2d as p2`` loads the mathematics only (numpy, no display needed).
The apps for the notebooks live in :mod:`polar2d.widgets` and the still pictures in
:mod:`polar2d.figures`, imported by name where they are needed.
"""

from .affine import compose, decompose, decompose_trs, to_homogeneous
from .interpolate import interp_polar, lerp
from .linalg2 import det2
from .polar import (
    is_rotation,
    is_symmetric,
    knob_angle,
    knob_residual,
    knob_vector,
    polar,
    polar_newton,
)
from .quaternion import quat_from_matrix, quat_to_matrix, slerp
from .rotation import angle, interp_rotation, rotation, wrap_angle
from .space import interp_polar3, polar3

__version__ = "0.1.0"

__all__ = [
    "rotation",
    "angle",
    "wrap_angle",
    "interp_rotation",
    "knob_vector",
    "knob_residual",
    "knob_angle",
    "polar",
    "polar_newton",
    "is_rotation",
    "is_symmetric",
    "decompose",
    "compose",
    "decompose_trs",
    "to_homogeneous",
    "det2",
    "lerp",
    "interp_polar",
    "quat_from_matrix",
    "quat_to_matrix",
    "slerp",
    "interp_polar3",
    "polar3",
]

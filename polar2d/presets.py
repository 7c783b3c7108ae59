"""Named matrices that the apps, the lessons and the command line share (numpy only).

- :data:`PRESETS` -- 2x2 end matrices: the cases every lesson comes back to.
- :data:`TRS_PRESETS` -- 3x3 homogeneous affine matrices for the TRS explorer.
"""

import numpy as np

from .rotation import rotation

__all__ = ["PRESETS", "TRS_PRESETS"]


def _rot(deg):
    return rotation(np.radians(deg))


#: The presets of every matrix input, name -> 2x2 matrix.
PRESETS = {
    "rotation 90°": np.array([[0.0, -1.0], [1.0, 0.0]]),
    "rotation 180°": np.array([[-1.0, 0.0], [0.0, -1.0]]),
    # a rotation by 60 degrees after a stretch by 1.5 along x and 0.6 along y
    "rotation + stretch": _rot(60.0) @ np.diag([1.5, 0.6]),
    "shear": np.array([[1.0, 1.0], [0.0, 1.0]]),
    # a mirror image (det < 0) that is not a pure reflection, so its knob is defined:
    # mirror in the y axis, scale by 1.2 and 0.8, rotate by 30 degrees
    "reflection": _rot(30.0) @ np.diag([-1.2, 0.8]),
    # symmetric with zero trace: every theta makes R(theta)^T M symmetric
    "degenerate knob": np.array([[1.0, 0.0], [0.0, -1.0]]),
    # det = 0.0975 against |M|^2 = 3.8: the F is squashed almost onto a line
    "near-singular": np.array([[1.0, 0.95], [0.95, 1.0]]),
}

#: Presets of the TRS explorer, name -> 3x3 affine matrix.
TRS_PRESETS = {
    "true TRS": np.array(
        [
            [*(_rot(30.0) @ np.diag([1.5, 0.7]))[0], 1.0],
            [*(_rot(30.0) @ np.diag([1.5, 0.7]))[1], 0.5],
            [0.0, 0.0, 1.0],
        ]
    ),
    "shear + translation": np.array([[1.0, 1.0, 1.5], [0.0, 1.0, 0.5], [0.0, 0.0, 1.0]]),
    "rotation 90° + translation": np.array([[0.0, -1.0, 2.0], [1.0, 0.0, 0.0], [0, 0, 1.0]]),
    "stretch, rotate, shear": np.array([[1.2, 0.8, -1.0], [0.4, 0.9, 1.0], [0.0, 0.0, 1.0]]),
}

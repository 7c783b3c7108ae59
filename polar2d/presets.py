"""Named matrices that the apps, the lessons and the command line share (numpy only).

- :data:`PRESETS` -- 2x2 end matrices: the cases every lesson comes back to.
- :data:`TRS_PRESETS` -- 3x3 homogeneous affine matrices for the TRS explorer.
- :data:`PRESETS_3D` -- pairs of 3x3 key frames for lesson 7's 3D view.
"""

import numpy as np

from .quaternion import axis_angle_matrix
from .rotation import rotation

__all__ = ["PRESETS", "TRS_PRESETS", "PRESETS_3D"]


def _rot(deg):
    return rotation(np.radians(deg))


def _turn(axis, deg):
    return axis_angle_matrix(axis, np.radians(deg))


#: The presets of every matrix input, name -> 2x2 matrix.
PRESETS: dict[str, np.ndarray] = {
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
TRS_PRESETS: dict[str, np.ndarray] = {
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

_TILTED = (0.3, 0.5, 1.0)  # out of the page, leaning: the F stays readable all the way
_S1 = np.array([[1.35, 0.25, 0.0], [0.25, 0.8, 0.1], [0.0, 0.1, 1.0]])  # stretch, tilted axes

#: Key frames of the 3D view, name -> (M0, M1, rotation axis to draw or None).
PRESETS_3D: dict[str, tuple[np.ndarray, np.ndarray, tuple[float, ...] | None]] = {
    "120° about a tilted axis": (np.eye(3), _turn(_TILTED, 120), _TILTED),
    "180° about the vertical axis": (np.eye(3), _turn((0, 1, 0), 180), (0, 1, 0)),
    "rotation + stretch": (np.diag([0.8, 1.2, 1.0]), _turn((0.5, 0.3, 1), 150) @ _S1, None),
    "pose to pose": (_turn((1, 0, 0), -50), _turn((0.2, 1, 1), 140), None),
}

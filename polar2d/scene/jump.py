"""Where the polar factors jump, as a scene: the knob of M at theta*, and more numbers.

:class:`JumpScene` is the knob picture (:class:`~polar2d.scene.knob.KnobScene`) always
at ``theta*``, and it also computes what the jump explorer reads out: the reflection
form ``M = Q P`` and the halfway angle of a polar interpolation from R(90 degrees).
"""

import numpy as np

from ..interpolate import interp_polar
from ..knob import knob_angle
from ..linalg2 import det2
from ..polar import polar
from ..rotation import angle, rotation
from .knob import KnobScene

__all__ = ["JumpScene", "JUMP_START"]

#: the other keyframe of the halfway angle: a quarter turn
JUMP_START = rotation(np.radians(90.0))


class JumpScene(KnobScene):
    """The knob of ``M`` at ``theta*``, with ``Q``, ``P``, ``det_q`` and ``halfway``.

    Attributes
    ----------
    R, S : ndarray
        The rotation form (``S`` from the knob scene; ``R = R(theta*)``).
    Q, P : ndarray
        The classical form ``polar(M, allow_reflection=True)``; ``det_q`` is det Q.
    q_unique : bool
        False where det M = 0: then Q is not determined by M (any choice works).
    halfway : float
        Degrees of the polar interpolation from R(90 degrees) to M at t = 0.5.
    """

    def __init__(self, M, style, **kwargs):
        super().__init__(M, knob_angle(M), style, **kwargs)

    def update(self, M=None, theta=None, **flags):
        """A new ``M`` moves theta to its theta* (``theta`` is ignored: always theta*)."""
        if M is not None:
            theta = knob_angle(np.asarray(M, dtype=float))
        return super().update(M=M, theta=theta, **flags)

    def _compute(self, M, theta):
        new = super()._compute(M, theta)
        Q, P = polar(M, allow_reflection=True)
        new.update(
            R=rotation(new["theta_star"]),
            Q=Q,
            P=P,
            det_q=float(det2(Q)),
            q_unique=bool(abs(det2(M)) > 1e-12 * max(float(np.sum(M * M)), 1e-300)),
            halfway=float(np.degrees(angle(polar(interp_polar(JUMP_START, M, 0.5))[0]))),
        )
        return new

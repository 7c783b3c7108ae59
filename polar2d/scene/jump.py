"""Where the polar factors jump, as a scene: the knob of M at theta*, and more numbers.

:class:`JumpScene` is the knob picture (:class:`~polar2d.scene.knob.KnobScene`) always
at ``theta*``, and it also computes what the jump explorer reads out: the reflection
form ``M = Q P`` and the halfway angle of a polar interpolation from R(90 degrees).
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np
import numpy.typing as npt

from ..interpolate import interp_polar
from ..knob import knob_angle
from ..linalg2 import det2, is_singular
from ..polar import polar
from ..rotation import angle, rotation
from .knob import KnobFit, KnobNumbers, KnobScene, KnobState
from .model import Frame

if TYPE_CHECKING:
    from ..style import Style

_JumpSceneT = TypeVar("_JumpSceneT", bound="JumpScene")

__all__ = ["JumpScene", "JumpNumbers", "JUMP_START"]

#: the other keyframe of the halfway angle: a quarter turn
JUMP_START = rotation(np.radians(90.0))


@dataclass(frozen=True, slots=True, eq=False)
class JumpNumbers(KnobNumbers):
    """The knob's numbers, and the reflection form and the halfway angle."""

    R: np.ndarray
    Q: np.ndarray
    P: np.ndarray
    det_q: float
    q_unique: bool
    halfway: float


class JumpScene(KnobScene):
    """The knob of ``M`` at ``theta*``, with ``Q``, ``P``, ``det_q`` and ``halfway``.

    Attributes
    ----------
    R, S : ndarray
        The rotation form (``S`` from the knob scene; ``R = R(theta*)``).
    Q, P : ndarray
        The classical form ``polar(M, allow_reflection=True)``; ``det_q`` is det Q.
    q_unique : bool
        False where M is singular: then Q is not determined by M (any choice works).
    halfway : float
        Degrees of the polar interpolation from R(90 degrees) to M at t = 0.5.
    """

    frame: Frame[KnobState, JumpNumbers, KnobFit]

    def __init__(self, M: npt.ArrayLike, style: Style, **kwargs: Any) -> None:
        super().__init__(M, float(knob_angle(M)), style, **kwargs)

    def update(
        self: _JumpSceneT,
        M: npt.ArrayLike | None = None,
        theta: float | None = None,
        **flags: bool | None,
    ) -> _JumpSceneT:
        """A new ``M`` moves theta to its theta* (``theta`` is ignored: always theta*)."""
        return super().update(M=M, **flags)

    def _next(self, old: KnobState | None, changes: dict[str, Any]) -> KnobState:
        new = super()._next(old, changes)
        return replace(new, theta=float(knob_angle(new.M)))

    def _numbers(self, s: KnobState, old: Frame | None = None) -> JumpNumbers:
        knob = super()._numbers(s, old)
        M = s.M
        Q, P = polar(M, allow_reflection=True)
        return JumpNumbers(
            **{f.name: getattr(knob, f.name) for f in fields(knob)},
            R=rotation(knob.theta_star),
            Q=Q,
            P=P,
            det_q=float(det2(Q)),
            q_unique=not is_singular(M),  # the one notion of singular
            halfway=float(np.degrees(angle(polar(interp_polar(JUMP_START, M, 0.5))[0]))),
        )

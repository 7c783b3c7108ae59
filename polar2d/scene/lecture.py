"""The lecture slide: interpolation and knob on one 2560 x 1120 picture.

Top row: naive lerp, polar interpolation, the area against t, S_t and the readouts
of t. Bottom row: the knob (F under M and R(theta)), the residual over a full turn,
the unit vector, and the matrices ``R(theta)^T M`` and ``S`` as numbers. The slide is
painted at this fixed size and scaled by the browser to fill the window.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np
import numpy.typing as npt

from ..style import ROLE, SLIDE
from .common import matrix_text
from .core import Panel, PanelView, Scene, Text
from .interp import InterpFit, InterpLayout, InterpNumbers, InterpScene, InterpState
from .knob import KnobFit, KnobLayout, KnobNumbers, KnobScene, KnobState
from .model import Frame, Model
from .shown import Declared, Shown

_LectureSceneT = TypeVar("_LectureSceneT", bound="LectureScene")

__all__ = ["LectureScene", "LectureFrame", "SLIDE_SIZE"]

SLIDE_SIZE = (2560, 1120)

_INTERP = InterpLayout(
    size=SLIDE_SIZE,
    title_lerp="naive lerp",
    lerp=(120, 60, 420, 420),
    title_polar="polar interpolation",
    polar=(680, 60, 420, 420),
    det=(1250, 60, 560, 260),
    stretch=(1290, 410, 170, 170),
    readout=(1900, 70),
)
_KNOB = KnobLayout(
    size=SLIDE_SIZE,
    title_shape="F under M and R(θ)",
    shape=(120, 620, 400, 400),
    title_residual="residual r(θ)",
    residual=(680, 620, 780, 380),
    circle=(1590, 650, 270, 270),
    readout=(1960, 575),
)
_MATRICES = (1960, 790, 580, 320)


@dataclass(frozen=True, slots=True, eq=False)
class LectureFrame:
    """The slide at one moment: both halves' frames and the matrices' panel."""

    interp: Frame[InterpState, InterpNumbers, InterpFit]
    knob: Frame[KnobState, KnobNumbers, KnobFit]
    matrices: PanelView


class LectureScene(Model[LectureFrame]):
    """Both scenes on one slide; ``interp`` and ``knob`` are their models.

    ``step`` is the theta slider's step in degrees: the knob's verdict follows it.
    An update computes both halves' next frames and the matrices before it shows any
    (:meth:`prepare`, then :meth:`commit`): if either half fails, neither changes.
    """

    scene: Scene

    def __init__(
        self,
        M0: npt.ArrayLike,
        M1: npt.ArrayLike,
        t: float = 0.0,
        theta: float = 0.0,
        show_answer: bool = True,
        step: float = 0.1,
    ) -> None:
        self.scene = Scene(*SLIDE_SIZE, SLIDE)
        self.interp = InterpScene(M0, M1, t, SLIDE, layout=_INTERP, scene=self.scene)
        self.knob = KnobScene(
            M1,
            theta,
            SLIDE,
            layout=_KNOB,
            scene=self.scene,
            show_answer=show_answer,
            step=step,
        )
        self.p_mats = self.scene.add("matrices", Panel(_MATRICES, frame=False))
        self.commit(
            LectureFrame(self.interp.frame, self.knob.frame, self._matrices(self.knob.frame))
        )

    @property
    def frame(self) -> LectureFrame:
        """What the slide shows now, as a :class:`LectureFrame`."""
        return LectureFrame(self.interp.frame, self.knob.frame, self._mats)

    def state(self) -> dict[str, Any]:
        """What the slide shows: a dict that :meth:`update` takes back."""
        i, k = self.interp.state(), self.knob.state()
        return {
            "M0": i["M0"],
            "M1": i["M1"],
            "t": i["t"],
            "theta": k["theta"],
            "show_answer": k["show_answer"],
        }

    def prepare(
        self,
        base: LectureFrame | None = None,
        M0: npt.ArrayLike | None = None,
        M1: npt.ArrayLike | None = None,
        t: float | None = None,
        theta: float | None = None,
        show_answer: bool | None = None,
    ) -> LectureFrame:
        """The slide's next frame, computed without changing anything (from ``base``
        instead of the frame shown, when it is given)."""
        interp = self.interp.prepare(None if base is None else base.interp, t=t, M0=M0, M1=M1)
        knob = self.knob.prepare(
            None if base is None else base.knob, M=M1, theta=theta, show_answer=show_answer
        )
        return LectureFrame(interp, knob, self._matrices(knob))

    def commit(self, frame: LectureFrame) -> None:
        """Show ``frame`` (from :meth:`prepare`, or one shown before): assignments only."""
        self.interp.commit(frame.interp)
        self.knob.commit(frame.knob)
        self.p_mats.show(frame.matrices)
        self._mats = frame.matrices

    def update(self: _LectureSceneT, **changes: Any) -> _LectureSceneT:
        """Both halves move together: if either fails, neither keeps the change."""
        return super().update(**changes)

    def set_show_answer(self: _LectureSceneT, on: bool) -> _LectureSceneT:
        return self.update(show_answer=on)

    def shown(self) -> list[Declared]:
        """What the slide shows (:mod:`polar2d.scene.shown`): both halves' own, and the
        entries of R(theta)^T M and (when theta* is shown) of S, in that order."""
        k = self.knob
        n = k.frame.numbers
        values = [*np.ravel(n.A), *(np.ravel(n.S) if k.frame.state.show_answer else ())]
        return [Shown(self.p_mats, "NUM", values, every=True), *self.interp.shown(),
                *k.shown()]  # fmt: skip

    def _matrices(self, knob: Frame[KnobState, KnobNumbers, KnobFit]) -> PanelView:
        """``R(theta)^T M`` and S as numbers, for the knob's frame ``knob``."""
        st, n = SLIDE, knob.numbers
        p = self.p_mats.draft()
        p.live[:] = []
        matrix_text(p, 0.0, 1.0, "R(θ)ᵀM =", n.A, st, {(0, 1): ROLE["rot"], (1, 0): ROLE["rot"]})
        if knob.state.show_answer:
            matrix_text(p, 0.0, 0.48, "S = R(θ*)ᵀM =", n.S, st, {}, color=ROLE["star"])
        else:
            p.live.append(
                Text(0.0, 0.5, "S = R(θ*)ᵀM = ?", ROLE["star"], st.readout, va="top", frame=True)
            )
        return p.view()

"""The knob explorer: turn theta until ``R(theta)^T M`` is symmetric.

Controls: the matrix (typed, a preset, or dragged by the tips of its two column
arrows in the picture), the theta slider (degrees), Snap (theta <- atan2), the
residual curve's box, and keys while the pointer is over the app: Up/Down turn theta
by 5 degrees, S snaps, R resets. In the exercise mode (``show_answer=False``) theta*
and the curve (whose two zeros answer "how many angles work?") are hidden until
Snap, or the box, shows them; a new matrix hides them again. The readout shows
``R(theta)^T M`` with the two entries that must agree, ``r(theta)``, and a verdict
that tells the two zeros apart: only at ``theta*``, where ``trace(R^T M) >= 0``, is
``R^T M`` the stretch S.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..controls import HIGHLIGHT, highlighted, ink, matrix_html, theta_slider
from ..knob import knob_angle
from ..presets import PRESETS
from ..rotation import wrap_angle
from ..scene.common import fmt
from ..scene.knob import KnobFit, KnobNumbers, KnobScene, KnobState, verdict_text
from ..scene.model import Frame
from ..scene.shown import READOUT, Declared, Shown, entries
from ..style import NOTEBOOK
from .base import App, matrix_words
from .checks import BIG, EXTREMES, Step
from .inputs import MatrixInput

__all__ = ["KnobExplorer", "knob_explorer", "knob_words"]


class KnobExplorer(App):
    """Turn theta until ``R(theta)^T M`` is symmetric (see :func:`knob_explorer`).

    Attributes
    ----------
    matrix : MatrixInput
        M: typed, a preset, or dragged by the tips of its column arrows.
    theta : ipywidgets.FloatSlider
        Degrees, -180 to 180 (class ``p2-theta``).
    snap : ipywidgets.Button
        Sets theta to ``degrees(atan2(m21 - m12, m11 + m22))`` (class ``p2-snap``), and
        shows theta* and the residual curve.
    curve : ipywidgets.Checkbox
        Shows the residual ``r(theta)`` over a full turn (class ``p2-show-curve``); in the
        exercise mode it starts unticked: the dot at the current theta is all there is.
    readout : ipywidgets.HTML
        ``R(theta)^T M`` with its off-diagonal entries highlighted, ``r(theta)`` (class
        ``p2-residual``), the verdict (class ``p2-verdict``) and ``theta*``.
    note : ipywidgets.HTML
        Explains the degenerate knob when it happens (class ``p2-note``).
    model : polar2d.scene.knob.KnobScene
        Painted live on ``live.widget`` (class ``p2-knob-figure``).
    """

    model: KnobScene
    name = "knob"
    title = "Knob explorer"
    lessons = (2,)
    sweep = ("theta", -np.pi, np.pi)
    sweep_what = "θ from −180° to 180°"

    def _build(
        self, M: npt.ArrayLike | None = None, theta: float = 0.0, show_answer: bool = True
    ) -> None:
        M = PRESETS["rotation + stretch"] if M is None else M
        self.exercise = not show_answer  # Snap shows theta* until the next matrix
        self.matrix = MatrixInput(M, description="M")
        self.message = self.matrix.message
        self.theta = theta_slider(theta, "26em")
        self.snap = W.Button(
            description="Snap to atan2",
            button_style="primary",  # white on Lab's brand blue: 4.5:1 ("info" is 3.5:1)
            tooltip="θ = atan2(m21 − m12, m11 + m22)",
            layout=W.Layout(width="auto"),
        )
        self.snap.add_class("p2-snap")
        self.curve = self._make_box("r(θ) over a full turn", "p2-show-curve", show_answer)
        self._make_readout()
        self.note = W.HTML(layout=W.Layout(min_height="1.2em"))
        self.note.add_class("p2-note")
        self.model = KnobScene(
            self.matrix.value,
            np.radians(theta),
            NOTEBOOK,
            show_answer=bool(show_answer),
            show_curve=bool(show_answer),
            step=self.theta.step,
        )

    def _keys(self) -> tuple[dict[str, Callable[[], object]], str]:
        return {**self._theta_keys(), "r": self.reset}, (
            "keys (pointer over the app): ↑/↓ turn θ by 5° · S snap · R reset · "
            "drag the tips of Me₁, Me₂ to change M"
        )

    def _wire(self) -> None:
        self._wire_theta()
        self.snap.on_click(self.guard(lambda _b: self.snap_to_atan2()))
        self.on_change(self.curve, lambda on: self.apply(show_curve=on))
        self.on_matrix(self.matrix, "M")
        self._drag_input("p_shape", self.matrix)

    def _layout(self) -> list[W.Widget]:
        return [
            W.HBox(
                [self.matrix, self.readout],
                layout=W.Layout(align_items="flex-start", grid_gap="24px"),
            ),
            W.HBox(
                [self.theta, self.snap, self.curve],
                layout=W.Layout(align_items="center", grid_gap="12px"),
            ),
            self.note,
            self.picture,
            self.hotkey_widget,
        ]

    def sweep_label(self, value: float) -> str:
        return f"θ = {np.degrees(value):.1f}°"

    def sweep_frames(self, frames: int = 41) -> list[tuple[str, dict[str, Any]]]:
        """The page turns theta once round, stopping at theta* and theta* + 180 too.

        Evenly spaced frames (9 degrees apart, for 41) would step over both zeros of
        the residual; they are added, so the page's slider reaches the answer.
        """
        n = int(frames) + (int(frames) % 2 == 0)
        star = float(self.model.frame.numbers.theta_star)
        zeros = {star: " = θ*", float(wrap_angle(star + np.pi)): " = θ* ± 180°"}
        even = np.linspace(self.sweep[1], self.sweep[2], n)
        keep = [v for v in even if min(abs(v - z) for z in zeros) > 1e-9]
        out = [(v, "") for v in keep] + list(zeros.items())
        return [(self.sweep_label(v) + mark, {"theta": v}) for v, mark in sorted(out)]

    @property
    def show_answer(self) -> bool:
        """Whether theta* is shown (False in the exercise mode until Snap)."""
        return self.model.frame.state.show_answer

    # -- actions
    def snap_to_atan2(self) -> None:
        """What the button does: theta <- atan2(m21 - m12, m11 + m22), in degrees; theta*
        and the residual curve show."""
        self._snap_theta(self.model.frame.state.M, show_answer=True, show_curve=True)

    def apply(self, **changes: Any) -> bool:
        """As :meth:`App.apply`; in the exercise mode a new matrix hides theta* and the
        residual curve again."""
        if self.exercise and changes.get("M") is not None and "show_answer" not in changes:
            changes["show_answer"] = False
            changes.setdefault("show_curve", False)
        return super().apply(**changes)

    # -- what the checks of every app read (polar2d.apps.checks)
    def readouts(self) -> list[Declared]:
        s, n = self.model.frame.state, self.model.frame.numbers
        out = [
            Shown(READOUT, f"R(θ)ᵀM = {entries(4)} trace = NUM", [*n.A.ravel(), n.trace]),
            Shown(READOUT, "r(θ) = NUM − NUM = NUM", [n.A[0, 1], n.A[1, 0], n.residual]),
        ]
        if s.show_answer:
            star = np.degrees(n.theta_star)
            out.append(Shown(READOUT, "atan2(NUM, NUM) = NUM°", [n.v[1], n.v[0], star]))
        return out + self.model.shown()

    def extremes(self) -> Iterator[Step]:
        notes = {
            "±1e6": ("F, R(θ)F drawn ×1e6 to be seen",),
            "1e-6 I": ("F, R(θ)F drawn ×1e-6 to fit",),
            "mixed 1e6/1e-6": ("drawn ×1e5 to be seen",),
        }
        cases: list[tuple[str, npt.ArrayLike]] = [
            *EXTREMES.items(),
            ("zero", [[0, 0], [0, 0]]),
            ("flat", [[BIG, 0.0], [0.0, 0.0]]),
        ]
        for name, M in cases:
            taken = None if name in ("±1e6", "1e-6 I", "flat") else ()  # no message
            yield from self.typed(name, self.matrix, M, notes=notes.get(name, ()), says=taken)
            yield Step(f"{name}: theta + 5", lambda: self.hotkey_widget.press("ArrowUp"))
            yield Step(f"{name}: snap", lambda: self.hotkey_widget.press("s"))
        yield from self.too_large(self.matrix)
        yield from self.drag_series(
            lambda: setattr(self.matrix.preset, "value", "rotation + stretch"),
            lambda: self.matrix.set_value(5e5 * np.eye(2)),
            lambda: self.model.p_shape,
            lambda: self.model.frame.state.M,
        )

    def layout_states(self) -> Iterator[str]:
        yield "as built"
        keys: list[tuple[str, npt.ArrayLike]] = [("lesson 2", [[2.0, -1.0], [0.5, 1.0]])]
        for preset, M in [*keys, *PRESETS.items()]:
            self.matrix.set_value(M)
            self.snap.click()
            yield f"{preset}, snapped"
            self.theta.value = round(float(np.degrees(knob_angle(M))) - 180.0, 1) % 360 - 180
            yield f"{preset}, the other zero"

    # -- text
    def _describe(self) -> str:
        return knob_words(self.model.frame)

    def _refresh(self) -> None:
        s, f = self.model.frame.state, self.model.frame.numbers
        if self.curve.value != s.show_curve:  # Snap or a new matrix moved it
            self.quietly(self.curve, s.show_curve)
        A, (x, y) = f.A, f.v
        text, color = self.model.verdict_text
        star = np.degrees(f.theta_star)
        answer = (
            f"θ* = atan2(m21 − m12, m11 + m22) = atan2({fmt(y)}, {fmt(x)}) = "
            f"<b class='p2-theta-star'>{star:.1f}°</b>"
            if s.show_answer
            else "θ* = atan2(m21 − m12, m11 + m22) = ? &nbsp;(turn θ to find it, or Snap)"
        )
        self.readout.value = (
            "<div style='line-height:1.6'>"
            f"R(θ)ᵀM = {matrix_html(A, HIGHLIGHT)} &nbsp; trace = {fmt(f.trace, 3)}<br>"
            f"r(θ) = {highlighted(fmt(A[0, 1], 3), HIGHLIGHT[0, 1])} − "
            f"{highlighted(fmt(A[1, 0], 3), HIGHLIGHT[1, 0])} = "
            f"<b class='p2-residual'>{fmt(f.residual, 3)}</b> &nbsp; "
            f"<b {ink(color, 'p2-verdict')}>{text}</b><br>"
            f"{answer}</div>"
        )
        if f.degenerate:
            self.note.value = (
                "<b>Degenerate knob.</b> Here m11 + m22 = 0 and m21 − m12 = 0, so "
                "R(θ)ᵀM is symmetric for <i>every</i> θ: the residual is 0 all the way "
                "round. atan2(0, 0) = 0 gives the convention θ* = 0, R = I."
            )
        elif f.verdict == "half-turn":
            self.note.value = (
                "<b>The other zero.</b> R(θ)ᵀM is symmetric here, but its trace is "
                "negative: it is −S, a stretch combined with a half turn. The polar "
                "factor is half a turn away, at θ* (trace ≥ 0)."
            )
        else:
            self.note.value = ""


def knob_words(frame: Frame[KnobState, KnobNumbers, KnobFit]) -> str:
    """What a knob frame shows, in words (the explorer's and the slide's
    :meth:`~polar2d.apps.base.App.describe`): M, θ, R(θ)ᵀM, r(θ), the verdict, and θ*
    unless it is hidden."""
    s, f = frame.state, frame.numbers
    text, _ = verdict_text(f)
    verdict = text.replace("\n", " ")
    (x, y) = f.v
    if s.show_answer:
        star = (
            f"θ* = atan2(m21 − m12, m11 + m22) = atan2({fmt(y)}, {fmt(x)}) = "
            f"{np.degrees(f.theta_star):.1f}°; the other zero is θ* ± 180°."
        )
    else:
        star = "θ* is hidden until Snap."
    curve = (" The residual curve over a full turn is shown." if s.show_curve
             else " The residual curve is hidden: only the dot at the current θ.")  # fmt: skip
    return (
        f"M = {matrix_words(s.M, 2)}, θ = {np.degrees(s.theta):.1f}°. "
        f"R(θ)ᵀM = {matrix_words(f.A)}, trace {fmt(f.trace, 3)}; "
        f"r(θ) = {fmt(f.residual, 3)}: {verdict}. {star}{curve}"
    )


def knob_explorer(M: npt.ArrayLike | None = None, show_answer: bool = True) -> KnobExplorer:
    """The knob explorer: a theta slider, live ``R(theta)^T M``, residual and snap.

    Returns a :class:`KnobExplorer`, an ``ipywidgets.VBox``: display it last in a cell.

    Parameters
    ----------
    M : array_like, shape (2, 2), optional
        Start matrix (default the "rotation + stretch" preset).
    show_answer : bool
        Show ``theta*`` (its value and marks) and the residual curve. ``False`` for an
        exercise: the student turns theta to find the zeros, with only the dot of the
        current theta on the residual panel; Snap reveals theta* and the curve, the
        box ``curve`` the curve alone.

    Examples
    --------
    >>> app = knob_explorer([[0.0, -2.0], [2.0, 0.0]])
    >>> app.snap.click()
    >>> app.theta.value
    90.0
    >>> abs(app.model.residual) < 1e-12, app.model.verdict
    (True, 'polar')
    >>> quiz = knob_explorer(show_answer=False)
    >>> quiz.model.show_curve, quiz.curve.value
    (False, False)
    >>> quiz.snap.click()
    >>> quiz.model.show_curve, quiz.curve.value, quiz.model.show_answer
    (True, True, True)
    """
    return KnobExplorer(M, show_answer=show_answer)

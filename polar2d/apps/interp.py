"""The interpolation explorer: naive lerp against polar interpolation.

Controls: both ends (typed or a preset; the end M1 also by dragging the tips of its
column arrows in the polar panel), t with Play (25 frames per second, a short hold
at each end), ghost frames, the areas' box (an exercise starts with the areas hidden:
``interp_explorer(..., show_area=False)``), and keys while the pointer is over the app:
Space plays or pauses, Left/Right step t by 0.05, R resets. The picture shows the
polar angle theta_t and the blended stretch S_t at the current t, and says when the
naive blend collapses the F.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from dataclasses import replace

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..controls import ink
from ..presets import PRESETS
from ..scene.common import ShapeLike, fmt
from ..scene.interp import InterpFit, InterpNumbers, InterpScene, InterpState
from ..scene.model import Frame
from ..scene.shown import READOUT, Declared, Shown
from ..style import NOTEBOOK, ROLE
from .base import App, matrix_words
from .checks import EXTREMES, FINE_STRETCH, Step
from .inputs import MatrixInput, singular_message

__all__ = ["InterpExplorer", "interp_explorer", "interp_words"]

COLLAPSED = {
    "point": "the naive blend collapsed the F to a point",
    "line": "the naive blend collapsed the F onto a line",
}


class InterpExplorer(App):
    """Naive lerp against polar interpolation (see :func:`interp_explorer`).

    Attributes
    ----------
    start, end : MatrixInput
        ``M0`` and ``M1``; singular ends are refused with a message.
    t : ipywidgets.FloatSlider
        0 to 1 (class ``p2-t``).
    play : ipywidgets.Play
        Runs t from 0 to 1 (class ``p2-play``); ``player`` holds it.
    ghosts : ipywidgets.Checkbox
        Ghost frames at t = 0.25, 0.5, 0.75 (class ``p2-ghosts``).
    area : ipywidgets.Checkbox
        Shows the area of both blends (the curves against t, their dots and numbers;
        class ``p2-show-area``). Unticked, the numbers read "?".
    readout : ipywidgets.HTML
        det of both ends and of both blends at t (spans of class ``p2-det-lerp`` and
        ``p2-det-polar``), theta_t and S_t (class ``p2-readout``).
    model : polar2d.scene.interp.InterpScene
        The naive and the polar blend at t (with the det-over-t and stretch panels),
        painted live on ``live.widget`` (class ``p2-interp-figure``).
    """

    model: InterpScene
    name = "interp"
    title = "Interpolation explorer"
    lessons = (1, 3, 5)

    def _build(
        self,
        M0: npt.ArrayLike | None = None,
        M1: npt.ArrayLike | None = None,
        t: float = 0.0,
        shape: ShapeLike | None = None,
        show_area: bool = True,
    ) -> None:
        M0 = np.eye(2) if M0 is None else M0
        M1 = PRESETS["rotation 90°"] if M1 is None else M1
        self.start = MatrixInput(M0, "M0", validate=functools.partial(singular_message, name="M0"))
        self.end = MatrixInput(M1, "M1", validate=functools.partial(singular_message, name="M1"))
        self._make_t_controls(t, "24em")
        self.area = self._make_box("area against t", "p2-show-area", show_area)
        self._make_readout()
        self.model = InterpScene(
            self.start.value,
            self.end.value,
            t,
            NOTEBOOK,
            shape=shape,
            show_lerp=bool(show_area),
            show_polar=bool(show_area),
        )

    def _keys(self) -> tuple[dict[str, Callable[[], object]], str]:
        return {**self._t_keys(), "r": self.reset}, (
            "keys (pointer over the app): Space play/pause · ←/→ t ∓0.05 · R reset · "
            "drag the tips of M1e₁, M1e₂ to change M1"
        )

    def _wire(self) -> None:
        self._wire_t()
        self.on_change(self.area, lambda on: self.apply(show_lerp=on, show_polar=on))
        self.on_matrix(self.start, "M0")
        self.on_matrix(self.end, "M1")
        self._drag_input("p_polar", self.end)

    def _layout(self) -> list[W.Widget]:
        return [
            W.HBox([self.start, self.end], layout=W.Layout(grid_gap="28px")),
            self._t_row(self.ghosts, self.area, gap="14px"),
            self.readout,
            self.message,
            self.picture,
            self.hotkey_widget,
        ]

    # -- what the checks of every app read (polar2d.apps.checks)
    def readouts(self) -> list[Declared]:
        s, n = self.model.frame.state, self.model.frame.numbers
        out = [Shown(READOUT, "det M0 = NUM, det M1 = NUM", [n.det_M0, n.det_M1])]
        if s.show_lerp:
            areas = [n.det_lerp, n.det_polar]
            out.append(Shown(READOUT, "lerp det = NUM , polar det = NUM", areas))
        parts = [np.degrees(n.theta_t), *n.S_t.ravel()]
        out.append(Shown(READOUT, "θₜ = NUM°, Sₜ = [[NUM, NUM], [NUM, NUM]]", parts))
        return out + self.model.shown()

    def extremes(self) -> Iterator[Step]:
        # no fixed-size reference in this picture: never a note of one drawn rescaled
        return (replace(step, notes=None) for step in self._extreme_steps())

    def _extreme_steps(self) -> Iterator[Step]:
        end = self.end.entries
        yield Step("1000: M1.m11 = 1000", lambda: setattr(end[0], "value", "1000"))
        yield Step("1000: M1.m22 = 1000", lambda: setattr(end[3], "value", "1000"))
        yield from self.t_steps("1000")
        for name, M in EXTREMES.items():
            yield Step(f"{name}: M1", functools.partial(self.end.set_value, M), says=None)
            yield from self.t_steps(name)
        yield from self.typed("M0 1e-6 I", self.start, EXTREMES["1e-6 I"])
        yield Step("M0 1e-6 I: M1 ±1e6", lambda: self.end.set_value(EXTREMES["±1e6"]))
        yield from self.t_steps("M0 1e-6 I")
        yield Step("identity", lambda: self.start.set_value(np.eye(2)))
        yield Step("fine stretch: M1", lambda: self.end.set_value(FINE_STRETCH), says=None)
        yield from self.t_steps("fine stretch")
        yield from self.too_large(self.end)
        yield from self.drag_series(
            lambda: setattr(self.end.preset, "value", "rotation 90°"),
            lambda: self.end.set_value(5e5 * np.eye(2)),
            lambda: self.model.p_polar,
            lambda: self.model.frame.state.M1,
        )

    def layout_states(self) -> Iterator[str]:
        yield "as built"
        for preset, M in PRESETS.items():
            if self.end.set_value(M):
                for t in (0.0, 0.5, 1.0):
                    self.t.value = t
                    yield f"{preset}, t = {t}"

    def _describe(self) -> str:
        return interp_words(self.model.frame)

    def _refresh(self) -> None:
        s, f = self.model.frame.state, self.model.frame.numbers
        S = f.S_t
        if self.area.value != s.show_lerp:  # a reset or a rollback moved it
            self.quietly(self.area, s.show_lerp)
        lerp_det = fmt(f.det_lerp, 3) if s.show_lerp else "?"
        polar_det = fmt(f.det_polar, 3) if s.show_polar else "?"
        self.readout.value = (
            "<div style='line-height:1.6'>"
            f"det M0 = {fmt(f.det_M0)}, det M1 = {fmt(f.det_M1)} &nbsp;|&nbsp; "
            f"at t = {s.t:.2f}: "
            f"<span {ink(ROLE['lerp'])}>lerp det = "
            f"<b class='p2-det-lerp'>{lerp_det}</b></span>, "
            f"<span {ink(ROLE['polar'])}>polar det = "
            f"<b class='p2-det-polar'>{polar_det}</b></span> &nbsp;|&nbsp; "
            f"θₜ = {np.degrees(f.theta_t):.1f}°, Sₜ = [[{fmt(S[0, 0])}, {fmt(S[0, 1])}], "
            f"[{fmt(S[1, 0])}, {fmt(S[1, 1])}]]"
            + (
                f" &nbsp; <b class='p2-collapsed'>{COLLAPSED[f.collapsed]}</b>"
                if f.collapsed
                else ""
            )
            + "</div>"
        )


def interp_words(frame: Frame[InterpState, InterpNumbers, InterpFit]) -> str:
    """What an interpolation frame shows, in words (the explorer's and the slides'
    :meth:`~polar2d.apps.base.App.describe`): both ends, the areas at t unless they are
    hidden, θₜ and Sₜ, and a collapse."""
    s, f = frame.state, frame.numbers
    lerp = f"lerp det = {fmt(f.det_lerp, 3)}" if s.show_lerp else "lerp det = ? (hidden)"
    polar = f"polar det = {fmt(f.det_polar, 3)}" if s.show_polar else "polar det = ? (hidden)"
    collapsed = f" {COLLAPSED[f.collapsed].capitalize()}." if f.collapsed else ""
    return (
        f"M0 = {matrix_words(s.M0, 2)} (det {fmt(f.det_M0)}), "
        f"M1 = {matrix_words(s.M1, 2)} (det {fmt(f.det_M1)}); at t = {s.t:.2f}: {lerp}, "
        f"{polar}; θₜ = {np.degrees(f.theta_t):.1f}°, Sₜ = {matrix_words(f.S_t, 2)}."
        f"{collapsed}"
    )


def interp_explorer(
    M0: npt.ArrayLike | None = None, M1: npt.ArrayLike | None = None, show_area: bool = True
) -> InterpExplorer:
    """The interpolation explorer: t slider, Play, ghosts, both ends editable.

    Returns a :class:`InterpExplorer`, an ``ipywidgets.VBox``: display it last in a cell.

    Parameters
    ----------
    M0, M1 : array_like, shape (2, 2), optional
        The ends (default the identity and a quarter turn).
    show_area : bool
        Show the area of both blends from the start. ``False`` for a lesson whose
        question asks for an area: the box ``area`` shows them when the student is
        ready.

    Examples
    --------
    >>> app = interp_explorer()
    >>> app.t.value = 0.5
    >>> round(app.model.det_lerp, 3), round(app.model.det_polar, 3)
    (0.5, 1.0)
    >>> app.end.entries[0].value = "0"; app.end.entries[1].value = "0"
    >>> app.end.message.value[:24]
    'M1 is singular (det = 0)'
    >>> quiz = interp_explorer(show_area=False)
    >>> "lerp det = <b class='p2-det-lerp'>?</b>" in quiz.readout.value
    True
    >>> quiz.area.value = True
    >>> round(quiz.model.det_lerp, 3), quiz.model.show_lerp
    (1.0, True)
    """
    return InterpExplorer(M0, M1, show_area=show_area)

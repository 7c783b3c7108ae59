"""Where the polar factors jump: slide a keyframe across a place where they are not unique.

Two families of keyframes, each with one slider:

- near the degenerate knob, ``M = [[m11, 0], [0, -1]]``: the knob vector
  ``[m11 - 1, 0]`` passes through 0 at ``m11 = 1``, and ``theta*`` jumps from 180 to
  0 degrees; a polar interpolation from R(90 degrees) then turns the other way;
- near det M = 0, ``M = [[1, 0], [0, m22]]``: the rotation form stays put
  (``theta* = 0``), but the reflection form's Q jumps from a mirror to the identity
  as ``m22`` crosses 0.

The picture is the knob's, always at ``theta*``; the readout gives ``theta*``, R, S,
the reflection form Q, P and the halfway angle of a polar interpolation from
R(90 degrees). Read it with ``polar2d.apps.jump??``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import ipywidgets as W
import numpy as np

from ..controls import matrix_html
from ..scene.jump import JumpScene
from ..scene.shown import READOUT, Declared, Shown, entries
from ..style import NOTEBOOK
from .base import App, matrix_words
from .checks import Step, setting, to_end

__all__ = ["KnobJumpExplorer", "knob_jump_explorer", "FAMILIES"]

#: name -> (slider label, slider range, matrix of the slider value)
FAMILIES: dict[str, tuple[str, tuple[float, float], Callable[[float], np.ndarray]]] = {
    "near the degenerate knob: [[m11, 0], [0, −1]]": (
        "m11",
        (0.9, 1.1),
        lambda x: np.array([[x, 0.0], [0.0, -1.0]]),
    ),
    "near det M = 0: [[1, 0], [0, m22]]": (
        "m22",
        (-0.1, 0.1),
        lambda x: np.array([[1.0, 0.0], [0.0, x]]),
    ),
}


class KnobJumpExplorer(App):
    """Slide one entry of a keyframe across a jump of its polar factors.

    Attributes
    ----------
    family : ipywidgets.Dropdown
        Which entry moves (class ``p2-family``).
    entry : ipywidgets.FloatSlider
        Its value (class ``p2-entry-slider``).
    readout : ipywidgets.HTML
        theta*, R, S, Q, P and the halfway angle (class ``p2-readout``; theta* in a span
        of class ``p2-theta-star``).
    model : polar2d.scene.jump.JumpScene
        The knob of M at theta* (canvas class ``p2-jump-figure``).
    """

    model: JumpScene
    name = "jump"
    title = "Jump explorer"
    factory = "knob_jump_explorer"
    press = (".p2-entry-slider .noUi-handle", ("ArrowRight", "ArrowLeft"))
    sweep_what = "the entry across its range"

    def _build(self, family: str | None = None, value: float | None = None) -> None:
        family = family or next(iter(FAMILIES))
        if family not in FAMILIES:
            raise ValueError(f"family must be one of {list(FAMILIES)}, got {family!r}")
        self.family = W.Dropdown(
            options=list(FAMILIES), value=family, layout=W.Layout(width="24em")
        )
        self.family.add_class("p2-family")
        label, (lo, hi), _ = FAMILIES[family]
        self.entry = W.FloatSlider(
            value=_middle(lo, hi) if value is None else value,
            min=lo,
            max=hi,
            step=0.001,
            description=label,
            readout_format=".3f",
            continuous_update=True,
            layout=W.Layout(width="30em"),
        )
        self.entry.add_class("p2-entry-slider")
        self._make_readout()
        self.model = JumpScene(self.M, NOTEBOOK)

    def _wire(self) -> None:
        self.on_change(self.entry, lambda _v: self.apply(M=self.M))
        self.on_change(self.family, self._on_family)
        # going back puts the slider's range and label back too, after the family
        self._track(self.entry, self._entry, self._set_entry)

    def _layout(self) -> list[W.Widget]:
        return [
            W.HBox([self.family, self.entry], layout=W.Layout(align_items="center")),
            self.readout,
            self.message,
            self.picture,
            self.hotkey_widget,
        ]

    def summary(self) -> str:
        return f"{self.entry.description} = {self.entry.value:.3f}"

    # -- what the checks of every app read (polar2d.apps.checks)
    def readouts(self) -> list[Declared]:
        f = self.model.frame.numbers
        star = np.degrees(f.theta_star)
        out = [Shown(READOUT, f"θ* = NUM° R = {entries(4)} S = {entries(4)}",
                     [star, *f.R.ravel(), *f.S.ravel()])]  # fmt: skip
        if f.q_unique:
            out.append(Shown(READOUT, f"Q = {entries(4)} (det NUM) P = {entries(4)}",
                             [*f.Q.ravel(), f.det_q, *f.P.ravel()]))  # fmt: skip
        out.append(Shown(READOUT, "polar interpolation: NUM°", [f.halfway]))
        return out + self.model.shown()

    def extremes(self) -> Iterator[Step]:
        for family in self.family.options:  # the slider within its range: nothing refused
            name = family.split(":")[0]
            yield Step(name, setting(self.family, family), None, None)
            for end in ("min", "max"):
                yield Step(
                    f"{name}: entry at its {end}",
                    to_end(self.entry, end),
                    None,
                    None,
                )

    def layout_states(self) -> Iterator[str]:
        yield "as built"
        for family, (_, (lo, hi), _) in FAMILIES.items():
            self.family.value = family
            for x in (lo, 0.5 * (lo + hi), hi):
                self.entry.value = x
                yield f"{family}: {x}"

    def _names(self) -> list[tuple[str, str]]:
        return [(".p2-family select", "family of keyframes")]

    def _describe(self) -> str:
        s, f = self.model.frame.state, self.model.frame.numbers
        q = (
            f"Q = {matrix_words(f.Q)} (det {f.det_q:+.0f}), P = {matrix_words(f.P)}"
            if f.q_unique
            else "Q is not unique (det M = 0)"
        )
        return (
            f"{self.family.value.split(':')[0]}: M = {matrix_words(s.M, 3)}, "
            f"θ* = {np.degrees(f.theta_star):.1f}°, R = {matrix_words(f.R)}, "
            f"S = {matrix_words(f.S)}; reflection form: {q}; halfway from R(90°) by polar "
            f"interpolation: {f.halfway:.1f}°."
        )

    @property
    def M(self) -> np.ndarray:
        """The keyframe the slider makes."""
        return FAMILIES[self.family.value][2](float(self.entry.value))

    def halfway_angle(self) -> float:
        """Degrees of the polar interpolation from R(90 degrees) to M at t = 0.5."""
        return self.model.frame.numbers.halfway

    def sweep_frames(self, frames: int = 41) -> list[tuple[str, dict[str, Any]]]:
        """The page sweeps the family's entry over the slider's range, across the jump."""
        _, _, make = FAMILIES[self.family.value]
        n = int(frames) + (int(frames) % 2 == 0)
        values = np.linspace(self.entry.min, self.entry.max, n)
        return [(f"{self.entry.description} = {x:.3f}", {"M": make(x)}) for x in values]

    def _on_family(self, name: str) -> None:
        label, (lo, hi), _ = FAMILIES[name]
        self._set_entry((lo, hi, label, _middle(lo, hi)))
        self.apply(M=self.M)

    def _entry(self) -> tuple[float, float, str, float]:
        """The entry slider as the student sees it: its range, its label and its value."""
        e = self.entry
        return e.min, e.max, e.description, e.value

    def _set_entry(self, shown: tuple[float, float, str, float]) -> None:
        """Put the slider's range, label and value (from :meth:`_entry`) back, quietly."""
        lo, hi, label, value = shown
        self._quiet += 1
        try:
            with self.entry.hold_trait_notifications():
                # widen first, so that the value is never clamped to the other range
                self.entry.min, self.entry.max = min(lo, self.entry.min), max(hi, self.entry.max)
                self.entry.value = value
                self.entry.min, self.entry.max = lo, hi
            self.entry.description = label
        finally:
            self._quiet -= 1

    def _refresh(self) -> None:
        s, f = self.model.frame.state, self.model.frame.numbers
        q = (
            f"Q = {matrix_html(f.Q)} (det {f.det_q:+.0f}) &nbsp; P = {matrix_html(f.P)}"
            if f.q_unique
            else "Q is not unique here (det M = 0): any Q with Q P = M will do"
        )
        self.readout.value = (
            "<div style='line-height:1.7'>"
            f"M = {matrix_html(s.M)} &nbsp; θ* = <b class='p2-theta-star'>"
            f"{np.degrees(f.theta_star):.1f}°</b> &nbsp; R = {matrix_html(f.R)} &nbsp; "
            f"S = {matrix_html(f.S)}<br>"
            f"reflection form: {q}<br>"
            "halfway from R(90°) by polar interpolation: "
            f"<b class='p2-halfway'>{f.halfway:.1f}°</b></div>"
        )


def _middle(lo: float, hi: float) -> float:
    """Where the slider starts: just past the middle of its range, off the jump itself."""
    return 0.5 * (lo + hi) + 0.02 * (hi - lo)


def knob_jump_explorer(family: str | None = None, value: float | None = None) -> KnobJumpExplorer:
    """Slide an entry of a keyframe across a jump of its polar factors.

    Returns a :class:`KnobJumpExplorer`, an ``ipywidgets.VBox``: display it last in a cell.

    Examples
    --------
    >>> app = knob_jump_explorer(value=0.999)
    >>> round(float(np.degrees(app.model.theta_star)))
    180
    >>> app.entry.value = 1.001
    >>> round(float(np.degrees(app.model.theta_star))), round(app.halfway_angle())
    (0, 45)
    """
    return KnobJumpExplorer(family, value)

"""The deck for the hall: nine scenes of the apps on one canvas, driven by a clicker.

The scenes (:mod:`polar2d.scene.slides`) are the apps' own scene models on a
1920 x 1000 picture: the shrink, the knob, the normalised vector, polar interpolation,
T·R·S, det < 0, where the factors jump, 3D, skinning. Each asks its questions before
it shows the answer. The keys, with nothing focused in a Voila page (while the pointer is over
the deck in JupyterLab):

PageDown / PageUp the next / previous step (the answer), then the next / previous
scene · B blanks the screen · Home / End the first / last scene · 1, 2, 3 a preset of
the scene · Space plays t (or bends the elbow) · Left / Right move t (or turn theta, slide
the entry, bend the elbow by 5 degrees) ·
Up / Down turn theta (or the camera) · S snaps theta to theta* · R resets the scene.

Each scene keeps its state (t, theta, preset, step) when you leave it. A pair of your
own (``deck(M0=..., M1=...)``, or "custom…" in the preset menu) goes to every scene
that blends a 2x2 pair; the answers are written from the matrices on screen, so they
are your pair's. The canvas measures itself in the browser and paints one canvas pixel
per device pixel, crisp from 720p to 4K and at device scale 2. Only the first scene is
built before the first paint; the others when they are first shown, or painted ahead
once the browser has measured the canvas.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Callable, Iterator
from typing import Any

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..controls import Player, steady_slider, theta_slider
from ..entry import matrix_message
from ..knob import knob_angle
from ..scene.common import wrap_degrees
from ..scene.core import Panel
from ..scene.deck import CUSTOM, DECK_SIZE, DeckModel, Slide
from ..scene.slides import deck_slides
from .base import App
from .canvas_size import CanvasSize
from .checks import Step
from .lecture import LectureDemo, _text, matrix_refusal, parse_matrix

#: what the deck says after refusing a matrix
KEEPS = "The scenes keep the last good matrices."

__all__ = ["Deck", "deck", "CanvasSize"]

LEGEND = (
    "keys: PageDown/PageUp step · B blank · Home/End · 1–3 presets · Space play · "
    "←/→ t, θ, entry or φ · ↑/↓ θ or camera · S snap · R reset the scene"
)
_ASPECT = DECK_SIZE[0] / DECK_SIZE[1]
_CHROME = "5.4rem"  # the controls, the message and the legend under the canvas
_CSS = f"""
<style>
.p2-deck {{ width: 100%; }}
.p2-deck .p2-deck-figure {{
  display: block; margin: 0 auto; height: auto !important;
  width: min(100%, calc((100vh - {_CHROME}) * {_ASPECT:.5f})) !important;
}}
.p2-deck .p2-deck-chrome {{ font-size: 14px; }}
.p2-deck .p2-deck-chrome .widget-label, .p2-deck .p2-deck-chrome .widget-readout,
.p2-deck .p2-deck-chrome select, .p2-deck .p2-deck-chrome input,
.p2-deck .p2-deck-chrome button {{ font-size: 14px !important; }}
.p2-deck .p2-controls {{ flex-wrap: wrap; justify-content: center; }}
.p2-deck .p2-keys-legend {{ font-size: 13px; text-align: center; }}
.p2-deck .p2-message {{ min-height: 0 !important; text-align: center; }}
.p2-deck.p2-blank .p2-deck-chrome {{ visibility: hidden; }}
body:has(.p2-deck.p2-blank), body:has(.p2-deck.p2-blank) .jp-Notebook,
body:has(.p2-deck.p2-blank) .jp-Cell {{ background: #000 !important; }}
body.p2-voila {{ overflow: hidden; margin: 0; }}
body.p2-voila .jp-MarkdownCell, body.p2-voila .jp-OutputPrompt {{ display: none; }}
body.p2-voila .jp-Notebook, body.p2-voila .jp-Cell, body.p2-voila .jp-OutputArea-child,
body.p2-voila .jp-OutputArea-output, body.p2-voila .jp-Cell-outputWrapper,
body.p2-voila #rendered_cells, body.p2-voila main
{{ padding: 0 !important; margin: 0 !important; }}
</style>
"""


class Deck(App):
    """The lecture deck (see :func:`deck`).

    Attributes
    ----------
    model : polar2d.scene.deck.DeckModel
        ``model.slides`` the nine scenes (:class:`~polar2d.scene.deck.Slides`, each
        built when first asked for); ``model.slide`` the one shown.
    scene_menu, preset : ipywidgets.Dropdown
        The scene (class ``p2-scene``) and its preset (class ``p2-preset``).
    t, play, theta : the t slider and its Play, the theta slider (classes ``p2-t``,
        ``p2-play``, ``p2-theta``), shown on the scenes that have them.
    phi, phi_play : the elbow's bend in degrees and its Play (classes ``p2-phi``,
        ``p2-phi-play``), shown on the skinning scene.
    custom_m0, custom_m1 : ipywidgets.Text
        The pair of your own (classes ``p2-custom-m0``, ``p2-custom-m1``).
    view_size : CanvasSize
        The canvas's width in device pixels, measured in the browser.
    """

    model: DeckModel
    name = "deck"
    title = "Lecture deck"
    factory = "deck"
    lessons = (6,)
    css_class = "p2-deck"
    canvas_class = "p2-deck-figure"
    sweep_what = "the scene's own slider"

    def _build(
        self,
        M0: npt.ArrayLike | str | None = None,
        M1: npt.ArrayLike | str | None = None,
        keys: str = "auto",
    ) -> None:
        self.key_scope = keys  # "auto": page-wide in a Voila page, as the lecture slide
        if M1 is None and M0 is not None:
            raise ValueError("M0 needs an M1: give the pair, deck(M0=..., M1=...)")
        pair = None
        if M1 is not None:
            pair = (np.eye(2) if M0 is None else parse_matrix(_text(M0), "M0"),
                    parse_matrix(_text(M1), "M1"))  # fmt: skip
        self.model = DeckModel(deck_slides(*(pair or ())))  # only the first built now
        names = [(f"{k + 1} · {name}", k) for k, name in enumerate(self.model.slides.names)]
        self.scene_menu = W.Dropdown(options=names, value=0, layout=W.Layout(width="22em"))
        self.scene_menu.add_class("p2-scene")
        self.preset = W.Dropdown(layout=W.Layout(width="14em"))
        self.preset.add_class("p2-preset")
        self._make_t_controls(0.0, "18em", ghosts=False)
        self.theta = theta_slider(0.0, "20em")
        self.theta.description = "θ (°)"
        self.phi = steady_slider(180.0, 0.0, 180.0, 0.5, "φ (°)", ".1f", "p2-phi", "20em")
        self.phi_player = Player(self.phi, self._say, steps=90, span=(0.0, 180.0))
        self.phi_play = self.phi_player.widget
        self.phi_play.add_class("p2-phi-play")
        pair = pair or (np.eye(2), np.array([[0.0, -1.0], [1.0, 0.0]]))
        self.custom_m0 = W.Text(_text(pair[0]), description="M0 =", layout=W.Layout(width="14em"))
        self.custom_m1 = W.Text(_text(pair[1]), description="M1 =", layout=W.Layout(width="14em"))
        for box, cls in ((self.custom_m0, "p2-custom-m0"), (self.custom_m1, "p2-custom-m1")):
            box.continuous_update = False  # Enter, or leaving the box
            box.add_class(cls)
        self.apply_button = W.Button(description="Show", button_style="primary")
        self.apply_button.add_class("p2-custom-apply")
        self.custom = W.HBox(
            [self.custom_m0, self.custom_m1, self.apply_button],
            layout=W.Layout(display="none", justify_content="center", grid_gap="10px"),
        )
        self.custom.add_class("p2-custom")
        self.view_size = CanvasSize(selector=f"canvas.{self.canvas_class}")
        self._prefetched = False
        self._editing = False  # the entry row stays open after a pair it refused

    def _keys(self) -> tuple[dict[str, Callable[[], object]], str]:
        last = len(self.model.slides) - 1
        keymap: dict[str, Callable[[], object]] = {
            "PageDown": lambda: self.step(+1),
            "PageUp": lambda: self.step(-1),
            "b": self.toggle_blank,
            "Home": lambda: self.go(0),
            "End": lambda: self.go(last),
            "Space": self.play_pause,
            "ArrowRight": lambda: self.nudge(+1),
            "ArrowLeft": lambda: self.nudge(-1),
            "ArrowUp": lambda: self.lift(+1),
            "ArrowDown": lambda: self.lift(-1),
            "s": self.snap_to_atan2,
            "r": self.reset,
        }
        for k in range(1, 10):
            keymap[str(k)] = functools.partial(self.pick_preset, k - 1)
        return keymap, LEGEND

    def _wire(self) -> None:
        # apply refuses what the custom boxes refuse (a pair), and what no matrix input
        # of the apps would take (the other matrices of the scenes)
        self.refuse("pair", self._pair_refusal)
        for key in ("M", "M0", "M1", "A0", "A1"):
            self.refuse(key, functools.partial(self._matrix_refusal, key))
        self._wire_t()
        self._wire_theta()
        self.on_change(self.phi, lambda d: self.apply(phi=np.radians(d)))
        self.on_change(self.scene_menu, self.go)
        self.on_change(self.preset, self._on_preset)
        self.on_change(self.custom_m0, lambda _v: self.show_custom())
        self.on_change(self.custom_m1, lambda _v: self.show_custom())
        self.apply_button.on_click(self.guard(lambda _b: self.show_custom()))
        self.view_size.observe(self.guard(self._on_size), names="device_width")
        self.live.KEEP = 64  # every step and preset of every scene (about 40 pictures)

    def _layout(self) -> list[W.Widget]:
        controls = W.HBox(
            [
                self.scene_menu,
                self.preset,
                self.play,
                self.t,
                self.theta,
                self.phi_play,
                self.phi,
            ],  # fmt: skip
            layout=W.Layout(align_items="center", grid_gap="8px"),
        )
        controls.add_class("p2-controls")
        chrome = W.VBox([controls, self.custom, self.message, self.hotkey_widget])
        chrome.add_class("p2-deck-chrome")
        return [self.canvas, chrome, self.view_size]

    def _css(self) -> str:
        return _CSS

    def summary(self) -> str:
        s = self.model.slide
        what = f"scene {s.number}/{s.count} ({s.name}), step {s.step + 1}/{len(s.steps)}"
        state = s.model.state()
        if "t" in s.keys:
            what += f", t = {state['t']:.2f}"
        if "theta" in s.keys:
            what += f", θ = {np.degrees(state['theta']):.1f}°"
        if "bend" in s.keys:
            what += f", φ = {np.degrees(state['phi']):.1f}°"
        return what + (", blank" if self.model.blank else "")

    def _names(self) -> list[tuple[str, str]]:
        return [(".p2-scene select", "scene"), (".p2-preset select", "preset of the scene")]

    def _describe(self) -> str:
        """The scene, its step, its question or answer, and every word and number the
        slide shows (read off the slide's text, which its models wrote: nothing that is
        hidden is said)."""
        if self.model.blank:
            return f"The screen is blank ({self.summary()}); B shows the scene again."
        s = self.model.slide
        _, shown = s.steps[s.step]
        # the caption's line as the slide wrote it ("? ..." or "✓ ..."): read, not
        # written again (a question may compute its numbers, and a description does no maths)
        caption = s.scene.panels["deck_caption"]
        line = [t for it in [*caption.static, *caption.live] if (t := getattr(it, "text", ""))]
        said = f"{'Answer' if shown else 'Question'}: {line[-1][2:] if line else ''}"
        panels = [
            words for key, panel in s.scene.panels.items()
            if key != "deck_caption" and (words := slide_words(panel))
        ]  # fmt: skip
        return f"{self.summary()}. {said} On the slide: {' · '.join(panels)}."

    def _repr_mimebundle_(self, **kwargs: Any) -> tuple[dict[str, Any], dict[str, Any]]:
        """The widget and a line of text; beside them a PNG, except in a page that Voila
        serves: there the widget is what shows, and painting a PNG no one sees (a whole
        picture in matplotlib) would only hold back the deck's first paint."""
        if _served_by_voila():
            bundle: dict[str, Any] = W.VBox._repr_mimebundle_(self, **kwargs)
            bundle["text/plain"] = self.describe()
            return bundle, {}
        return super()._repr_mimebundle_(**kwargs)

    # -- what the checks of every app read (polar2d.apps.checks)
    full_window = True
    show_pair = LectureDemo.show_pair

    def moves(self) -> dict[str, Callable[[], object]]:
        return {"custom pair": lambda: setattr(self.custom_m1, "value", "0, -2; 2, 0")}

    def extremes(self) -> Iterator[Step]:
        pairs = {
            "limit": ("1, 0; 0, 1", "1e6, 0; 0, 1e6"),
            "1e-6 pair": ("1e-6, 0; 0, 1e-6", "0, -1e-6; 1e-6, 0"),
            "1e10": ("1, 0; 0, 1", "1e10, 0; 0, 1e10"),
        }
        for name, (m0, m1) in pairs.items():
            says = ("M1 has an entry of 1e+10, larger than 1e+06",) if name == "1e10" else None
            yield Step(f"{name}: custom", functools.partial(self.show_pair, m0, m1), says=says)
            for k in range(12):  # through the steps of the first scenes, with the pair
                yield Step(f"{name}: PageDown {k + 1}",
                           lambda: self.hotkey_widget.press("PageDown"))  # fmt: skip
            yield Step(f"{name}: Home", lambda: self.hotkey_widget.press("Home"))

    # -- the picture: the scene shown now
    def repaint(self) -> None:
        self.live.scene = self.model.scene
        super().repaint()

    def _on_size(self, change: dict[str, Any]) -> None:
        """The browser measured the canvas: paint one canvas pixel per device pixel, then
        paint ahead the picture behind every step and preset of every scene."""
        k = min(max(change["new"] / DECK_SIZE[0], 0.25), 2.5)
        if self.live.set_resolution(k) or not self._prefetched:
            self._prefetched = self.live.prefetch(self._pictures())

    def _pictures(self) -> Iterator[Callable[[], object]]:
        """Jobs for :meth:`LiveCanvas.prefetch`, made as it asks for them: each scene at
        each of its steps and presets, from the scene shown on; each puts its scene back
        as it was. A scene not built yet is built by its first job, in a turn of its own."""
        slides = self.model.slides
        n, here = len(slides), self.model.index
        order = [(here + k) % n for k in range(n)]
        # first each scene as it is now, decoded (a switch to it copies pixels) ...
        for k in order:
            yield functools.partial(self.live.keep, slides[k].scene, decoded=True)
        yield functools.partial(self.live.keep, self.model.black, decoded=True)
        # ... then each at every step and preset (a PNG, decoded when it is shown)
        for k in order:
            slide = slides[k]
            moves: list[dict[str, Any]] = [{"step": j} for j in range(len(slide.steps))]
            moves += [{"preset": p} for p in slide.presets]
            yield from (functools.partial(self._keep_picture, slide, m) for m in moves)

    def _keep_picture(self, slide: Slide, change: dict[str, Any]) -> None:
        before = slide.frame
        try:
            slide.update(**change)
            self.live.keep(slide.scene)
        finally:
            slide.commit(before)  # the frame shown before: assignments, no maths

    def _refresh(self) -> None:
        s, state = self.model.slide, self.model.slide.model.state()
        self._quiet += 1
        try:
            self.scene_menu.value = self.model.index
            options = list(s.presets) + ([CUSTOM] if s.pair and CUSTOM not in s.presets else [])
            if list(self.preset.options) != options:
                self.preset.options = options
            self.preset.value = s.preset
            if "t" in state:
                self.t.value = state["t"]
            if "theta" in state and _echoes(self.theta, state["theta"]):
                self.theta.value = wrap_degrees(np.degrees(state["theta"]))
            if "bend" in s.keys and _echoes(self.phi, state["phi"]):
                self.phi.value = float(np.degrees(state["phi"]))
        finally:
            self._quiet -= 1
        bend = "bend" in s.keys
        for widget, on in ((self.t, "t" in s.keys), (self.play, "t" in s.keys),
                           (self.theta, "theta" in s.keys), (self.phi, bend),
                           (self.phi_play, bend)):  # fmt: skip
            widget.layout.display = None if on else "none"
        editing = self.preset.value == CUSTOM or (self._editing and s.pair)
        self.custom.layout.display = "flex" if editing else "none"
        (self.add_class if self.model.blank else self.remove_class)("p2-blank")

    # -- the clicker
    def step(self, direction: int) -> None:  # type: ignore[override]  # a step of the deck, not of t
        """PageDown (+1) / PageUp (-1): the next step of the scene, then the next scene."""
        where = self.model.next_step(direction)
        if where is None:
            self._say("This is the last scene." if direction > 0 else "This is the first scene.")
            return
        index, step = where
        if index != self.model.index:
            self._stop()
        self.apply(scene=index, step=step, blank=False)

    def _stop(self) -> None:
        """Stop both Plays (t's and the bend's): the scene shown changes, or resets."""
        self.play.playing = False
        self.phi_play.playing = False

    def go(self, index: int) -> None:
        """Show scene ``index`` (0-based) as it was left."""
        if index != self.model.index:
            self._stop()
        self.apply(scene=int(index), blank=False)

    def toggle_blank(self) -> None:
        """B: a black screen, and back."""
        self.apply(blank=not self.model.blank)

    def pick_preset(self, k: int) -> None:
        """A number key: preset ``k`` (0-based) of the scene shown."""
        names = list(self.model.slide.presets)
        if k < len(names) and self.apply(preset=names[k]):
            self._editing = False  # a preset picked: the entry row closes
            self._refresh()

    def play_pause(self) -> None:
        """Space: play or pause t, or the bend of the elbow."""
        keys = self.model.slide.keys
        if "t" in keys:
            self.player.toggle()
        elif "bend" in keys:
            self.phi_player.toggle()

    def nudge(self, direction: int) -> None:
        """Left / Right: t by 0.05, theta by 5 degrees, the sliding entry by a step, or the
        elbow's bend by 5 degrees (0 to 180)."""
        s = self.model.slide
        state = s.model.state()
        if "t" in s.keys:
            self.apply(t=float(np.clip(round(state["t"] + 0.05 * direction, 6), 0.0, 1.0)))
        elif "theta" in s.keys:
            self.turn(5.0 * direction)
        elif "entry" in s.keys:
            self.apply(x=round(state["x"] + s.entry_step * direction, 9))
        elif "bend" in s.keys:
            bend = np.clip(round(np.degrees(state["phi"]) + 5.0 * direction, 6), 0.0, 180.0)
            self.apply(phi=np.radians(float(bend)))

    def lift(self, direction: int) -> None:
        """Up / Down: theta by 5 degrees, or the camera by 15 degrees about the vertical."""
        s = self.model.slide
        if "theta" in s.keys:
            self.turn(5.0 * direction)
        elif "orbit" in s.keys:
            self.apply(azimuth=s.model.state()["azimuth"] + 15.0 * direction)

    def turn(self, degrees: float) -> None:
        theta = np.degrees(self.model.slide.model.state()["theta"]) + degrees
        self.apply(theta=np.radians(wrap_degrees(theta)))

    def snap_to_atan2(self) -> None:
        """S: theta to theta* = atan2(m21 - m12, m11 + m22) (the knob scenes)."""
        s = self.model.slide
        if "theta" in s.keys:
            self.apply(theta=float(knob_angle(s.model.state()["M"])))

    def reset(self) -> None:
        """R: the scene shown back to how it started (the deck stays on it)."""
        self._stop()
        self.apply(scene=self.model.index, blank=False, **self.model.slide.start)

    # -- what apply refuses
    @staticmethod
    def _pair_refusal(pair: tuple[npt.ArrayLike, npt.ArrayLike]) -> str | None:
        for name, M in zip(("M0", "M1"), pair, strict=True):
            msg = matrix_refusal(M, name)
            if msg:
                return f"{msg} {KEEPS}"
        return None

    def _matrix_refusal(self, key: str, M: npt.ArrayLike) -> str | None:
        """The scene shown: a pair of its own as the custom boxes take it, the 3D key
        frames as 3x3 maps of space, the TRS keyframes as 3x3 affine, a knob's M 2x2."""
        s = self.model.slide
        if s.pair and key in ("M0", "M1"):
            msg = matrix_refusal(M, key)
        elif key in ("M0", "M1"):
            msg = matrix_message(M, key, [(3, 3)], affine=False)
        elif key in ("A0", "A1"):
            msg = matrix_message(M, key, [(3, 3)])
        else:
            msg = matrix_message(M, key, [(2, 2)])
        return None if msg is None else f"{msg} {KEEPS}"

    # -- a pair of your own
    def show_custom(self) -> bool:
        """Carry the typed M0, M1 to every scene that blends a 2x2 pair.

        Text that is no pair leaves every scene, the menu and the picture as they were
        (the entry row stays open to correct it) and says why.
        """
        try:
            pair = (parse_matrix(self.custom_m0.value, "M0"),
                    parse_matrix(self.custom_m1.value, "M1"))  # fmt: skip
        except ValueError as err:
            self._editing = True
            self._refresh()  # the menu back to the preset the picture shows
            self._say(f"{err} {KEEPS}")
            return False
        if not self.apply(pair=pair):
            self._editing = True
            self._refresh()
            return False
        self._editing = False
        if not self.model.slide.pair:
            scenes = ", ".join(str(k + 1) for k in self.model.slides.pairs)
            self._say(f"Your pair is shown in scenes {scenes}.")
        return True

    def _on_preset(self, name: str | None) -> None:
        if name == CUSTOM:
            self.show_custom()
        elif name is not None and self.apply(preset=name):
            self._editing = False
            self._refresh()

    # -- the page of the scene shown
    def sweep_frames(self, frames: int = 41) -> list[tuple[str, dict[str, Any]]]:
        """The scene's own sweep: t from 0 to 1, theta over a full turn, the entry, the
        elbow's bend from 0 to 180 degrees."""
        key, lo, hi = self.model.slide.sweep
        n = int(frames) + (int(frames) % 2 == 0)
        label = {"t": "t = {:.2f}", "x": "entry = {:.3f}"}
        angle = {"theta": "θ", "phi": "φ"}
        out = []
        for v in np.linspace(lo, hi, n):
            if key in angle:
                text = f"{angle[key]} = {np.degrees(v):.1f}°"
            else:
                text = label[key].format(v)
            out.append((text, {key: float(v)}))
        return out


#: marks of a legend's sample (a filled square, a dashed line ...): the words say it
_MARKS = ("■", "□", "●", "◆", "◇", "◠", "- -", "—")


def slide_words(panel: Panel) -> str:
    """The words a panel of a slide shows, in one line: its title, then its texts; the
    numbers between brackets (a matrix, row by row) read as ``[[a, b], [c, d]]``.

    >>> from polar2d.scene.core import Panel, Text
    >>> p = Panel((0, 0, 100, 100), title="knob")
    >>> p.live += [Text(0, 0, t, "black", 10) for t in ("M =", "[", "2", "-1", "]",
    ...            "[", "0.5", "1", "]", "■ M F")]
    >>> slide_words(p)
    'knob: M = [[2, -1], [0.5, 1]], M F'
    """
    parts: list[str] = []
    rows: list[str] = []
    row: list[str] | None = None
    for it in [*panel.static, *panel.live]:
        text = getattr(it, "text", None)
        if text is None:
            continue
        text = " ".join(text.split())
        if text == "[":
            row = []
        elif text == "]" and row is not None:
            rows.append("[" + ", ".join(row) + "]")
            row = None
        elif row is not None:
            row.append(text)
        else:
            if rows:  # the matrix before this text ends
                parts[-1] = f"{parts[-1]} [{', '.join(rows)}]" if parts else f"[{', '.join(rows)}]"
                rows = []
            for mark in _MARKS:
                text = text.removeprefix(mark).strip()
            if text:
                parts.append(text)
    if rows:
        parts[-1] = f"{parts[-1]} [{', '.join(rows)}]" if parts else f"[{', '.join(rows)}]"
    body = ""
    for part in parts:  # "halfway from R(90°):" runs on into its number
        body += part if not body else (" " if body.endswith((":", "=")) else ", ") + part
    if panel.title and body:
        return f"{panel.title}: {body}"
    return panel.title or body


def _echoes(slider: W.FloatSlider, radians: float) -> bool:
    """Whether a slider of degrees must be set to show ``radians`` (it shows another
    angle; not merely the same one, rounded)."""
    return bool(abs(np.radians(slider.value) - radians) > 1e-9)


def _served_by_voila() -> bool:
    """Whether this kernel runs a page for Voila (it names its kernel so)."""
    return "VOILA_KERNEL_ID" in os.environ


def deck(
    M0: npt.ArrayLike | str | None = None,
    M1: npt.ArrayLike | str | None = None,
    keys: str = "auto",
) -> Deck:
    """The lecture deck: nine scenes for the hall, driven by PageDown/PageUp.

    Returns a :class:`Deck`, an ``ipywidgets.VBox``: display it last in a cell.

    Parameters
    ----------
    M0, M1 : array_like or str, optional
        A pair of your own (``"a, b; c, d"`` or arrays), for the scenes that blend a
        2x2 pair (the shrink, polar interpolation); M0 defaults to the identity.
    keys : {"auto", "page", "app"}
        Where the keys listen: the whole page in Voila ("auto" finds out), or while
        the pointer is over the deck in JupyterLab.

    Examples
    --------
    >>> d = deck()
    >>> d.model.slide.name, d.model.slide.step
    ('The shrink', 0)
    >>> d.hotkey_widget.press("PageDown"); d.model.slide.model.show_lerp
    True
    >>> d.hotkey_widget.press("End"); d.model.slide.name
    'Skinning: the elbow under linear and dual blends'
    >>> deck(M1="0, -2; 2, 0").model.slide.preset
    'custom…'
    """
    return Deck(M0, M1, keys=keys)

"""The lecture demo: one slide that fills the projector, driven from the keyboard.

The slide (:class:`polar2d.scene.lecture.LectureScene`) is painted at 2560 x 1120
and scaled to the window: it never scrolls, from 1280 x 720 to 4K. Under it, one row
of controls (matrix menu with "custom…", Play, t, theta, Snap, Reset) and a line
that lists the keys:

Space play/pause · Left/Right t by 0.05 · Up/Down theta by 5 degrees · S snap ·
R reset · 1 to 7 presets (one key per preset).

In a Voila page the keys work anywhere with nothing focused; in JupyterLab while
the pointer is over the demo (Lab's own shortcuts then stay quiet). The menu's
"custom…" shows two entry lines for M0 and M1 (format ``a, b; c, d``).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..controls import theta_slider
from ..entry import matrix_message
from ..entry import parse_matrix as parse_entries
from ..presets import PRESETS
from ..scene.interp import InterpScene
from ..scene.knob import KnobScene
from ..scene.lecture import SLIDE_SIZE, LectureScene
from ..style import ROLE
from .base import App, MatrixDrag
from .checks import Step
from .inputs import singular_message
from .interp import interp_words
from .knob import knob_words

__all__ = ["LectureDemo", "lecture_demo", "parse_matrix"]

CUSTOM = "custom…"
LEGEND = (
    "keys: Space play/pause · ←/→ t ∓0.05 · ↑/↓ θ ∓5° · S snap · R reset · "
    f"1–{min(len(PRESETS), 9)} presets · drag Me₁, Me₂"
)
# the height that the controls and the legend take under the slide
_CHROME = "9.5rem"
_CSS = f"""
<style>
.p2-lecture {{ width: 100%; }}
.p2-lecture .p2-canvas {{
  display: block; margin: 0 auto; height: auto !important;
  width: min(100%, calc((100vh - {_CHROME}) * {SLIDE_SIZE[0] / SLIDE_SIZE[1]:.5f})) !important;
}}
.p2-lecture.p2-custom-open .p2-canvas {{
  width: min(100%, calc((100vh - {_CHROME} - 3rem) * {SLIDE_SIZE[0] / SLIDE_SIZE[1]:.5f}))
    !important;
}}
.p2-lecture .widget-label, .p2-lecture .widget-readout, .p2-lecture button,
.p2-lecture select, .p2-lecture input, .p2-lecture .widget-html-content
{{ font-size: clamp(15px, 1.05vw, 30px) !important; }}
.p2-lecture .p2-keys-legend {{ font-size: clamp(14px, 0.95vw, 28px); text-align: center; }}
.p2-lecture .widget-slider .noUi-base {{ background: {ROLE["ref"]}; height: 6px; }}
.p2-lecture .widget-slider .noUi-handle {{ border: 2px solid {ROLE["ink"]}; }}
.p2-lecture .p2-controls {{ flex-wrap: wrap; justify-content: center; }}
body.p2-voila {{ overflow: hidden; }}
body.p2-voila .jp-MarkdownCell {{ display: none; }}
</style>
"""


#: why the slide and the deck take 2x2 matrices only
TWO_BY_TWO = "the slide blends linear maps of the plane; the TRS explorer takes 3x3"


def matrix_refusal(M: npt.ArrayLike, name: str) -> str | None:
    """Why the slide (and the deck) refuse ``M`` as an end, or None: what its entry
    boxes refuse (:func:`polar2d.entry.matrix_message`, 2x2) and a singular end."""
    return matrix_message(M, name, [(2, 2)], why=TWO_BY_TWO) or singular_message(M, name)


#: what the slide (and the deck) says after refusing a matrix
KEEPS = "The slide keeps the last good matrices."


def end_refusal(name: str, keeps: str = KEEPS) -> Callable[[npt.ArrayLike], str | None]:
    """``check(M)`` for :meth:`App.refuse`: the line the custom boxes show for ``M``."""

    def check(M: npt.ArrayLike) -> str | None:
        msg = matrix_refusal(M, name)
        return None if msg is None else f"{msg} {keeps}"

    return check


def parse_matrix(text: str, name: str) -> np.ndarray:
    """``"a, b; c, d"`` (or ``[[a, b], [c, d]]``) to a 2x2 array, or a ValueError message.

    The grammar is the command line's (:func:`polar2d.entry.parse_matrix`); the slide
    takes 2x2 matrices that are not singular (:func:`matrix_refusal`).
    """
    M = parse_entries(text, name, [(2, 2)], why=TWO_BY_TWO)
    msg = matrix_refusal(M, name)
    if msg:
        raise ValueError(msg)
    return M


class LectureDemo(App):
    """One slide for a projector (see :func:`lecture_demo`).

    Attributes
    ----------
    preset : ipywidgets.Dropdown
        The end matrix M (class ``p2-preset``): the presets and "custom…".
    t, play, theta, snap, reset_button : the controls (classes ``p2-t``, ``p2-play``,
        ``p2-theta``, ``p2-snap``, ``p2-reset``)
    custom_m0, custom_m1 : ipywidgets.Text
        The custom matrices (classes ``p2-custom-m0``, ``p2-custom-m1``).
    model : polar2d.scene.lecture.LectureScene
        ``model.interp`` and ``model.knob`` hold the numbers the slide shows.
    """

    model: LectureScene
    name = "lecture"
    title = "Lecture slide"
    factory = "lecture_demo"
    css_class = "p2-lecture"
    sweep_what = "t from 0 to 1 (θ stays where it is)"

    def _build(
        self,
        preset: str = "rotation 180°",
        M0: npt.ArrayLike | str | None = None,
        M1: npt.ArrayLike | str | None = None,
        keys: str = "auto",
    ) -> None:
        self.key_scope = keys  # "auto": a Voila page has no Lab shell, so keys are page-wide
        start = np.eye(2) if M0 is None else parse_matrix(_text(M0), "M0")
        if M1 is not None:
            preset = CUSTOM
            end = parse_matrix(_text(M1), "M1")
        elif preset not in PRESETS:
            raise ValueError(f"preset must be one of {list(PRESETS)}, got {preset!r}")
        else:
            end = PRESETS[preset]
        self.preset = W.Dropdown(
            options=[*PRESETS, CUSTOM], value=preset, layout=W.Layout(width="13em")
        )
        self.preset.add_class("p2-preset")
        self._make_t_controls(0.0, "20em", repeat=True, ghosts=False)
        self.theta = theta_slider(0.0, "23em")
        self.theta.description = "θ (°)"
        self.snap = W.Button(description="Snap θ", button_style="primary")  # 4.5:1
        self.snap.add_class("p2-snap")
        self.reset_button = W.Button(description="Reset")
        self.reset_button.add_class("p2-reset")
        self.custom_m0 = W.Text(_text(start), description="M0 =", layout=W.Layout(width="16em"))
        self.custom_m1 = W.Text(_text(end), description="M1 =", layout=W.Layout(width="16em"))
        self.custom_m0.add_class("p2-custom-m0")
        self.custom_m1.add_class("p2-custom-m1")
        for box in (self.custom_m0, self.custom_m1):  # Enter or leaving the box
            box.continuous_update = False
        self.apply_button = W.Button(description="Show", button_style="primary")
        self.apply_button.add_class("p2-custom-apply")
        self.custom = W.HBox(
            [self.custom_m0, self.custom_m1, self.apply_button],
            layout=W.Layout(justify_content="center", grid_gap="12px"),
        )
        self.custom.add_class("p2-custom")
        self._show_custom_row(preset == CUSTOM)
        self.model = LectureScene(start, end, step=self.theta.step)

    def _keys(self) -> tuple[dict[str, Callable[[], object]], str]:
        keymap = {**self._t_keys(), **self._theta_keys(), "r": self.reset}
        for k, name in enumerate(list(PRESETS)[:9], start=1):
            keymap[str(k)] = functools.partial(setattr, self.preset, "value", name)
        return keymap, LEGEND

    def _wire(self) -> None:
        for key in ("M0", "M1"):  # apply refuses what the custom boxes refuse
            self.refuse(key, end_refusal(key))
        self.on_change(self.preset, self._on_preset)
        self._wire_t()
        self._wire_theta()
        self.on_change(self.custom_m0, lambda _v: self.show_custom())
        self.on_change(self.custom_m1, lambda _v: self.show_custom())
        self.snap.on_click(self.guard(lambda _b: self.snap_to_atan2()))
        self.reset_button.on_click(self.guard(lambda _b: self.reset()))
        self.apply_button.on_click(self.guard(lambda _b: self.show_custom()))
        self.drag = MatrixDrag(
            self.live,
            self.model.knob.handle_at,
            lambda: self.model.knob.p_shape,
            lambda: self.M,
            self.guard(self._dragged),
            scenes=[self.model.knob, self.model.interp],
            released=self.guard(self._released),
        )

    def _layout(self) -> list[W.Widget]:
        controls = W.HBox(
            [self.preset, self.play, self.t, self.theta, self.snap, self.reset_button],
            layout=W.Layout(align_items="center", grid_gap="10px"),
        )
        controls.add_class("p2-controls")
        return [self.canvas, controls, self.custom, self.message, self.hotkey_widget]

    def _css(self) -> str:
        return _CSS

    def summary(self) -> str:
        t, theta = self.model.interp.frame.state.t, self.model.knob.frame.state.theta
        return f"t = {t:.2f}, θ = {np.degrees(theta):.1f}°"

    # -- what the checks of every app read (polar2d.apps.checks)
    full_window = True

    def moves(self) -> dict[str, Callable[[], object]]:
        return {"custom M1": lambda: setattr(self.custom_m1, "value", "0, -2; 2, 0")}

    def extremes(self) -> Iterator[Step]:
        pairs = {
            "limit": ("1, 0; 0, 1", "1e6, 0; 0, 1e6"),
            "±1e6": ("1, 0; 0, 1", "1e6, -1e6; 1e6, 1e6"),
            "1e-6 pair": ("1e-6, 0; 0, 1e-6", "0, -1e-6; 1e-6, 0"),
            "mixed pair": ("1e-6, 0; 0, 1e-6", "1e6, 1e-6; -1e-6, 0.1"),
            "fine stretch": ("1, 0; 0, 1", "1000, 0; 0, 0.001"),
            "1e10": ("1, 0; 0, 1", "1e10, 0; 0, 1e10"),
        }
        notes = {"limit": ("F, R(θ)F drawn ×1e6 to be seen",),
                 "1e-6 pair": ("F, R(θ)F drawn ×1e-6 to fit",)}  # fmt: skip
        for name, (m0, m1) in pairs.items():
            taken = None if name in ("limit", "±1e6", "1e-6 pair", "fine stretch") else ()
            says = ("M1 has an entry of 1e+10, larger than 1e+06",) if name == "1e10" else taken
            yield Step(f"{name}: custom", functools.partial(self.show_pair, m0, m1),
                       notes=notes.get(name, ()), says=says)  # fmt: skip
            yield from self.t_steps(name)
            yield Step(f"{name}: theta + 5", lambda: self.hotkey_widget.press("ArrowUp"))
            yield Step(f"{name}: snap", lambda: self.hotkey_widget.press("s"))
        yield from self.drag_series(
            lambda: self.hotkey_widget.press("3"),
            lambda: self.show_pair("1, 0; 0, 1", "5e5, 0; 0, 5e5"),
            lambda: self.model.knob.p_shape,
            lambda: self.M,
        )

    def show_pair(self, m0: str, m1: str) -> None:
        """What a lecturer does: types M0, then M1 and Enter (the slide shows the pair)."""
        self.quietly(self.custom_m0, m0)
        self.custom_m1.value = m1

    def _names(self) -> list[tuple[str, str]]:
        return [(".p2-preset select", "the end matrix M1: a preset, or custom")]

    def _describe(self) -> str:
        m = self.model
        return (
            f"{self.summary()}. Interpolation: {interp_words(m.interp.frame)} "
            f"The knob of M1: {knob_words(m.knob.frame)}"
        )

    # -- state
    @property
    def M(self) -> np.ndarray:
        """The end matrix M1 (the knob's matrix)."""
        return self.model.interp.frame.state.M1.copy()

    @property
    def M0(self) -> np.ndarray:
        """The start matrix M0."""
        return self.model.interp.frame.state.M0.copy()

    @property
    def interp(self) -> InterpScene:
        return self.model.interp

    @property
    def knob(self) -> KnobScene:
        return self.model.knob

    # -- actions
    def reset(self) -> None:
        """t = 0, theta = 0 and the pair the slide started with, playing stopped."""
        super().reset()
        self._show_custom_row(self.preset.value == CUSTOM)

    def snap_to_atan2(self) -> None:
        """S, or the Snap button: theta to theta* of M."""
        self._snap_theta(self.M)

    def show_custom(self) -> bool:
        """Use the typed M0 and M1 (a message, and nothing changes, if one is bad)."""
        try:
            M0 = parse_matrix(self.custom_m0.value, "M0")
            M1 = parse_matrix(self.custom_m1.value, "M1")
        except ValueError as err:
            self._say(f"{err} {KEEPS}")
            return False
        self.quietly(self.preset, CUSTOM)  # the menu says what is shown: your own pair
        shown = self._new_pair(M0, M1)
        self._show_custom_row(self.preset.value == CUSTOM)  # after a rollback, too
        return shown

    def _new_pair(self, M0: np.ndarray, M1: np.ndarray) -> bool:
        """New ends, theta back to 0 (what a preset or a typed pair does)."""
        self.quietly(self.theta, 0.0)
        if self.apply(M0=M0, M1=M1, theta=0.0):
            self.message.value = ""
            return True
        return False

    # -- callbacks
    def _dragged(self, M: np.ndarray) -> None:
        # a singular end is refused (the interpolation needs an invertible one)
        if self.apply(M1=M):
            self.quietly(self.custom_m1, _text(M))
            self.quietly(self.preset, CUSTOM)  # the menu says what is shown: your own M
            # (its entry row opens when the button is let go)

    def _released(self) -> None:
        """The drag is let go: the axes fit M1 again (the last good state now), and the
        entry row opens when the menu says custom."""
        self._keep_good()
        self._show_custom_row(self.preset.value == CUSTOM)

    def _show_custom_row(self, on: bool) -> None:
        self.custom.layout.display = "flex" if on else "none"
        (self.add_class if on else self.remove_class)("p2-custom-open")

    def _on_preset(self, name: str) -> None:
        self._show_custom_row(name == CUSTOM)
        if name == CUSTOM:
            self.show_custom()
        elif self._new_pair(self.M0, PRESETS[name]):  # a preset change resets theta
            self.quietly(self.custom_m1, _text(PRESETS[name]))
        else:  # refused: the menu went back to what the slide shows
            self._show_custom_row(self.preset.value == CUSTOM)


def _text(M: npt.ArrayLike | str) -> str:
    if isinstance(M, str):
        return M
    A = np.asarray(M, dtype=float)
    return "; ".join(", ".join(f"{x + 0.0:.4g}" for x in row) for row in A)


def lecture_demo(
    preset: str = "rotation 180°",
    M0: npt.ArrayLike | str | None = None,
    M1: npt.ArrayLike | str | None = None,
    keys: str = "auto",
) -> LectureDemo:
    """The lecture demo: one slide that fills the window, with hotkeys.

    Returns a :class:`LectureDemo`, an ``ipywidgets.VBox``: display it last in a cell.

    Parameters
    ----------
    preset : str
        The first end matrix (a name of :data:`polar2d.presets.PRESETS`).
    M0, M1 : array_like or str, optional
        A pair of your own (``"a, b; c, d"`` or arrays); M0 defaults to the identity.
    keys : {"auto", "page", "app"}
        Where the hotkeys listen: the whole page in Voila ("auto" finds out), or
        while the pointer is over the demo in JupyterLab.

    Examples
    --------
    >>> demo = lecture_demo()
    >>> demo.hotkey_widget.press("ArrowRight"); demo.t.value
    0.05
    >>> demo.hotkey_widget.press("3"); demo.preset.value
    'rotation + stretch'
    >>> demo.model.knob.verdict
    'no'
    """
    return LectureDemo(preset, M0=M0, M1=M1, keys=keys)

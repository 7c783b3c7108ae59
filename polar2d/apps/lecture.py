"""The lecture demo: one slide that fills the projector, driven from the keyboard.

The slide (:class:`polar2d.scene.lecture.LectureScene`) is painted at 2560 x 1120
and scaled to the window: it never scrolls, from 1280 x 720 to 4K. Under it, one row
of controls (matrix menu with "custom…", Play, t, theta, Snap, Reset) and a line
that lists the keys:

Space play/pause · Left/Right t by 0.05 · Up/Down theta by 5 degrees · S snap ·
R reset · 1-9 presets.

In a Voila page the keys work anywhere with nothing focused; in JupyterLab while
the pointer is over the demo (Lab's own shortcuts then stay quiet). The menu's
"custom…" shows two entry lines for M0 and M1 (format ``a, b; c, d``).
"""

import ipywidgets as W
import numpy as np

from ..controls import ExactAngle, Hotkeys, theta_slider
from ..polar import knob_angle
from ..presets import PRESETS
from ..scene.lecture import SLIDE_SIZE, LectureScene
from ..style import ROLE
from .base import App, MatrixDrag
from .inputs import singular_message

__all__ = ["LectureDemo", "lecture_demo", "parse_matrix"]

CUSTOM = "custom…"
LEGEND = (
    "keys: Space play/pause · ←/→ t ∓0.05 · ↑/↓ θ ∓5° · S snap · R reset · "
    "1–9 presets · drag Me₁, Me₂"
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


def parse_matrix(text, name):
    """``"a, b; c, d"`` (or ``[[a, b], [c, d]]``) to a 2x2 array, or a ValueError message."""
    from ..entry import parse_entry

    s = str(text).strip().replace("[[", "").replace("]]", "").replace("],", ";")
    s = s.replace("[", "").replace("]", "")
    rows = [r for r in s.split(";")]
    cells = [c for r in rows for c in r.replace(",", " ").split()]
    if len(rows) != 2 or len(cells) != 4:
        raise ValueError(f'{name}: type two rows of two numbers, e.g. "0, -1; 1, 0".')
    vals = []
    for k, c in enumerate(cells):
        v, err = parse_entry(c, f"{name}[{k // 2 + 1}{k % 2 + 1}]")
        if err:
            raise ValueError(err)
        vals.append(v)
    M = np.array(vals).reshape(2, 2)
    msg = singular_message(M, name)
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
    figure : polar2d.scene.lecture.LectureScene
        ``figure.interp`` and ``figure.knob`` hold the numbers the slide shows.
    """

    canvas_class = "p2-lecture-figure"

    def __init__(self, preset="rotation 180°", M0=None, M1=None, keys="auto", **kwargs):
        super().__init__(**kwargs)
        self._start()
        self._first = preset
        options = [*PRESETS, CUSTOM]
        self.M0 = np.eye(2) if M0 is None else parse_matrix(_text(M0), "M0")
        if M1 is not None:
            preset = CUSTOM
            M1 = parse_matrix(_text(M1), "M1")
        elif preset not in PRESETS:
            raise ValueError(f"preset must be one of {list(PRESETS)}, got {preset!r}")
        self._M1 = PRESETS[preset] if M1 is None else M1
        self.preset = W.Dropdown(options=options, value=preset, layout=W.Layout(width="13em"))
        self.preset.add_class("p2-preset")
        self._make_t_controls(0.0, "20em", repeat=True, ghosts=False)
        self.theta = theta_slider(0.0, "23em")
        self.theta.description = "θ (°)"
        self.snap = W.Button(description="Snap θ", button_style="info")
        self.snap.add_class("p2-snap")
        self.reset_button = W.Button(description="Reset")
        self.reset_button.add_class("p2-reset")
        self.custom_m0 = W.Text(_text(self.M0), description="M0 =", layout=W.Layout(width="16em"))
        self.custom_m1 = W.Text(_text(self._M1), description="M1 =", layout=W.Layout(width="16em"))
        self.custom_m0.add_class("p2-custom-m0")
        self.custom_m1.add_class("p2-custom-m1")
        self.apply = W.Button(description="Show", button_style="primary")
        self.apply.add_class("p2-custom-apply")
        self.custom = W.HBox(
            [self.custom_m0, self.custom_m1, self.apply],
            layout=W.Layout(display="none", justify_content="center", grid_gap="12px"),
        )
        self.custom.add_class("p2-custom")
        self.figure = LectureScene(self.M0, self._M1)
        canvas = self._make_canvas()
        self._angle = ExactAngle(self.theta)
        self.preset.observe(self.guard(self._on_preset), names="value")
        self.t.observe(self.guard(self._on_t), names="value")
        self.theta.observe(self.guard(self._on_theta), names="value")
        self.snap.on_click(self.guard(lambda _b: self.snap_to_atan2()))
        self.reset_button.on_click(self.guard(lambda _b: self.reset()))
        self.apply.on_click(self.guard(lambda _b: self.show_custom()))
        self._quiet = False  # set while the app itself writes the menu or the boxes
        for box in (self.custom_m0, self.custom_m1):  # Enter or leaving the box
            box.continuous_update = False
            box.observe(self.guard(self._on_custom_box), names="value")
        self.drag = MatrixDrag(
            self.live,
            self.figure.knob.handle_at,
            lambda: self.figure.knob.p_shape,
            lambda: self._M1,
            self.guard(self._dragged),
            scenes=[self.figure.knob, self.figure.interp],
            released=self.guard(lambda: self._show_custom_row(self.preset.value == CUSTOM)),
        )
        keymap = {
            **self._t_keys(),
            "ArrowUp": lambda: self.turn(5.0),
            "ArrowDown": lambda: self.turn(-5.0),
            "s": self.snap_to_atan2,
            "r": self.reset,
        }
        for k, name in enumerate(list(PRESETS)[:9], start=1):
            keymap[str(k)] = lambda name=name: setattr(self.preset, "value", name)
        # "auto": a Voila page has no Lab shell, so there the keys work page-wide
        self.hotkey_widget = Hotkeys(
            {k: self.guard(f) for k, f in keymap.items()}, LEGEND, scope=keys, report=self._say
        )
        controls = W.HBox(
            [self.preset, self.play, self.t, self.theta, self.snap, self.reset_button],
            layout=W.Layout(align_items="center", grid_gap="10px"),
        )
        controls.add_class("p2-controls")
        self.children = [
            W.HTML(_CSS),
            canvas,
            controls,
            self.custom,
            self.message,
            self.hotkey_widget,
        ]
        self.add_class("p2-lecture")
        if preset == CUSTOM:
            self.custom.layout.display = "flex"
        self.repaint()

    # -- state
    @property
    def M(self):
        """The end matrix M1 (the knob's matrix)."""
        return self._M1.copy()

    @property
    def interp(self):
        return self.figure.interp

    @property
    def knob(self):
        return self.figure.knob

    # -- actions
    def snap_to_atan2(self):
        star = float(np.degrees(knob_angle(self._M1)))
        self._angle.snap(star)
        self.figure.update(theta=np.radians(star))
        self.repaint()

    def reset(self):
        """t = 0, theta = 0 and the first preset, playing stopped."""
        self.play.playing = False
        self.M0 = np.eye(2)
        if self.preset.value == self._first:
            self._set_ends(self.M0, PRESETS[self._first])
        else:
            self.preset.value = self._first
        self.t.value = 0.0
        self._set_theta(0.0)

    def show_custom(self):
        """Use the typed M0 and M1 (a message, and nothing changes, if one is bad)."""
        try:
            M0 = parse_matrix(self.custom_m0.value, "M0")
            M1 = parse_matrix(self.custom_m1.value, "M1")
        except ValueError as err:
            self._say(f"{err} The slide keeps the last good matrices.")
            return False
        self.M0 = M0
        self._set_ends(M0, M1)
        self._set_theta(0.0)
        return True

    # -- callbacks
    def _set_ends(self, M0, M1):
        self._M1 = np.array(M1, dtype=float)
        self.figure.update(M0=M0, M1=self._M1)
        self.message.value = ""
        self.repaint()

    def _set_theta(self, degrees):
        self._angle.exact = None
        if self.theta.value != degrees:
            self.theta.value = degrees  # repaints through _on_theta
        else:
            self.figure.update(theta=np.radians(degrees))
            self.repaint()

    def _quietly(self, widget, value):
        """Set a menu or box without its callback (the app already did the work)."""
        self._quiet = True
        try:
            widget.value = value
        finally:
            self._quiet = False

    def _dragged(self, M):
        msg = singular_message(M, "M1")
        if msg:  # the interpolation needs an invertible end: keep the last good one
            self._say(msg + " The slide keeps the last good matrix.")
            return
        self._quietly(self.custom_m1, _text(M))
        self._quietly(self.preset, CUSTOM)  # the menu says what is shown: your own M
        self._set_ends(self.M0, M)  # (its entry row opens when the button is let go)

    def _show_custom_row(self, on):
        self.custom.layout.display = "flex" if on else "none"
        (self.add_class if on else self.remove_class)("p2-custom-open")

    def _on_custom_box(self, _change):
        if not self._quiet:
            self.show_custom()

    def _on_preset(self, change):
        name = change["new"]
        if self._quiet:  # the app set the menu itself (a drag): it did the work already
            return
        self._show_custom_row(name == CUSTOM)
        if name == CUSTOM:
            self.show_custom()
            return
        self._quietly(self.custom_m1, _text(PRESETS[name]))
        self._set_ends(self.M0, PRESETS[name])
        self._set_theta(0.0)  # a preset change resets theta

    def _on_t(self, change):
        self.figure.update(t=change["new"])
        self.repaint()

    def _on_theta(self, change):
        self.figure.update(theta=np.radians(self._angle.degrees(change["new"])))
        self.repaint()


def _text(M):
    if isinstance(M, str):
        return M
    M = np.asarray(M, dtype=float)
    return "; ".join(", ".join(f"{x + 0.0:.4g}" for x in row) for row in M)


def lecture_demo(preset="rotation 180°", M0=None, M1=None, keys="auto"):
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
    >>> demo.figure.knob.verdict
    'no'
    """
    return LectureDemo(preset, M0=M0, M1=M1, keys=keys)

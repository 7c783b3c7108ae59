"""Controls the apps share: sliders, Play with a hold at each end, messages.

- :func:`guarded` -- a callback whose errors become a one-line message, never a
  traceback (the app keeps its last good state).
- :func:`theta_slider`, :func:`t_slider` -- the one theta and one t of every app
  (:func:`steady_slider` makes a slider like them over another range).
- :class:`Player` -- a Play that drives t from 0 to 1 at 25 frames per second and
  holds for a moment at t = 0 and t = 1, so a loop does not jump.
- :class:`SteadySlider` -- the slider of theta and t: its value stays what the kernel
  set although the browser echoes it back rounded, and late.
- :class:`AccessibleNames` -- names the parts of an app a screen reader finds
  unnamed: entry boxes, slider handles, Play's buttons, menus with no label.
The apps' keys are :class:`polar2d.hotkeys.Hotkeys`.
"""

import functools
import html
import time

import anywidget
import ipywidgets as W
import numpy as np
import traitlets

from .scene.common import fmt
from .style import DARK, LIGHT, ROLE

__all__ = [
    "APP_CSS",
    "PICTURE_MIN_WIDTH",
    "guarded",
    "theta_slider",
    "t_slider",
    "steady_slider",
    "Player",
    "SteadySlider",
    "message_line",
    "ink",
    "matrix_html",
    "highlighted",
    "highlight_style",
    "font",
    "AccessibleNames",
]


#: an app reflows to its column (a narrow window, 200 % zoom, the file browser open):
#: the picture scales down with its aspect, the rows of controls wrap and a wide table
#: scrolls in its own box; in a column narrower than this (CSS px) a readout goes under
#: its matrix and the key legend wraps
PICTURE_MIN_WIDTH = 720

#: the style sheet every app carries (its first child)
APP_CSS = f"""
<style>
.p2-app {{ container-type: inline-size; }}
.p2-app .p2-picture {{ width: 100%; }}
.p2-app .p2-picture > .p2-canvas {{ flex: 1 1 auto; width: 100%; min-width: 0; max-width: 100%; }}
.p2-app:focus {{ outline: 2px solid {ROLE["focus"]}; outline-offset: 2px; }}
.p2-app .widget-hbox {{ flex-wrap: wrap; }}
.p2-app .widget-hbox > *, .p2-app .widget-vbox > * {{ max-width: 100%; }}
.p2-app .widget-hbox > .p2-matrix-input {{ flex: 0 0 auto; }}
.p2-app .widget-hbox > .p2-readout {{ flex: 1 1 0; min-width: 16em; }}
.p2-app .p2-readout {{ overflow-x: auto; }}
.p2-app .p2-matrix-label, .p2-app .p2-matrix-label * {{ white-space: nowrap; }}
@container (max-width: {PICTURE_MIN_WIDTH}px) {{
  .p2-app .widget-hbox > .p2-readout {{ flex-basis: 100%; min-width: 0; }}
  .p2-app .p2-keys-legend {{ white-space: normal; }}
}}
body[data-jp-theme-light="false"] .p2-app .p2-message,
body[data-jp-theme-light="false"] .p2-app .p2-message * {{
  color: {ROLE["message_dark"]} !important; }}
.p2-app .p2-ink {{ color: var(--p2-ink); }}
body[data-jp-theme-light="false"] .p2-app .p2-ink {{ color: var(--p2-ink-dark); }}
</style>
"""


def guarded(report):
    """Decorate a callback so that any exception becomes a message via ``report(text)``."""

    def deco(fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            try:
                return fn(*args, **kwargs)
            except Exception as err:  # noqa: BLE001 - the app must never show a traceback
                report(
                    f"Something went wrong ({type(err).__name__}: {err}). "
                    "The app keeps its last good state."
                )
                return None

        return wrapper

    return deco


def font(widget, size):
    """Set a widget's font size where its style supports it (ipywidgets 8)."""
    style = getattr(widget, "style", None)
    if style is not None and "font_size" in style.keys:
        style.font_size = size


#: what the theta and t sliders share: live updates, the label at its natural width
_SLIDER_LOOK = dict(continuous_update=True, style={"description_width": "initial"})


def steady_slider(value, lo, hi, step, description, fmt, cls, width):
    """A live :class:`SteadySlider` from ``lo`` to ``hi`` (class ``cls``), its label whole."""
    slider = SteadySlider(
        value=float(value),
        min=lo,
        max=hi,
        step=step,
        description=description,
        readout_format=fmt,
        layout=W.Layout(width=width),
        **_SLIDER_LOOK,
    )
    slider.add_class(cls)
    return slider


def theta_slider(value=0.0, width="26em"):
    """The theta slider: degrees over a full turn (class ``p2-theta``)."""
    return steady_slider(value, -180.0, 180.0, 0.1, "θ (degrees)", ".1f", "p2-theta", width)


def t_slider(value=0.0, width="24em"):
    """The t slider: 0 to 1 (class ``p2-t``)."""
    return steady_slider(value, 0.0, 1.0, 0.01, "t", ".2f", "p2-t", width)


class Player:
    """A Play button (class ``p2-play``) that runs ``slider`` (0..1) and holds at the ends.

    The Play counts frames ``0 .. steps + 2 * hold`` every ``interval`` ms; the first
    and last ``hold`` frames keep t at 0 and at 1. Dragging the slider moves the Play
    along, so Play continues from where t is. ``span = (lo, hi)`` runs a slider over
    another range the same way (the bend of the skinning app, 0 to 180 degrees).
    """

    def __init__(
        self, slider, report, steps=50, hold=12, interval=40, repeat=False, span=(0.0, 1.0)
    ):
        self.slider, self.steps, self.hold = slider, int(steps), int(hold)
        self.lo, self.hi = float(span[0]), float(span[1])
        self.widget = W.Play(
            value=self._frame(slider.value),
            min=0,
            max=self.steps + 2 * self.hold,
            step=1,
            interval=int(interval),
            repeat=bool(repeat),
            description="play",
        )
        self.widget.add_class("p2-play")
        self._busy = False
        self.widget.observe(guarded(report)(self._from_play), names="value")
        slider.observe(guarded(report)(self._from_slider), names="value")

    def _frame(self, t):
        u = (float(t) - self.lo) / (self.hi - self.lo)
        return self.hold + int(round(u * self.steps))

    def t_of(self, frame):
        """The t that Play frame ``frame`` shows (a value of the span)."""
        u = min(max((frame - self.hold) / self.steps, 0.0), 1.0)
        return self.lo + u * (self.hi - self.lo) if (self.lo, self.hi) != (0.0, 1.0) else u

    def _from_play(self, change):
        if self._busy:
            return
        self._busy = True
        try:
            self.slider.value = self.t_of(change["new"])
        finally:
            self._busy = False

    def _from_slider(self, change):
        if self._busy:
            return
        self._busy = True
        try:
            frame = self._frame(change["new"])
            if self.t_of(self.widget.value) != self.t_of(frame):
                self.widget.value = frame
        finally:
            self._busy = False

    def toggle(self):
        """Play or pause (what Space does); a finished run starts again from t = 0."""
        play = self.widget
        if not play.playing and self.t_of(play.value) >= self.hi:
            play.value = 0  # a finished run (or t at its end) starts again from the start
        play.playing = not play.playing


class SteadySlider(W.FloatSlider):
    """A FloatSlider that keeps the value the kernel gave it, whatever the browser echoes.

    The browser's slider snaps each value it is sent to its step (noUiSlider works in
    percent of the range) and sends the snapped float back, often one key press later.
    Keys that turn theta or step t from Python would then build on a stale value: 60
    presses of ↑ ended 40° short. So the slider remembers the values the kernel set,
    and a value from the browser that lies

    - within half a step of the value set now is its echo: the exact value stays
      (a snapped ``atan2`` angle between two steps stays exact too);
    - within half a step of a value set earlier is a late echo: it is dropped, and
      the value set now is sent again;
    - anywhere else is a move in the browser (a drag, the slider's own keys): taken.

    A value set is forgotten once the browser has echoed it or a later one, at a move,
    and ``memory`` seconds after the kernel last set the slider or the browser last
    echoed a value set (a busy browser can echo a storm of keys for longer than that).
    """

    memory = 60.0  # a busy browser echoed the last of 200 keys 17 s after the kernel set it

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._sent, self._last, self._browser = [], 0.0, False
        self.observe(self._note, names="value")

    def _note(self, change):
        if not self._browser:
            self._sent = [*self._sent[-255:], float(change["new"])]
            self._last = time.monotonic()

    def set_state(self, sync_data):
        """A state from the browser: its value sorted out as the class docstring says."""
        late = False
        if "value" in sync_data:
            echo, late = self._echo(float(sync_data["value"]))
            if echo:  # the kernel's value stays; so does what the browser echoes to itself
                sync_data = {k: v for k, v in sync_data.items() if k != "value"}
        self._browser = True
        try:
            super().set_state(sync_data)
        finally:
            self._browser = False
        if late:
            self.send_state("value")
            self._sent.append(float(self.value))
            self._last = time.monotonic()

    def _echo(self, value):
        """``(echo, late)`` for a value from the browser."""
        half = 0.5 * self.step + 1e-9 * max(1.0, abs(value))
        sent = self._sent if time.monotonic() - self._last <= self.memory else []
        # the browser echoes in order: the first value it matches is the one echoed
        k = next((k for k, v in enumerate(sent) if abs(value - v) <= half), None)
        self._sent = sent if k is None else sent[k + 1 :]
        if k is not None:  # the browser is still catching up: remember the rest longer
            self._last = time.monotonic()
        if abs(value - self.value) <= half:
            return True, False
        if k is not None:
            return True, True
        self._sent = []
        return False, False


def message_line():
    """An HTML line for messages (class ``p2-message``), dark vermillion on white."""
    msg = W.HTML(value="", layout=W.Layout(min_height="1.4em"))
    msg.add_class("p2-message")
    msg.style.text_color = ROLE["message"]
    return msg


def say(widget, text):
    widget.value = html.escape(text, quote=False)


def ink(colour, cls=""):
    """The attributes of an HTML element whose text is in ``colour`` (a :data:`ROLE` hue).

    The hue stays; the shade is the one the painters write text in
    (:meth:`polar2d.style.Palette.text`): 4.5:1 or more on white, and another that
    reaches it on Lab's dark theme, which :data:`APP_CSS` picks when the page is dark.

    >>> ink(ROLE["lerp"], "p2-verdict")
    "class='p2-ink p2-verdict' style='--p2-ink:#C35600;--p2-ink-dark:#D55E00'"
    """
    classes = f"p2-ink {cls}".strip()
    return (
        f"class='{classes}' style='--p2-ink:{LIGHT.text(colour)};"
        f"--p2-ink-dark:{DARK.text(colour)}'"
    )


def highlight_style(bg):
    """CSS of a highlighted number: a light background with its own dark text.

    The text colour is fixed, not the theme's: on Lab's dark theme the theme's light
    text on a light highlight would be unreadable (contrast 1.4:1).
    """
    return f"background:{bg};color:{ROLE['text']};"


def highlighted(text, bg):
    """``text`` in a span with a highlight (see :func:`highlight_style`)."""
    return f"<span class='p2-highlight' style='{highlight_style(bg)}'>{text}</span>"


def _cell(x, bg=None, bold=False):
    style = "padding:2px 10px;text-align:right;font-family:monospace;"
    if bg:
        style += highlight_style(bg)
    if bold:
        style += "font-weight:bold;"
    cls = " class='p2-highlight'" if bg else ""
    return f"<td{cls} style='{style}'>{fmt(x, 3)}</td>"


def matrix_html(A, highlight=None, cls="p2-table"):
    """A small matrix as an HTML table; ``highlight`` maps (i, j) -> background.

    The brackets are drawn in the text's colour, so they follow the theme.
    """
    highlight = highlight or {}
    rows = []
    for i, row in enumerate(np.asarray(A)):
        cells = "".join(
            _cell(x, highlight.get((i, j)), (i, j) in highlight) for j, x in enumerate(row)
        )
        rows.append(f"<tr>{cells}</tr>")
    return (
        f"<table class='{cls}' style='border-left:2px solid currentColor;"
        "border-right:2px solid currentColor;border-collapse:separate;display:inline-table;"
        f"vertical-align:middle'>{''.join(rows)}</table>"
    )


HIGHLIGHT = {(0, 1): ROLE["highlight0"], (1, 0): ROLE["highlight1"]}


_NAMES_ESM = r"""
function render({ model, el }) {
  el.classList.add("p2-names");
  el.style.display = "none";
  const ICONS = { "fa-play": "Play", "fa-pause": "Pause", "fa-stop": "Stop",
                  "fa-retweet": "Repeat", "fa-repeat": "Repeat" };
  const name = (e, text) => {
    if (text && e.getAttribute("aria-label") !== text) e.setAttribute("aria-label", text);
  };
  function apply(host) {
    // what the app names itself: [selector, name]
    for (const [sel, text] of model.get("names"))
      for (const e of host.querySelectorAll(sel)) name(e, text);
    // an entry box or a menu that only a tooltip names: the tooltip's words
    for (const e of host.querySelectorAll("input[title], select[title], textarea[title]"))
      if (!e.getAttribute("aria-label")) name(e, e.getAttribute("title"));
    // a slider's handle: the slider's label ("θ (degrees)")
    for (const s of host.querySelectorAll(".widget-slider")) {
      const label = s.querySelector(".widget-label");
      const text = label && label.textContent.trim();
      for (const h of s.querySelectorAll("[role=slider]")) name(h, text || "slider");
    }
    // Play's icon buttons: what each one does
    for (const b of host.querySelectorAll(".widget-play button")) {
      const icon = b.querySelector("i");
      const what = icon && Object.keys(ICONS).find((k) => icon.classList.contains(k));
      if (what) name(b, ICONS[what]);
    }
  }
  let watch = null, tries = 0;
  function attach() {
    const host = el.closest(".p2-app");
    if (!host) { if (tries++ < 100) requestAnimationFrame(attach); return; }
    apply(host);
    // widgets render late, and again (a menu's options, a shown row): name them then too
    watch = new MutationObserver(() => apply(host));
    watch.observe(host, { childList: true, subtree: true });
    model.on("change:names", () => apply(host));
  }
  requestAnimationFrame(attach);
  return () => watch && watch.disconnect();
}
export default { render };
"""


class AccessibleNames(anywidget.AnyWidget):
    """Names, for a screen reader, the parts of an app that ipywidgets leaves unnamed.

    It shows nothing. In the app around it (class ``p2-app``) it gives an
    ``aria-label`` to: an entry box or a menu named only by its tooltip (the
    tooltip's words, ``"M: m12"``); a slider's handle (the slider's label,
    ``"θ (degrees)"``); Play's icon buttons ("Play", "Stop", "Repeat"); and what the app
    names itself, ``names``: ``[(CSS selector, name), ...]`` (a menu with no label).
    """

    _esm = _NAMES_ESM
    names = traitlets.List(traitlets.List(traitlets.Unicode())).tag(sync=True)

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

import ipywidgets as W
import numpy as np

from ..controls import matrix_html
from ..interpolate import interp_polar
from ..polar import knob_angle, polar
from ..rotation import angle, rotation
from ..scene.knob import KnobScene
from ..style import NOTEBOOK
from .base import App

__all__ = ["KnobJumpExplorer", "knob_jump_explorer", "FAMILIES"]

#: name -> (slider label, slider range, matrix of the slider value)
FAMILIES = {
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
_START = rotation(np.radians(90.0))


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
    figure : polar2d.scene.knob.KnobScene
        The knob of M at theta* (canvas class ``p2-jump-figure``).
    """

    canvas_class = "p2-jump-figure"

    def __init__(self, family=None, value=None, **kwargs):
        super().__init__(**kwargs)
        self._start()
        family = family or next(iter(FAMILIES))
        self.family = W.Dropdown(
            options=list(FAMILIES), value=family, layout=W.Layout(width="24em")
        )
        self.family.add_class("p2-family")
        label, (lo, hi), _ = FAMILIES[family]
        self.entry = W.FloatSlider(
            value=0.5 * (lo + hi) + 0.02 * (hi - lo) if value is None else value,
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
        M = self.M
        self.figure = KnobScene(M, knob_angle(M), NOTEBOOK)
        canvas = self._make_canvas()
        self.entry.observe(self.guard(self._on_entry), names="value")
        self.family.observe(self.guard(self._on_family), names="value")
        self.children = [
            self.css(),
            W.HBox([self.family, self.entry], layout=W.Layout(align_items="center")),
            self.readout,
            self.message,
            canvas,
        ]
        self.add_class("p2-jump-explorer")
        self._refresh()

    @property
    def M(self):
        """The keyframe the slider makes."""
        return FAMILIES[self.family.value][2](float(self.entry.value))

    def halfway_angle(self):
        """Degrees of the polar interpolation from R(90 degrees) to M at t = 0.5."""
        R = polar(interp_polar(_START, self.M, 0.5))[0]
        return float(np.degrees(angle(R)))

    def _on_entry(self, change):
        self._refresh()

    def _on_family(self, change):
        label, (lo, hi), _ = FAMILIES[change["new"]]
        with self.entry.hold_trait_notifications():
            self.entry.min, self.entry.max = min(lo, self.entry.min), max(hi, self.entry.max)
            self.entry.value = 0.5 * (lo + hi) + 0.02 * (hi - lo)
            self.entry.min, self.entry.max = lo, hi
        self.entry.description = label
        self._refresh()

    def _refresh(self):
        M = self.M
        star = knob_angle(M)
        self.figure.update(M=M, theta=star)
        R, S = polar(M)
        Q, P = polar(M, allow_reflection=True)
        det_q = float(np.linalg.det(Q))
        self.readout.value = (
            "<div style='line-height:1.7'>"
            f"M = {matrix_html(M)} &nbsp; θ* = <b class='p2-theta-star'>"
            f"{np.degrees(star):.1f}°</b> &nbsp; R = {matrix_html(R)} &nbsp; "
            f"S = {matrix_html(S)}<br>"
            f"reflection form: Q = {matrix_html(Q)} (det {det_q:+.0f}) &nbsp; "
            f"P = {matrix_html(P)}<br>"
            "halfway from R(90°) by polar interpolation: "
            f"<b class='p2-halfway'>{self.halfway_angle():.1f}°</b></div>"
        )
        self.repaint()


def knob_jump_explorer(family=None, value=None):
    """Slide an entry of a keyframe across a jump of its polar factors.

    Examples
    --------
    >>> app = knob_jump_explorer(value=0.999)
    >>> round(float(np.degrees(app.figure.theta_star)))
    180
    >>> app.entry.value = 1.001
    >>> round(float(np.degrees(app.figure.theta_star))), round(app.halfway_angle())
    (0, 45)
    """
    return KnobJumpExplorer(family, value)

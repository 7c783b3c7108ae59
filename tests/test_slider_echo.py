"""Keys that move a slider from Python end where they should, whatever the browser echoes.

The browser's slider (noUiSlider, in percent of its range) snaps each value it is sent
to its step and sends the snapped float back, often a key press later. ``FakeBrowser``
does the same to a slider in this process: it takes every value the kernel sends,
snaps it, and sends it back late. Issue 17: 60 presses of ↑ at key-repeat speed ended
at −100° instead of −60° in Voilà.
"""

import ipywidgets as W
import numpy as np
import pytest
from numpy.testing import assert_allclose

from polar2d import widgets
from polar2d.apps import APPS
from polar2d.controls import SteadySlider, theta_slider


class FakeBrowser:
    """The browser's side of one slider: snap what the kernel sends, echo it back late.

    Every value comes back changed in its last bits at least (the worst case); the
    echoes are sent in order, when :meth:`deliver` says so.
    """

    def __init__(self, slider):
        self.slider = slider
        self.echoes = []  # snapped values on their way back to the kernel
        self.shown = slider.value
        send = slider._send

        def _send(msg, buffers=None):
            state = msg.get("state", {})
            if msg.get("method") == "update" and "value" in state:
                self.shown = self.snap(state["value"])
                self.echoes.append(self.shown)
            return send(msg, buffers)

        slider._send = _send

    def snap(self, value):
        s = self.slider
        span = s.max - s.min
        pct = (value - s.min) * 100 / span  # noUiSlider's percent of the range
        step = s.step * 100 / span
        snapped = round(pct / step) * step * span / 100 + s.min
        return snapped if snapped != value else float(np.nextafter(value, np.inf))

    def deliver(self, n=None):
        """Send the oldest ``n`` echoes (all when None) to the kernel."""
        n = len(self.echoes) if n is None else min(n, len(self.echoes))
        for _ in range(n):
            self.slider.set_state({"value": self.echoes.pop(0)})

    def drag_to(self, value):
        """A move in the browser: the handle dragged to ``value``."""
        self.shown = self.snap(value)
        self.slider.set_state({"value": self.shown})


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def test_the_fake_browser_breaks_a_plain_slider():
    # the failure it stands for: keys that build on the slider's value lose steps
    slider = W.FloatSlider(value=0.0, min=-180.0, max=180.0, step=0.1)
    browser = FakeBrowser(slider)
    for _ in range(60):
        slider.value = wrap_deg(slider.value + 5.0)
        browser.deliver(max(0, len(browser.echoes) - 1))  # each echo one press late
    browser.deliver()
    assert abs(slider.value - -60.0) > 1.0


def test_a_held_up_key_ends_at_the_right_theta():
    app = widgets.lecture_demo()
    browser = FakeBrowser(app.theta)
    for _ in range(60):  # key repeat: each echo arrives after the next press
        app.hotkey_widget.press("ArrowUp")
        browser.deliver(max(0, len(browser.echoes) - 1))
    browser.deliver()
    assert app.theta.value == -60.0  # 60 x 5° = 300°, i.e. -60°
    assert_allclose(np.degrees(app.knob.theta), -60.0, atol=1e-12)
    assert abs(browser.shown - -60.0) < 1e-9  # the browser shows it too
    assert "θ = -60.0°" in app.describe()


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_key_storm_ends_at_the_right_t_and_theta(seed):
    app = widgets.lecture_demo()
    rng = np.random.default_rng(seed)
    browsers = [FakeBrowser(app.theta), FakeBrowser(app.t)]
    names = ["ArrowUp", "ArrowDown", "ArrowRight", "ArrowLeft"]
    keys = rng.choice(names, 200, p=[0.4, 0.1, 0.3, 0.2])
    theta, t = 0.0, 0.0
    for key in keys:
        app.hotkey_widget.press(str(key))
        theta = wrap_deg(theta + {"ArrowUp": 5.0, "ArrowDown": -5.0}.get(key, 0.0))
        t = min(max(round(t + {"ArrowRight": 0.05, "ArrowLeft": -0.05}.get(key, 0.0), 6), 0), 1)
        for b in browsers:  # echoes arrive late, in order, in bursts
            b.deliver(int(rng.integers(0, 3)))
    for b in browsers:
        b.deliver()
        b.deliver()  # what the kernel sent again after a late echo comes back too
    assert_allclose(app.theta.value, theta, atol=1e-9)
    assert_allclose(np.degrees(app.knob.theta), theta, atol=1e-9)
    assert_allclose([app.t.value, app.interp.t], t, atol=1e-12)


def test_a_storm_whose_echoes_all_come_after_the_last_press():
    app = widgets.lecture_demo()
    browser = FakeBrowser(app.theta)
    for _ in range(200):
        app.hotkey_widget.press("ArrowUp")
    browser.deliver()
    browser.deliver()
    assert app.theta.value == wrap_deg(1000.0) == -80.0
    assert_allclose(np.degrees(app.knob.theta), -80.0, atol=1e-12)


def test_a_storm_whose_echoes_trickle_in_long_after_the_last_press(monkeypatch):
    """A busy browser echoed the last values of 200 keys 17 s after the last press
    (JupyterLab, load 10 on two cores): each echo comes within ``memory`` of the one
    before, so all are still known as echoes, and none moves theta back."""
    import polar2d.controls as controls

    clock = [0.0]
    monkeypatch.setattr(controls.time, "monotonic", lambda: clock[0])
    app = widgets.lecture_demo()
    browser = FakeBrowser(app.theta)
    for _ in range(199):
        app.hotkey_widget.press("ArrowUp")
    app.hotkey_widget.press("ArrowDown")
    while browser.echoes:
        clock[0] += 0.8 * SteadySlider.memory
        browser.deliver(1)
    want = wrap_deg(199 * 5.0 - 5.0)
    assert app.theta.value == pytest.approx(want, abs=1e-9)
    assert_allclose(np.degrees(app.knob.theta), want, atol=1e-9)


def test_a_move_in_the_browser_is_taken():
    app = widgets.lecture_demo()
    browser = FakeBrowser(app.theta)
    for _ in range(3):
        app.hotkey_widget.press("ArrowUp")
    browser.deliver()
    browser.drag_to(33.3)
    assert_allclose([app.theta.value, np.degrees(app.knob.theta)], 33.3, atol=1e-9)
    app.hotkey_widget.press("ArrowUp")  # the keys go on from where the drag left theta
    browser.deliver()
    assert_allclose(app.theta.value, 38.3, atol=1e-9)


def test_values_set_long_ago_are_forgotten(monkeypatch):
    slider = theta_slider()
    browser = FakeBrowser(slider)
    slider.value, slider.value = 5.0, 10.0
    browser.echoes.clear()  # lost on the way
    monkeypatch.setattr(SteadySlider, "memory", 0.0)
    browser.drag_to(5.0)  # a move to where a key once was: no echo any more
    assert_allclose(slider.value, 5.0, atol=1e-9)


@pytest.mark.parametrize("make", ["knob", "lecture"])
def test_snap_survives_the_browser_rounding_the_slider(make):
    if make == "knob":
        app = widgets.knob_explorer(widgets.PRESETS["shear"])
        view = app.model
    else:
        app = widgets.lecture_demo("shear")
        view = app.knob
    browser = FakeBrowser(app.theta)
    app.snap.click()
    star = float(np.degrees(np.arctan2(-1.0, 2.0)))  # -26.565..., between two steps
    browser.deliver()  # the echo, rounded to the step: -26.6
    assert app.theta.value == pytest.approx(star, abs=1e-12)
    assert_allclose(np.degrees(view.theta), star)
    assert abs(view.residual) < 1e-12
    browser.drag_to(app.theta.value + 2 * app.theta.step)  # a real move
    assert abs(view.residual) > 1e-3


def test_every_theta_and_t_slider_keeps_its_value():
    # every app with a theta or t slider gets it from controls, so keys never lose a step
    apps = [cls.factory_function()() for cls in APPS.values()]
    sliders = [getattr(app, a) for app in apps for a in ("theta", "t") if hasattr(app, a)]
    assert len(sliders) >= 6  # knob, interp, trs, view3d and both of the lecture slide
    assert all(isinstance(s, SteadySlider) for s in sliders)

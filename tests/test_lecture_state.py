"""The slide's picture, numbers, menu and inputs always describe one matrix (issue 17).

- After a failed update the knob must not keep the refused matrix while the
  interpolation shows the last good one.
- Typing a custom M1 puts the menu on "custom…" (and its entry row stays open).

Failures are injected where a huge matrix made them happen (issue 17: MemoryError
while the picture is built, after the numbers are computed).
"""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from polar2d import widgets
from polar2d.apps.lecture import CUSTOM
from polar2d.presets import PRESETS

REFUSED = np.array([[3.0, 0.0], [0.0, 3.0]])  # a fine matrix; the injected failure refuses it


def fail_on(half, M):
    """Make ``half`` (the slide's knob or interp scene) fail to draw matrix ``M``: its
    items fail to build, after its numbers are computed."""
    build = half._build_live

    def failing(state, numbers, fit, panels):
        ends = [getattr(state, n, None) for n in ("M", "M1")]
        if any(e is not None and np.allclose(e, M) for e in ends):
            raise MemoryError("injected: Unable to allocate 33.4 GiB")
        return build(state, numbers, fit, panels)

    half._build_live = failing


def one_matrix(app, M1, preset):
    """Picture, numbers, menu and the M1 box all say ``M1`` (and ``preset``)."""
    assert_allclose(app.knob.M, M1)
    assert_allclose(app.interp.M1, M1)
    assert app.preset.value == preset
    box = [float(x) for x in app.custom_m1.value.replace(";", ",").split(",")]
    assert_allclose(np.reshape(box, (2, 2)), M1)
    # "custom…" shows its entry row (and the slide makes room for it)
    assert (app.custom.layout.display == "flex") == (preset == CUSTOM)
    assert ("p2-custom-open" in app._dom_classes) == (preset == CUSTOM)


@pytest.mark.parametrize("half", ["knob", "interp"])
def test_the_scene_keeps_both_halves_on_one_matrix(half):
    app = widgets.lecture_demo("shear")
    model = app.model
    fail_on(getattr(model, half), REFUSED)
    with pytest.raises(MemoryError):
        model.update(M1=REFUSED)
    assert_allclose(model.knob.M, PRESETS["shear"])
    assert_allclose(model.interp.M1, PRESETS["shear"])


@pytest.mark.parametrize("half", ["knob", "interp"])
@pytest.mark.parametrize("start", ["shear", CUSTOM])
def test_a_refused_custom_m1_leaves_the_slide_on_the_last_good_one(half, start):
    if start == CUSTOM:
        app = widgets.lecture_demo(M1="0, -2; 2, 0")
        good = np.array([[0.0, -2.0], [2.0, 0.0]])
    else:
        app = widgets.lecture_demo(start)
        good = PRESETS[start]
    one_matrix(app, good, start)
    app.theta.value = 20.0
    app.t.value = 0.3
    fail_on(getattr(app.model, half), REFUSED)
    painted = app.live.paints["live"]
    app.custom_m1.value = "3, 0; 0, 3"
    assert "MemoryError" in app.message.value and "last good" in app.message.value
    one_matrix(app, good, start)
    assert app.theta.value == 20.0 and app.t.value == 0.3  # not the new pair's theta = 0
    assert_allclose([np.degrees(app.knob.theta), app.interp.t], [20.0, 0.3])
    assert app.live.paints["live"] >= painted  # painted back, never left half drawn
    app.custom_m1.value = "0, -1; 1, 0"  # the next good matrix shows, and the message goes
    assert app.message.value == ""
    one_matrix(app, [[0.0, -1.0], [1.0, 0.0]], CUSTOM)


def test_typing_a_custom_m1_puts_the_menu_on_custom():
    app = widgets.lecture_demo("shear")
    app.custom_m1.value = "0, -2; 2, 0"
    one_matrix(app, [[0.0, -2.0], [2.0, 0.0]], CUSTOM)
    app.preset.value = "rotation 90°"  # and back to a preset: the row closes
    one_matrix(app, PRESETS["rotation 90°"], "rotation 90°")


def test_a_refused_preset_keeps_the_menu_on_what_is_shown():
    app = widgets.lecture_demo(M1="0, -2; 2, 0")
    fail_on(app.model.knob, PRESETS["shear"])
    app.preset.value = "shear"
    assert "MemoryError" in app.message.value
    one_matrix(app, [[0.0, -2.0], [2.0, 0.0]], CUSTOM)


def test_a_refused_drag_keeps_the_menu_and_the_box():
    app = widgets.lecture_demo("rotation 90°")
    k = app.knob
    fail_on(k, [[0.0, -1.0], [2.0, 0.0]])
    app.drag.down(*k.p_shape.to_pixels([0.0, 1.0]))
    app.drag.move(*k.p_shape.to_pixels([0.0, 2.0]))  # M1 -> [[0, -1], [2, 0]]: refused
    assert "MemoryError" in app.message.value
    one_matrix(app, PRESETS["rotation 90°"], "rotation 90°")
    app.drag.move(*k.p_shape.to_pixels([0.0, 1.5]))  # the next step of the drag is fine
    app.drag.up()
    one_matrix(app, [[0.0, -1.0], [1.5, 0.0]], CUSTOM)

"""The apps without a browser: widget values in, scene items and messages out."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import shapes, widgets
from polar2d.apps.jump import FAMILIES
from polar2d.scene.core import Dots, Path, Poly, Text
from polar2d.style import ROLE

# these tests read scene items, widgets and paint counts, never the pixels of the
# static picture: it is one small stand-in (matplotlib would paint every axis)
pytestmark = pytest.mark.usefixtures("quick_backgrounds")

PRESET_NAMES = [
    "rotation 90°",
    "rotation 180°",
    "rotation + stretch",
    "shear",
    "reflection",
    "degenerate knob",
    "near-singular",
]


def polys(panel, color):
    """The polygons of ``panel``'s live layer outlined in ``color``."""
    return [it.points for it in panel.live if isinstance(it, Poly) and it.edge == color]


def texts(panel):
    return " | ".join(it.text for it in panel.live if isinstance(it, Text))


def _atan2_deg(M):
    (m11, m12), (m21, m22) = M
    return np.degrees(np.arctan2(m21 - m12, m11 + m22))


# --------------------------------------------------------------------------- presets


def test_presets_are_the_agreed_seven():
    assert list(widgets.PRESETS) == PRESET_NAMES
    P = widgets.PRESETS
    assert_allclose(P["rotation 90°"], [[0, -1], [1, 0]])
    assert_allclose(P["rotation 180°"], [[-1, 0], [0, -1]])
    assert_allclose(P["shear"], [[1, 1], [0, 1]])
    assert_allclose(P["degenerate knob"], [[1, 0], [0, -1]])
    R, S = p2.polar(P["rotation + stretch"])
    assert_allclose(np.degrees(p2.angle(R)), 60.0)
    assert_allclose(np.linalg.eigvalsh(S), [0.6, 1.5])
    assert np.linalg.det(P["reflection"]) < 0
    d = np.linalg.det(P["near-singular"])
    assert 0 < d < 0.05 * np.sum(P["near-singular"] ** 2)
    for M in P.values():
        assert M.shape == (2, 2) and np.isfinite(M).all()


@pytest.mark.parametrize("name", PRESET_NAMES)
def test_choosing_a_preset_sets_the_matrix_and_the_boxes(name):
    box = widgets.MatrixInput(np.eye(2))
    seen = []
    box.observe_value(seen.append)
    box.preset.value = name
    assert_allclose(box.value, widgets.PRESETS[name])
    assert_allclose(seen[-1], widgets.PRESETS[name])
    typed = [float(e.value) for e in box.entries]
    assert_allclose(typed, widgets.PRESETS[name].ravel(), atol=5e-4)
    assert box.message.value == ""


# --------------------------------------------------------------------------- matrix input


@pytest.mark.parametrize(
    "text, words",
    [
        ("1.5x", "not a number"),
        ("", "empty"),
        ("nan", "not a finite"),
        ("inf", "not a finite"),
        ("1/0", "divides by zero"),
        ("<b>", "not a number"),
    ],
)
def test_bad_entry_gives_a_message_and_keeps_the_matrix(text, words):
    box = widgets.MatrixInput([[1, 2], [3, 4]])
    seen = []
    box.observe_value(seen.append)
    box.entries[2].value = text
    assert words in box.message.value
    assert "m21" in box.message.value
    assert "<" not in box.message.value  # plain text, escaped
    assert_allclose(box.value, [[1, 2], [3, 4]])
    assert seen == []
    # fixing the entry clears the message and delivers the new matrix
    box.entries[2].value = "-3"
    assert box.message.value == ""
    assert_allclose(seen[-1], [[1, 2], [-3, 4]])


def test_huge_entries_are_refused():
    app = widgets.knob_explorer()
    good = app.model.M.copy()
    app.matrix.entries[0].value = "1e300"
    assert "too large" in app.matrix.message.value
    assert_allclose(app.model.M, good)


def test_entries_accept_fractions_and_a_decimal_comma():
    box = widgets.MatrixInput()
    box.entries[0].value = "1/4"
    box.entries[3].value = "0,5"
    box.entries[1].value = "−2"  # a Unicode minus
    assert_allclose(box.value, [[0.25, -2.0], [0.0, 0.5]])


def test_editing_a_box_shows_custom_and_keeps_other_entries_exact():
    box = widgets.MatrixInput()
    box.preset.value = "rotation + stretch"
    exact = widgets.PRESETS["rotation + stretch"]
    box.entries[3].value = "2"
    assert box.preset.value == "custom"
    expected = exact.copy()
    expected[1, 1] = 2.0
    assert_allclose(box.value, expected, rtol=0, atol=0)


def test_set_value_refuses_non_finite_and_wrong_shape():
    box = widgets.MatrixInput()
    assert not box.set_value([[np.nan, 0], [0, 1]])
    assert "finite" in box.message.value
    assert not box.set_value(np.eye(3))
    assert_allclose(box.value, np.eye(2))
    assert box.set_value(widgets.PRESETS["shear"])
    assert box.preset.value == "shear"


def test_a_failing_callback_becomes_a_message_and_keeps_the_last_good_value():
    box = widgets.MatrixInput()

    def broken(M):
        raise RuntimeError("boom")

    box.observe_value(broken)
    box.entries[1].value = "3"
    assert "boom" in box.message.value
    assert_allclose(box.value, np.eye(2))


def test_css_classes_for_the_browser_tests():
    box = widgets.MatrixInput()
    assert all("p2-matrix-entry" in e._dom_classes for e in box.entries)
    assert "p2-preset" in box.preset._dom_classes
    assert "p2-message" in box.message._dom_classes


# --------------------------------------------------------------------------- knob explorer


def test_knob_slider_moves_the_shapes_and_the_readout():
    app = widgets.knob_explorer()
    f = app.model
    (before,) = polys(f.p_shape, ROLE["rot"])
    painted = app.live.paints["live"]
    text = app.readout.value
    app.theta.value = 35.0
    (after,) = polys(f.p_shape, ROLE["rot"])
    assert_allclose(after, shapes.letter_f() @ p2.rotation(np.radians(35.0)).T)
    assert not np.allclose(after, before)
    assert app.live.paints["live"] == painted + 1  # one paint per step
    assert app.readout.value != text
    A = p2.rotation(np.radians(35.0)).T @ app.matrix.value
    assert f"{A[0, 1]:.3f}" in app.readout.value and f"{A[1, 0]:.3f}" in app.readout.value
    dots = [it for it in f.p_res.live if isinstance(it, Dots) and it.face == ROLE["rot"]]
    assert_allclose(dots[0].points, [[35.0, f.residual]])


@pytest.mark.parametrize("name", PRESET_NAMES)
def test_snap_gives_the_atan2_angle(name):
    app = widgets.knob_explorer()
    app.matrix.preset.value = name
    app.theta.value = -33.0
    app.snap.click()
    M = widgets.PRESETS[name]
    assert_allclose(app.theta.value, _atan2_deg(M), atol=1e-9)
    assert abs(app.model.residual) < 1e-12
    assert "class='p2-residual'>0.000<" in app.readout.value
    if name == "degenerate knob":
        assert app.model.verdict == "degenerate"
    else:
        assert app.model.verdict == "polar"
        assert "trace ≥ 0 ✓" in app.readout.value


def test_the_two_zeros_are_told_apart():
    # rotation 180° at theta = 0: R^T M = -I is symmetric, but it is not the polar S
    app = widgets.knob_explorer(widgets.PRESETS["rotation 180°"])
    assert abs(app.model.residual) < 1e-12
    assert app.model.verdict == "half-turn"
    assert "✓" not in app.readout.value
    assert "half a turn" in app.readout.value and "other zero" in app.note.value
    assert "half a turn" in texts(app.model.p_res)
    app.theta.value = 180.0
    assert app.model.verdict == "polar" and "✓" in app.readout.value
    assert app.note.value == ""
    # a stretch too: the other zero of rotation + stretch is theta* - 180
    app.matrix.preset.value = "rotation + stretch"
    app.theta.value = 60.0 - 180.0
    assert app.model.verdict == "half-turn"
    app.theta.value = 60.0
    assert app.model.verdict == "polar"


def test_knob_can_hide_the_answer_until_snap():
    app = widgets.knob_explorer(widgets.PRESETS["shear"], show_answer=False)
    star = _atan2_deg(widgets.PRESETS["shear"])
    assert f"{star:.1f}°" not in app.readout.value
    assert f"{star:.1f}" not in texts(app.model.p_res)
    assert not [it for it in app.model.p_res.live if isinstance(it, Dots) and it.marker == "D"]
    assert len([it for it in app.model.p_circ.live if it.color == ROLE["star"]]) == 0
    app.theta.value = round(star) + 1.0  # close, by hand
    assert "almost" in app.readout.value
    app.snap.click()
    assert f"{star:.1f}°" in app.readout.value
    assert [it for it in app.model.p_res.live if isinstance(it, Dots) and it.marker == "D"]
    assert "✓" in app.readout.value


def test_knob_degenerate_is_explained_not_refused():
    app = widgets.knob_explorer()
    app.matrix.preset.value = "degenerate knob"
    assert app.matrix.message.value == ""
    assert "every" in app.note.value and "θ" in app.note.value
    app.theta.value = 77.0
    assert abs(app.model.residual) < 1e-12  # any theta works
    assert "degenerate knob" in texts(app.model.p_res)
    app.matrix.set_value(np.zeros((2, 2)))  # the zero matrix is degenerate too
    assert app.model.degenerate and "Degenerate" in app.note.value
    app.matrix.preset.value = "shear"
    assert app.note.value == ""


def test_knob_bad_entry_keeps_the_picture():
    app = widgets.knob_explorer([[0.0, -2.0], [2.0, 0.0]])
    (before,) = polys(app.model.p_shape, ROLE["M"])
    painted = app.live.paints["live"]
    app.matrix.entries[0].value = "two"
    assert "not a number" in app.matrix.message.value
    assert_allclose(app.model.M, [[0.0, -2.0], [2.0, 0.0]])
    assert_allclose(polys(app.model.p_shape, ROLE["M"])[0], before)
    assert app.live.paints["live"] == painted


def test_knob_callback_errors_become_messages(monkeypatch):
    app = widgets.knob_explorer()

    def broken(**kwargs):
        raise RuntimeError("draw failed")

    monkeypatch.setattr(app.model, "update", broken)
    app.theta.value = 10.0  # must not raise
    assert "draw failed" in app.matrix.message.value


def test_knob_drag_moves_a_column_of_M():
    app = widgets.knob_explorer([[1.0, 0.0], [0.0, 1.0]])
    f = app.model
    tip = f.p_shape.to_pixels([1.0, 0.0])  # the tip of M e1
    assert f.handle_at(*tip) == 0
    assert f.handle_at(*(tip + 200)) is None
    app.drag.down(*tip)
    app.drag.move(*f.p_shape.to_pixels([1.5, 0.52]))
    assert_allclose(app.matrix.value, [[1.5, 0.0], [0.5, 1.0]])  # rounded to 0.05
    assert [e.value for e in app.matrix.entries] == ["1.5", "0", "0.5", "1"]
    assert_allclose(f.M, app.matrix.value)
    assert_allclose(f.theta_star, p2.knob_angle(app.matrix.value))
    app.drag.up()
    app.drag.move(*f.p_shape.to_pixels([0.0, 0.0]))  # no button: nothing moves
    assert_allclose(app.matrix.value, [[1.5, 0.0], [0.5, 1.0]])
    # dragging onto a line (det 0) is fine for the knob: every matrix is allowed
    app.drag.down(*f.p_shape.to_pixels([0.0, 1.0]))
    app.drag.move(*f.p_shape.to_pixels([3.0, 1.0]))
    assert_allclose(app.matrix.value[:, 1], [3.0, 1.0])


def test_knob_hotkeys_turn_snap_and_reset():
    app = widgets.knob_explorer(widgets.PRESETS["rotation 90°"])
    keys = app.hotkey_widget
    assert keys.scope == "app" and {"ArrowUp", "ArrowDown", "s", "r"} <= set(keys.key_names)
    keys.press("ArrowUp")
    keys.press("ArrowUp")
    assert_allclose(app.theta.value, 10.0)
    keys.press("ArrowDown")
    assert_allclose(app.theta.value, 5.0)
    app.theta.value = 178.0
    keys.press("ArrowUp")
    assert_allclose(app.theta.value, -177.0)  # round the circle
    keys.press("s")
    assert_allclose(app.theta.value, 90.0)
    app.matrix.preset.value = "shear"
    keys.press("r")
    assert_allclose(app.matrix.value, widgets.PRESETS["rotation 90°"])
    assert app.theta.value == 0.0


def test_knob_classes():
    app = widgets.knob_explorer()
    assert "p2-theta" in app.theta._dom_classes
    assert "p2-snap" in app.snap._dom_classes
    assert "p2-readout" in app.readout._dom_classes
    assert {"p2-canvas", "p2-knob-figure"} <= set(app.live.widget._dom_classes)
    assert app.picture in app.children and app.picture.children == (app.live.widget,)
    assert "p2-app" in app._dom_classes and "p2-picture" in app.picture._dom_classes
    assert (app.live.widget.width, app.live.widget.height) == (1800, 720)


# --------------------------------------------------------------------------- interpolation


def test_interp_slider_moves_the_shapes_and_the_numbers():
    app = widgets.interp_explorer()
    f = app.model
    (lerp0,) = polys(f.p_lerp, ROLE["lerp"])
    (polar0,) = polys(f.p_polar, ROLE["polar"])
    text = app.readout.value
    app.t.value = 0.5
    (lerp1,) = polys(f.p_lerp, ROLE["lerp"])
    (polar1,) = polys(f.p_polar, ROLE["polar"])
    assert not np.allclose(lerp1, lerp0) and not np.allclose(polar1, polar0)
    area = shapes.polygon_area(shapes.letter_f())
    assert_allclose(shapes.polygon_area(lerp1), 0.5 * area)
    assert_allclose(shapes.polygon_area(polar1), area)
    assert app.readout.value != text
    assert "class='p2-det-lerp'>0.500<" in app.readout.value
    assert "class='p2-det-polar'>1.000<" in app.readout.value
    assert "lerp det = 0.500" in texts(f.p_det)
    assert "θₜ = 45.0°" in texts(f.p_det)


def test_interp_shows_theta_t_and_the_stretch_ellipse():
    M1 = widgets.PRESETS["rotation + stretch"]
    app = widgets.interp_explorer(np.eye(2), M1)
    app.t.value = 0.5
    f = app.model
    assert_allclose(np.degrees(f.theta_t), 30.0)
    S1 = p2.polar(M1)[1]
    assert_allclose(f.S_t, 0.5 * (np.eye(2) + S1))
    ellipse = [it for it in f.p_stretch.live if isinstance(it, Path)][0]
    assert_allclose(ellipse.points[0], f.S_t @ [1.0, 0.0])
    assert "θₜ = 30.0°" in app.readout.value
    assert f"det Sₜ = {np.linalg.det(f.S_t):.3f}" in texts(f.p_det)


def test_interp_collapse_is_drawn_and_said():
    app = widgets.interp_explorer(np.eye(2), widgets.PRESETS["rotation 180°"])
    app.t.value = 0.5
    f = app.model
    assert f.collapsed == "point"
    assert "collapsed to a point" in texts(f.p_lerp)
    dots = [it for it in f.p_lerp.live if isinstance(it, Dots)]
    assert_allclose(dots[0].points, [[0.0, 0.0]])
    assert "collapsed the F to a point" in app.readout.value
    app.t.value = 0.4
    assert f.collapsed is None and "collapsed" not in texts(f.p_lerp)


def test_interp_play_drives_t_with_holds_at_both_ends():
    app = widgets.interp_explorer()
    p = app.player
    assert app.play.interval <= 40  # 25 frames per second or more
    app.play.value = 0
    assert app.t.value == 0.0
    app.play.value = p.hold  # still t = 0: the hold
    assert app.t.value == 0.0
    app.play.value = p.hold + p.steps // 2
    assert_allclose(app.t.value, 0.5)
    assert_allclose(app.model.t, 0.5)
    app.play.value = app.play.max
    assert app.t.value == 1.0
    app.play.value = app.play.max - p.hold  # the hold at the end
    assert app.t.value == 1.0
    app.t.value = 0.8
    assert_allclose(p.t_of(app.play.value), 0.8)


def test_interp_hotkeys_step_play_and_reset():
    app = widgets.interp_explorer()
    keys = app.hotkey_widget
    keys.press("ArrowRight")
    keys.press("ArrowRight")
    assert_allclose(app.t.value, 0.1)
    keys.press("ArrowLeft")
    assert_allclose(app.t.value, 0.05)
    for _ in range(30):
        keys.press("ArrowRight")
    assert app.t.value == 1.0
    keys.press("Space")
    assert app.play.playing  # at the end: starts again from t = 0
    assert app.t.value == 0.0
    keys.press("Space")
    assert not app.play.playing
    app.end.preset.value = "shear"
    keys.press("r")
    assert_allclose(app.end.value, widgets.PRESETS["rotation 90°"])


def test_interp_drag_moves_a_column_of_M1():
    app = widgets.interp_explorer()
    f = app.model
    tip = f.p_polar.to_pixels([0.0, 1.0])  # M1 e1 of the quarter turn
    assert f.handle_at(*tip) == 0
    app.drag.down(*tip)
    app.drag.move(*f.p_polar.to_pixels([0.0, 2.0]))
    assert_allclose(app.end.value, [[0.0, -1.0], [2.0, 0.0]])
    assert_allclose(f.M1, app.end.value)
    # a drag onto a singular M1 is refused like a typed one
    app.drag.move(*f.p_polar.to_pixels([0.0, 0.0]))
    assert "M1 is" in app.end.message.value
    assert_allclose(f.M1, [[0.0, -1.0], [2.0, 0.0]])


def test_interp_ghosts_checkbox():
    app = widgets.interp_explorer()
    n = len(app.model.p_polar.live)
    app.ghosts.value = True
    ghosts = [it for it in app.model.p_polar.live if isinstance(it, Poly) and it.alpha < 0.1]
    assert len(ghosts) == 3 and len(app.model.p_polar.live) == n + 3


@pytest.mark.parametrize(
    "entries", [("0", "0", "0", "0"), ("1", "2", "2", "4"), ("1e-9", "0", "0", "1")]
)
def test_interp_singular_end_is_refused(entries):
    app = widgets.interp_explorer()
    app.t.value = 0.5
    for e, text in zip(app.end.entries, entries, strict=True):
        good = app.end.value  # the last good matrix before this keystroke
        e.value = text
    # the last entry made M1 singular: refused, with the last good end kept
    assert "M1 is" in app.end.message.value
    assert_allclose(app.end.value, good)
    assert_allclose(app.model.M1, good)
    assert widgets.singular_message(good) is None
    assert_allclose(
        polys(app.model.p_lerp, ROLE["lerp"])[0],
        shapes.letter_f() @ p2.lerp(np.eye(2), good, 0.5).T,
    )


def test_interp_near_singular_preset_is_usable_and_new_ends_update():
    app = widgets.interp_explorer()
    app.t.value = 0.5
    app.end.preset.value = "near-singular"
    assert app.end.message.value == ""
    assert_allclose(app.model.M1, widgets.PRESETS["near-singular"])
    app.start.preset.value = "shear"
    assert_allclose(app.model.M0, widgets.PRESETS["shear"])
    lerp = p2.lerp(widgets.PRESETS["shear"], widgets.PRESETS["near-singular"], 0.5)
    assert_allclose(app.model.det_lerp, np.linalg.det(lerp))
    assert f"{np.linalg.det(lerp):.3f}" in app.readout.value


def test_interp_classes():
    app = widgets.interp_explorer()
    assert "p2-t" in app.t._dom_classes and "p2-play" in app.play._dom_classes
    assert "p2-readout" in app.readout._dom_classes
    assert "p2-interp-figure" in app.live.widget._dom_classes


# --------------------------------------------------------------------------- lecture demo


def test_lecture_demo_keys_and_presets():
    app = widgets.lecture_demo()
    keys = app.hotkey_widget
    assert keys.scope == "auto"
    assert set("123456789") & set(keys.key_names) == set("1234567")  # seven presets
    assert app.knob.verdict == "half-turn"  # rotation 180° at theta = 0: the other zero
    keys.press("ArrowRight")
    keys.press("ArrowRight")
    assert_allclose(app.t.value, 0.1)
    assert_allclose(app.interp.t, 0.1)
    keys.press("ArrowUp")
    assert_allclose(app.theta.value, 5.0)
    keys.press("3")
    assert app.preset.value == "rotation + stretch"
    assert app.theta.value == 0.0  # a preset change resets theta
    assert_allclose(app.knob.M, widgets.PRESETS["rotation + stretch"])
    assert_allclose(app.interp.M1, widgets.PRESETS["rotation + stretch"])
    keys.press("s")
    assert_allclose(app.theta.value, 60.0)
    assert app.knob.verdict == "polar"
    keys.press("Space")
    assert app.play.playing and app.play.repeat
    keys.press("r")
    assert not app.play.playing
    assert app.preset.value == "rotation 180°" and app.t.value == 0.0
    assert app.theta.value == 0.0


def test_lecture_demo_shows_the_matrices_on_the_slide():
    app = widgets.lecture_demo("rotation + stretch")
    app.theta.value = 20.0
    A = p2.rotation(np.radians(20.0)).T @ widgets.PRESETS["rotation + stretch"]
    S = p2.polar(widgets.PRESETS["rotation + stretch"])[1]
    shown = texts(app.model.p_mats)
    for x in (*A.ravel(), *S.ravel()):
        assert f"{x + 0.0:.3f}" in shown
    assert "R(θ)ᵀM" in shown and "S = R(θ*)ᵀM" in shown
    app.t.value = 0.5
    assert "polar det = " in texts(app.model.interp.p_det)


def test_lecture_demo_custom_pair():
    app = widgets.lecture_demo(M1="0, -2; 2, 0")
    assert app.preset.value == "custom…" and app.custom.layout.display == "flex"
    assert_allclose(app.knob.M, [[0, -2], [2, 0]])
    app.custom_m0.value = "1, 0; 0, 2"
    assert_allclose(app.interp.M0, [[1, 0], [0, 2]])
    app.custom_m1.value = "1, x; 0, 1"
    assert "not a number" in app.message.value
    assert_allclose(app.knob.M, [[0, -2], [2, 0]])  # the last good pair stays
    app.custom_m1.value = "1, 2; 2, 4"
    assert "singular" in app.message.value
    app.custom_m1.value = "[[0, -1], [1, 0]]"
    assert app.message.value == ""
    assert_allclose(app.knob.M, [[0, -1], [1, 0]])
    app.preset.value = "shear"
    assert app.custom.layout.display == "none"
    with pytest.raises(ValueError, match="preset must be one of"):
        widgets.lecture_demo("nonsense")


def test_lecture_demo_drag_and_snap():
    app = widgets.lecture_demo("rotation 90°")
    k = app.knob
    app.drag.down(*k.p_shape.to_pixels([0.0, 1.0]))
    app.drag.move(*k.p_shape.to_pixels([0.0, 2.0]))
    assert_allclose(app.M, [[0.0, -1.0], [2.0, 0.0]])
    assert_allclose(app.interp.M1, app.M)
    assert app.custom_m1.value == "0, -1; 2, 0"
    app.snap.click()
    assert abs(k.residual) < 1e-12
    assert_allclose(app.theta.value, 90.0)


def test_lecture_slide_is_big_and_its_text_readable():
    app = widgets.lecture_demo()
    s = app.model.scene
    assert (s.width, s.height) == (2560, 1120)
    assert s.style.tick >= 0.025 * s.height  # the smallest text: 2.5 % of the height
    assert min(s.style.title, s.style.readout) > s.style.tick
    assert "p2-lecture-figure" in app.live.widget._dom_classes


# --------------------------------------------------------------------------- the jump


def test_knob_jump_explorer_finds_the_half_turn():
    app = widgets.knob_jump_explorer(value=0.999)
    assert_allclose(np.degrees(app.model.theta_star), 180.0)
    assert_allclose(app.halfway_angle(), 135.0)
    assert "180.0°" in app.readout.value
    painted = app.live.paints["live"]
    app.entry.value = 1.001
    assert_allclose(np.degrees(app.model.theta_star), 0.0, atol=1e-12)
    assert_allclose(app.halfway_angle(), 45.0)  # the spin reversed
    assert app.model.verdict == "polar"  # the knob stays snapped
    assert app.live.paints["live"] == painted + 1
    app.entry.value = 1.0
    assert app.model.degenerate
    # near det = 0 the rotation form stays put, the reflection form jumps
    app.family.value = list(FAMILIES)[1]
    assert app.entry.description == "m22"
    app.entry.value = 0.05
    q_pos = p2.polar(app.M, allow_reflection=True)[0]
    app.entry.value = -0.05
    q_neg = p2.polar(app.M, allow_reflection=True)[0]
    assert np.linalg.det(q_pos) > 0 > np.linalg.det(q_neg)
    assert_allclose(app.model.theta_star, 0.0)
    assert "det -1" in app.readout.value


def test_a_drag_holds_the_axes_and_fits_them_when_let_go():
    app = widgets.interp_explorer()
    f = app.model
    lim = f.p_polar.xlim
    start, drop = f.p_polar.to_pixels([0.0, 1.0]), f.p_polar.to_pixels([0.6, 1.2])
    static = app.live.paints["static"]
    app.drag.down(*start)
    for a in np.linspace(0.0, 1.0, 8):
        app.drag.move(*((1 - a) * start + a * drop))
    assert f.p_polar.xlim == lim  # nothing rescaled while dragging ...
    assert app.live.paints["static"] == static  # ... so no static repaint per move
    assert_allclose(app.end.value[:, 0], [0.6, 1.2])  # the tip is where it was dropped
    app.drag.up(*drop)
    assert f.p_polar.xlim != lim  # the F under the new M1 needs more room: fitted now
    assert app.live.paints["static"] == static + 1


def test_lecture_drag_says_custom_and_keeps_theta():
    app = widgets.lecture_demo("rotation 90°")
    app.theta.value = 30.0
    k = app.knob
    app.drag.down(*k.p_shape.to_pixels([0.0, 1.0]))
    app.drag.move(*k.p_shape.to_pixels([0.0, 1.5]))
    assert app.preset.value == "custom…"
    assert app.custom.layout.display == "none"  # no layout change under the pointer
    assert app.theta.value == 30.0  # a drag is not a preset change
    assert_allclose(app.M, [[0.0, -1.0], [1.5, 0.0]])
    painted = app.live.paints["live"]
    app.drag.move(*k.p_shape.to_pixels([0.0, 0.0]))  # onto the origin: singular
    assert "singular" in app.message.value
    assert_allclose(app.M, [[0.0, -1.0], [1.5, 0.0]])
    assert app.live.paints["live"] == painted
    app.drag.up()
    assert app.custom.layout.display == "flex"  # the typed pair, shown after the drag
    assert app.custom_m1.value == "0, -1; 1.5, 0"

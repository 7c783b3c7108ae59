"""The apps without a browser: widget values in, artists and messages out."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import plotting, shapes, widgets

from .conftest import needs_ipympl

PRESET_NAMES = [
    "rotation 90°",
    "rotation 180°",
    "rotation + stretch",
    "shear",
    "reflection",
    "degenerate knob",
    "near-singular",
]


pytestmark = pytest.mark.usefixtures("agg_canvas")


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
    good = app.figure.M.copy()
    app.matrix.entries[0].value = "1e300"
    assert "too large" in app.matrix.message.value
    assert_allclose(app.figure.M, good)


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


def test_knob_slider_moves_the_artists_and_the_readout():
    app = widgets.knob_explorer()
    fig = app.figure
    before = fig.shape_R.points()
    dot = fig.res_now.get_xydata().copy()
    text = app.readout.value
    app.theta.value = 35.0
    assert not np.allclose(fig.shape_R.points(), before)
    assert not np.allclose(fig.res_now.get_xydata(), dot)
    assert app.readout.value != text
    A = p2.rotation(np.radians(35.0)).T @ app.matrix.value
    assert f"{A[0, 1]:.3f}" in app.readout.value and f"{A[1, 0]:.3f}" in app.readout.value


@pytest.mark.parametrize("name", PRESET_NAMES)
def test_snap_gives_the_atan2_angle(name):
    app = widgets.knob_explorer()
    app.matrix.preset.value = name
    app.theta.value = -33.0
    app.snap.click()
    M = widgets.PRESETS[name]
    assert_allclose(app.theta.value, _atan2_deg(M), atol=1e-9)
    assert abs(app.figure.residual) < 1e-12
    assert "symmetric ✓" in app.readout.value
    assert "class='p2-residual'>0.000<" in app.readout.value


def test_knob_can_hide_the_answer_until_snap():
    app = widgets.knob_explorer(widgets.PRESETS["shear"], show_answer=False)
    star = _atan2_deg(widgets.PRESETS["shear"])
    assert f"{star:.1f}°" not in app.readout.value
    assert not app.figure.res_star.get_visible() and not app.figure.vec_star.get_visible()
    app.theta.value = round(star) + 1.0  # close, by hand
    assert "almost" in app.readout.value
    app.snap.click()
    assert f"{star:.1f}°" in app.readout.value
    assert app.figure.res_star.get_visible()
    assert "symmetric ✓" in app.readout.value


@pytest.mark.parametrize("make", ["knob", "lecture"])
def test_snap_survives_the_browser_rounding_the_slider(make):
    # the browser rounds a value set from Python to the slider step and sends it back
    if make == "knob":
        app = widgets.knob_explorer(widgets.PRESETS["shear"])
        view = app.figure
    else:
        app = widgets.lecture_demo("shear")
        view = app.knob
    app.snap.click()
    star = _atan2_deg(widgets.PRESETS["shear"])  # -26.565..., between steps
    assert_allclose(np.degrees(view.theta), star)
    app.theta.value = round(star / app.theta.step) * app.theta.step  # the echo
    assert_allclose(np.degrees(view.theta), star)
    assert abs(view.residual) < 1e-12
    assert "class='p2-residual'>0.000<" in app.readout.value
    app.theta.value = app.theta.value + 2 * app.theta.step  # a real move
    assert abs(view.residual) > 1e-3
    app.theta.value = star + 0.2 * app.theta.step  # near the old snap: a move now
    assert_allclose(np.degrees(view.theta), star + 0.2 * app.theta.step)


def test_knob_degenerate_is_explained_not_refused():
    app = widgets.knob_explorer()
    app.matrix.preset.value = "degenerate knob"
    assert app.matrix.message.value == ""
    assert "every" in app.note.value and "θ" in app.note.value
    app.theta.value = 77.0
    assert abs(app.figure.residual) < 1e-12  # any theta works
    app.matrix.set_value(np.zeros((2, 2)))  # the zero matrix is degenerate too
    assert app.figure.degenerate and "Degenerate" in app.note.value
    app.matrix.preset.value = "shear"
    assert app.note.value == ""


def test_knob_bad_entry_keeps_the_figure():
    app = widgets.knob_explorer([[0.0, -2.0], [2.0, 0.0]])
    before = app.figure.shape_M.points()
    app.matrix.entries[0].value = "two"
    assert "not a number" in app.matrix.message.value
    assert_allclose(app.figure.M, [[0.0, -2.0], [2.0, 0.0]])
    assert_allclose(app.figure.shape_M.points(), before)


def test_knob_callback_errors_become_messages(monkeypatch):
    app = widgets.knob_explorer()

    def broken(**kwargs):
        raise RuntimeError("draw failed")

    monkeypatch.setattr(app.figure, "update", broken)
    app.theta.value = 10.0  # must not raise
    assert "draw failed" in app.matrix.message.value


def test_knob_classes():
    app = widgets.knob_explorer()
    assert "p2-theta" in app.theta._dom_classes
    assert "p2-snap" in app.snap._dom_classes
    assert "p2-readout" in app.readout._dom_classes
    assert "p2-knob-figure" in app.figure.fig.canvas._dom_classes
    assert plotting.figure_widget(app.figure.fig) in app.children


# --------------------------------------------------------------------------- interpolation


def test_interp_slider_moves_the_shapes_and_the_numbers():
    app = widgets.interp_explorer()
    f = app.figure
    lerp0 = f.panels["lerp"]["now"].points()
    polar0 = f.panels["polar"]["now"].points()
    text = app.readout.value
    app.t.value = 0.5
    assert not np.allclose(f.panels["lerp"]["now"].points(), lerp0)
    assert not np.allclose(f.panels["polar"]["now"].points(), polar0)
    assert app.readout.value != text
    assert "class='p2-det-lerp'>0.500<" in app.readout.value
    assert "class='p2-det-polar'>1.000<" in app.readout.value


def test_interp_play_drives_t_and_t_moves_play():
    app = widgets.interp_explorer()
    app.play.value = 25
    assert_allclose(app.t.value, 0.25)
    assert_allclose(app.figure.t, 0.25)
    app.t.value = 0.8
    assert app.play.value == 80


def test_interp_ghosts_checkbox():
    app = widgets.interp_explorer()
    g = app.figure.panels["polar"]["ghosts"][0].artist
    assert not g.get_visible()
    app.ghosts.value = True
    assert g.get_visible()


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
    assert_allclose(app.figure.M1, good)
    assert widgets.singular_message(good) is None
    assert_allclose(
        app.figure.panels["lerp"]["now"].points(),
        shapes.letter_f() @ p2.lerp(np.eye(2), good, 0.5).T,
    )


def test_interp_singular_preset_matrix_via_set_value_is_refused():
    app = widgets.interp_explorer()
    assert not app.start.set_value([[1.0, 2.0], [2.0, 4.0]])
    assert "M0 is singular" in app.start.message.value
    assert_allclose(app.figure.M0, np.eye(2))


def test_interp_near_singular_preset_is_usable_and_new_ends_update():
    app = widgets.interp_explorer()
    app.t.value = 0.5
    app.end.preset.value = "near-singular"
    assert app.end.message.value == ""
    assert_allclose(app.figure.M1, widgets.PRESETS["near-singular"])
    app.start.preset.value = "shear"
    assert_allclose(app.figure.M0, widgets.PRESETS["shear"])
    lerp = p2.lerp(widgets.PRESETS["shear"], widgets.PRESETS["near-singular"], 0.5)
    assert_allclose(app.figure.det_lerp, np.linalg.det(lerp))
    assert f"{np.linalg.det(lerp):.3f}" in app.readout.value


def test_interp_classes():
    app = widgets.interp_explorer()
    assert "p2-t" in app.t._dom_classes
    assert "p2-readout" in app.readout._dom_classes
    assert "p2-interp-figure" in app.figure.fig.canvas._dom_classes


# --------------------------------------------------------------------------- TRS, lecture


def test_trs_explorer_shows_translation_and_the_failed_read_off():
    app = widgets.trs_explorer()
    assert "(1.50, 0.50)" in app.readout.value
    assert "not</b> a rotation" in app.readout.value
    app.matrix.preset.value = "true TRS"
    assert "here the read-off is a rotation" in app.readout.value
    assert_allclose(app.figure.scales, [1.5, 0.7])
    app.matrix.entries[2].value = "-4"  # tx
    assert_allclose(app.figure.A[0, 2], -4.0)
    assert "(-4.00, 0.50)" in app.readout.value
    app.matrix.entries[0].value = "0"
    app.matrix.entries[1].value = "0"
    assert "A is" in app.matrix.message.value  # singular linear part refused


def test_lecture_demo_builds_in_presentation_style_and_restores_it():
    app = widgets.lecture_demo()
    assert not plotting.presentation_on()
    assert app.interp.ax_area.title.get_fontsize() >= 14
    app.preset.value = "rotation 90°"
    assert_allclose(app.interp.M1, widgets.PRESETS["rotation 90°"])
    assert_allclose(app.knob.M, widgets.PRESETS["rotation 90°"])
    app.t.value = 0.5
    assert "class='p2-det-lerp'>0.50<" in app.readout.value
    app.snap.click()
    assert_allclose(app.theta.value, 90.0)
    assert "class='p2-residual'>0.000<" in app.readout.value
    app.play.value = 100
    assert_allclose(app.t.value, 1.0)


def test_apps_build_on_the_ipympl_canvas(monkeypatch):
    needs_ipympl()
    Canvas = plotting._ipympl_backend().Canvas  # a plain import would switch pyplot's backend

    monkeypatch.setenv("POLAR2D_CANVAS", "ipympl")
    knob = widgets.knob_explorer()
    interp = widgets.interp_explorer()
    assert isinstance(knob.figure.fig.canvas, Canvas)
    assert knob.figure.fig.canvas in knob.children
    assert interp.figure.fig.canvas in interp.children
    interp.t.value = 0.7
    knob.snap.click()
    assert abs(knob.figure.residual) < 1e-12
    assert_allclose(
        shapes.polygon_area(interp.figure.panels["polar"]["now"].points()),
        shapes.polygon_area(shapes.letter_f()),
    )

"""The skinning explorer: its controls, its drag, its keys, and all-or-nothing updates."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d.scene.skin as skin_scene
from polar2d.apps.skin import POSES, skin_explorer
from polar2d.scene.primitives import primitives

from .painters import assert_same_primitives


def test_the_poses_set_the_sliders_and_the_menu_follows_them():
    app = skin_explorer()
    assert app.pose.value == "right angle (90°)"
    app.pose.value = "folded (180°)"
    assert (app.phi.value, app.width.value) == (180.0, 0.8)
    assert app.model.n.collapsed and "collapsed the elbow to a point" in app.readout.value
    app.width.value = 1.0
    assert app.pose.value == "custom"  # the sliders match no pose now
    app.hotkey_widget.press("r")
    assert app.pose.value == "right angle (90°)" and app.phi.value == 90.0


@pytest.mark.parametrize("pose", list(POSES))
def test_each_pose_draws_without_a_message(pose):
    app = skin_explorer()
    app.pose.value = pose
    deg, width = POSES[pose]
    assert app.message.value == ""
    assert_allclose([np.degrees(app.model.s.phi), app.model.s.width], [deg, width])


def test_keys_bend_fold_move_the_origin_and_hide_the_curves():
    app = skin_explorer(phi=30)
    keys = app.hotkey_widget
    keys.press("ArrowRight")
    assert app.phi.value == 35.0
    keys.press("ArrowLeft"), keys.press("ArrowLeft")
    assert app.phi.value == 25.0
    keys.press("f")
    assert app.phi.value == 180.0 and app.pose.value == "folded (180°)"
    keys.press("ArrowRight")
    assert app.phi.value == 180.0  # an elbow bends no further
    keys.press("o")
    assert app.model.s.origin == "elbow" and app.origin.value == "elbow"
    assert app.model.n.moved["polar"] < 1e-12  # about the elbow, the elbow stays put
    keys.press("c")
    assert not app.model.s.curves and not app.curves.value


def test_dragging_the_hand_bends_the_elbow_towards_the_pointer():
    app = skin_explorer(phi=0)
    p = app.model.panels["polar"]
    app.drag.down(*p.to_pixels(app.model.n.hand))
    assert app.drag.active
    app.drag.move(*p.to_pixels([1.0, 1.0]))  # straight above the elbow
    assert app.phi.value == 90.0
    app.drag.move(*p.to_pixels([0.0, 0.0001]))  # back along the upper arm
    assert app.phi.value == 180.0
    app.drag.up(*p.to_pixels([2.0, -1.0]))  # below the arm: the nearer end, straight
    assert app.phi.value == 0.0 and not app.drag.active
    app.drag.move(*p.to_pixels([1.0, 1.0]))  # a move after the release does nothing
    assert app.phi.value == 0.0


def test_a_press_away_from_the_hand_drags_nothing():
    app = skin_explorer(phi=45)
    app.drag.down(5.0, 5.0)
    assert not app.drag.active
    app.drag.move(300.0, 300.0)
    assert app.phi.value == 45.0


def test_play_sweeps_phi_over_0_to_180_and_starts_again_at_the_end():
    app = skin_explorer(phi=0)
    player = app.player
    assert player.t_of(0) == 0.0 and player.t_of(player.widget.max) == 180.0
    app.play.value = player.hold + player.steps // 2
    assert app.phi.value == 90.0
    app.phi.value = 180.0
    assert player.t_of(app.play.value) == 180.0
    player.toggle()  # at the end: Play starts again from the start
    assert app.play.playing and app.play.value == 0
    player.toggle()
    assert not app.play.playing


def _fails(name):
    def failing(*args, **kwargs):
        raise RuntimeError(f"{name} failed")

    return failing


CALLS = ["blend_linear", "blend_polar", "blend_dual", "centre_of_rotation", "strip_area",
         "polyline_length", "falloff_weights", "elbow_bones", "singular_kind", "det2"]  # fmt: skip


@pytest.mark.parametrize("call", CALLS)
@pytest.mark.parametrize("change", [{"phi": 2.0}, {"width": 1.5}, {"origin": "elbow"}])
def test_a_failing_maths_call_leaves_the_scene_as_it_was(call, change, monkeypatch):
    app = skin_explorer()
    m = app.model
    state, numbers = m.state(), m.n
    pic = primitives(m.scene, "live")
    monkeypatch.setattr(skin_scene, call, _fails(call))
    with pytest.raises(RuntimeError, match=f"{call} failed"):
        m.update(**change)
    assert m.state() == state and m.n is numbers
    assert_same_primitives(primitives(m.scene, "live"), pic)


def test_the_curves_are_computed_again_only_when_the_width_or_origin_changes():
    app = skin_explorer()
    curves = app.model.n.curve_area
    app.phi.value = 120.0
    assert app.model.n.curve_area is curves
    app.width.value = 1.2
    assert app.model.n.curve_area is not curves


def test_bad_state_is_refused_with_a_message():
    m = skin_explorer().model
    with pytest.raises(ValueError, match="origin must be one of"):
        m.update(origin="hip")
    with pytest.raises(ValueError, match="must be finite"):
        m.update(phi=float("nan"))
    with pytest.raises(TypeError, match="unknown state"):
        m.update(theta=1.0)
    m.update(phi=7.0, width=-3.0)  # out of range: clamped to what the sliders allow
    assert (m.s.phi, m.s.width) == (np.pi, 0.0)


def test_the_numbers_can_wait_for_their_question():
    m = skin_explorer().model
    m.update(phi=np.pi, numbers=False)
    texts = [it.text for p in m.panels.values() for it in p.live if hasattr(it, "text")]
    assert "elbow det = ?" in texts and "length = ?" in texts
    assert not any("collapsed" in t or "0.000" in t for t in texts)
    m.update(numbers=True)
    texts = [it.text for p in m.panels.values() for it in p.live if hasattr(it, "text")]
    assert "elbow det = 0.000" in texts and "collapsed to a point" in texts


def test_the_page_shows_the_curves_even_when_the_app_hides_them(tmp_path):
    app = skin_explorer(curves=False)
    frames = app.sweep_frames(5)
    assert [c["curves"] for _, c in frames] == [True] * 5
    assert [round(float(np.degrees(c["phi"]))) for _, c in frames] == [0, 45, 90, 135, 180]
    app.save_html(tmp_path / "page.html", frames=5)
    assert app.model.s.curves is False  # and the app is put back as it was

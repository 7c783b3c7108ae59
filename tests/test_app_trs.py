"""The TRS explorer: decompose T, R, S, interpolate each part, compose -- animated."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import polar2d as p2  # noqa: E402
from polar2d import shapes  # noqa: E402
from polar2d.apps.trs import TRSExplorer, trs_explorer  # noqa: E402
from polar2d.paint.palette import themed  # noqa: E402
from polar2d.presets import TRS_PRESETS  # noqa: E402
from polar2d.scene.trs import TRS_LAYOUT, TRSScene  # noqa: E402
from polar2d.style import NOTEBOOK  # noqa: E402

from .conftest import fail_once  # noqa: E402
from .painters import assert_same_primitives, paint_both_ways  # noqa: E402

ROT90 = TRS_PRESETS["rotation 90° + translation"]


@pytest.fixture
def app():
    return trs_explorer()


def test_defaults(app):
    assert isinstance(app, TRSExplorer)
    assert np.allclose(app.model.A, TRS_PRESETS["shear + translation"])
    assert np.allclose(app.model.A0, np.eye(3))
    assert app.matrix.preset.value == "shear + translation"
    assert "p2-trs-explorer" in app._dom_classes
    assert "p2-trs-figure" in app.live.widget._dom_classes
    assert "p2-ghosts" in app.ghosts._dom_classes
    assert "p2-readout" in app.readout._dom_classes
    assert app.player.widget.repeat is False
    assert (app.live.widget.width, app.live.widget.height) == TRS_LAYOUT.size == (1800, 668)
    assert app.model.t == 0.0
    assert np.allclose(app.model.M_polar, np.eye(3))


def test_rotation_90_halfway(app):
    app.matrix.preset.value = "rotation 90° + translation"
    app.t.value = 0.5
    f = app.model
    assert f.t == 0.5
    assert f.det_polar == pytest.approx(1.0)
    assert f.det_lerp == pytest.approx(0.5)
    assert np.allclose(f.T_t, [1.0, 0.0])  # halfway along the translation
    assert np.degrees(f.theta_t) == pytest.approx(45.0)
    assert np.allclose(f.S_t, np.eye(2))
    assert np.allclose(f.M_lerp, 0.5 * (np.eye(3) + ROT90))
    assert np.allclose(f.M_polar, p2.compose(f.T_t, p2.rotation(f.theta_t), f.S_t))
    assert np.allclose(f.M_polar, p2.interp_polar(np.eye(3), ROT90, 0.5))


@pytest.mark.parametrize("name", list(TRS_PRESETS))
@pytest.mark.parametrize("t", [0.0, 0.3, 1.0])
def test_parts_compose_to_the_pipeline(name, t):
    A0 = TRS_PRESETS["true TRS"] if name != "true TRS" else np.eye(3)
    A1 = TRS_PRESETS[name]
    T, theta, S = p2.interp_polar_parts(A0, A1, t)
    assert np.allclose(p2.compose(T, p2.rotation(theta), S), p2.interp_polar(A0, A1, t))


@pytest.mark.parametrize("name", list(TRS_PRESETS))
def test_view_covers_every_frame(name):
    f = TRSScene(np.eye(3), TRS_PRESETS[name], 0.0, NOTEBOOK)
    F = shapes.letter_f()
    view0 = (f.p_lerp.xlim, f.p_lerp.ylim)
    for t in np.linspace(0, 1, 21):
        f.update(t=t)
        assert (f.p_lerp.xlim, f.p_lerp.ylim) == view0  # fixed while t moves
        assert (f.p_trs.xlim, f.p_trs.ylim) == view0
        for M in (f.M_lerp, f.M_polar):
            P = shapes.transform(M, F)
            assert P[:, 0].min() > view0[0][0] and P[:, 0].max() < view0[0][1]
            assert P[:, 1].min() > view0[1][0] and P[:, 1].max() < view0[1][1]


def test_end_readout_and_old_doctest(app):
    G = app.model.R_trs.T @ app.model.R_trs
    assert abs(G[0, 1]) > 0.5
    assert "not</b> a rotation" in app.readout.value
    app.matrix.preset.value = "true TRS"
    G = app.model.R_trs.T @ app.model.R_trs
    assert abs(G[0, 1]) < 1e-12
    assert "here the read-off is a rotation" in app.readout.value
    assert np.allclose(app.model.scales, [1.5, 0.7])
    assert np.allclose(app.model.R_polar @ app.model.S_polar, TRS_PRESETS["true TRS"][:2, :2])
    assert "p2-trs-table" in app.readout.value


def _current_f(panel):
    return [it.points for it in panel.live if getattr(it, "alpha", 0) == 0.35][-1]


def test_presets_change_the_scene(app):
    app.t.value = 0.5
    seen = [_current_f(app.model.p_trs)]
    texts = {tuple(getattr(it, "text", "") for it in app.model.p_parts.live)}
    for name in ["true TRS", "rotation 90° + translation", "stretch, rotate, shear"]:
        app.matrix.preset.value = name
        assert np.allclose(app.model.A1, TRS_PRESETS[name])
        F = _current_f(app.model.p_trs)
        assert not any(np.allclose(F, G) for G in seen)
        seen.append(F)
        texts.add(tuple(getattr(it, "text", "") for it in app.model.p_parts.live))
    assert len(texts) == 4


def test_start_keyframe(app):
    app.start.preset.value = "true TRS"
    assert np.allclose(app.model.A0, TRS_PRESETS["true TRS"])
    app.t.value = 0.0
    assert np.allclose(app.model.M_polar, TRS_PRESETS["true TRS"])
    assert np.allclose(app.model.T_t, TRS_PRESETS["true TRS"][:2, 2])


def test_bad_entry_keeps_the_state(app):
    app.t.value = 0.4
    A = app.model.A1.copy()
    app.matrix.entries[0].value = "abc"
    assert "not a number" in app.matrix.message.value
    assert np.allclose(app.model.A1, A)
    # a singular end is refused with the input's message
    app.matrix.entries[0].value = "0"
    app.matrix.entries[1].value = "0"
    assert app.matrix.message.value.startswith("A1 is")
    assert np.allclose(app.model.A1, A)
    assert app.model.t == 0.4
    app.start.set_value([[1, 2, 0], [2, 4, 0], [0, 0, 1]])
    assert app.start.message.value.startswith("A0 is singular")
    assert np.allclose(app.model.A0, np.eye(3))


def test_ghosts_add_frames(app):
    n = len(app.model.p_trs.live)
    app.ghosts.value = True
    assert app.model.ghosts
    assert len(app.model.p_trs.live) == n + 3
    app.ghosts.value = False
    assert len(app.model.p_trs.live) == n


def test_hotkeys(app):
    keys = app.hotkey_widget
    keys.press("ArrowRight")
    assert app.t.value == pytest.approx(0.05)
    assert app.model.t == pytest.approx(0.05)
    keys.press("ArrowRight")
    keys.press("ArrowLeft")
    assert app.t.value == pytest.approx(0.05)
    keys.press("ArrowLeft")
    keys.press("ArrowLeft")
    assert app.t.value == 0.0  # kept in 0..1
    keys.press("Space")
    assert app.player.widget.playing
    keys.press("Space")
    assert not app.player.widget.playing
    app.matrix.preset.value = "true TRS"
    app.t.value = 0.7
    keys.press("r")
    assert app.t.value == 0.0
    assert np.allclose(app.model.A1, TRS_PRESETS["shear + translation"])
    assert keys.pressed == ["ArrowRight"] * 2 + ["ArrowLeft"] * 3 + ["Space"] * 2 + ["r"]


def test_player_drives_t(app):
    play = app.player
    play.widget.value = play.hold + play.steps // 2
    assert app.model.t == pytest.approx(0.5)
    play.widget.value = play.widget.max
    assert app.model.t == 1.0


def test_callback_errors_become_messages(app, monkeypatch):
    def boom(**kw):
        raise RuntimeError("boom")

    monkeypatch.setattr(app.model, "update", boom)
    app.t.value = 0.3
    assert "boom" in app.message.value


def test_savefig_writes_a_png(app, tmp_path):
    app.t.value = 0.5
    app.ghosts.value = True
    path = app.savefig(tmp_path / "trs.png")
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 10_000


def test_both_painters_paint_the_same_scene(app, monkeypatch):
    app.matrix.preset.value = "rotation 90° + translation"
    app.ghosts.value = True
    app.t.value = 0.35
    _, file_live, canvas_live, _ = paint_both_ways(monkeypatch, app.model.scene)
    assert_same_primitives(file_live, canvas_live)
    assert_same_primitives(canvas_live, themed(app.model.scene, "live"))


def test_a_failing_end_keeps_the_picture(app, monkeypatch):
    import polar2d.scene.trs as scene_trs

    A = app.model.A1.copy()
    fail_once(monkeypatch, scene_trs, "polar_keys")
    app.matrix.preset.value = "true TRS"
    assert "flaky" in app.matrix.message.value
    assert np.allclose(app.model.A1, A)
    assert np.allclose(app.matrix.value, A)

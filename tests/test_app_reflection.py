"""The reflection explorer: det M < 0 as R S (R a rotation) and as Q P (Q a reflection)."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from polar2d.apps.reflection import ReflectionExplorer, reflection_explorer  # noqa: E402
from polar2d.paint.palette import themed  # noqa: E402
from polar2d.presets import PRESETS  # noqa: E402
from polar2d.scene.reflection import ReflectionScene  # noqa: E402
from polar2d.style import NOTEBOOK  # noqa: E402

from .conftest import fail_once  # noqa: E402
from .painters import assert_same_primitives, paint_both_ways  # noqa: E402


@pytest.fixture
def app():
    return reflection_explorer()


def test_defaults(app):
    assert isinstance(app, ReflectionExplorer)
    assert np.allclose(app.model.M, PRESETS["reflection"])
    assert "p2-reflection-figure" in app.live.widget._dom_classes
    assert "p2-readout" in app.readout._dom_classes
    assert (app.live.widget.width, app.live.widget.height) == (1800, 720)


@pytest.mark.parametrize("name", ["reflection", "degenerate knob"])
def test_both_forms(name):
    f = ReflectionScene(PRESETS[name], NOTEBOOK)
    M = PRESETS[name]
    assert np.allclose(f.R @ f.S, M) and np.allclose(f.Q @ f.P, M)
    assert f.det_M < 0
    assert f.det_R == pytest.approx(1.0)
    assert f.det_Q == pytest.approx(-1.0)
    assert np.allclose(f.R.T @ f.R, np.eye(2)) and np.allclose(f.Q.T @ f.Q, np.eye(2))
    assert np.allclose(f.S, f.S.T) and np.allclose(f.P, f.P.T)
    assert f.eig_S[0] > 0 > f.eig_S[1]  # one negative eigenvalue: S flips
    assert f.eig_P[1] >= 0  # positive semidefinite
    assert np.allclose(np.abs(f.eig_S), f.eig_P)
    # Q reflects in its mirror line: the line's direction is kept
    a = np.radians(f.mirror_deg)
    u = np.array([np.cos(a), np.sin(a)])
    assert np.allclose(f.Q @ u, u)


def test_the_negative_axis_is_dashed():
    f = ReflectionScene(PRESETS["reflection"], NOTEBOOK)
    dashed = [it for it in f.p_S.live if getattr(it, "dash", None)]
    assert len(dashed) == 1
    assert not [it for it in f.p_P.live if getattr(it, "dash", None)]
    texts = " ".join(getattr(it, "text", "") for it in f.scene.panels["refl_P"].live)
    assert "det Q = -1.000" in texts and "1.200, 0.800" in texts
    texts = " ".join(getattr(it, "text", "") for it in f.p_S.live)
    assert "det R = 1.000" in texts and "1.200, -0.800" in texts


def test_det_positive_forms_agree(app):
    app.matrix.preset.value = "rotation + stretch"
    f = app.model
    assert f.det_M > 0
    assert np.allclose(f.Q, f.R) and np.allclose(f.P, f.S)
    assert f.mirror_deg is None
    assert f.p_refl.title == "M = Q P, Q orthogonal"
    app.matrix.preset.value = "reflection"
    assert app.model.p_refl.title == "M = Q P, Q a reflection"


def test_presets_change_the_scene(app):
    before = [it.points.copy() for it in app.model.p_rot.live if hasattr(it, "points")]
    app.matrix.preset.value = "degenerate knob"
    after = [it.points for it in app.model.p_rot.live if hasattr(it, "points")]
    assert not all(np.allclose(a, b) for a, b in zip(before, after, strict=False))
    assert np.allclose(app.model.M, PRESETS["degenerate knob"])


def test_bad_entry_keeps_the_state(app):
    M = app.model.M.copy()
    app.matrix.entries[0].value = "x"
    assert "not a number" in app.matrix.message.value
    assert np.allclose(app.model.M, M)
    app.matrix.set_value([[1, 2], [2, 4]])
    assert app.matrix.message.value.startswith("M is singular")
    assert np.allclose(app.model.M, M)


def test_typed_matrix_and_reset(app):
    app.matrix.set_value([[0, 2], [1, 0]])  # det -2
    assert app.model.det_M == pytest.approx(-2.0)
    assert np.allclose(app.model.Q @ app.model.P, [[0, 2], [1, 0]])
    assert "Q = " in app.readout.value
    app.hotkey_widget.press("r")
    assert np.allclose(app.model.M, PRESETS["reflection"])


def test_savefig_writes_a_png(app, tmp_path):
    data = open(app.savefig(tmp_path / "refl.png"), "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"


def test_both_painters_paint_the_same_scene(app, monkeypatch):
    _, file_live, canvas_live, _ = paint_both_ways(monkeypatch, app.model.scene)
    assert_same_primitives(file_live, canvas_live)
    assert_same_primitives(canvas_live, themed(app.model.scene, "live"))


def test_a_failing_matrix_keeps_the_picture(app, monkeypatch):
    import polar2d.scene.reflection as scene_refl

    M = app.model.M.copy()
    fail_once(monkeypatch, scene_refl, "polar")
    app.matrix.preset.value = "shear"
    assert "flaky" in app.matrix.message.value
    assert np.allclose(app.model.M, M)

"""Lesson 7's 3D view without a browser: the F, the scene, both painters, the controls."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from polar2d import shapes3d
from polar2d.apps import view3d
from polar2d.scene import solid as scene3d
from polar2d.scene.core import Poly, Text
from polar2d.style import ROLE

from .painters import assert_same_primitives, paint_both_ways


def test_block_f_normals_point_outwards():
    f = shapes3d.block_f()
    for face, n in zip(f.faces, f.normals, strict=True):
        P = f.vertices[face]
        # Newell's normal of the counter-clockwise face agrees with the stored one
        newell = sum(np.cross(P[i], P[(i + 1) % len(P)]) for i in range(len(P)))
        assert_allclose(newell / np.linalg.norm(newell), n, atol=1e-12)


def test_view_builds_and_moves_with_t_in_every_preset():
    view = view3d.interp3d_view()
    assert view.canvas.width == 1600 and view.canvas.height == 700
    assert view.canvas.layout.width == "100%"
    assert "p2-view3d-canvas" in view.canvas._dom_classes
    assert "p2-t" in view.t._dom_classes and "p2-play" in view.play._dom_classes
    for name in view3d.PRESETS_3D:
        view.preset.value = name
        for t in np.linspace(0, 1, 11):
            view.t.value = float(t)
            assert view.message.value == "", (name, t, view.message.value)
    view.play.value = view.player.hold + view.player.steps // 2  # Play drives t
    assert view.t.value == pytest.approx(0.5)
    assert view.model.det_polar == pytest.approx(1.0)


def test_a_t_step_repaints_only_the_live_layer():
    view = view3d.interp3d_view()
    before = dict(view.live.paints)
    for t in (0.1, 0.2, 0.3):
        view.t.value = t
    assert view.live.paints["static"] == before["static"]
    assert view.live.paints["live"] == before["live"] + 3
    view.preset.value = "pose to pose"  # new key frames: new outlines behind
    assert view.live.paints["static"] == before["static"] + 1


@pytest.mark.parametrize(
    "preset, naive_det",
    [("120° about a tilted axis", 0.25), ("180° about the vertical axis", 0.0)],
)
def test_halfway_determinants(preset, naive_det):
    # between two rotations: det of the naive blend is cos^2(phi / 2); polar keeps 1
    view = view3d.interp3d_view(preset=preset, t=0.5)
    assert view.model.det_lerp == pytest.approx(naive_det, abs=1e-12)
    assert view.model.det_polar == pytest.approx(1.0, abs=1e-12)
    assert f"{naive_det:.3f}" in view.readout.value


def test_faces_culled_and_sorted():
    f = shapes3d.block_f()
    polys, det = scene3d.solid_faces(f, np.eye(3), ROLE["polar"])
    assert det == 1.0
    # the camera looks from the front, a little from the right and above: the front,
    # some sides, never the back
    assert 3 <= len(polys) < len(f.faces)
    front, _ = scene3d._project(f.vertices[f.faces[0]])
    back, _ = scene3d._project(f.vertices[f.faces[1]])
    assert any(np.array_equal(p.points, front) for p in polys)
    assert not any(np.array_equal(p.points, back) for p in polys)
    # half a turn about the vertical: now the back shows and the front is culled
    polys, _ = scene3d.solid_faces(f, np.diag([-1.0, 1.0, -1.0]), ROLE["polar"])
    back, _ = scene3d._project(f.vertices[f.faces[1]] * [-1, 1, -1])
    assert any(p.points.shape == back.shape and np.allclose(p.points, back) for p in polys)
    # a flattened F (the half turn, halfway) keeps every face and draws thick edges
    polys, det = scene3d.solid_faces(f, np.diag([0.0, 1.0, 0.0]), ROLE["lerp"])
    assert det == 0.0 and len(polys) == len(f.faces) and all(p.lw > 5 for p in polys)


def test_scene_uses_the_style_roles():
    model = scene3d.build_scene(*view3d.PRESETS_3D["120° about a tilted axis"][:2], 0.5)
    items = [it for p in model.scene.panels.values() for it in p.static]
    titles = {it.text: it.color for it in items if isinstance(it, Text)}
    assert titles["naive lerp"] == ROLE["lerp"]
    assert titles["polar: slerp R, lerp S"] == ROLE["polar"]
    refs = [it for it in model.scene["lerp"].static if isinstance(it, Poly)]
    assert len(refs) == 2 and all(it.edge == ROLE["ref"] for it in refs)
    dets = [it for it in model.scene["polar"].live if isinstance(it, Text)]
    assert [d.text for d in dets] == ["det = 1.000"]


@pytest.mark.parametrize("preset", list(view3d.PRESETS_3D))
def test_both_painters_get_the_same_polygons(monkeypatch, preset):
    M0, M1, axis = view3d.PRESETS_3D[preset]
    scene = scene3d.build_scene(M0, M1, 0.37, axis).scene
    file_static, file_live, canvas_live, _ = paint_both_ways(monkeypatch, scene)
    polys = [p for p in canvas_live if p.kind == "poly"]
    assert len(polys) > 5
    assert_same_primitives(file_live, canvas_live)
    assert len(file_static) >= 8  # titles, formulas, outlines, the divider, the note


def test_savefig_writes_the_png(tmp_path):
    view = view3d.interp3d_view(preset="rotation + stretch", t=0.5)
    path = view.savefig(tmp_path / "frame.png")
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    from matplotlib.image import imread

    img = imread(path)
    assert img.shape[:2] == (700, 1600)
    # both panel colours are in the picture
    rgb = (img[..., :3] * 255).round().reshape(-1, 3)
    for colour in (ROLE["lerp"], ROLE["polar"]):
        target = np.array([int(colour[i : i + 2], 16) for i in (1, 3, 5)])
        assert (np.abs(rgb - target).max(axis=1) < 40).any(), colour


def test_errors_become_a_message(monkeypatch):
    view = view3d.interp3d_view()

    def boom(*args, **kwargs):
        raise RuntimeError("projection failed")

    monkeypatch.setattr(scene3d, "solid_faces", boom)
    view.t.value = 0.4  # must not raise
    assert "projection failed" in view.message.value
    assert "Something went wrong" in view.message.value
    monkeypatch.undo()
    view.t.value = 0.5
    assert view.message.value == ""


def test_bad_preset_is_refused():
    with pytest.raises(ValueError, match="preset must be one of"):
        view3d.interp3d_view(preset="nope")


def test_scene_module_is_numpy_only():
    import subprocess
    import sys

    code = (
        "import sys, polar2d.scene.solid; "
        "bad = [m for m in ('matplotlib', 'ipywidgets', 'ipycanvas') if m in sys.modules]; "
        "print(bad)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout

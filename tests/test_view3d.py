"""Lesson 7's 3D view without a browser: the F, the scene, both painters, the controls."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import shapes3d
from polar2d.apps import view3d
from polar2d.scene import solid as scene3d
from polar2d.scene.core import Path, Poly, Text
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
    # new key frames and a new view angle move the outlines and the axis: live items too
    view.preset.value = "pose to pose"
    view.hotkey_widget.press("l")
    assert view.live.paints["static"] == before["static"]
    assert view.live.paints["live"] == before["live"] + 5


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
    refs = [it for it in model.scene["lerp"].live if isinstance(it, Poly) and it.dash]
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
    assert len(file_static) == 6  # titles, formulas, the divider, the note
    dashed = [p for p in canvas_live if p.kind == "poly" and p.dash]
    assert len(dashed) == 4  # the F at t = 0 and t = 1, in both panels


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


# --------------------------------------------------------------------------- the orbit


def _axis_path(panel):
    (path,) = [it for it in panel.live if isinstance(it, Path) and it.dash == (18, 6, 3, 6)]
    return path


def test_the_view_angle_is_state_and_turns_the_picture():
    view = view3d.interp3d_view(t=0.3)
    start = view.state()
    assert (start["azimuth"], start["elevation"]) == (scene3d.AZIMUTH, scene3d.ELEVATION)
    faces = [it.points.copy() for it in view.model.p_polar.live if isinstance(it, Poly)]
    view.hotkey_widget.press("l")
    view.hotkey_widget.press("i")
    assert view.view_angle() == (scene3d.AZIMUTH + 10, scene3d.ELEVATION + 10)
    moved = [it.points for it in view.model.p_polar.live if isinstance(it, Poly)]
    assert len(moved) != len(faces) or not all(
        np.allclose(a, b) for a, b in zip(faces, moved, strict=True)
    )
    view.hotkey_widget.press("j")
    view.hotkey_widget.press("k")
    assert view.view_angle() == pytest.approx((scene3d.AZIMUTH, scene3d.ELEVATION))
    # t, the key frames and the determinants do not depend on the view
    assert view.model.det_polar == pytest.approx(1.0)
    view.orbit_to(120.0, -40.0)
    assert view.t.value == 0.3 and view.state()["M1"] == pytest.approx(start["M1"])
    view.t.value = 0.8
    view.hotkey_widget.press("r")  # reset turns the view back, and t
    assert view.view_angle() == (scene3d.AZIMUTH, scene3d.ELEVATION)
    assert view.t.value == 0.3


def test_view_angle_wraps_and_clips():
    model = scene3d.build_scene(*view3d.PRESETS_3D["rotation + stretch"][:2], 0.5)
    model.update(azimuth=190.0, elevation=120.0)
    assert model.azimuth == pytest.approx(-170.0)
    assert model.elevation == scene3d.MAX_ELEVATION
    model.update(azimuth=-180.0, elevation=-200.0)
    assert (model.azimuth, model.elevation) == (180.0, -scene3d.MAX_ELEVATION)
    with pytest.raises(ValueError, match="view angle"):
        model.update(azimuth=float("nan"))
    assert model.azimuth == 180.0  # a refused angle changes nothing


def test_looking_along_the_axis_shows_it_as_a_point():
    """From the side the axis is a long line; looking down it, a point -- and the F
    turned about it keeps every length along it (nothing shrinks along the axis)."""
    M0, M1, axis = view3d.PRESETS_3D["180° about the vertical axis"]
    model = scene3d.build_scene(M0, M1, 0.5, axis, azimuth=0.0, elevation=0.0)
    ends = _axis_path(model.p_lerp).points
    side = np.hypot(*np.ptp(ends, axis=0))
    assert np.ptp(ends[:, 0]) < 1e-9 and side > 2.0  # upright, long
    model.update(elevation=scene3d.MAX_ELEVATION)  # from (nearly) above: short
    assert np.hypot(*np.ptp(_axis_path(model.p_lerp).points, axis=0)) < 0.25 * side
    # the naive blend at t = 0.5 is the stick [[0, 0, 0], [0, 1, 0], [0, 0, 0]]: height kept
    assert_allclose(p2.lerp(M0, M1, 0.5) @ [0, 1, 0], [0, 1, 0], atol=1e-12)


@pytest.mark.parametrize("preset", [p for p, v in view3d.PRESETS_3D.items() if v[2]])
@pytest.mark.parametrize("azimuth", [-150.0, -28.0, 0.0, 60.0, 180.0])
@pytest.mark.parametrize("elevation", [-60.0, 18.0, 80.0])
def test_the_axis_is_drawn_over_the_faces_in_every_view(preset, azimuth, elevation):
    M0, M1, axis = view3d.PRESETS_3D[preset]
    model = scene3d.build_scene(M0, M1, 0.4, axis, azimuth=azimuth, elevation=elevation)
    for panel in (model.p_lerp, model.p_polar):
        kinds = [type(it).__name__ for it in panel.live]
        path = _axis_path(panel)
        last_face = max(i for i, it in enumerate(panel.live) if isinstance(it, Poly))
        assert panel.live.index(path) > last_face, kinds  # painted after every face
        assert path.color == ROLE["ink"]
        # inside the panel, so that no painter clips it away
        (x0, x1), (y0, y1) = panel.xlim, panel.ylim
        assert (path.points[:, 0] >= x0).all() and (path.points[:, 0] <= x1).all()
        assert (path.points[:, 1] >= y0).all() and (path.points[:, 1] <= y1).all()


def test_dragging_the_picture_orbits_the_view():
    view = view3d.interp3d_view()
    az, el = view.view_angle()
    view.orbit.down(400.0, 300.0)
    view.orbit.move(450.0, 300.0)  # 50 picture pixels to the right
    assert view.view_angle() == pytest.approx((az + 50 * view3d.DRAG_STEP, el))
    view.orbit.up(450.0, 340.0)  # and 40 down, where the button is let go
    assert view.view_angle() == pytest.approx((az + 10.0, el + 8.0))
    view.orbit.move(600.0, 600.0)  # the button is up: nothing moves
    assert view.view_angle() == pytest.approx((az + 10.0, el + 8.0))


def test_a_failed_orbit_rolls_back(monkeypatch):
    view = view3d.interp3d_view()
    angle = view.view_angle()

    def boom(*args, **kwargs):
        raise RuntimeError("projection failed")

    monkeypatch.setattr(scene3d, "solid_faces", boom)
    view.hotkey_widget.press("l")
    assert "projection failed" in view.message.value
    monkeypatch.undo()
    assert view.view_angle() == angle  # the model is as it was, and so is the picture
    view.hotkey_widget.press("l")
    assert view.message.value == "" and view.view_angle()[0] == angle[0] + 10


def test_the_orbit_keys_leave_t_and_space_alone():
    view = view3d.interp3d_view()
    keys = view.hotkey_widget.key_names
    assert {"j", "l", "i", "k"} <= set(keys) and {"Space", "ArrowLeft", "ArrowRight"} <= set(keys)
    assert len(keys) == len(set(keys))
    assert "J/L" in view.hotkey_widget.legend and "I/K" in view.hotkey_widget.legend

"""Lesson 7's 3D view without a browser: the scene, both painters, the controls."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from polar2d import scene3d, shapes3d, view3d

pytestmark = pytest.mark.usefixtures("agg_canvas")


def test_block_f_normals_point_outwards():
    f = shapes3d.block_f()
    centre = f.vertices.mean(axis=0)
    for face, n in zip(f.faces, f.normals, strict=True):
        P = f.vertices[face]
        # Newell's normal of the counter-clockwise face agrees with the stored one
        newell = sum(np.cross(P[i], P[(i + 1) % len(P)]) for i in range(len(P)))
        assert_allclose(newell / np.linalg.norm(newell), n, atol=1e-12)
        # the face lies on the far side of its plane from the inside of the solid
        assert np.dot(P.mean(axis=0) - centre, n) > 0 or abs(n[2]) < 1


def test_view_builds_and_moves_with_t_in_every_preset():
    view = view3d.interp3d_view()
    assert view.canvas.width == 1600 and view.canvas.height == 700
    assert view.canvas.layout.width == "100%"
    assert "p2-t" in view.t._dom_classes and "p2-play" in view.play._dom_classes
    for name in view3d.PRESETS_3D:
        view.preset.value = name
        for t in np.linspace(0, 1, 11):
            view.t.value = float(t)
            assert view.message.value == "", (name, t, view.message.value)
    view.play.value = view.player.hold + view.player.steps // 2  # Play drives t
    assert view.t.value == pytest.approx(0.5)
    assert view.scene().info["det_polar"] == pytest.approx(1.0)


@pytest.mark.parametrize(
    "preset, naive_det",
    [("120° about a tilted axis", 0.25), ("180° about the vertical axis", 0.0)],
)
def test_halfway_determinants(preset, naive_det):
    # between two rotations: det of the naive blend is cos^2(phi / 2); polar keeps 1
    view = view3d.interp3d_view(preset=preset, t=0.5)
    info = view.scene().info
    assert info["det_lerp"] == pytest.approx(naive_det, abs=1e-12)
    assert info["det_polar"] == pytest.approx(1.0, abs=1e-12)
    assert f"{naive_det:.3f}" in view.readout.value


def test_faces_culled_and_sorted_at_the_start():
    f = shapes3d.block_f()
    scene = scene3d.Scene()
    scene3d._add_solid(scene, f, np.eye(3), "#0072B2", (400, 350))
    # the camera looks from the front, a little from the right and above: the front,
    # some sides, never the back
    assert 3 <= len(scene.items) < len(f.faces)
    front, _ = scene3d._project(f.vertices[f.faces[0]], (400, 350))
    assert any(np.array_equal(it["points"], front) for it in scene.items)
    back, _ = scene3d._project(f.vertices[f.faces[1]], (400, 350))
    assert not any(np.array_equal(it["points"], back) for it in scene.items)
    # half a turn about the vertical: now the back shows and the front is culled
    scene = scene3d.Scene()
    scene3d._add_solid(scene, f, np.diag([-1.0, 1.0, -1.0]), "#0072B2", (400, 350))
    back, _ = scene3d._project(f.vertices[f.faces[1]] * [-1, 1, -1], (400, 350))
    assert any(
        it["points"].shape == back.shape and np.allclose(it["points"], back) for it in scene.items
    )


class RecordingCanvas:
    """Stands in for an ipycanvas Canvas and records the polygons it is sent."""

    def __init__(self):
        self.polygons = []

    def fill_polygon(self, points):
        self.polygons.append(("fill", np.asarray(points)))

    def stroke_polygon(self, points):
        self.polygons.append(("stroke", np.asarray(points)))

    def stroke_line(self, x0, y0, x1, y1):
        self.polygons.append(("stroke", np.array([[x0, y0], [x1, y1]])))

    def __getattr__(self, name):  # clear, fill_text, set_line_dash, ...
        return lambda *args, **kwargs: None


@pytest.mark.parametrize("preset", list(view3d.PRESETS_3D))
def test_both_painters_receive_the_same_polygons(preset):
    from matplotlib.figure import Figure
    from matplotlib.patches import Polygon

    M0, M1, axis = view3d.PRESETS_3D[preset]
    scene = view3d.build_scene(M0, M1, 0.37, axis)
    canvas = RecordingCanvas()
    view3d.paint_canvas(canvas, scene)
    live = []
    for kind, pts in canvas.polygons:  # a filled and stroked face arrives twice
        if not live or kind == "fill" or not np.array_equal(live[-1], pts):
            live.append(pts)
    fig = Figure(figsize=(16, 7), dpi=100)
    ax = fig.add_axes((0, 0, 1, 1))
    view3d.paint_matplotlib(ax, scene)
    patches = [p for p in ax.patches if isinstance(p, Polygon)]
    filed = [p.get_xy()[: len(s)] for p, s in zip(patches, scene.polygons(), strict=True)]
    assert len(live) == len(filed) == len(scene.polygons()) > 10
    for a, b in zip(live, filed, strict=True):
        assert_allclose(a, b)
    # and the text both show
    texts = [t.get_text() for t in ax.texts]
    assert any(t.startswith("det = ") for t in texts)


def test_canvas_painter_drives_a_real_ipycanvas():
    from ipycanvas import Canvas

    canvas = Canvas(width=view3d.WIDTH, height=view3d.HEIGHT)
    sent = []
    canvas.fill_polygon = lambda pts: sent.append(np.asarray(pts))
    M0, M1, axis = view3d.PRESETS_3D["pose to pose"]
    scene = view3d.build_scene(M0, M1, 0.5, axis)
    view3d.paint_canvas(canvas, scene)
    fills = [it["points"] for it in scene.items if it["kind"] == "polygon" and it["fill"]]
    assert len(sent) == len(fills)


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
    for colour in ("#D55E00", "#0072B2"):
        target = np.array([int(colour[i : i + 2], 16) for i in (1, 3, 5)])
        assert (np.abs(rgb - target).max(axis=1) < 40).any(), colour


def test_client_ready_repaints():
    view = view3d.interp3d_view()
    painted = []
    original = view3d.paint_canvas
    try:
        view3d.paint_canvas = lambda canvas, scene: painted.append(scene)
        view.canvas._client_ready_callbacks()
    finally:
        view3d.paint_canvas = original
    assert len(painted) == 1


def test_errors_become_a_message(monkeypatch):
    view = view3d.interp3d_view()

    def boom(*args, **kwargs):
        raise RuntimeError("projection failed")

    monkeypatch.setattr(view3d, "build_scene", boom)
    view.t.value = 0.4  # must not raise
    assert "projection failed" in view.message.value
    assert "Something went wrong" in view.message.value
    monkeypatch.undo()
    view.t.value = 0.5
    assert view.message.value == ""


def test_bad_preset_is_refused():
    with pytest.raises(ValueError, match="preset must be one of"):
        view3d.interp3d_view(preset="nope")


def test_every_paint_names_its_canvas_again():
    """ipycanvas says which canvas to draw on only when the target changes; a browser
    view that connected later (Voila) missed it, so every paint must say it again."""
    from ipycanvas import Canvas
    from ipycanvas.canvas import COMMANDS

    canvas = Canvas(width=view3d.WIDTH, height=view3d.HEIGHT)
    manager = canvas._canvas_manager
    sent = []
    original = manager._send_custom
    manager._send_custom = lambda command, buffers=(): sent.append(command)
    try:
        M0, M1, axis = view3d.PRESETS_3D["pose to pose"]
        for t in (0.2, 0.4):
            view3d.paint_canvas(canvas, view3d.build_scene(M0, M1, t, axis))
    finally:
        manager._send_custom = original
    assert len(sent) == 2  # one message per paint (hold_canvas)
    for batch in sent:
        assert batch[0][0] == COMMANDS["switchCanvas"]


def test_scene_colours_are_the_style_roles():
    from polar2d.style import ROLE

    M0, M1, axis = view3d.PRESETS_3D["pose to pose"]
    scene = view3d.build_scene(M0, M1, 0.5, axis)
    titles = {it["text"]: it["colour"] for it in scene.items if it["kind"] == "text"}
    assert titles["naive lerp"] == ROLE["lerp"]
    assert titles["polar: slerp R, lerp S"] == ROLE["polar"]
    refs = [it for it in scene.items if it["kind"] == "polygon" and it["dash"] == [10, 8]]
    assert len(refs) == 4 and all(it["stroke"] == ROLE["ref"] for it in refs)


def test_scene_module_is_numpy_only():
    import subprocess
    import sys

    code = (
        "import sys, polar2d.scene3d; "
        "bad = [m for m in ('matplotlib', 'ipywidgets', 'ipycanvas') if m in sys.modules]; "
        "print(bad)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout

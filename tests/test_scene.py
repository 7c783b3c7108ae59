"""One scene, two painters: the matplotlib file and the live canvas paint the same items."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d.paint import canvas as canvas_paint
from polar2d.paint import mpl
from polar2d.paint.palette import themed
from polar2d.presets import PRESETS
from polar2d.scene.core import Arrow, Dots, Panel, Path, Poly, Scene, Text
from polar2d.scene.interp import InterpScene, collapse_kind
from polar2d.scene.knob import KnobScene, is_degenerate_knob, knob_verdict
from polar2d.scene.lecture import LectureScene
from polar2d.scene.primitives import primitives
from polar2d.style import NOTEBOOK, SLIDE

from .painters import assert_same_primitives, paint_both_ways


def _scenes():
    knob = KnobScene(PRESETS["rotation + stretch"], 0.4, NOTEBOOK)
    interp = InterpScene(np.eye(2), PRESETS["rotation 180°"], 0.5, NOTEBOOK, ghosts=True)
    lecture = LectureScene(np.eye(2), PRESETS["shear"], 0.3, 0.2)
    return {"knob": knob.scene, "interp": interp.scene, "lecture": lecture.scene}


def test_panel_pixels_and_data_round_trip():
    p = Panel((100, 50, 400, 200)).square(1.0)
    assert p.ylim == (-1.0, 1.0) and p.xlim == (-2.0, 2.0)  # equal scale: wider in x
    assert_allclose(
        p.to_pixels([[-2.0, 1.0], [2.0, -1.0], [0.0, 0.0]]), [[100, 50], [500, 250], [300, 150]]
    )
    assert_allclose(p.to_data(300, 150), [0.0, 0.0])
    rng = np.random.default_rng(3)
    P = rng.normal(size=(20, 2))
    px = p.to_pixels(P)
    assert_allclose(np.array([p.to_data(*q) for q in px]), P)
    # one data unit is as long in x as in y
    d = p.to_pixels([[1.0, 0.0]]) - p.to_pixels([[0.0, 0.0]])
    e = p.to_pixels([[0.0, 1.0]]) - p.to_pixels([[0.0, 0.0]])
    assert_allclose(np.hypot(*d[0]), np.hypot(*e[0]))


def test_primitives_are_pixels_clipped_to_their_panel():
    s = Scene(400, 300, NOTEBOOK)
    p = s.add("a", Panel((10, 20, 200, 200)).square(1.0))
    p.live += [
        Poly([[0, 0], [1, 0], [0, 1]], face="#000000", edge="#111111", lw=2),
        Path([[-1, -1], [1, 1]], "#222222", 3, dash=(6, 4)),
        Dots([[0, 0]], "#333333", 5, marker="D"),
        Arrow((0, 0), (1, 0), "#444444", 4),
        Text(0.5, 1.0, "a\nb", "#555555", 20, frame=True, va="top"),
    ]
    prims = primitives(s, "live")
    assert [q.kind for q in prims] == ["poly", "path", "dots", "path", "poly", "text"]
    assert_allclose(prims[0].pts[0], [110, 120])
    assert all(q.clip == p.rect for q in prims if q.kind != "text")
    head = prims[4].pts
    assert_allclose(head[0], p.to_pixels([1.0, 0.0]))  # the arrow's head ends at its tip
    assert prims[5].lines == ("a", "b") and (prims[5].x, prims[5].y) == (110.0, 20.0)
    # baselines: the first a line's ascent below the top, the next 1.25 sizes lower
    assert_allclose(prims[5].ys, [20.0 + 0.76 * 20, 20.0 + 0.76 * 20 + 25.0])
    assert primitives(s, "static") == []


@pytest.mark.parametrize("name", ["knob", "interp", "lecture"])
def test_both_painters_get_the_same_scene(monkeypatch, name):
    scene = _scenes()[name]
    file_static, file_live, canvas_live, background = paint_both_ways(monkeypatch, scene)
    assert len(canvas_live) > 10
    assert_same_primitives(file_live, canvas_live)
    assert_same_primitives(background, file_static)
    assert_same_primitives(canvas_live, themed(scene, "live"))


class _Recorder:
    """A stand-in canvas layer that records the commands it is sent."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        def call(*args):
            self.calls.append((name, args))

        return call

    def __setattr__(self, name, value):
        if name == "calls":
            object.__setattr__(self, name, value)
        else:
            self.calls.append(("set " + name, (value,)))


def test_canvas_painter_sends_one_command_per_shape_and_text_line():
    scene = _scenes()["knob"]
    prims = primitives(scene, "live")
    rec = _Recorder()
    canvas_paint.paint_primitives(rec, prims)
    names = [n for n, _ in rec.calls]
    fills = sum(q.kind == "poly" and q.face is not None for q in prims)
    assert names.count("fill_polygon") >= fills
    assert names.count("stroke_lines") == sum(q.kind == "path" for q in prims)
    assert names.count("fill_text") == sum(len(q.lines) for q in prims if q.kind == "text")
    assert names.count("save") == names.count("restore")  # clipping is balanced
    fonts = [a[0] for n, a in rec.calls if n == "set font"]
    sizes = [float(f.split("px")[0].split()[-1]) for f in fonts]
    assert all("DejaVu Sans" in f for f in fonts) and min(sizes) > 10


def test_matplotlib_file_is_the_scene_size_and_shows_what_moves(tmp_path):
    k = KnobScene(PRESETS["shear"], 0.0, NOTEBOOK)
    a = mpl.rgba(k.scene)
    assert a.shape == (720, 1800, 4)
    k.update(theta=1.0)
    b = mpl.rgba(k.scene)
    changed = np.any(a != b, axis=-1)
    # only the live items moved: the rotated F, the theta line and dot, the readout
    assert 0.002 < changed.mean() < 0.2
    path = mpl.savefig(k.scene, tmp_path / "knob.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    bg = mpl.background_png(k.scene)
    assert bg[:8] == b"\x89PNG\r\n\x1a\n"


def test_static_picture_is_painted_again_only_when_it_changes():
    k = KnobScene(PRESETS["rotation 90°"], 0.0, NOTEBOOK)
    live = canvas_paint.LiveCanvas(k.scene)
    live.paint()
    assert live.paints == {"static": 1, "live": 1}
    for th in np.linspace(0, 3, 7):
        k.update(theta=th)
        live.paint()
    assert live.paints == {"static": 1, "live": 8}
    k.update(M=10 * PRESETS["rotation 90°"])  # needs wider limits: new axes
    live.paint()
    assert live.paints["static"] == 2


def test_knob_verdict_tells_the_two_zeros_apart():
    M = PRESETS["rotation + stretch"]
    star = p2.knob_angle(M)
    assert knob_verdict(M, star) == "polar"
    assert knob_verdict(M, star + np.pi) == "half-turn"
    assert knob_verdict(M, star + np.radians(1.5)) == "almost"
    assert knob_verdict(M, star + 0.5) == "no"
    assert knob_verdict(-np.eye(2), 0.0) == "half-turn"
    assert knob_verdict([[1.0, 0.0], [0.0, -1.0]], 1.0) == "degenerate"
    assert knob_verdict(np.zeros((2, 2)), 0.3) == "degenerate"
    # at the polar zero R^T M is S (trace >= 0); at the other, -S
    for th, sign in ((star, 1.0), (star + np.pi, -1.0)):
        A = p2.rotation(th).T @ M
        assert_allclose(A, sign * p2.polar(M)[1], atol=1e-12)
    # huge and tiny matrices: the same words
    assert knob_verdict(1e200 * M, star) == "polar"
    assert knob_verdict(1e-200 * M, star + np.pi) == "half-turn"
    assert is_degenerate_knob(1e-300 * np.array([[1.0, 0.0], [0.0, -1.0]]))


def test_collapse_kinds():
    assert collapse_kind(np.zeros((2, 2))) == "point"
    assert collapse_kind([[1.0, 2.0], [2.0, 4.0]]) == "line"
    assert collapse_kind(np.eye(2)) is None
    assert collapse_kind(p2.lerp(np.eye(2), -np.eye(2), 0.5)) == "point"


def test_slide_style_is_bigger_than_the_notebook_style():
    for field in ("tick", "label", "title", "readout", "lw", "lw_ref", "dot"):
        assert getattr(SLIDE, field) > getattr(NOTEBOOK, field)
    # the smallest text is at least 2.5 % of the picture's height
    assert SLIDE.tick >= 0.025 * 1120 and NOTEBOOK.tick >= 0.025 * 720 * 1.2


def test_the_background_is_kept_by_what_it_shows(monkeypatch):
    from polar2d.scene.knob import KnobScene
    from polar2d.style import NOTEBOOK

    monkeypatch.setattr(mpl, "_BACKGROUNDS", {})
    drawn = []
    real = mpl.figure
    monkeypatch.setattr(mpl, "figure", lambda *a, **k: drawn.append(1) or real(*a, **k))
    a = KnobScene(np.eye(2), 0.0, NOTEBOOK)
    first = mpl.background_png(a.scene)
    b = KnobScene(np.eye(2), 0.5, NOTEBOOK)  # the same axes and static items
    assert mpl.background_png(b.scene) == first and len(drawn) == 1
    b.update(M=[[9.0, 0.0], [0.0, 9.0]])  # wider axes: a new picture
    assert mpl.background_png(b.scene) != first and len(drawn) == 2
    b.p_circ.static.append(b.p_circ.static[0])  # a static item more: a new picture
    mpl.background_png(b.scene)
    assert len(drawn) == 3

"""The two painters draw the same marks: every app's scene, primitive by primitive.

What the canvas painter sends is recorded off ipycanvas' wire and read as the
browser's 2D context would (:mod:`tests.painted`); what matplotlib draws is read off
its artists. Both must make the same fills, strokes and texts, with the same
colours, widths, dashes, marker sizes and clips. ``tests/browser/test_painters.py``
compares the pixels of the same scenes painted in Chromium.
"""

import functools
import warnings
from types import SimpleNamespace

import ipycanvas.canvas as ipc
import numpy as np
import pytest

from polar2d.apps import APPS
from polar2d.paint import canvas as canvas_paint
from polar2d.paint import mpl
from polar2d.paint.palette import themed
from polar2d.scene.core import Arrow, Dots, Panel, Path, Poly, Scene, Text
from polar2d.scene.primitives import primitives
from polar2d.style import NOTEBOOK

from .painted import canvas_marks, commands, painter_differences, record, same_marks


def _app_scene(name, along):
    """The scene of app ``name`` as built, or (``along``) at the middle frame of its sweep."""
    app = APPS[name]()
    if along:
        frames = app.sweep_frames(3)
        if len(frames) < 2:
            pytest.skip(f"{name} sweeps nothing (one frame: {frames[0][0]})")
        app = APPS[name]()
        assert app.apply(**frames[1][1])
    return app.model.scene


def every_kind_of_item():
    """One scene with each item kind and each option the painters must agree on."""
    s = Scene(400, 300, NOTEBOOK)
    p = s.add("a", Panel((20, 20, 260, 260)).square(1.0))
    p.live += [
        Poly([[0, 0], [0.8, 0], [0, 0.8]], face="#0072B2", edge="#000000", alpha=0.35, lw=3),
        Poly([[0, 0], [-0.8, 0], [0, -0.8]], edge="#D55E00", lw=2, dash=(8, 5)),
        Poly([[0.2, 0.2], [0.9, 0.2], [0.9, 0.9]], face="#009E73", alpha=0.5),
        Path([[-1, -1], [1, 1]], "#222222", 3, dash=(6, 4), alpha=0.6),
        Path([[-1, 1], [0, 0.5], [1, 1]], "#CC79A7", 5),
        Dots([[0.5, -0.5], [-0.5, 0.5]], "#E69F00", 8),
        Dots([[0.7, -0.2]], "#009E73", 9, marker="D"),
        Dots([[-0.7, -0.2]], None, 9, marker="D", edge="#009E73", lw=2),
        Dots([[-0.2, -0.7]], None, 7),  # hollow, with no edge given: a black ring
        Dots([[0.2, -0.7]], "#56B4E9", 7, lw=0),  # no ring
        Arrow((0, 0), (0.9, -0.9), "#444444", 4),
        Arrow((0, 0), (-0.9, 0.9), "#0072B2", 3, head=20),
        Text(0.5, 1.0, "a\nb", "#555555", 20, frame=True, va="top", ha="center"),
        Text(0.0, 0.0, "θ* = 1.5°", "#009E73", 17.5, bold=True, va="bottom", offset=(4, 6)),
        Text(1.0, 0.5, "right\nmiddle", "black", 16, frame=True, ha="right"),
    ]
    return s


# every registered app as built and halfway along its sweep, and one scene of every kind
# of item; built when a test first asks (not while pytest collects)
STATES = [f"{name}-{when}" for name in APPS for when in ("built", "along")]
STATES.append("every-kind-of-item")


@functools.cache
def scene_of(state):
    if state == "every-kind-of-item":
        return every_kind_of_item()
    name, when = state.rsplit("-", 1)
    return _app_scene(name, when == "along")


@pytest.mark.parametrize("state", STATES)
def test_both_painters_make_the_same_marks(state):
    scene = scene_of(state)
    assert len(primitives(scene, "live")) > 5
    assert painter_differences(scene) == []


def _live_marks(scene):
    """The marks of the live layer painted as the app paints it (one held message)."""
    live = canvas_paint.LiveCanvas(scene)
    with record() as messages:
        live.paint()
    layer = ipc.widget_serialization["to_json"](live.widget[1], None)
    return canvas_marks(commands(messages))[layer]


@pytest.mark.parametrize("state", ["knob-built", "lecture-built", "every-kind-of-item"])
def test_a_whole_paint_makes_the_marks_of_its_primitives(state):
    """The pen's remembered styles (sent once, across clips) change nothing drawn."""
    scene = scene_of(state)
    one_by_one = []
    c = ipc.Canvas(width=scene.width, height=scene.height)
    for p in themed(scene, "live"):  # what the live canvas paints (the light palette)
        with record() as messages:
            canvas_paint.paint_primitives(c, [p])
        (drawn,) = canvas_marks(commands(messages)).values()
        one_by_one += drawn
    assert same_marks(_live_marks(scene), one_by_one) == []


# -- planted disagreements: the check must see each of them
def test_a_painter_that_resolves_a_default_itself_is_caught(monkeypatch):
    """The old matplotlib painter gave a marker with no ring a black one."""
    real = mpl._dots

    def old_dots(ov, p):
        line = real(ov, p)
        if p.edge is None:
            line.set_markeredgecolor("black")
            line.set_markeredgewidth(3.0 * mpl._PT)
        return line

    monkeypatch.setattr(mpl, "_SHAPES", {**mpl._SHAPES, "dots": old_dots})
    problems = painter_differences(scene_of("every-kind-of-item"))
    assert len(problems) == 1 and "Marks" in problems[0] and "1 marks against 2" in problems[0]


def test_a_diamond_of_another_size_is_caught(monkeypatch):
    """The old matplotlib painter drew diamonds with their tips at 1.77 r, not 1.25 r."""
    monkeypatch.setitem(mpl._MARKER_SIZE, "D", 2.5 * mpl._PT / 1.25)
    problems = painter_differences(scene_of("knob-built"))
    assert problems and all("Marks" in p and "shape" in p for p in problems)


def test_a_missing_item_is_caught(monkeypatch):
    monkeypatch.setitem(canvas_paint._PAINT, "text", lambda c, pen, p: None)
    problems = painter_differences(scene_of("interp-built"))
    texts = [p for p in primitives(scene_of("interp-built"), "live") if p.kind == "text"]
    assert len(problems) == len(texts) > 3


# -- ipycanvas' private pieces (issue 14.8)
def test_the_private_pieces_of_this_ipycanvas_are_there():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fast = canvas_paint.fast_styles(ipc)
    assert fast is not None and fast[0] == ipc.COMMANDS["set"]
    assert canvas_paint._FAST is not None  # so the pen uses them


@pytest.mark.parametrize(
    "broken",
    [
        dict(COMMANDS={"fillRect": 0}),  # no "set" command
        dict(COMMANDS=None),
        dict(Canvas=SimpleNamespace(ATTRS={"fill_style": 0})),  # styles missing
        dict(_CanvasManager=object),  # no send_command
        dict(Canvas=type("Canvas", (), {"ATTRS": ipc.Canvas.ATTRS})),  # no _canvas_manager
    ],
)
def test_changed_private_pieces_fall_back_to_the_public_api_with_one_warning(broken):
    module = SimpleNamespace(
        COMMANDS=ipc.COMMANDS, Canvas=ipc.Canvas, _CanvasManager=ipc._CanvasManager
    )
    for name, value in broken.items():
        setattr(module, name, value)
    with pytest.warns(RuntimeWarning) as caught:
        assert canvas_paint.fast_styles(module) is None
    (w,) = caught
    text = str(w.message)
    assert text.count(". ") == 0 and text.endswith("slower.")  # one sentence
    assert canvas_paint.KNOWN_IPYCANVAS in text and "public API" in text


def test_the_public_api_sends_the_same_commands_as_the_fast_path():
    scene = scene_of("every-kind-of-item")
    prims = primitives(scene, "live")
    c = ipc.Canvas(width=scene.width, height=scene.height)
    sent = []
    for fast in (None, False):
        with record() as messages:
            canvas_paint.paint_primitives(c, prims, fast=fast)
        sent.append(commands(messages))
    fast, public = sent
    assert len(fast) == len(public) > len(prims)
    for (n, a), (m, b) in zip(fast, public, strict=True):
        assert n == m
        assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True)), (n, a, b)

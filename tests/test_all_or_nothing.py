"""A scene's update is all or nothing: fail any one maths call, and nothing changed.

For every scene model (the apps', the lecture slide's, each of the deck's slides, the
deck itself, the 3D solid's, the skinned arm's) and a few updates of each: count the
maths calls the update makes (:class:`tests.faults.Faults`), then make call k fail, for
every k, and
check that the model is exactly as it was -- state, numbers (the very same frame),
axes and items -- and that the same update still works afterwards. For every app,
the same with a move a student makes: its inputs (a slider's range and label too),
readouts and picture are as they were, and the message line says what went wrong.
"""

from dataclasses import replace

import ipywidgets as W
import numpy as np
import pytest

from polar2d.apps import APPS
from polar2d.presets import PRESETS, PRESETS_3D, TRS_PRESETS
from polar2d.scene.deck import DeckModel
from polar2d.scene.interp import InterpScene
from polar2d.scene.jump import JumpScene
from polar2d.scene.knob import KnobScene
from polar2d.scene.lecture import LectureScene
from polar2d.scene.reflection import ReflectionScene
from polar2d.scene.skin import SkinScene
from polar2d.scene.slides import SPECS
from polar2d.scene.solid import LAYOUT_3D, Interp3DScene
from polar2d.scene.trs import TRSScene
from polar2d.style import NOTEBOOK

from .faults import Faults, Injected, assert_same_state, assert_unchanged, snapshot

# what is compared is the models' items and the inputs, never the pixels: the static
# pictures are one small stand-in (matplotlib would paint every axis of every try)
pytestmark = pytest.mark.usefixtures("quick_backgrounds")

I2 = np.eye(2)
R90 = PRESETS["rotation 90°"]
TILTED, HALF = PRESETS_3D["120° about a tilted axis"], PRESETS_3D["180° about the vertical axis"]


def update(**changes):
    return lambda m: m.update(**changes)


def dragged(M):
    """A drag held the axes while M moved (made before the update under test)."""

    def setup(m):
        m.hold_limits = True
        m.update(M=M)

    return setup


def slide(name):
    """Make the deck's slide ``name`` (a pair slide on its presets)."""
    spec = next(s for s in SPECS if s.name == name)
    return lambda: spec.build(spec.name, None) if spec.pair else spec.build(spec.name)


def solid(layout=LAYOUT_3D):
    return lambda: Interp3DScene(*TILTED[:2], 0.2, axis=TILTED[2], layout=layout)


# name -> (make the model, {what: change})
MODELS = {
    "knob": (
        lambda: KnobScene(PRESETS["shear"], 0.3, NOTEBOOK),
        {
            "M": update(M=PRESETS["rotation + stretch"]),
            "theta": update(theta=1.0),
            "flags": update(show_answer=False, show_curve=False, show_vector=True),
            "release": (dragged(20 * np.eye(2)), lambda m: m.release_limits()),
        },
    ),
    "jump": (
        lambda: JumpScene(np.array([[0.999, 0.0], [0.0, -1.0]]), NOTEBOOK),
        {"M": update(M=[[1.001, 0.0], [0.0, -1.0]])},
    ),
    "reflection": (
        lambda: ReflectionScene(PRESETS["reflection"], NOTEBOOK),
        {"M": update(M=500 * np.array(PRESETS["shear"])), "flag": update(show_factors=False)},
    ),
    "interp": (
        lambda: InterpScene(I2, R90, 0.2, NOTEBOOK),
        {"M1": update(M1=PRESETS["shear"]), "t": update(t=0.7), "ghosts": update(ghosts=True)},
    ),
    "trs": (
        lambda: TRSScene(
            np.eye(3), TRS_PRESETS["shear + translation"], 0.2, NOTEBOOK, show_readoff=True
        ),  # fmt: skip
        {"A1": update(A1=TRS_PRESETS["true TRS"]), "t": update(t=0.6)},
    ),
    "solid": (
        solid(),
        {
            "t": update(t=0.5),
            "view": update(azimuth=10.0),
            "ends": update(M0=HALF[0], M1=HALF[1], axis=HALF[2]),
        },  # fmt: skip
    ),
    "solid-fixed-view": (
        solid(replace(LAYOUT_3D, orbit=False)),
        {"view": update(azimuth=10.0), "ends": update(M0=HALF[0], M1=HALF[1], axis=None)},
    ),
    "lecture": (
        lambda: LectureScene(I2, PRESETS["shear"]),
        {"M1": update(M1=R90), "t-theta": update(t=0.4, theta=0.5)},
    ),
    "skin": (
        lambda: SkinScene(NOTEBOOK),
        {
            "phi": update(phi=2.5),  # the curves are kept
            "width": update(width=0.2),  # the curves are made again
            "origin": update(origin="elbow"),
            "flags": update(curves=False, numbers=False),
        },
    ),
    "deck": (
        lambda: DeckModel(
            [slide(n)() for n in ("The shrink", "The knob", "Where the factors jump")]
        ),
        {
            "scene-step": update(scene=2, step=1),
            "pair": update(pair=(I2, 2 * R90)),
            "step": update(step=1),
        },
    ),
}
for _k, _spec in enumerate(SPECS, start=1):
    MODELS[f"slide-{_k}"] = (
        slide(_spec.name),
        {"step": update(step=1), "preset": lambda s: s.update(preset=list(s.presets)[-1])},
    )
# a reveal read off the model once its other changes are made (the t where the naive
# area vanishes, where the polar area peaks): both steps of the update are failed
for _k in (1, 4):
    MODELS[f"slide-{_k}"][1]["reveal-read-off"] = (update(step=2), update(step=3))

CASES = [(name, what) for name, (_, ops) in MODELS.items() for what in ops]


@pytest.mark.parametrize(("name", "what"), CASES)
def test_failing_any_maths_call_of_an_update_leaves_the_model_as_it_was(name, what, monkeypatch):
    make, ops = MODELS[name]
    setup, op = ops[what] if isinstance(ops[what], tuple) else (lambda m: None, ops[what])
    faults = Faults(monkeypatch)
    done = make()  # the update as it goes when nothing fails: count its maths calls
    setup(done)
    snapshot(done)  # as for ``model`` below (a deck's snapshot builds every slide)
    with faults.arm():
        op(done)
    n = faults.calls
    assert n > 0, "the update made no maths call that could fail"
    model = make()
    setup(model)
    before = snapshot(model)
    for k in range(1, n + 1):
        with faults.arm(fail_at=k), pytest.raises(Injected):
            op(model)
        assert_unchanged(model, before)
    op(model)  # and then the update works, as if nothing had failed
    assert_same_state(model.state(), done.state())


# --------------------------------------------------------------------------- the apps
def widgets_of(w):
    out = []
    for c in getattr(w, "children", ()):
        out += [c, *widgets_of(c)]
    return out


def app_snapshot(app):
    """What a student sees of an app: the model (as above), every input -- with a
    slider's range and label --, every readout and the message-free picture."""
    inputs = []
    for widget, read, _ in app._inputs:
        shown = read()
        shown = shown.copy() if isinstance(shown, np.ndarray) else shown
        extra = tuple(getattr(widget, k, None) for k in ("min", "max", "description"))
        inputs.append((shown, extra))
    texts = [  # the readouts; not the message lines, which say what went wrong
        w.value
        for w in widgets_of(app)
        if isinstance(w, W.HTML) and "p2-message" not in w._dom_classes
    ]
    return snapshot(app.model), inputs, texts


def assert_app_unchanged(app, before):
    model, inputs, texts = before
    now_model, now_inputs, now_texts = app_snapshot(app)
    assert_unchanged(app.model, model)
    for (a, ra), (b, rb) in zip(now_inputs, inputs, strict=True):
        assert np.array_equal(a, b) if isinstance(a, np.ndarray) else a == b
        assert ra == rb, "a slider's range or label changed"
    assert now_texts == texts, "a readout changed"


# each app's moves (App.moves: what a student does that changes what its inputs show;
# the sliders' updates are failed call by call on the scene models above)
@pytest.mark.parametrize("name", list(APPS))
def test_failing_any_maths_call_of_a_move_leaves_the_app_as_it_was(name, monkeypatch):
    names = list(APPS[name]().moves())
    assert names, f"{name} has no move (a matrix to type, a menu): declare App.moves"
    faults = Faults(monkeypatch)
    for what in names:
        check_move(name, what, faults)


def check_move(name, what, faults):
    done = APPS[name]()
    app_snapshot(done)  # as for ``app`` below: the deck's snapshot builds every slide
    with faults.arm():
        done.moves()[what]()
    n = faults.calls
    assert n > 0, what
    app = APPS[name]()
    before = app_snapshot(app)
    move = app.moves()[what]
    for k in range(1, n + 1):
        with faults.arm(fail_at=k):
            move()
        assert "injected failure" in app.message.value + "".join(
            getattr(w, "message", app.message).value for w, _, _ in app._inputs
        )
        assert "going back failed" not in app.message.value
        assert_app_unchanged(app, before)
    move()  # and the same move works afterwards
    assert_same_state(app.state(), done.state())

"""The numbers a student reads agree with the picture, for every registered app.

Each app declares what its readout line and its picture show (``app.readouts()``:
records of :mod:`polar2d.scene.shown`, by default its scene model's ``shown()``). Here
they are read back in the states a student reaches (as built, after its first slider
moves, after each of its moves: ``app.moves()``): the numbers in its readout HTML and
in the live Text items of its picture are compared with the model's numbers, each to
the digits it is shown with, and the shapes drawn with the matrices the model holds.
One computation of each quantity, shown twice. The numbers themselves are checked
against a second computation (:data:`IDENTITIES`, by the kind of numbers a scene
model holds: an app that reuses a scene gets them).
"""

import dataclasses
import html
import re

import numpy as np
import pytest
from numpy.testing import assert_allclose

from polar2d import (
    arm_strip,
    elbow_bones,
    falloff_weights,
    interp_polar3,
    lerp,
    skin_dual,
    skin_linear,
    skin_polar,
)
from polar2d.apps import APPS
from polar2d.rotation import rotation
from polar2d.scene.blend import BlendAtT
from polar2d.scene.core import Dots, Panel, Poly, Text
from polar2d.scene.deck import DeckModel
from polar2d.scene.interp import InterpNumbers
from polar2d.scene.jump import JumpNumbers
from polar2d.scene.knob import KnobNumbers
from polar2d.scene.model import Model, SceneModel
from polar2d.scene.reflection import ReflectionNumbers
from polar2d.scene.shown import NUM, READOUT, Dot, Drawn, Said, Shown
from polar2d.scene.skin import ORIGINS, SkinNumbers
from polar2d.scene.solid import Solid3DNumbers
from polar2d.scene.trs import TRSNumbers

NUMBER = r"([-+]?\d+(?:\.\d+)?)"


# -- reading
def readout(app):
    """The readout's text, tags and entities gone, one space between words."""
    text = html.unescape(re.sub(r"<[^>]+>", " ", app.readout.value))
    return " ".join(text.split())


def panels_of(app, where):
    if isinstance(where, Panel):
        return [where]
    if where is None:
        return list(app.model.scene.panels.values())
    return list(where)


def text_of(app, where):
    """What ``where`` of a :class:`Shown` or :class:`Said` says: the readout line, or
    the live Text items of its panels, one a line."""
    if where == READOUT:
        return readout(app)
    panels = panels_of(app, where)
    return "\n".join(it.text for p in panels for it in p.live if isinstance(it, Text))


def regex(pattern):
    """A pattern of :mod:`polar2d.scene.shown` as a regular expression: NUM a number, a
    space any white space (or none), "…" anything."""
    parts = re.split(r"(NUM|…|\s+)", pattern)
    return "".join(
        NUMBER if p == NUM else ".*" if p == "…" else r"\s*" if p.isspace() else re.escape(p)
        for p in parts
    )


def agree(strings, values, what):
    """Each shown number equals its value to the digits shown."""
    assert len(strings) == len(values), (what, strings, values)
    for s, v in zip(strings, values, strict=True):
        digits = len(s.split(".")[1]) if "." in s else 0
        assert abs(float(s) - float(v)) <= 0.5 * 10.0**-digits + 1e-9, (what, s, v)


def check_record(app, record):
    if isinstance(record, Shown):
        text = text_of(app, record.where)
        if record.every:
            found = re.findall(regex(record.pattern), text)
        else:
            m = re.search(regex(record.pattern), text, re.S)
            assert m, f"{record.pattern!r} not in {text!r}"
            found = m.groups()
        agree(found, record.values, record.pattern)
    elif isinstance(record, Said):
        text = text_of(app, record.where)
        assert (record.text in text) == record.shown, (record.text, record.shown, text)
    elif isinstance(record, Drawn):
        drawn = [
            it.points
            for it in record.panel.live
            if isinstance(it, Poly)
            and (record.color is None or it.edge == record.color)
            and (record.alpha is None or it.alpha == record.alpha)
        ]
        want = record.points
        assert any(P.shape == want.shape and np.allclose(P, want) for P in drawn), (
            f"no polygon in {record.color} with the points declared"
        )
    elif isinstance(record, Dot):
        dots = [it.points for it in record.panel.live if isinstance(it, Dots)]
        assert any(np.allclose(P, [record.xy]) for P in dots), f"no dot at {record.xy}"
    else:  # pragma: no cover - a record this test does not know
        raise AssertionError(f"unknown record {record!r}")


# -- the numbers, computed a second way
def models_of(model):
    """The scene models an app's model is made of (the deck: its slide shown)."""
    if isinstance(model, SceneModel):
        return [model]
    if isinstance(model, DeckModel):
        return models_of(model.slide.model)
    return [m for v in vars(model).values() if isinstance(v, Model) for m in models_of(v)]


def knob_identities(k):
    assert_allclose(k.A, rotation(k.theta).T @ k.M, atol=1e-12)
    assert_allclose(k.residual, k.A[0, 1] - k.A[1, 0], atol=1e-12)
    assert_allclose(k.v, [k.M[0, 0] + k.M[1, 1], k.M[1, 0] - k.M[0, 1]])


def jump_identities(f):
    assert_allclose(f.R @ f.S, f.M, atol=1e-12)
    if f.q_unique:
        assert_allclose(f.Q @ f.P, f.M, atol=1e-12)


def blend_identities(f):
    M = np.asarray(f.M_polar)
    assert_allclose(M[:2, :2], rotation(f.theta_t) @ f.S_t, atol=1e-12)
    if M.shape == (3, 3):
        assert_allclose(M[:2, 2], f.T_t, atol=1e-12)


def interp_identities(f):
    dets = [np.linalg.det(f.M_lerp[:2, :2]), np.linalg.det(f.M_polar[:2, :2])]
    assert_allclose([f.det_lerp, f.det_polar, f.det_S_t], [*dets, np.linalg.det(f.S_t)],
                    atol=1e-12)  # fmt: skip
    assert_allclose([f.det_M0, f.det_M1], [np.linalg.det(f.M0), np.linalg.det(f.M1)])


def trs_identities(f):
    assert_allclose(f.R_polar @ f.S_polar, f.A[:2, :2], atol=1e-12)
    assert_allclose(f.gram_trs, f.R_trs.T @ f.R_trs, atol=1e-12)


def reflection_identities(f):
    assert_allclose([f.R @ f.S, f.Q @ f.P], [f.M, f.M], atol=1e-12)


def solid_identities(m):
    want = [np.linalg.det(lerp(m.M0, m.M1, m.t)), np.linalg.det(interp_polar3(m.M0, m.M1, m.t))]
    assert_allclose([m.det_lerp, m.det_polar], want, atol=1e-12)


def skin_identities(m):
    s, n = m.s, m.n
    P = arm_strip(2.0, 0.4, columns=81, rows=5).reshape(-1, 2)
    w, bones = falloff_weights(P[:, 0], 1.0, s.width), elbow_bones(s.phi)
    skins = {
        "linear": skin_linear(P, w, bones),
        "polar": skin_polar(P, w, bones, origin=ORIGINS[s.origin]),
        "dual": skin_dual(P, w, bones),
    }
    for name, skin in skins.items():
        assert_allclose(n.skin[name].reshape(-1, 2), skin, atol=1e-12)
    assert_allclose(n.det_elbow["linear"], np.cos(s.phi / 2) ** 2, atol=1e-12)
    assert_allclose([n.det_elbow["polar"], n.det_elbow["dual"]], [1.0, 1.0], atol=1e-12)


#: the kind of numbers a scene model holds -> their second computation (optional: a
#: new kind of scene may bring one)
IDENTITIES = {
    KnobNumbers: knob_identities,
    JumpNumbers: jump_identities,
    BlendAtT: blend_identities,
    InterpNumbers: interp_identities,
    TRSNumbers: trs_identities,
    ReflectionNumbers: reflection_identities,
    Solid3DNumbers: solid_identities,
    SkinNumbers: skin_identities,
}


def check(app):
    records = app.readouts()
    assert records, f"{app.name} declares nothing its readout or picture shows"
    for record in records:
        check_record(app, record)
    for model in models_of(app.model):
        for kind, identities in IDENTITIES.items():
            if isinstance(model.frame.numbers, kind):
                identities(model)


# -- the states
def move_first_slider(app):
    slider = app.tracked("slider")[0]
    slider.value = round(slider.min + 0.37 * (slider.max - slider.min), 3)


def _same(a, b):
    try:
        return np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    except (TypeError, ValueError):
        return a == b


def changed(before, after):
    return any(not _same(before[k], after[k]) for k in before)


@pytest.mark.parametrize("name", list(APPS))
def test_readout_and_picture_show_the_models_numbers_as_built(name):
    check(APPS[name]())


@pytest.mark.parametrize("name", list(APPS))
def test_readout_and_picture_show_the_models_numbers_after_a_slider_moves(name):
    app = APPS[name]()
    if not app.tracked("slider"):
        pytest.skip(f"{name} has no slider")
    before = app.state()
    move_first_slider(app)
    assert changed(before, app.state()), "the slider changed nothing"
    check(app)


@pytest.mark.parametrize("name", list(APPS))
def test_readout_and_picture_show_the_models_numbers_after_each_move(name):
    app = APPS[name]()
    moves = app.moves()
    assert moves, f"{name} has no move (a matrix to type, a menu): declare App.moves"
    for what, move in moves.items():
        before = app.state()
        move()
        assert changed(before, app.state()), f"{what} changed nothing"
        assert app.message.value == "", (what, app.message.value)
        check(app)


@pytest.mark.parametrize(
    "name, attr",
    [
        ("knob", "residual"),
        ("knob", "A"),
        ("interp", "S_t"),
        ("interp", "det_M0"),
        ("trs", "T_t"),
        ("trs", "gram_trs"),
        ("reflection", "Q"),
        ("jump", "halfway"),
        ("view3d", "det_polar"),
    ],
)
def test_a_number_shown_from_elsewhere_is_caught(name, attr):
    """A model number that the readout or the picture does not show fails the check."""
    app = APPS[name]()
    check(app)
    frame = app.model.frame  # its numbers, off by one (the picture and readout as they were)
    wrong = dataclasses.replace(frame.numbers, **{attr: getattr(frame.numbers, attr) + 1.0})
    app.model.frame = dataclasses.replace(frame, numbers=wrong)
    with pytest.raises(AssertionError):
        check(app)


def test_a_record_that_does_not_hold_is_caught():
    app = APPS["knob"]()
    p = app.model.p_res
    for record in (
        Shown(READOUT, "trace = NUM", [app.model.trace + 0.01]),
        Shown(p, "θ = NUM°", [1.0, 2.0]),
        Said(READOUT, "trace", shown=False),
        Drawn(app.model.p_shape, "black", app.model.shape[1][:3]),
        Dot(p, (1e3, 1e3)),
    ):
        with pytest.raises(AssertionError):
            check_record(app, record)

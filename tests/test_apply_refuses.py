"""``apply()`` refuses what the inputs refuse, with their message, for every app.

From Python an app takes ``app.apply(M1=...)``; the input boxes refuse a matrix too
large to draw (1e300), a NaN, a wrong shape, a singular end. Each matrix of every
registered app's state is given such a value (an app with no matrix: each of its
numbers a NaN or an infinity): ``apply`` says what the input would say
and changes nothing, and the app can still show itself (its display bundle and its
HTML page), which it could not when the refused state had been saved.
"""

import base64

import numpy as np
import pytest

from polar2d.apps import APPS

from .faults import assert_same_state
from .test_app_contract import assert_same_picture, picture

BAD = {
    "huge": lambda M: 1e300 * np.asarray(M, dtype=float),
    "nan": lambda M: np.full(np.shape(M), np.nan),
    "shape": lambda M: np.ones((4, 4)),
}


BAD_NUMBERS = {"nan": lambda x: np.nan, "inf": lambda x: np.inf}


def matrix_keys(app):
    return [k for k, v in app.state().items() if isinstance(v, np.ndarray) and v.ndim == 2]


def number_keys(app):
    return [k for k, v in app.state().items() if isinstance(v, float)]


def the_input_of(app, key):
    """The matrix input that sets state ``key``, if the app has one."""
    for widget, read, _ in app._inputs:
        if hasattr(widget, "refusal") and np.array_equal(read(), app.state()[key]):
            return widget
    return None


def still_pages(app):
    """Every frame of the app's HTML page can be made (the picture itself is as it
    was, and painted before: tests/test_app_contract.py)."""
    for _, changes in app.sweep_frames(5):
        app.model.prepare(**changes)


@pytest.mark.parametrize("name", list(APPS))
def test_apply_refuses_what_the_inputs_refuse(name):
    app = APPS[name]()
    keys, bads = matrix_keys(app), BAD
    if not keys:  # an app of no matrix: its numbers
        keys, bads = number_keys(app), BAD_NUMBERS
    assert keys, f"{name} has no matrix and no number in its state"
    for key in keys:
        for bad, make in bads.items():
            state, pic = app.state(), picture(app)
            value = make(state[key])
            assert app.apply(**{key: value}) is False, (key, bad)
            said = app.message.value
            assert said and "going back failed" not in said and "went wrong" not in said, said
            assert_same_state(app.state(), state)
            assert_same_picture(picture(app), pic)
            box = the_input_of(app, key)
            if box is not None:  # the very words the input says when given the matrix
                assert box.set_value(value) is False
                assert box.message.value == said
            # and the app still takes a good change
            assert app.apply(**{key: state[key] * 1.0}) is True
    app.apply(**{keys[-1]: next(iter(bads.values()))(app.state()[keys[-1]])})
    still_pages(app)  # after a refusal, the app still pages


def test_the_trs_page_is_written_after_a_refused_keyframe(tmp_path):
    app = APPS["trs"]()
    assert app.apply(A1=BAD["huge"](app.state()["A1"])) is False
    assert app.save_html(tmp_path / "page.html", frames=3).stat().st_size > 0


def test_the_slide_still_shows_itself_after_a_refused_end():
    app = APPS["lecture"]()
    assert app.apply(M1=1e300 * np.eye(2)) is False
    assert "last good" in app.message.value
    assert base64.b64decode(app._repr_mimebundle_()[0]["image/png"])[:4] == b"\x89PNG"
    app.hotkey_widget.press("ArrowRight")  # and a key still moves it, without a message
    assert app.state()["t"] == 0.05 and "going back failed" not in app.message.value


def test_the_slide_refuses_a_singular_end_as_its_boxes_do():
    app = APPS["lecture"]()
    assert app.apply(M1=[[1.0, 2.0], [2.0, 4.0]]) is False
    said = app.message.value
    app.custom_m1.value = "1, 2; 2, 4"
    assert app.message.value == said and "singular" in said


@pytest.mark.parametrize("scene", [0, 1, 4, 7])  # a pair, a knob, T R S and 3D
def test_the_deck_refuses_on_every_kind_of_scene(scene):
    app = APPS["deck"]()
    app.go(scene)
    keys = matrix_keys(app)
    assert keys
    for key in keys:
        state, pic = app.state(), picture(app)
        assert app.apply(**{key: BAD["huge"](state[key])}) is False
        assert "too large to draw" in app.message.value
        assert_same_state(app.state(), state)
        assert_same_picture(picture(app), pic)
    assert app.apply(pair=(np.eye(2), 1e300 * np.eye(2))) is False
    assert "M1 has an entry of 1e+300" in app.message.value
    still_pages(app)

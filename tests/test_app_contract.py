"""What every registered app promises, checked for each one the registry holds.

The apps come from :data:`polar2d.apps.APPS`, the one registry: an app added later is
checked here without touching this file.
"""

import base64
import io
import re

import numpy as np
import pytest
from numpy.testing import assert_allclose

from polar2d.apps import APPS
from polar2d.scene.primitives import primitives

from .painters import assert_same_primitives

NAMES = list(APPS)


def make(name):
    return APPS[name].factory_function()()


def picture(app):
    """What the canvas paints now: the live primitives and the static key."""
    return primitives(app.model.scene, "live"), app.model.scene.static_key()


def assert_same_picture(a, b):
    (pa, ka), (pb, kb) = a, b
    assert ka == kb
    assert_same_primitives(pa, pb)


def assert_same_state(a, b):
    assert a.keys() == b.keys()
    for k in a:
        if isinstance(a[k], np.ndarray):
            assert_allclose(a[k], b[k])
        else:
            assert a[k] == b[k], k


def an_input(app):
    """``(move, read)``: move the app's first slider (or, with none, its first matrix
    entry) to a value it does not have now, and read that input back."""
    sliders = [
        w
        for w, _, _ in app._inputs
        if hasattr(w, "min") and hasattr(w, "step") and not hasattr(w, "options")
    ]
    if sliders:
        w = sliders[0]
        value = round(w.min + 0.37 * (w.max - w.min), 3)
        return lambda: setattr(w, "value", value), lambda: w.value
    box = a_matrix_input(app)
    assert box is not None, f"{app.name} has neither a slider nor a matrix input"
    entry = box.entries[0]
    value = "1.25" if entry.value != "1.25" else "1.5"
    return lambda: setattr(entry, "value", value), lambda: entry.value


def a_matrix_input(app):
    for widget, _, _ in app._inputs:
        if hasattr(widget, "entries"):
            return widget
    return None


def test_the_registry_holds_every_app_of_the_lessons():
    assert set(NAMES) >= {"knob", "interp", "trs", "reflection", "jump", "view3d", "lecture"}
    from polar2d import widgets

    for cls in APPS.values():  # widgets.py offers each factory and class by name
        assert getattr(widgets, cls.factory) is cls.factory_function()
        assert getattr(widgets, cls.__name__) is cls


@pytest.mark.parametrize("name", NAMES)
def test_classes_message_line_and_canvas(name):
    app = make(name)
    assert {"p2-app", app.css_class} <= set(app._dom_classes)
    assert {"p2-canvas", app.canvas_class} <= set(app.canvas._dom_classes)
    assert "p2-message" in app.message._dom_classes
    assert app.message in _descendants(app)
    assert app.canvas in _descendants(app) and app.hotkey_widget in _descendants(app)


def _descendants(w):
    out = []
    for c in getattr(w, "children", ()):
        out += [c, *_descendants(c)]
    return out


@pytest.mark.parametrize("name", NAMES)
def test_display_bundle_has_a_picture_and_a_line_of_text(name):
    app = make(name)
    bundle, metadata = app._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    png = base64.b64decode(bundle["image/png"])
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    from PIL import Image

    im = Image.open(io.BytesIO(png))
    assert im.size == (app.model.scene.width, app.model.scene.height)
    text = bundle["text/plain"]
    assert "\n" not in text and "children=" not in text
    assert text.startswith(app.title) and "JupyterLab" not in text  # true of every front-end
    assert metadata["image/png"]["alt"] == text  # nbconvert's and Lab's alt
    assert im.text["Description"] == text  # the PNG says it too
    assert app.hotkey_widget.label == text  # the canvas's aria-label says the same


@pytest.mark.parametrize("name", NAMES)
def test_the_text_follows_the_state(name):
    app = make(name)
    before = app.describe()
    move, _ = an_input(app)
    move()
    assert app.describe() != before
    assert app.hotkey_widget.label == app.describe()


@pytest.mark.parametrize("name", NAMES)
def test_reset_goes_back_to_the_start(name):
    app = make(name)
    start, pic = app.state(), picture(app)
    move, read = an_input(app)
    before = read()
    move()
    assert read() != before
    app.hotkey_widget.press("r")
    assert_same_state(app.state(), start)
    assert_same_picture(picture(app), pic)
    assert read() == before


@pytest.mark.parametrize("name", NAMES)
def test_savefig_writes_the_picture(name, tmp_path):
    app = make(name)
    path = app.savefig(tmp_path / "app.png")
    assert path.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("where", ["model", "readout"])
def test_a_failed_update_keeps_picture_numbers_and_inputs(name, where, monkeypatch):
    """A failure in the middle of an update (after the model has moved, or while the
    readouts are written) leaves everything on the last good state."""
    app = make(name)
    move, read = an_input(app)
    old_value = read()
    state, pic = app.state(), picture(app)
    readout = getattr(app, "readout", None)
    text = readout.value if readout is not None else None
    real_refresh = app._refresh
    broken_update, failed = fail_once_after(app.model.update)

    def broken_refresh():
        if not failed:
            failed.append(1)
            raise RuntimeError("injected failure")
        real_refresh()

    if where == "model":  # the model moves, then fails: the worst case
        monkeypatch.setattr(app.model, "update", broken_update)
    else:
        monkeypatch.setattr(app, "_refresh", broken_refresh)
    move()
    assert failed, "the injected failure was not reached"
    assert "injected failure" in app.message.value
    assert "last good state" in app.message.value
    assert_same_state(app.state(), state)
    assert_same_picture(picture(app), pic)
    assert read() == old_value
    if readout is not None:
        assert readout.value == text
    # and the app still works
    move()
    assert read() != old_value
    assert "injected failure" not in app.message.value


def fail_once_after(real_update):
    """``real_update`` that moves the model, then fails the first time it is called."""
    failed = []

    def update(**changes):
        real_update(**changes)
        if not failed:
            failed.append(1)
            raise RuntimeError("injected failure")

    return update, failed


@pytest.mark.parametrize("name", NAMES)
def test_a_refused_matrix_keeps_the_boxes_on_the_last_good_matrix(name, monkeypatch):
    app = make(name)
    box = a_matrix_input(app)
    if box is None:
        pytest.skip(f"{name} has no typed matrix")
    good, state, pic = box.value, app.state(), picture(app)
    shown = [e.value for e in box.entries]
    update, failed = fail_once_after(app.model.update)
    monkeypatch.setattr(app.model, "update", update)
    box.entries[0].value = "1.25"
    assert failed
    assert "injected failure" in app.message.value + box.message.value
    assert_allclose(box.value, good)
    assert [e.value for e in box.entries] == shown
    assert_same_state(app.state(), state)
    assert_same_picture(picture(app), pic)


@pytest.mark.parametrize("name", NAMES)
def test_hotkeys_have_a_legend_and_reset(name):
    app = make(name)
    keys = app.hotkey_widget
    assert "r" in keys.key_names and "R reset" in keys.legend


@pytest.mark.parametrize("name", NAMES)
def test_save_html_sweeps_and_puts_the_app_back(name, tmp_path):
    app = make(name)
    state, pic = app.state(), picture(app)
    path = app.save_html(tmp_path / "page.html", frames=5)
    page = path.read_text(encoding="utf-8")
    frames = re.findall(r'"data:image/png;base64,', page)
    assert len(frames) == len(app.sweep_frames(5))
    assert not re.search(r"(src|href)=\"https?:", page)
    assert "http://" not in page and "https://" not in page
    assert_same_state(app.state(), state)
    assert_same_picture(picture(app), pic)

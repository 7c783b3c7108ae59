"""What every picture says it shows: the description an app gives of its state.

An app's :meth:`~polar2d.apps.base.App.describe` is the picture's ``alt`` (the display
bundle's metadata and the PNG's ``Description``), its ``text/plain`` and the canvas's
accessible name. It must say what the picture shows in that state: every number the
readouts show (or, where an app has no readout, the slide's own text), nothing the
picture hides, and something else when the state changes. The HTML page gives each
frame its own.
"""

import html
import io
import json
import re

import numpy as np
import pytest
from PIL import Image

from polar2d.apps import APPS
from polar2d.apps.interp import interp_explorer
from polar2d.apps.knob import knob_explorer
from polar2d.apps.skin import skin_explorer
from polar2d.scene.core import Text

from .test_app_contract import an_input, make

NAMES = list(APPS)
NUMBER = re.compile(r"[-−]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def numbers(text):
    """The numbers written in ``text``, as they are written (``-0.50`` and ``−0.50``
    are one number)."""
    return {n.replace("−", "-") for n in NUMBER.findall(text)}


def shown_text(app):
    """What the app shows as text: its readout (HTML to text), or the words painted on
    its picture where it has none (the lecture slide, the deck)."""
    readout = getattr(app, "readout", None)
    if readout is not None:
        return re.sub(r"<[^>]+>", " ", html.unescape(readout.value))
    return " ".join(
        it.text for p in app.model.scene.panels.values() for it in p.live if isinstance(it, Text)
    )


def assert_says_what_it_shows(app):
    text = app.describe()
    missing = numbers(shown_text(app)) - numbers(text)
    assert not missing, f"{app.name}: the readout shows {sorted(missing)}, not said in {text!r}"
    assert "\n" not in text and text.startswith(app.title)


@pytest.mark.parametrize("name", NAMES)
def test_the_description_names_every_number_the_app_shows(name):
    app = make(name)
    assert_says_what_it_shows(app)
    before = app.describe()
    move, _ = an_input(app)
    move()
    assert_says_what_it_shows(app)
    assert app.describe() != before
    # one description everywhere: the canvas's name, the text and the picture's alt
    data, meta = app._repr_mimebundle_()
    assert app.hotkey_widget.label == data["text/plain"] == meta["image/png"]["alt"]
    assert data["text/plain"] == app.describe()


def test_the_knob_explorer_says_its_matrices_numbers_and_verdict():
    app = knob_explorer([[2.0, -1.0], [0.5, 1.0]])
    text = app.describe()
    assert "M = [[2.00, -1.00], [0.50, 1.00]]" in text
    assert "θ = 0.0°" in text and "r(θ) = -1.500" in text and "not symmetric yet" in text
    app.snap.click()
    text = app.describe()
    star = f"{np.degrees(app.model.theta_star):.1f}°"
    assert f"θ = {star}" in text and "r(θ) = 0.000" in text and "this is S" in text
    assert "R(θ)ᵀM = [[" in text and "trace" in text


def test_what_the_picture_hides_the_description_does_not_say():
    quiz = knob_explorer([[2.0, -1.0], [0.5, 1.0]], show_answer=False)
    star = f"{np.degrees(quiz.model.theta_star):.1f}°"
    assert star not in quiz.describe() and "hidden" in quiz.describe()
    quiz.snap.click()
    assert star in quiz.describe()

    interp = interp_explorer(show_area=False)
    interp.t.value = 0.5
    assert "lerp det = ?" in interp.describe() and "0.500" not in interp.describe()
    interp.area.value = True
    assert "lerp det = 0.500" in interp.describe()

    arm = skin_explorer()
    arm.apply(numbers=False)
    assert "elbow det" not in arm.describe() and "hidden" in arm.describe()


def test_the_deck_says_its_question_then_its_answer():
    deck = make("deck")
    s = deck.model.slide
    q, _ = s.steps[0]
    ask, answer = q.says(s, False), q.says(s, True)
    assert f"Question: {ask}" in deck.describe() and answer not in deck.describe()
    deck.step(+1)
    assert f"Answer: {answer}" in deck.describe()
    deck.toggle_blank()
    assert "blank" in deck.describe()


@pytest.mark.parametrize("name", ["knob", "skin", "reflection"])
def test_the_png_carries_its_description(name):
    app = make(name)
    im = Image.open(io.BytesIO(app.png()))
    assert im.text["Description"] == app.describe()


@pytest.mark.parametrize("name", ["knob", "interp", "skin"])
def test_every_frame_of_the_html_page_has_its_own_alt(tmp_path, name):
    app = make(name)
    start = app.describe()
    page = app.save_html(tmp_path / f"{name}.html", frames=5).read_text(encoding="utf-8")
    assert app.describe() == start  # the page's sweep put the app back
    alts = json.loads(re.search(r"const P2_ALTS = (\[.*?\]);\n", page).group(1))
    plan = app.sweep_frames(5)
    assert len(alts) == len(plan) and len(set(alts)) == len(alts)
    for alt, (_, changes) in zip(alts, plan, strict=True):
        app.model.update(**changes)
        assert alt == app.describe()
    assert f'alt="{html.escape(alts[0])}"' in page
    assert "img.alt = P2_ALTS[i]" in page  # the alt follows the slider

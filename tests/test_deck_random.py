"""The deck under random actions: the caption, the menus and the picture agree after each.

A seeded stream of what a lecturer (or a clicker with a stuck key) does: every key of
the deck, picks in both menus (the preset menu's "custom…" too), good and bad text in
the custom boxes, the Show button and the skinning scene's bend slider. After every
action:

- the scene menu shows the scene, and the preset menu the preset, the picture shows;
- the scene's matrices are that preset's (or the last good pair of your own), and the
  bend slider shows the elbow's bend;
- the caption's numbers are the maths layer's for those matrices
  (:func:`tests.test_deck_answers.check_caption`);
- the picture painted last is the scene as it is now (its live items, its static key).
"""

import numpy as np
import pytest

from polar2d.apps.deck import deck
from polar2d.scene.deck import CUSTOM
from polar2d.scene.primitives import primitives

from .test_deck_answers import check_caption

KEYS = ["PageDown", "PageUp", "Home", "End", "b", "1", "2", "3", "4"]
KEYS += ["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "s", "r"]
GOOD = ["0, -1; 1, 0.5", "2, 0; 0, 1", "1, 0; 0, -1", "0, -2; 2, 0", "1, 1; 0, 1"]
BAD = ["1, 2", "abc", "1, 1; 1, 1", "1e10, 0; 0, 1", "", "nan, 0; 0, 1"]
MATRICES = ("M", "M0", "M1", "A0", "A1")


pytestmark = pytest.mark.usefixtures("quick_backgrounds")


def painted_by(d):
    """Record what the canvas paints: ``[(scene, static key, live primitives)]``."""
    log = []
    live = d.live
    paint_live = live._paint_live

    def recorded():
        paint_live()
        log.append((live.scene, live._static_key, primitives(live.scene, "live")))

    live._paint_live = recorded
    return log


def actions(d, rng):
    """An endless seeded stream of ``(what, do)``."""
    while True:
        kind = rng.choice(["key"] * 6 + ["scene", "preset", "box", "show", "phi"])
        if kind == "key":
            key = str(rng.choice(KEYS))
            yield key, lambda k=key: d.hotkey_widget.press(k)
        elif kind == "scene":
            k = int(rng.integers(len(d.model.slides)))
            yield f"scene menu {k}", lambda k=k: setattr(d.scene_menu, "value", k)
        elif kind == "preset":
            name = str(rng.choice(list(d.preset.options)))
            yield f"preset menu {name}", lambda n=name: setattr(d.preset, "value", n)
        elif kind == "box":
            box = [d.custom_m0, d.custom_m1][int(rng.integers(2))]
            text = str(rng.choice(GOOD if rng.random() < 0.5 else BAD))
            yield f"{box.description} {text!r}", lambda b=box, t=text: setattr(b, "value", t)
        elif kind == "phi":  # the bend slider, while it is shown (the skinning scene)
            if d.phi.layout.display == "none":
                continue
            deg = float(rng.choice([0.0, 42.5, 90.0, 157.0, 180.0]))
            yield f"phi slider {deg}", lambda v=deg: setattr(d.phi, "value", v)
        else:
            yield "Show", lambda: d.apply_button.click()


def check_agrees(d, log, what):
    slide = d.model.slide
    assert d.scene_menu.value == d.model.index, what
    assert d.preset.value == slide.preset, (what, d.preset.value, slide.preset)
    state = slide.model.state()
    for key, value in slide.presets[slide.preset].items():
        if key in MATRICES:
            assert np.allclose(state[key], value), (what, slide.preset, key)
    if "bend" in slide.keys:
        assert np.isclose(np.radians(d.phi.value), state["phi"]), (what, d.phi.value)
    check_caption(d)
    scene, static_key, items = log[-1]
    assert scene is d.model.scene, what
    shown = (id(scene), scene.static_key(), d.live.resolution, d.live.palette.name)
    assert static_key == shown, what
    assert items == primitives(scene, "live"), (what, "the picture painted last is stale")
    if d.preset.value != CUSTOM and not d._editing:
        assert d.custom.layout.display == "none", what


@pytest.mark.parametrize("seed", [2024, 7])
def test_caption_menus_and_picture_agree_after_every_random_action(seed):
    d = deck()
    log = painted_by(d)
    d.repaint()
    rng = np.random.default_rng(seed)
    done = []
    for (what, do), _ in zip(actions(d, rng), range(500), strict=False):
        do()
        done.append(what)
        check_agrees(d, log, done[-8:])
    kinds = {w.split()[0] for w in done}
    assert {"PageDown", "scene", "preset", "M0", "M1", "Show", "phi"} <= kinds, kinds
    skinning = len(d.model.slides) - 1
    assert any(w.startswith(f"scene menu {skinning}") for w in done), "never on the skinning scene"


def test_bad_text_then_custom_keeps_the_menu_on_the_preset_shown():
    d = deck()
    log = painted_by(d)
    d.custom_m1.value = "1, 2"  # refused: no pair
    assert d.model.slide.preset == "rotation 90°"
    d.preset.value = CUSTOM
    assert "must be 2x2" in d.message.value  # the one parser's wording
    assert d.preset.value == "rotation 90°" == d.model.slide.preset
    assert d.custom.layout.display == "flex"  # still open, to correct the text
    d.custom_m1.value = "0, -2; 2, 0"
    assert d.preset.value == CUSTOM == d.model.slide.preset
    check_agrees(d, log, "corrected")

"""The deck for the hall: its scenes, their steps, its keys.

Every scene at every step is read as data (its Text items, its panels) and painted
with matplotlib, so these checks hold for what the canvas paints too (both painters
paint the same primitives: tests/test_scene.py).
"""

import base64

import numpy as np
import pytest
from matplotlib.text import Text as MplText
from numpy.testing import assert_allclose

from polar2d import widgets
from polar2d.apps.deck import deck
from polar2d.paint import mpl
from polar2d.presets import PRESETS
from polar2d.scene.core import Path, Text
from polar2d.scene.deck import CUSTOM, DECK_SIZE
from polar2d.style import ROLE

# these tests read scene items, widgets and paint counts, never the pixels of the
# static picture: it is one small stand-in (matplotlib would paint every axis)
pytestmark = pytest.mark.usefixtures("quick_backgrounds")

# the scenes in the order of the lectures (course/lecture_plan.md names them so)
SCENES = [
    "The shrink",
    "The knob",
    "The normalised vector",
    "Polar interpolation",
    "T·R·S against the naive blend",
    "det < 0: M = R S against M = Q P",
    "Where the factors jump",
    "3D: slerp and S against the naive 3×3 blend",
    "Skinning: the elbow under linear and dual blends",
]
LAST = len(SCENES) - 1


@pytest.fixture(scope="module")
def app():
    return deck()


def every_step(app):
    """Go to every step of every scene; yields ``(slide, step)`` at each."""
    for index, slide in enumerate(app.model.slides):
        for step in range(len(slide.steps)):
            assert app.apply(scene=index, step=step)
            yield slide, step


def test_nine_scenes_in_the_order_of_the_notes(app):
    from polar2d.apps import APPS

    assert [s.name for s in app.model.slides] == SCENES
    assert APPS["deck"] is type(app) and widgets.deck is deck


@pytest.mark.slow
def test_every_text_is_readable_from_the_back(app):
    """Every Text item of every scene at every step, and every tick label, axis label
    and title (painted from the style), is at least 3.5 % of the picture's height."""
    smallest = {}
    for slide, step in every_step(app):
        scene = slide.scene
        least = 0.035 * scene.height
        for _panel, item in scene.static_items() + scene.live_items():
            if isinstance(item, Text):
                smallest[slide.name] = min(smallest.get(slide.name, 1e9), item.size)
                assert item.size >= least, (slide.name, step, item.text, item.size)
        st = scene.style
        for name, panel in scene.panels.items():
            if panel.frame and (panel.xticks or panel.yticks):
                assert st.tick >= least, (slide.name, name, "tick labels", st.tick)
            if panel.xlabel or panel.ylabel:
                assert st.label >= least, (slide.name, name, "axis label")
            if panel.title:
                assert st.title >= least, (slide.name, name, "title")
    print({k: round(v / DECK_SIZE[1], 4) for k, v in smallest.items()})
    assert len(smallest) == len(SCENES)


def test_at_most_three_panels_per_scene(app):
    """A panel is a region of the slide with its own coordinates: axes, the 3D views,
    a block of readout text. The caption strip along the top does not count."""
    for slide in app.model.slides:
        panels = [n for n in slide.scene.panels if n != "deck_caption"]
        assert 1 <= len(panels) <= 3, (slide.name, panels)


@pytest.mark.slow
def test_no_text_leaves_the_picture(app):
    """Painted by matplotlib, every text lies inside the 1920 x 1000 picture."""
    W, H = DECK_SIZE
    for slide, step in every_step(app):
        fig = mpl.figure(slide.scene, live=True)
        fig.canvas.draw()  # places the tick and axis labels
        renderer = fig.canvas.get_renderer()
        for art in fig.findobj(MplText):
            if not art.get_visible() or not art.get_text().strip():
                continue
            box = art.get_window_extent(renderer)
            where = (slide.name, step, art.get_text())
            assert box.x0 >= -1 and box.x1 <= W + 1, where
            assert box.y0 >= -1 and box.y1 <= H + 1, where


def test_the_caption_says_the_name_k_of_n_and_the_question(app):
    app.apply(scene=1, step=0)
    texts = [it.text for it in app.model.scene["deck_caption"].live]
    assert "The knob" in texts and "2 / 9" in texts
    assert any(t.startswith("? ") and "how many" in t for t in texts)
    app.hotkey_widget.press("PageDown")  # the reveal
    texts = [it.text for it in app.model.scene["deck_caption"].live]
    assert any(t.startswith("✓ Two, half a turn apart") for t in texts)


def _curves(panel, color):
    return [it for it in panel.live if isinstance(it, Path) and it.color == color]


def test_predict_then_reveal_the_area_curve():
    d = deck()
    m = d.model.slide.model
    assert not _curves(m.p_det, ROLE["lerp"]) and _curves(m.p_det, ROLE["polar"])
    assert any(it.text == "lerp det = ?" for it in m.p_det.live if isinstance(it, Text))
    d.hotkey_widget.press("PageDown")
    assert _curves(m.p_det, ROLE["lerp"]) and m.t == 0.5
    assert round(m.det_lerp, 12) == 0.5
    d.hotkey_widget.press("PageDown")  # the next question: a half turn, hidden again
    assert not _curves(m.p_det, ROLE["lerp"]) and m.t == 0.0
    assert_allclose(m.M1, PRESETS["rotation 180°"])


def test_predict_then_reveal_theta_star():
    d = deck()
    d.hotkey_widget.press("End")
    d.hotkey_widget.press("Home")
    d.apply(scene=1)
    k = d.model.slide.model
    assert not k.show_curve and not k.show_answer
    d.hotkey_widget.press("PageDown")
    assert k.show_curve and not k.show_answer
    d.hotkey_widget.press("PageDown")  # "which one do we want?"
    assert not k.show_answer
    d.hotkey_widget.press("PageDown")  # theta* is marked, and theta is there
    assert k.show_answer and k.verdict == "polar"
    assert_allclose(np.degrees(k.theta), 26.565051177, atol=1e-6)
    stars = [it for it in k.p_res.live if getattr(it, "face", None) == ROLE["star"]]
    assert stars, "theta* is not marked on the residual"


def test_page_down_and_up_walk_every_step_of_every_scene_and_back():
    d = deck()
    keys = d.hotkey_widget
    seen = []
    total = sum(len(s.steps) for s in d.model.slides)
    for _ in range(total - 1):
        keys.press("PageDown")
        seen.append((d.model.index, d.model.slide.step))
    assert seen[-1] == (LAST, len(d.model.slides[LAST].steps) - 1)
    assert len(set(seen)) == total - 1
    keys.press("PageDown")  # past the end: stays, and says so
    assert d.model.index == LAST and "last scene" in d.message.value
    for _ in range(total - 1):
        keys.press("PageUp")
    assert (d.model.index, d.model.slide.step) == (0, 0)


def test_each_scene_keeps_its_state_when_left():
    d = deck()
    keys = d.hotkey_widget
    keys.press("ArrowRight")
    keys.press("2")  # the half turn
    before = d.state()
    d.scene_menu.value = 7  # the 3D scene
    keys.press("ArrowRight")  # its t
    keys.press("ArrowUp")  # its camera
    three_d = d.state()
    keys.press("End")  # the skinning scene
    keys.press("ArrowLeft")  # the elbow unbends by 5 degrees
    skin = d.state()
    keys.press("Home")
    after = d.state()
    assert after["t"] == before["t"] == 0.05 and after["preset"] == "rotation 180°"
    assert_allclose(after["M1"], before["M1"])
    d.scene_menu.value = 7
    assert d.state()["t"] == three_d["t"] == 0.05
    assert d.state()["azimuth"] == three_d["azimuth"] == -13.0
    keys.press("End")
    assert d.state()["phi"] == skin["phi"] == pytest.approx(np.radians(175.0))
    assert d.phi.value == pytest.approx(175.0)


def test_blank_home_end_and_the_presets():
    d = deck()
    keys = d.hotkey_widget
    keys.press("b")
    assert d.model.blank and d.model.scene is d.model.black and "p2-blank" in d._dom_classes
    assert d.model.scene.background == "black" and not d.model.scene.panels
    keys.press("b")
    assert not d.model.blank and d.model.scene is d.model.slides[0].scene
    keys.press("End")
    assert d.model.index == LAST
    keys.press("2")
    assert d.model.slide.preset == "right angle (90°)"
    assert d.model.slide.model.s.phi == pytest.approx(np.pi / 2)
    keys.press("9")  # no ninth preset: nothing happens
    assert d.model.slide.preset == "right angle (90°)"
    keys.press("Home")
    assert d.model.index == 0


def test_the_scenes_own_keys():
    d = deck()
    keys = d.hotkey_widget
    d.apply(scene=1)  # the knob: arrows turn theta, S snaps
    keys.press("ArrowUp")
    assert_allclose(np.degrees(d.model.slide.model.theta), 5.0)
    assert d.theta.value == pytest.approx(5.0)
    keys.press("s")
    assert d.model.slide.model.verdict == "polar"
    d.apply(scene=6)  # the jump: arrows slide the entry
    x = d.model.slide.model.x
    keys.press("ArrowRight")
    keys.press("ArrowRight")
    assert d.model.slide.model.x == pytest.approx(x + 0.002)
    assert round(np.degrees(d.model.slide.model.knob.theta_star)) == 0  # past the jump
    assert d.t.layout.display == "none" and d.theta.layout.display == "none"
    d.apply(scene=0)
    assert d.t.layout.display is None
    assert d.phi.layout.display == d.phi_play.layout.display == "none"


def test_the_skinning_scenes_keys_and_slider_bend_the_elbow():
    """Left / Right bend it by 5 degrees (within 0 to 180), the phi slider (shown on this
    scene alone) bends it too and follows the keys, Space plays the bend, R resets."""
    d = deck()
    keys = d.hotkey_widget
    keys.press("End")
    m = d.model.slide.model
    assert d.phi.layout.display is None and d.phi_play.layout.display is None
    assert d.t.layout.display == "none" and d.theta.layout.display == "none"
    assert m.s.phi == pytest.approx(np.pi) and d.phi.value == pytest.approx(180.0)
    keys.press("ArrowRight")  # already folded: stays at 180
    assert m.s.phi == pytest.approx(np.pi)
    keys.press("ArrowLeft")
    keys.press("ArrowLeft")
    assert m.s.phi == pytest.approx(np.radians(170.0)) and d.phi.value == pytest.approx(170.0)
    assert "φ = 170.0°" in d.summary()
    d.phi.value = 120.0  # the slider
    assert m.s.phi == pytest.approx(np.radians(120.0))
    keys.press("Space")
    assert d.phi_play.playing and not d.play.playing
    keys.press("Space")
    assert not d.phi_play.playing
    keys.press("r")
    assert m.s.phi == pytest.approx(np.pi) and d.phi.value == pytest.approx(180.0)
    assert not m.s.show_linear  # back at the first question, the linear blend hidden
    frames = d.sweep_frames(5)
    assert [label for label, _ in frames] == [f"φ = {v:.1f}°" for v in (0, 45, 90, 135, 180)]


def test_the_custom_pair_carries_across_the_pair_scenes():
    d = deck()
    d.apply(scene=1)  # on the knob scene, which takes one matrix
    d.custom_m1.value = "0, -2; 2, 0"
    pair_scenes = [s for s in d.model.slides if s.pair]
    assert [s.number for s in pair_scenes] == [1, 4]
    for s in pair_scenes:
        assert s.preset == CUSTOM
        assert_allclose(s.model.M1, [[0, -2], [2, 0]])
    assert "scenes 1, 4" in d.message.value
    assert_allclose(d.model.slide.model.M, [[2, -1], [0.5, 1]])  # the knob keeps its own
    good = d.model.slides[0].state()
    d.custom_m1.value = "1, 1; 1, 1"  # singular: refused, nothing changes
    assert "singular" in d.message.value
    assert_allclose(d.model.slides[0].state()["M1"], good["M1"])
    started = deck(M0="1, 0; 0, 1", M1="0, -1; 1, 0")
    assert started.model.slides[3].preset == CUSTOM
    started.hotkey_widget.press("r")  # R goes back to the pair it started with
    assert started.model.slide.preset == CUSTOM


def test_a_failed_pair_leaves_every_scene_as_it_was(monkeypatch):
    d = deck()
    before = [s.state() for s in d.model.slides]
    fourth = d.model.slides[3]
    real = fourth.model.prepare

    def boom(base=None, **changes):
        if changes.get("M1") is not None:
            raise RuntimeError("injected failure")
        return real(base, **changes)

    monkeypatch.setattr(fourth.model, "prepare", boom)
    d.custom_m1.value = "0, -2; 2, 0"
    assert "injected failure" in d.message.value
    for s, state in zip(d.model.slides, before, strict=True):
        now = s.state()
        assert now.keys() == state.keys()
        for k in state:
            assert np.array_equal(now[k], state[k]), (s.name, k)


def test_the_first_scene_paints_before_the_others_are_built():
    """deck() builds scene 1 alone; a key, the menu or a pair builds the one it needs,
    and every scene is what it would have been built first (its caption's k / N)."""
    d = deck()
    built = lambda: [d.model.slides.built(k) for k in range(len(SCENES))]  # noqa: E731
    assert built() == [True] + [False] * LAST and d.live.paints["live"] == 1
    assert [label for label, _ in d.scene_menu.options][LAST].endswith("linear and dual blends")
    d.hotkey_widget.press("End")
    assert built()[LAST] and not any(built()[1:LAST])
    assert "9 / 9" in [it.text for it in d.model.scene["deck_caption"].live]
    d.scene_menu.value = 4
    assert d.model.slide.name == SCENES[4] and built()[4]
    d.custom_m1.value = "0, -2; 2, 0"  # a pair builds the pair scenes it goes to
    assert built()[3] and d.model.slides[3].preset == CUSTOM
    d.hotkey_widget.press("Home")
    for _ in range(6):
        d.hotkey_widget.press("PageDown")  # past scene 1's last step, into scene 2
    assert (d.model.index, d.model.slide.step) == (1, 0) and built()[1]


def test_a_voila_page_gets_the_widget_without_a_png(monkeypatch):
    """Voila shows the widget: the deck paints no PNG for it (matplotlib would hold back
    the first paint); elsewhere (nbconvert, GitHub) the bundle keeps its picture."""
    d = deck()
    view = "application/vnd.jupyter.widget-view+json"
    bundle, metadata = d._repr_mimebundle_()
    assert base64.b64decode(bundle["image/png"])[:4] == b"\x89PNG" and view in bundle
    assert metadata["image/png"]["alt"] == d.describe()
    monkeypatch.setenv("VOILA_KERNEL_ID", "b5f1")
    bundle, metadata = d._repr_mimebundle_()
    assert "image/png" not in bundle and "text/html" not in bundle and view in bundle
    assert bundle["text/plain"].startswith("Lecture deck: scene 1/9")


def test_switching_back_paints_no_picture_again():
    d = deck()
    for k in range(len(d.model.slides)):
        d.go(k)
    rendered = d.live.rendered
    for k in (3, 0, 8, 7, 1):
        d.go(k)
    assert d.live.rendered == rendered


def test_the_canvas_paints_one_pixel_per_device_pixel():
    d = deck()
    d.view_size.device_width = 2880  # 1440 css px at device scale 2
    assert d.live.resolution == pytest.approx(1.5)
    assert (d.canvas.width, d.canvas.height) == (2880, 1500)
    painted = d.live.paints["live"]
    d.hotkey_widget.press("PageDown")
    assert d.live.paints["live"] == painted + 1
    d.view_size.device_width = 1920
    assert (d.canvas.width, d.canvas.height) == DECK_SIZE


def test_lecture_demo_still_works_beside_it():
    demo = widgets.lecture_demo(M0="1, 0; 0, 1", M1="0, -2; 2, 0")
    assert demo.preset.value == "custom…"
    demo.hotkey_widget.press("ArrowRight")
    assert demo.t.value == 0.05

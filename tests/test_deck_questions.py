"""A question step of the deck does not give its answer away.

For each of the deck's questions: what its reveal adds (a curve, a marker, a number, a
label, the state the answer is about) is absent while it is asked and present once it
is revealed, and the axes while it is asked are the same for matrices whose answers
differ (so the limits say nothing of the answer). The answer's own line is nowhere in
the picture before the reveal.
"""

import numpy as np
import pytest

from polar2d.apps.deck import deck
from polar2d.scene.core import Arrow, Dots, Path, Poly, Text
from polar2d.style import ROLE

pytestmark = pytest.mark.usefixtures("quick_backgrounds")


def texts(scene, caption=True):
    """Every text the picture shows: the items' and the panels' titles (without the
    caption strip's, which asks the question, unless ``caption``)."""
    panels = [p for name, p in scene.panels.items() if caption or name != "deck_caption"]
    out = [p.title for p in panels if p.title]
    return out + [it.text for p in panels for it in p.static + p.live if isinstance(it, Text)]


def drawn(panel, color, kinds=(Path, Dots, Arrow)):
    """The items of ``panel`` in ``color`` (a curve, a dot, an arrow; a ring's edge)."""
    return [
        it
        for it in panel.live
        if isinstance(it, kinds)
        and color
        in (getattr(it, "color", None), getattr(it, "face", None), getattr(it, "edge", None))
    ]


def no_text(*words):
    return lambda m, s: not any(w in t for t in texts(s, caption=False) for w in words)


def the_text(text):
    return lambda m, s: text in texts(s)


# (scene, question) -> what the reveal adds: each is "hidden" while the question is asked
def _shrink(m, s):
    return not drawn(m.p_det, ROLE["lerp"])


def _no_linear_skin(m, s):
    """The skinning scene: no skin of the linear blend, and no curve of it."""
    skin = [it for it in m.panels["linear"].live if isinstance(it, Poly)]
    return not skin and not drawn(m.p_area, ROLE["lerp"], (Path, Dots))


HIDDEN = {
    (0, 0): [_shrink, the_text("lerp det = ?")],
    (0, 1): [_shrink, the_text("lerp det = ?")],
    (0, 2): [_shrink, the_text("lerp det = ?")],
    (1, 0): [lambda m, s: not drawn(m.p_res, "black", (Path,))],
    (1, 1): [lambda m, s: not drawn(m.p_res, ROLE["star"]), the_text("S = R(θ*)ᵀM = ?")],
    (1, 2): [lambda m, s: not drawn(m.p_res, ROLE["star"]), the_text("S = R(θ*)ᵀM = ?")],
    (2, 0): [lambda m, s: not drawn(m.p_circ, ROLE["M"]), the_text("  = ?")],
    (2, 1): [lambda m, s: not m.degenerate, no_text("v = 0")],
    (3, 0): [
        lambda m, s: not drawn(m.p_det, ROLE["lerp"]) and not drawn(m.p_det, ROLE["polar"]),
        the_text("polar det = ?"),
    ],
    (3, 1): [lambda m, s: not drawn(m.p_det, ROLE["polar"]), the_text("polar det = ?")],
    (3, 2): [lambda m, s: not m.show_polar or no_text("positive definite")(m, s)],
    (4, 0): [lambda m, s: m.t == 0.0],
    (4, 1): [no_text("apart")],
    (4, 2): [no_text("apart")],
    (5, 0): [
        no_text("reflection", "mirror"),
        the_text("S: λ = ?, ?"),
        lambda m, s: not drawn(m.forms.p_refl, ROLE["rot"], (Path, Poly)),
    ],
    (5, 1): [
        lambda m, s: (
            not drawn(m.area.p_det, ROLE["lerp"]) and not drawn(m.area.p_det, ROLE["polar"])
        ),
        the_text("lerp det = ?"),
    ],
    (6, 0): [lambda m, s: m.x == 0.999],
    (6, 1): [lambda m, s: m.x == -0.001],
    (7, 0): [lambda m, s: m.t == 0.0],
    (7, 1): [lambda m, s: m.t == 0.0],
    (8, 0): [_no_linear_skin, the_text("elbow det = ?"), no_text("collapsed")],
    (8, 1): [_no_linear_skin, the_text("elbow det = ?")],
}


def test_every_question_has_its_checks():
    d = deck()
    assert sorted(HIDDEN) == [
        (i, q) for i, s in enumerate(d.model.slides) for q in range(len(s.questions))
    ]


@pytest.mark.parametrize("where", sorted(HIDDEN), ids=lambda w: f"scene{w[0] + 1}-q{w[1] + 1}")
def test_a_question_hides_what_its_reveal_shows(where):
    index, q = where
    d = deck()
    assert d.apply(scene=index, step=2 * q)
    slide = d.model.slide
    checks = HIDDEN[where]
    answer = slide.says(2 * q + 1)
    assert [c(slide.model, slide.scene) for c in checks] == [True] * len(checks)
    assert answer not in texts(slide.scene) and f"✓ {answer}" not in texts(slide.scene)
    d.hotkey_widget.press("PageDown")  # the reveal: what was hidden is there now
    assert (d.model.index, slide.step) == (index, 2 * q + 1)
    if where != (3, 2):  # "why may S be blended" reveals a sentence, nothing drawn
        assert not all(c(slide.model, slide.scene) for c in checks), "the reveal shows nothing"


def _axis(panel):
    return panel.ylim, panel.yticks, panel.zero_line


def _axis_at_ask(d, index, q, pair_or_preset):
    """The area axis at question ``q`` of scene ``index`` with a preset or a pair, and
    the range of the curve it hides."""
    assert d.apply(scene=index, step=2 * q)
    if isinstance(pair_or_preset, str):
        assert d.apply(preset=pair_or_preset)
    else:
        assert d.apply(pair=pair_or_preset)
    slide = d.model.slide
    m = slide.model
    assert slide.step == 2 * q
    hidden = "det_lerp" if not m.show_lerp else "det_polar"
    curve = [m.blend_at(t)[hidden] for t in np.linspace(0, 1, 41)]
    return _axis(m.p_det), (round(min(curve), 6), round(max(curve), 6))


I2 = np.eye(2)
R10 = np.array(
    [
        [np.cos(0.17453292519943295), -np.sin(0.17453292519943295)],
        [np.sin(0.17453292519943295), np.cos(0.17453292519943295)],
    ]
)

# (scene, question, [presets or pairs whose shown curves agree but whose answers do not])
SAME_AXES = [
    (0, 0, ["rotation 90°", "rotation 180°", (I2, R10)]),
    (0, 1, ["rotation 180°", "rotation 90°", (I2, R10)]),
    (0, 2, ["rotation 120°", "rotation 180°", (I2, R10)]),
    (3, 0, ["to 2·R(90°)", (I2, 2.0 * I2)]),
    (3, 1, ["shear", (I2, I2)]),
]


@pytest.mark.parametrize(
    "index, q, cases", SAME_AXES, ids=lambda v: str(v) if isinstance(v, int) else None
)
def test_the_area_axis_says_nothing_of_a_hidden_curve(index, q, cases):
    d = deck()
    seen = [_axis_at_ask(d, index, q, c) for c in cases]
    axes = [a for a, _ in seen]
    assert all(a == axes[0] for a in axes), axes
    # ... while the hidden curves differ (what the axis would have shown)
    assert len({curve for _, curve in seen}) == len(cases), seen


def test_the_mirror_scene_area_axis_says_nothing_of_the_zeros():
    from polar2d.scene.deck import deck_scene
    from polar2d.scene.slides_beyond import MirrorScene

    hidden = {"show_lerp": False, "show_polar": False, "t": 0.0}
    M = np.array([[-3.0, 0.0], [0.0, 0.32]])  # the same det as the preset, other curves
    a = MirrorScene(M, deck_scene())
    a.update(**hidden)
    d = deck()
    assert d.apply(scene=5, step=2)
    b = d.model.slide.model
    assert np.isclose(np.linalg.det(M), np.linalg.det(b.forms.M))
    assert _axis(a.area.p_det) == _axis(b.area.p_det)
    ts = np.linspace(0, 1, 401)
    zeros = [ts[np.argmin([abs(m.area.blend_at(t)["det_lerp"]) for t in ts])] for m in (a, b)]
    assert abs(zeros[0] - zeros[1]) > 0.1, zeros  # the answers differ: 0.25 and 0.461


def test_the_vector_circle_says_nothing_of_a_hidden_v():
    d = deck()
    lengths, axes = set(), set()
    for preset in ("lesson 2's M", "degenerate knob"):
        assert d.apply(scene=2, step=0) and d.apply(preset=preset)
        m = d.model.slide.model
        assert not m.show_vector
        lengths.add(round(m.v_norm, 6))
        axes.add((m.p_circ.xlim, m.p_circ.ylim))
    assert len(lengths) == 2 and len(axes) == 1, (lengths, axes)

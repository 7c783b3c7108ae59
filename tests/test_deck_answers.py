"""The deck's captions state only numbers of the matrices the scene shows.

Every step of every scene is walked with the presets and with pairs of the lecturer's
own, and at every step each preset key is pressed too (a preset picked while an answer
is shown). Each time, the numbers in the caption's question or answer are read off the
painted text and held against what the maths layer (``polar2d``'s functions, called
here on the matrices the scene shows, not the deck's own code) says they must be:
every number the answer must state is there, and every number it states is one of the
numbers that belong to the question.
"""

import re

import numpy as np
import pytest

import polar2d as p2
from polar2d.apps.deck import deck
from polar2d.scene.slides_beyond import JUMP_FAMILIES

#: pairs of the lecturer's own: the one of the report, one with M0 not I, one whose
#: naive blend passes through det 0 (a mirror), one close to a half turn
PAIRS = [
    ("1, 0; 0, 1", "0, -1; 1, 0.5"),
    ("2, 0; 0, 1", "0, -1; 3, 0"),
    ("1, 0; 0, 1", "1, 0; 0, -1"),
    ("1, 0; 0, 1", "-1, 0.2; 0, -1"),
]


pytestmark = pytest.mark.usefixtures("quick_backgrounds")


_NUMBER = re.compile(r"(?<![\w.·/^])([−-]?)(\d+(?:\.\d+)?(?:e[−-]?\d+)?|½)")
_DENSE = np.linspace(0.0, 1.0, 20001)


def numbers(text):
    """``[(value, decimals, text before it)]`` of each number written in ``text``."""
    out = []
    for m in _NUMBER.finditer(text):
        sign, body = m.groups()
        value = 0.5 if body == "½" else float(body.replace("−", "-"))
        decimals = 3 if body == "½" else len(body.split("e")[0].partition(".")[2])
        out.append((-value if sign else value, decimals, text[: m.start()]))
    return out


def _close(value, decimals, truth):
    return abs(value - truth) <= 0.5 * 10.0**-decimals + 1e-9 * max(1.0, abs(truth))


def names(M):
    """What a caption may write to name the 2x2 matrix M: its entries, and c, phi and
    S's diagonal of its polar factors (``2·R(90°)``, ``R(60°) diag(1.5, 0.6)``)."""
    M = np.asarray(M, dtype=float)
    R, S = p2.polar(M)
    return [*M.ravel(), np.sqrt(abs(np.linalg.det(M))), np.degrees(p2.angle(R)), *np.diag(S)]


def _areas(M0, M1):
    return np.linalg.det(p2.lerp(M0, M1, _DENSE)), np.linalg.det(p2.interp_polar(M0, M1, _DENSE))


def _zeros(d):
    """Where ``d`` (on the dense grid) vanishes: sign changes and touching minima."""
    change = np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) < 0)[0]
    touch = [k for k in range(1, len(d) - 1) if abs(d[k]) < 1e-9 and abs(d[k]) <= abs(d[k - 1])]
    return sorted({round(float(_DENSE[k]), 4) for k in [*change, *touch]})


def _pair(slide):
    """The two ends a pair scene shows, what may name them, and their areas at t = 1/2."""
    M0, M1 = slide.model.M0, slide.model.M1
    half = [float(np.linalg.det(f(M0, M1, 0.5))) for f in (p2.lerp, p2.interp_polar)]
    return M0, M1, names(M0) + names(M1), half


def shrink_truths(slide, q, shown, text):
    M0, M1, allowed, half = _pair(slide)
    h = 0.5
    if q == 0:
        return (half, allowed + [h]) if shown else ([h], allowed)
    if q == 1:
        if not shown:
            return [], allowed
        lerp_d, _ = _areas(M0, M1)
        zeros = _zeros(lerp_d)
        if zeros:
            return [zeros[0]], zeros + [0.0]
        k = int(np.argmin(lerp_d))
        return [round(float(_DENSE[k]), 2), float(lerp_d[k])], []
    phi = abs(np.degrees(p2.wrap_angle(p2.angle(M1) - p2.angle(M0))))
    turns = all(np.allclose(M.T @ M, np.eye(2)) and np.linalg.det(M) > 0 for M in (M0, M1))
    if not shown:
        return [h], [phi] if turns else []
    return [half[0]], ([phi / 2] if turns else [h])


def blend_truths(slide, q, shown, text):
    M0, M1, allowed, half = _pair(slide)
    h = 0.5
    if q == 0:
        return (half, []) if shown else ([h], allowed)
    if q == 1:
        ends = [float(np.linalg.det(M0)), float(np.linalg.det(M1))]
        if not shown:
            return ends, allowed
        lerp_d, polar_d = _areas(M0, M1)
        k = int(np.argmax(polar_d))
        if polar_d[k] - max(ends) <= 1e-3 * max(abs(max(ends)), 1e-300):
            return [max(ends)], []
        t = [v for v, _, before in numbers(text) if before.endswith("t = ")][0]
        assert abs(t - _DENSE[k]) <= 0.011, (t, _DENSE[k])
        dl, dp = (float(np.linalg.det(f(M0, M1, t))) for f in (p2.lerp, p2.interp_polar))
        return [dp, t, dl], []
    return [], []


def knob_truths(slide, q, shown, text):
    M = slide.model.M
    star = float(np.degrees(p2.knob_angle(M)))
    S = p2.polar(M)[1]
    if not shown:
        return [], (names(M) if q == 2 else [])
    if q == 0:
        return [star, star - 180.0 if star > 0 else star + 180.0], []
    if q == 1:
        return [star, float(np.trace(S))], [0.0]
    return [star], [*S.ravel()]


def vector_truths(slide, q, shown, text):
    M = slide.model.M
    v = np.array([M[0, 0] + M[1, 1], M[1, 0] - M[0, 1]])
    n = float(np.hypot(*v))
    if not shown:
        return [], []
    if q == 0:
        return ([*(v / n)], []) if n > 0 else ([0.0], [])
    return ([float(np.trace(M))], [0.0]) if n == 0 else ([n], [0.0])


def trs_truths(slide, q, shown, text):
    A0, A1 = slide.model.A0, slide.model.A1
    if not shown:
        return [], [0.5] if q == 0 else []
    if q == 0:
        naive, pipe = p2.lerp(A0, A1, 0.5), p2.interp_polar(A0, A1, 0.5)
        assert np.allclose(naive[:2, 2], pipe[:2, 2])  # "both at T"
        dets = [float(np.linalg.det(A[:2, :2])) for A in (naive, pipe)]
        return [*pipe[:2, 2], *dets], []
    c0, c1 = A1[:2, 0], A1[:2, 1]
    cos = c0 @ c1 / np.linalg.norm(c0) / np.linalg.norm(c1)
    return [float(np.degrees(np.arccos(np.clip(cos, -1, 1))))], []


def mirror_truths(slide, q, shown, text):
    M = slide.model.forms.M
    if not shown:
        return [], [1.0] if q == 0 else []
    if q == 0:
        S = p2.polar(M)[1]
        Q = p2.polar(M, allow_reflection=True)[0]
        return [*np.linalg.eigvalsh(S), float(np.linalg.det(Q))], []
    lerp_d, polar_d = _areas(np.eye(2), M)
    return [1.0, float(np.linalg.det(M)), _zeros(lerp_d)[0], _zeros(polar_d)[0]], [0.0]


def jump_truths(slide, q, shown, text):
    question = slide.questions[q]
    x0 = slide.presets[question.before["preset"]]["x"]
    x1 = question.reveal["x"]
    if not shown:
        return [x0, x1], []
    make = JUMP_FAMILIES[slide.model.family]
    stars = [float(np.degrees(p2.knob_angle(make(x)))) for x in (x0, x1)]
    dets = [float(np.linalg.det(p2.polar(make(x), allow_reflection=True)[0])) for x in (x0, x1)]
    return [stars[1], dets[1]], [stars[0], dets[0]]


def solid_truths(slide, q, shown, text):
    m = slide.model
    R = m.M1 @ m.M0.T
    phi = float(np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))))
    if not shown:
        return [], [phi]
    naive = float(np.linalg.det(p2.lerp(m.M0, m.M1, 0.5)))
    kept = float(np.linalg.det(p2.interp_polar3(m.M0, m.M1, 0.5)))
    assert np.isclose(naive, np.cos(np.radians(phi / 2)) ** 2)  # what the answer says
    return [naive, kept], [phi / 2]


def _shoelace(ring):
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def skin_truths(slide, q, shown, text):
    """The arm on screen skinned here by ``polar2d.skin_linear`` and ``skin_dual``: the
    det of the elbow's middle (weights 1/2, 1/2) and the area of the skin within half
    the arm's thickness of the elbow, over its area at rest."""
    s = slide.model.s
    deg = float(np.degrees(s.phi))
    if not shown:
        return [deg], [0.5] if q == 1 else []
    strip = p2.arm_strip(2.0, 0.4, columns=81, rows=5)
    P = strip.reshape(-1, 2)
    bones = p2.elbow_bones(s.phi)
    middle = 0.5 * bones[0, :2, :2] + 0.5 * bones[1, :2, :2]  # linear blend of the bones
    det = float(np.linalg.det(middle))
    assert np.isclose(det, np.cos(s.phi / 2) ** 2)  # what the answer says it is
    band = np.abs(strip[0, :, 0] - 1.0) <= 0.2 + 1e-12
    weights = p2.falloff_weights(P[:, 0], 1.0, s.width)

    def kept(skin):
        posed = skin.reshape(strip.shape)[:, band]
        rest = strip[:, band]
        ring = lambda Q: np.concatenate([Q[0], Q[-1, ::-1]])  # noqa: E731
        return _shoelace(ring(posed)) / _shoelace(ring(rest))

    area_linear = kept(p2.skin_linear(P, weights, bones))
    area_dual = kept(p2.skin_dual(P, weights, bones))
    if q == 0:
        return [deg / 2, det, area_linear, area_dual], []
    return [deg / 2, det, 1.0], [1.0]  # the dual blend keeps det 1; "scene 1"


TRUTHS = [
    shrink_truths,
    knob_truths,
    vector_truths,
    blend_truths,
    trs_truths,
    mirror_truths,
    jump_truths,
    solid_truths,
    skin_truths,
]


def caption_line(slide):
    """The question or answer line as painted in the caption strip."""
    texts = [it.text for it in slide.scene["deck_caption"].live]
    line = [t for t in texts if t.startswith(("? ", "✓ "))]
    assert len(line) == 1, texts
    return line[0][2:]


def check_caption(d):
    slide, index = d.model.slide, d.model.index
    q, shown = divmod(slide.step, 2)
    text = caption_line(slide)
    assert text == slide.says(), "the caption is not the one the slide says now"
    required, allowed = TRUTHS[index](slide, q, bool(shown), text)
    found = numbers(text)
    where = (slide.number, slide.step, slide.preset, text)
    for truth in required:
        assert any(_close(v, k, truth) for v, k, _ in found), (*where, "missing", truth)
    for v, k, _ in found:
        assert any(_close(v, k, truth) for truth in [*required, *allowed]), (*where, v)
    return text


def walk(d, presets=True):
    """Every step of every scene, and (``presets``) at each one every preset of the
    scene pressed in turn; yields after each."""
    for index, slide in enumerate(d.model.slides):
        for step in range(len(slide.steps)):
            assert d.apply(scene=index, step=step)
            yield
            for k in range(len(slide.presets) if presets else 0):
                d.hotkey_widget.press(str(k + 1))
                yield
            assert d.apply(scene=index, step=step)


def test_the_numbers_parser_reads_what_captions_write():
    found = numbers("det(½ I + ½ R(90°)) = 0.625; atan2(m21 − m12) at t = −1.5e3, S½ cos²(φ/2)")
    assert [(v, k) for v, k, _ in found] == [(0.5, 3), (0.5, 3), (90.0, 0), (0.625, 3), (-1500, 1)]
    assert not _close(0.5, 3, 0.625) and _close(0.625, 3, 0.62504)


def test_every_caption_states_the_numbers_of_the_presets_shown():
    d = deck()
    seen = {check_caption(d) for _ in walk(d)}
    assert len(seen) > 40  # the answers change with the preset shown


@pytest.mark.parametrize("m0, m1", PAIRS)
def test_every_caption_states_the_numbers_of_a_pair_of_your_own(m0, m1):
    d = deck(M0=m0, M1=m1)
    shown = 0
    for _ in walk(d, presets=(m0, m1) == PAIRS[0]):  # the presets once: custom is key 4
        check_caption(d)
        shown += d.model.slide.preset == "custom…"
    assert shown >= 10  # the pair scenes' steps, with the pair on screen (not the 120° turn)


def test_the_pair_of_the_report_gets_its_own_answer():
    """M1 = [[0, -1], [1, 0.5]]: scene 1's first answer is 0.625 and 1.015, the numbers
    its readouts show beside it, not the quarter turn's 1/2 and 1."""
    d = deck(M1="0, -1; 1, 0.5")
    d.hotkey_widget.press("PageDown")
    text = caption_line(d.model.slide)
    assert "0.625" in text and "1.015" in text and "½ I + ½" in text, text
    readout = [it.text for it in d.model.slide.model.p_det.live if hasattr(it, "text")]
    assert "lerp det = 0.625" in readout and "polar det = 1.015" in readout


def test_a_preset_picked_on_an_answer_changes_the_answer():
    """PageDown (the quarter turn's answer), then 2: the caption is the half turn's."""
    d = deck()
    d.hotkey_widget.press("PageDown")
    assert "R(90°)" in caption_line(d.model.slide)
    d.hotkey_widget.press("2")
    assert d.model.slide.preset == "rotation 180°"
    text = check_caption(d)
    assert "R(180°)" in text and "= 0." in text, text  # det(½ I + ½ R(180°)) = 0


def test_scene_1_shows_the_turn_its_third_question_answers_for():
    d = deck()
    d.apply(scene=0, step=5)
    m = d.model.slide.model
    assert np.allclose(m.M1, p2.rotation(np.radians(120.0)))
    assert "120°" in d.model.slide.says(4) and "cos²(60°) = 0.25" in d.model.slide.says(5)

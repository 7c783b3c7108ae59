"""The eight slides of the lecture, in the order of the notes and the lessons.

Each is an app's scene model with a layout for a 1920 x 1000 slide
(:mod:`polar2d.scene.deck`), its presets (number keys) and its questions, as the
lecture plan (``course/lecture_plan.md``) asks them:

1. the shrink (lerp against polar, the area against t);
2. the knob (r(theta), its two zeros, R(theta)^T M and S);
3. the normalised vector ``v = [m11 + m22, m21 - m12]``;
4. polar interpolation (theta_t, S_t as an ellipse, the area bulge on a shear);
5. the T R S pipeline against the naive affine blend;
6. det < 0 (M = R S against M = Q P);
7. where the factors jump;
8. 3D (the naive 3x3 blend against slerp and S, the camera orbits).

Slides 5 to 8 are in :mod:`polar2d.scene.slides_beyond`. Every number a slide shows
comes from its model (the maths layer); the text panels only write those numbers down,
and so do the captions: a question's answer is written from the matrices the slide
shows when it is revealed (:mod:`polar2d.scene.deck_text`), a preset's or a pair of
the lecturer's own.
"""

import numpy as np

from ..presets import PRESETS
from ..rotation import rotation
from ..style import DECK, ROLE
from .common import fmt, matrix_text, wrap_degrees
from .deck import (
    CUSTOM,
    PANEL_TOP,
    Question,
    Slide,
    Slides,
    SlideSpec,
    deck_scene,
    slide_layout,
    text_panel,
    text_rows,
)
from .deck_text import blend_least, blend_zeros, matrix_name, num, turn_of
from .interp import InterpScene
from .knob import KnobScene
from .slides_beyond import jump, mirror, solid, trs

__all__ = ["build_slides", "deck_slides", "SPECS", "LESSON2_M", "shrink", "knob", "vector"]
__all__ += ["polar_blend"]

I2 = np.eye(2)
#: lesson 2's matrix: theta* = atan2(1.5, 3) = 26.57 degrees
LESSON2_M = np.array([[2.0, -1.0], [0.5, 1.0]])


def _pair(M1, M0=I2):
    return {"M0": np.array(M0, dtype=float), "M1": np.array(M1, dtype=float)}


# -- 1 and 4: blends of a 2x2 pair -------------------------------------------------------
def _names(slide):
    """The slide's two ends as a caption names them (``I``, ``R(90°)``, ``M1`` ...): a
    pair of the lecturer's own by the names of its entry boxes, unless it is short."""
    m, own = slide.model, slide.preset == CUSTOM
    names = []
    for M, key in ((m.M0, "M0"), (m.M1, "M1")):
        name = matrix_name(M, key)
        names.append(key if own and len(name) > 8 else name)
    return tuple(names)


def _from_to(slide):
    return "From {} to {}".format(*_names(slide))


def _areas(m, key):
    """The area ``key`` (``"det_lerp"``, ``"det_polar"``) at t = 0, 1/2 and 1."""
    return [m.blend_at(t)[key] for t in (0.0, 0.5, 1.0)]


def _vanishes_at(m):
    """Where the naive F vanishes first, or (none) where its area is least."""
    zeros = blend_zeros(*_areas(m, "det_lerp"))
    return zeros[0] if zeros else blend_least(*_areas(m, "det_lerp"))


def _half_area(slide):
    m, (n0, n1) = slide.model, _names(slide)
    half = m.blend_at(0.5)
    a, p = half["det_lerp"], half["det_polar"]
    keeps = max(abs(p - m.det_M0), abs(p - m.det_M1)) < 5e-4
    verb = "keeps" if keeps else "has"
    return f"det(½ {n0} + ½ {n1}) = {num(a)}. The polar F {verb} area {num(p)}."


def _vanishes(slide):
    m = slide.model
    zeros = blend_zeros(*_areas(m, "det_lerp"))
    if not zeros:
        t = blend_least(*_areas(m, "det_lerp"))
        least = num(m.blend_at(t)["det_lerp"])
        return f"No: its area is least at t = {num(t, 2)}, where it is {least}."
    at = m.blend_at(zeros[0])
    what = {"point": "the zero matrix, the F a point", "line": "singular, the F a line"}
    more = f" (and at t = {num(zeros[1], 3)})" if len(zeros) > 1 else ""
    thing = what.get(at["collapsed"], f"of area {num(at['det_lerp'])}")
    return f"Yes, at t = {num(zeros[0], 3)}{more}: there the blend is {thing}."


def _two_turns(m):
    """The angle (degrees) from M0 to M1 when both are turns, else None."""
    turns = [turn_of(M) for M in (m.M0, m.M1)]
    if any(t is None or abs(t[0] - 1.0) > 1e-9 for t in turns):
        return None
    return wrap_degrees(turns[1][1] - turns[0][1])


def _turn_ask(slide):
    phi = _two_turns(slide.model)
    here = f"here {num(abs(phi), 2)}°" if phi is not None else "not these ends"
    return f"Two turns φ apart ({here}): what is the area at t = ½?"


def _turn_answer(slide):
    m = slide.model
    a, phi = m.blend_at(0.5)["det_lerp"], _two_turns(m)
    if phi is None:
        return f"cos²(φ/2) for two turns; these ends are not turns: {num(a)} at t = ½."
    half = num(abs(phi) / 2, 2)
    return f"cos²(φ/2): lengths shrink by cos(φ/2). Here cos²({half}°) = {num(a)}."


def shrink(name, pair=None):
    panels = {
        "lerp": (100, 640, 640, "naive lerp"),
        "polar": (840, 640, 640, "polar interpolation"),
        "det": (1560, 330, 300, "area (det)"),
    }
    layout = slide_layout(panels, det_ticks=(0, 0.5, 1), readout=(1500, 610), readout_rows=3)
    presets = {"rotation 90°": _pair(PRESETS["rotation 90°"])}
    presets["rotation 180°"] = _pair(PRESETS["rotation 180°"])
    presets["rotation 120°"] = _pair(rotation(np.radians(120.0)))
    model = InterpScene(I2, PRESETS["rotation 90°"], 0.0, DECK, layout=layout,
                        scene=deck_scene(), handles=False)  # fmt: skip
    hidden = {"show_lerp": False, "t": 0.0}
    questions = [
        Question(
            lambda s: f"{_from_to(s)}: what is the area of the F at t = ½?",
            _half_area,
            before={"preset": "rotation 90°", **hidden},
            reveal={"show_lerp": True, "t": 0.5},
            general=True,
        ),
        Question(
            lambda s: f"{_from_to(s)}: does the naive F vanish? At what t?",
            _vanishes,
            before={"preset": "rotation 180°", **hidden},
            reveal={"show_lerp": True, "t": _vanishes_at},
            general=True,
        ),
        Question(
            _turn_ask,
            _turn_answer,
            before={"preset": "rotation 120°", **hidden},
            reveal={"show_lerp": True, "t": 0.5},
        ),
    ]
    return _pair_slide(name, model, questions, presets, pair)


def _naive_and_polar(slide):
    half = slide.model.blend_at(0.5)
    a, p = half["det_lerp"], half["det_polar"]
    return (
        f"Naive {num(a)}, polar {num(p)}: the polar area is det S½ = {num(half['det_S_t'])} alone."
    )


def _bulge_ask(slide):
    m = slide.model
    return f"{_from_to(slide)} (areas {num(m.det_M0)}, {num(m.det_M1)}): does polar rise above?"


def _bulge_at(m):
    return 0.5 if m.bulge is None else m.bulge[0]


def _bulge(slide):
    m = slide.model
    if m.bulge is None:
        return f"No: the polar area stays at most {num(max(m.det_M0, m.det_M1))}, an end's."
    t = m.bulge[0]
    at = m.blend_at(t)
    naive = num(at["det_lerp"])
    return (
        f"Yes: {num(at['det_polar'])} at t = {num(t, 2)}, a bulge (the naive area there: {naive})."
    )


def polar_blend(name, pair=None):
    panels = {
        "polar": (100, 640, 640, "polar: θₜ turns, Sₜ blends"),
        "det": (870, 540, 330, "area (det)"),
        "stretch": (1500, 390, 390),
    }
    layout = slide_layout(panels, det_ticks=(0, 0.5, 1), readout=(820, 640))
    presets = {"to 2·R(90°)": _pair(2 * PRESETS["rotation 90°"])}
    presets["shear"] = _pair(PRESETS["shear"])
    presets["rotation + stretch"] = _pair(PRESETS["rotation + stretch"])
    model = InterpScene(I2, presets["to 2·R(90°)"]["M1"], 0.0, DECK, layout=layout,
                        scene=deck_scene(), handles=False)  # fmt: skip
    questions = [
        Question(
            lambda s: f"{_from_to(s)}: the area at t = ½, naive and polar?",
            _naive_and_polar,
            before={"preset": "to 2·R(90°)", "show_lerp": False, "show_polar": False, "t": 0.0},
            reveal={"show_lerp": True, "show_polar": True, "t": 0.5},
            general=True,
        ),
        Question(
            _bulge_ask,
            _bulge,
            before={"preset": "shear", "show_lerp": True, "show_polar": False, "t": 0.0},
            reveal={"show_polar": True, "t": _bulge_at},
            general=True,
        ),
        Question(
            "Why may S be blended entry by entry, and R not?",
            "A blend of two positive definite S is one: no turn to lose.",
            before={"show_lerp": True, "show_polar": True},
            general=True,
        ),
    ]
    return _pair_slide(name, model, questions, presets, pair)


def _pair_slide(name, model, questions, presets, pair):
    if pair is not None:
        presets = {**presets, CUSTOM: _pair(pair[1], pair[0])}
    slide = Slide(name, model, questions, presets, {"t"}, ("t", 0.0, 1.0), pair=True)
    if pair is not None:
        slide.update(preset=CUSTOM)
        slide.start = slide.state()
    return slide


# -- 2, 3 and 7: the knob ----------------------------------------------------------------
def knob(name):
    scene = deck_scene()
    panels = {
        "shape": (100, 560, 560, "F under M and R(θ)"),
        "residual": (760, 540, 440, "residual r(θ)"),
    }
    layout = slide_layout(panels, readout=(1340, PANEL_TOP - 10))
    model = KnobScene(LESSON2_M, 0.0, DECK, layout=layout, scene=scene, step=0.1)
    panel = text_panel(scene, (1340, 450, 570, 520), _knob_matrices)
    presets = {"lesson 2's M": {"M": LESSON2_M}, "rotation + stretch": {}}
    presets["rotation + stretch"] = {"M": PRESETS["rotation + stretch"]}
    hidden = {"show_curve": False, "show_answer": False, "theta": 0.0}
    questions = [
        Question(
            "Turn θ until RᵀM is symmetric: how many such θ in a full turn?",
            _how_many,
            before={"preset": "lesson 2's M", **hidden},
            reveal={"show_curve": True},
        ),
        Question(
            "Both make RᵀM symmetric. Which one do we want, and why?",
            _which_one,
            before={"preset": "lesson 2's M", **hidden, "show_curve": True},
            reveal={"show_answer": True, "theta": _theta_star},
        ),
        Question(
            lambda s: f"M = {matrix_name(s.model.M)}: what S do you expect?",
            _expected_s,
            before={"preset": "rotation + stretch", **hidden, "show_curve": True},
            reveal={"show_answer": True, "theta": _theta_star},
        ),
    ]
    return Slide(name, model, questions, presets, {"theta"}, ("theta", -np.pi, np.pi),
                 texts=[panel])  # fmt: skip


def _theta_star(k):
    return k.theta_star


def _deg(rad):
    return f"{num(np.degrees(rad), 2)}°"


def _how_many(slide):
    k = slide.model
    if k.degenerate:
        return "Every θ: r(θ) vanishes all the way round (a degenerate knob)."
    other = k.theta_star - np.pi if k.theta_star > 0 else k.theta_star + np.pi
    return f"Two, half a turn apart: {_deg(k.theta_star)} and {_deg(other)}."


def _which_one(slide):
    k = slide.model
    trace = num(np.trace(k.S))
    return f"θ* = atan2(m21 − m12, m11 + m22) = {_deg(k.theta_star)}: there trace S = {trace} ≥ 0."


def _expected_s(slide):
    k = slide.model
    S = matrix_name(k.S)
    if S.startswith("diag"):
        return f"θ* = {_deg(k.theta_star)} and S = {S}: the knob undoes the turn."
    return f"θ* = {_deg(k.theta_star)}, and S = R(θ*)ᵀM = {S}."


def _knob_matrices(k, p):
    rot = {(0, 1): ROLE["rot"], (1, 0): ROLE["rot"]}
    matrix_text(p, 0.0, 1.0, "R(θ)ᵀM =", k.A, DECK, rot)
    if k.show_answer:
        matrix_text(p, 0.0, 0.48, "S = R(θ*)ᵀM =", k.S, DECK, {}, color=ROLE["star"])
    else:
        text_rows(p, [("S = R(θ*)ᵀM = ?", ROLE["star"], True)], y0=0.52 * p.rect[3])


def vector(name):
    scene = deck_scene()
    panels = {
        "circle": (100, 620, 620, "v = (m11 + m22, m21 − m12)"),
        "shape": (840, 440, 440, "F under M and R(θ)"),
    }
    layout = slide_layout(panels, vector=True)
    model = KnobScene(LESSON2_M, 0.0, DECK, layout=layout, scene=scene, step=0.1)
    panel = text_panel(scene, (1340, PANEL_TOP - 10, 560, 800), _vector_numbers)
    presets = {"lesson 2's M": {"M": LESSON2_M}, "degenerate knob": {}}
    presets["degenerate knob"] = {"M": PRESETS["degenerate knob"]}
    questions = [
        Question(
            "Can we get cos θ* and sin θ* without any trigonometry?",
            _normalised,
            before={"preset": "lesson 2's M", "show_vector": False, "show_answer": False},
            reveal={"show_vector": True, "show_answer": True},
        ),
        Question(
            "When does this fail?",
            _fails,
            before={"preset": "lesson 2's M", "show_vector": True, "show_answer": True},
            reveal={"preset": "degenerate knob"},
        ),
    ]
    return Slide(name, model, questions, presets, {"theta"},
                 ("theta", -np.pi, np.pi), texts=[panel])  # fmt: skip


def _normalised(slide):
    k = slide.model
    if k.v_norm == 0:
        return "Not for this M: v = 0 has no direction (the next question)."
    c, s = (num(x) for x in k.u)
    return f"Yes: v / |v| = ({c}, {s}) = (cos θ*, sin θ*), then R = [[c, −s], [s, c]]."


def _fails(slide):
    k = slide.model
    if k.v_norm == 0:
        return f"When v = 0: M symmetric with trace {num(np.trace(k.M))}. Every θ works; R = I."
    return f"When v = 0 (M symmetric, trace 0). This M has |v| = {num(k.v_norm)}: it works."


def _vector_numbers(k, p):
    v, n, u = k.v, k.v_norm, k.u
    matrix_text(p, 0.0, 1.0, "M =", k.M, DECK, {}, color=ROLE["M"])
    y0 = 0.31 * p.rect[3]
    if not k.show_vector:
        text_rows(p, [("v = (m11+m22, m21−m12)", ROLE["M"], False), ("  = ?", ROLE["M"], True)],
              y0)  # fmt: skip
        return
    rows = [
        ("v = (m11+m22, m21−m12)", ROLE["M"], False),
        (f"  = ({fmt(v[0])}, {fmt(v[1])})", ROLE["M"], True),
        (f"|v| = {fmt(n, 3)}", ROLE["M"], True),
    ]
    if n > 0:
        rows += [
            (f"v / |v| = ({fmt(u[0], 3)}, {fmt(u[1], 3)})", ROLE["star"], True),
            ("   = (cos θ*, sin θ*)", ROLE["star"], False),
            (f"θ* = {np.degrees(k.theta_star):.1f}°", ROLE["star"], True),
        ]
    else:
        rows += [
            ("v = 0: no direction", ROLE["bad"], True),
            ("atan2(0, 0) = 0: R = I", ROLE["bad"], False),
        ]
    text_rows(p, rows, y0)


#: the eight slides in order: each is built when it is first shown (the names are the
#: scene menu's before that)
SPECS = (
    SlideSpec("The shrink", shrink, pair=True),
    SlideSpec("The knob", knob),
    SlideSpec("The normalised vector", vector),
    SlideSpec("Polar interpolation", polar_blend, pair=True),
    SlideSpec("T·R·S against the naive blend", trs),
    SlideSpec("det < 0: M = R S against M = Q P", mirror),
    SlideSpec("Where the factors jump", jump),
    SlideSpec("3D: slerp and S against the naive 3×3 blend", solid),
)


def _pair_of(M0, M1):
    return None if M1 is None else (I2 if M0 is None else M0, M1)


def deck_slides(M0=None, M1=None):
    """The eight slides as :class:`~polar2d.scene.deck.Slides`, none built yet; ``M0, M1``
    (2x2) start the pair slides on that pair."""
    return Slides(SPECS, pair=_pair_of(M0, M1))


def build_slides(M0=None, M1=None):
    """The eight slides, in order, all built now (see :func:`deck_slides`)."""
    pair = _pair_of(M0, M1)
    return [spec.build(spec.name, pair) if spec.pair else spec.build(spec.name) for spec in SPECS]

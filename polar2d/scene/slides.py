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
comes from its model (the maths layer); the text panels only write those numbers down.
"""

import numpy as np

from ..knob import knob_angle
from ..presets import PRESETS
from ..style import DECK, ROLE
from .common import fmt, matrix_text
from .deck import (
    CUSTOM,
    PANEL_TOP,
    Question,
    Slide,
    deck_scene,
    slide_layout,
    text_panel,
    text_rows,
)
from .interp import InterpScene
from .knob import KnobScene
from .slides_beyond import jump, mirror, solid, trs

__all__ = ["build_slides", "LESSON2_M", "shrink", "knob", "vector", "polar_blend"]

I2 = np.eye(2)
#: lesson 2's matrix: theta* = atan2(1.5, 3) = 26.57 degrees
LESSON2_M = np.array([[2.0, -1.0], [0.5, 1.0]])


def _pair(M1, M0=I2):
    return {"M0": np.array(M0, dtype=float), "M1": np.array(M1, dtype=float)}


# -- 1 and 4: blends of a 2x2 pair -------------------------------------------------------
def shrink(pair=None):
    panels = {
        "lerp": (100, 640, 640, "naive lerp"),
        "polar": (840, 640, 640, "polar interpolation"),
        "det": (1560, 330, 300, "area (det)"),
    }
    layout = slide_layout(panels, det_ticks=(0, 0.5, 1), readout=(1500, 610), readout_rows=3)
    presets = {"rotation 90°": _pair(PRESETS["rotation 90°"])}
    presets["rotation 180°"] = _pair(PRESETS["rotation 180°"])
    model = InterpScene(I2, PRESETS["rotation 90°"], 0.0, DECK, layout=layout,
                        scene=deck_scene(), handles=False)  # fmt: skip
    questions = [
        Question(
            "A quarter turn: what is the area of the F at t = ½?",
            "½: det(½ I + ½ R(90°)) = ½. The polar F keeps area 1.",
            before={"preset": "rotation 90°", "show_lerp": False, "t": 0.0},
            reveal={"show_lerp": True, "t": 0.5},
        ),
        Question(
            "A half turn: at what t does the F vanish?",
            "At t = ½: (1 − t) I − t I = 0. The area is (1 − 2t)².",
            before={"preset": "rotation 180°", "show_lerp": False, "t": 0.0},
            reveal={"show_lerp": True, "t": 0.5},
        ),
        Question(
            "A turn by φ: what is the area at t = ½?",
            "cos²(φ/2): each length shrinks by cos(φ/2). 120°: 0.25.",
            before={"show_lerp": True},
        ),
    ]
    return _pair_slide("The shrink", model, questions, presets, pair)


def polar_blend(pair=None):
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
            "From I to 2·R(90°): the area at t = ½, naive and polar?",
            "Naive 1.25, polar 2.25: S½ = 1.5 I, and a turn has area 1.",
            before={"preset": "to 2·R(90°)", "show_lerp": False, "show_polar": False, "t": 0.0},
            reveal={"show_lerp": True, "show_polar": True, "t": 0.5},
        ),
        Question(
            "The shear has area 1 at both ends. Does polar keep 1?",
            "No: 1.059 at t = ½, a bulge (the naive blend stays at 1).",
            before={"preset": "shear", "show_lerp": True, "show_polar": False, "t": 0.0},
            reveal={"show_polar": True, "t": 0.5},
        ),
        Question(
            "Why may S be blended entry by entry, and R not?",
            "A blend of two positive definite S is one: no turn to lose.",
            before={"show_lerp": True, "show_polar": True},
        ),
    ]
    return _pair_slide("Polar interpolation", model, questions, presets, pair)


def _pair_slide(name, model, questions, presets, pair):
    if pair is not None:
        presets = {**presets, CUSTOM: _pair(pair[1], pair[0])}
    slide = Slide(name, model, questions, presets, {"t"}, ("t", 0.0, 1.0), pair=True)
    if pair is not None:
        slide.update(preset=CUSTOM)
        slide.start = slide.state()
    return slide


# -- 2, 3 and 7: the knob ----------------------------------------------------------------
def knob():
    scene = deck_scene()
    panels = {
        "shape": (100, 560, 560, "F under M and R(θ)"),
        "residual": (760, 540, 440, "residual r(θ)"),
    }
    layout = slide_layout(panels, readout=(1340, PANEL_TOP - 10))
    model = KnobScene(LESSON2_M, 0.0, DECK, layout=layout, scene=scene, step=0.1)
    panel = text_panel(scene, (1340, 450, 570, 520), _knob_matrices)
    star2, star_rs = float(knob_angle(LESSON2_M)), float(knob_angle(PRESETS["rotation + stretch"]))
    presets = {"lesson 2's M": {"M": LESSON2_M}, "rotation + stretch": {}}
    presets["rotation + stretch"] = {"M": PRESETS["rotation + stretch"]}
    hidden = {"show_curve": False, "show_answer": False, "theta": 0.0}
    questions = [
        Question(
            "Turn θ until RᵀM is symmetric: how many such θ in a full turn?",
            "Two, half a turn apart: 26.57° and −153.43°.",
            before={"preset": "lesson 2's M", **hidden},
            reveal={"show_curve": True},
        ),
        Question(
            "Both make RᵀM symmetric. Which one do we want, and why?",
            "θ* = atan2(m21 − m12, m11 + m22) = 26.57°: there trace S ≥ 0.",
            before={"preset": "lesson 2's M", **hidden, "show_curve": True},
            reveal={"show_answer": True, "theta": star2},
        ),
        Question(
            "M = R(60°) diag(1.5, 0.6): what S do you expect?",
            "θ* = 60° and S = diag(1.5, 0.6): the knob undoes the turn.",
            before={"preset": "rotation + stretch", **hidden, "show_curve": True},
            reveal={"show_answer": True, "theta": star_rs},
        ),
    ]
    return Slide("The knob", model, questions, presets, {"theta"}, ("theta", -np.pi, np.pi),
                 texts=[panel])  # fmt: skip


def _knob_matrices(k, p):
    rot = {(0, 1): ROLE["rot"], (1, 0): ROLE["rot"]}
    matrix_text(p, 0.0, 1.0, "R(θ)ᵀM =", k.A, DECK, rot)
    if k.show_answer:
        matrix_text(p, 0.0, 0.48, "S = R(θ*)ᵀM =", k.S, DECK, {}, color=ROLE["star"])
    else:
        text_rows(p, [("S = R(θ*)ᵀM = ?", ROLE["star"], True)], y0=0.52 * p.rect[3])


def vector():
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
            "Yes: (cos θ*, sin θ*) = v / |v|, then R = [[c, −s], [s, c]].",
            before={"preset": "lesson 2's M", "show_vector": False, "show_answer": False},
            reveal={"show_vector": True, "show_answer": True},
        ),
        Question(
            "When does this fail?",
            "When v = 0 (M symmetric, trace 0): every θ works; R = I.",
            before={"preset": "lesson 2's M", "show_vector": True, "show_answer": True},
            reveal={"preset": "degenerate knob"},
        ),
    ]
    return Slide("The normalised vector", model, questions, presets, {"theta"},
                 ("theta", -np.pi, np.pi), texts=[panel])  # fmt: skip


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


def build_slides(M0=None, M1=None):
    """The eight slides, in order; ``M0, M1`` (2x2) start the pair slides on that pair."""
    pair = None if M1 is None else (I2 if M0 is None else M0, M1)
    return [
        shrink(pair),
        knob(),
        vector(),
        polar_blend(pair),
        trs(),
        mirror(),
        jump(),
        solid(),
    ]

"""Slides 2 and 3 of the lecture: the knob, and the normalised vector.

See :mod:`polar2d.scene.slides` (the order of all nine, and the pair slides 1 and 4).
"""

import numpy as np

from ..presets import PRESETS
from ..style import DECK, ROLE
from .common import fmt, matrix_text
from .deck import (
    DECK_SIZE,
    PANEL_TOP,
    Question,
    Slide,
    deck_rect,
    deck_scene,
    text_panel,
    text_rows,
)
from .deck_text import matrix_name, num
from .knob import KnobLayout, KnobScene

__all__ = ["knob", "vector", "LESSON2_M"]

#: lesson 2's matrix: theta* = atan2(1.5, 3) = 26.57 degrees
LESSON2_M = np.array([[2.0, -1.0], [0.5, 1.0]])


def knob(name: str) -> Slide:
    scene = deck_scene()
    layout = KnobLayout(
        size=DECK_SIZE,
        shape=deck_rect(100, 560, 560),
        title_shape="F under M and R(θ)",
        residual=deck_rect(760, 540, 440),
        title_residual="residual r(θ)",
        readout=(1340, PANEL_TOP - 10),
    )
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


def vector(name: str) -> Slide:
    scene = deck_scene()
    layout = KnobLayout(
        size=DECK_SIZE,
        circle=deck_rect(100, 620, 620),
        title_circle="v = (m11 + m22, m21 − m12)",
        shape=deck_rect(840, 440, 440),
        title_shape="F under M and R(θ)",
        vector=True,
    )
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

"""The last four slides of the lecture: T R S, det < 0, the jumps, 3D.

See :mod:`polar2d.scene.slides` (the first four, and :func:`build_slides`).
"""

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..presets import PRESETS, PRESETS_3D, TRS_PRESETS
from ..style import DECK, ROLE
from .common import matrix_text
from .deck import PANEL_TOP, Question, Slide, deck_scene, slide_layout, text_panel, text_rows
from .interp import InterpScene
from .jump import JumpScene
from .model import Model
from .reflection import ReflectionScene
from .solid import LAYOUT_3D, Interp3DScene
from .trs import TRSScene

__all__ = ["trs", "mirror", "jump", "solid", "EntryKnob", "MirrorScene", "JUMP_FAMILIES"]

I2 = np.eye(2)


@dataclass(frozen=True, slots=True, eq=False)
class EntryFrame:
    """The jump slide's model at one moment: the family, the entry and the knob's frame."""

    family: str
    x: float
    knob: Any


class EntryKnob(Model):
    """The knob of a keyframe with one moving entry ``x``, at theta* (the jump slide).

    ``family`` names how ``x`` makes the matrix (:data:`JUMP_FAMILIES`); ``knob`` is the
    :class:`~polar2d.scene.jump.JumpScene` of that matrix.
    """

    def __init__(self, family, x, layout, scene):
        self.family, self.x = family, float(x)
        self.knob = JumpScene(JUMP_FAMILIES[family](self.x), DECK, layout=layout, scene=scene)
        self.scene = scene

    @property
    def frame(self):
        return EntryFrame(self.family, self.x, self.knob.frame)

    def state(self):
        return {"family": self.family, "x": self.x}

    def prepare(self, base=None, family=None, x=None):
        base = self.frame if base is None else base
        family = base.family if family is None else family
        x = base.x if x is None else float(x)
        if family not in JUMP_FAMILIES:
            raise ValueError(f"family must be one of {list(JUMP_FAMILIES)}, got {family!r}")
        return EntryFrame(family, x, self.knob.prepare(base.knob, M=JUMP_FAMILIES[family](x)))

    def commit(self, frame):
        self.knob.commit(frame.knob)
        self.family, self.x = frame.family, frame.x

    def at(self, frame):
        other = EntryKnob.__new__(EntryKnob)
        other.family, other.x, other.scene = frame.family, frame.x, self.scene
        other.knob = self.knob.at(frame.knob)
        return other


#: name -> the keyframe of the entry x
JUMP_FAMILIES = {
    "[[m11, 0], [0, −1]]": lambda x: np.array([[x, 0.0], [0.0, -1.0]]),
    "[[1, 0], [0, m22]]": lambda x: np.array([[1.0, 0.0], [0.0, x]]),
}


def jump():
    scene = deck_scene()
    layout = slide_layout(
        {
            "shape": (100, 600, 600, "F under M and R(θ*)"),
            "circle": (820, 460, 460, "direction of v"),
        }
    )
    families = list(JUMP_FAMILIES)
    model = EntryKnob(families[0], 0.999, layout, scene)
    panel = text_panel(scene, (1340, PANEL_TOP - 10, 560, 800), _jump_numbers)
    presets = {
        "m11 across 1": {"family": families[0], "x": 0.999},
        "m22 across 0": {"family": families[1], "x": -0.001},
    }
    questions = [
        Question(
            "m11 goes from 0.999 to 1.001: what happens to θ*?",
            "It jumps from 180° to 0°: v = (m11 − 1, 0) passes through 0.",
            before={"preset": "m11 across 1"},
            reveal={"x": 1.001},
        ),
        Question(
            "m22 crosses 0: which form jumps now?",
            "θ* stays at 0°; the classical Q jumps from a mirror to I.",
            before={"preset": "m22 across 0"},
            reveal={"x": 0.001},
        ),
    ]
    return Slide("Where the factors jump", model, questions, presets, {"entry"}, ("x", 0.99, 1.01),
                 texts=[panel])  # fmt: skip


def _jump_numbers(e, p):
    k = e.knob
    matrix_text(p, 0.0, 1.0, "M =", k.M, DECK, {}, color=ROLE["M"])
    rows = [
        (f"θ* = {np.degrees(k.theta_star):.1f}°", ROLE["star"], True),
        ("halfway from R(90°):", "black", False),
        (f"  {k.halfway:.1f}°", ROLE["polar"], True),
    ]
    if k.q_unique:
        what = "a mirror" if k.det_q < 0 else "a rotation"
        rows.append((f"Q: det {k.det_q:+.0f}, {what}", ROLE["rot"], True))
    else:
        rows.append(("det M = 0: Q not unique", ROLE["bad"], True))
    text_rows(p, rows, 0.31 * p.rect[3])


# -- 5, 6 and 8 --------------------------------------------------------------------------
def trs():
    layout = slide_layout(
        {"lerp": (100, 600, 600), "trs": (790, 600, 600)},
        parts=(1420, PANEL_TOP - 20, 490, 780),
        legend_short=True,
    )
    presets = {name: {"A0": np.eye(3), "A1": TRS_PRESETS[name]} for name in (
        "rotation 90° + translation", "shear + translation", "true TRS")}  # fmt: skip
    model = TRSScene(np.eye(3), TRS_PRESETS["rotation 90° + translation"], 0.0, DECK,
                     layout=layout, scene=deck_scene())  # fmt: skip
    questions = [
        Question(
            "Where is the F at t = ½, and how big?",
            "Both at T = (1, 0); the naive F has area 0.5, the pipeline's 1.",
            before={"preset": "rotation 90° + translation", "show_readoff": False, "t": 0.0},
            reveal={"t": 0.5},
        ),
        Question(
            "Can we read R and the scales off the columns of A1?",
            "For a true T·R·S, yes: its columns are perpendicular.",
            before={"preset": "true TRS", "show_readoff": False, "t": 0.0},
            reveal={"show_readoff": True},
        ),
        Question(
            "And for the shear?",
            "No: its columns are 45° apart. Normalised, they are no rotation.",
            before={"preset": "shear + translation", "show_readoff": False, "t": 0.0},
            reveal={"show_readoff": True},
        ),
    ]
    return Slide("T·R·S against the naive blend", model, questions, presets, {"t"},
                 ("t", 0.0, 1.0))  # fmt: skip


@dataclass(frozen=True, slots=True, eq=False)
class MirrorFrame:
    """The det < 0 slide's model at one moment: both of its scenes' frames."""

    forms: Any
    area: Any


class MirrorScene(Model):
    """det M < 0 two ways (:class:`ReflectionScene`) and the area from I to M
    (:class:`InterpScene`, its area panel alone), on one slide."""

    def __init__(self, M, scene):
        self.scene = scene
        self.forms = ReflectionScene(M, DECK, layout=_MIRROR, scene=scene)
        self.area = InterpScene(I2, M, 0.0, DECK, layout=_MIRROR_AREA, scene=scene)

    @property
    def frame(self):
        return MirrorFrame(self.forms.frame, self.area.frame)

    def state(self):
        a = self.area.state()
        keep = ("t", "show_lerp", "show_polar")
        return {**self.forms.state(), **{k: a[k] for k in keep}}

    def prepare(self, base=None, M=None, show_factors=None, **area):
        """Both scenes' next frames: the forms of M and the area from I to M."""
        base = self.frame if base is None else base
        forms = self.forms.prepare(base.forms, M=M, show_factors=show_factors)
        return MirrorFrame(forms, self.area.prepare(base.area, M1=M, **area))

    def commit(self, frame):
        self.forms.commit(frame.forms)
        self.area.commit(frame.area)


_MIRROR = slide_layout(
    {"rot": (100, 500, 500), "refl": (720, 500, 500)},
    rot_text=(40, 800),
    refl_text=(660, 800),
    short=True,
)
_MIRROR_AREA = slide_layout(
    {"det": (1390, 500, 330, "area from I to M")},
    det_ticks=(0, 0.5, 1),
    readout=(1330, 630),
    readout_rows=3,
)


def mirror():
    model = MirrorScene(PRESETS["reflection"], deck_scene())
    presets = {"reflection": {"M": PRESETS["reflection"]}}
    hidden = {"show_lerp": False, "show_polar": False, "t": 0.0}
    questions = [
        Question(
            "R is a rotation, det R = 1. Where does the mirror go?",
            "Into S: one negative eigenvalue. In M = Q P, Q mirrors.",
            before={"preset": "reflection", "show_factors": False, **hidden},
            reveal={"show_factors": True},
        ),
        Question(
            "Blend I into this M: can the F keep its size all the way?",
            "No: det goes from 1 to −0.96, through 0 (t = 0.461 naive, 0.556 polar).",
            before={"preset": "reflection", "show_factors": True, **hidden},
            reveal={"show_lerp": True, "show_polar": True},
        ),
    ]
    return Slide("det < 0: M = R S against M = Q P", model, questions, presets, {"t"},
                 ("t", 0.0, 1.0))  # fmt: skip


def solid():
    layout = {
        **LAYOUT_3D,
        "size": (1920, 1000),
        "area": (0, 132, 1920, 868),
        "scale": 230.0,
        "centre_y": 500.0,
        "title_y": 48,
        "formula_y": 104,
        "t_y": 66,
        "det_y": 66,
        "divider": (100, 140),
        "sizes": {"title": 46, "formula": 38, "note": 36, "axis": 36, "det": 46, "t": 40},
        "orbit": True,
    }
    presets = {}
    for name in ("120° about a tilted axis", "180° about the vertical axis"):
        M0, M1, axis = PRESETS_3D[name]
        presets[name] = {"M0": M0, "M1": M1, "axis": axis}
    first = presets["120° about a tilted axis"]
    model = Interp3DScene(first["M0"], first["M1"], 0.0, axis=first["axis"], style=DECK,
                          layout=layout, scene=deck_scene())  # fmt: skip
    questions = [
        Question(
            "Halfway from I to a 120° turn: what volume has the naive F?",
            "0.25 = cos²(60°): along the axis nothing shrinks. Polar keeps 1.",
            before={"preset": "120° about a tilted axis", "t": 0.0},
            reveal={"t": 0.5},
        ),
        Question(
            "And halfway through a half turn?",
            "0: the naive F is a stick on the axis. Slerp keeps it whole.",
            before={"preset": "180° about the vertical axis", "t": 0.0},
            reveal={"t": 0.5},
        ),
    ]
    return Slide("3D: slerp and S against the naive 3×3 blend", model, questions, presets,
                 {"t", "orbit"}, ("t", 0.0, 1.0))  # fmt: skip

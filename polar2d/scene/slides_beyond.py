"""The last four slides of the lecture: T R S, det < 0, the jumps, 3D.

See :mod:`polar2d.scene.slides` (the first four, and :data:`SPECS`).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
import numpy.typing as npt

from ..knob import knob_angle
from ..polar import is_rotation, polar
from ..presets import PRESETS, PRESETS_3D, TRS_PRESETS
from ..style import DECK, ROLE
from .common import matrix_text, wrap_degrees
from .core import Scene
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
from .deck_text import blend_zeros, num
from .interp import InterpLayout, InterpScene
from .jump import JumpScene
from .knob import KnobLayout
from .model import Frame, Model
from .reflection import ReflectionLayout, ReflectionScene
from .shown import Declared
from .solid import Interp3DScene, Layout3D, TextSizes3D
from .trs import TRSLayout, TRSScene

__all__ = ["trs", "mirror", "jump", "solid", "EntryKnob", "MirrorScene", "JUMP_FAMILIES"]

I2 = np.eye(2)


@dataclass(frozen=True, slots=True, eq=False)
class EntryFrame:
    """The jump slide's model at one moment: the family, the entry and the knob's frame."""

    family: str
    x: float
    knob: Frame[Any, Any, Any]


class EntryKnob(Model[EntryFrame]):
    """The knob of a keyframe with one moving entry ``x``, at theta* (the jump slide).

    ``family`` names how ``x`` makes the matrix (:data:`JUMP_FAMILIES`); ``knob`` is the
    :class:`~polar2d.scene.jump.JumpScene` of that matrix.
    """

    scene: Scene

    def __init__(self, family: str, x: float, layout: KnobLayout, scene: Scene) -> None:
        self.family, self.x = family, float(x)
        self.knob = JumpScene(JUMP_FAMILIES[family](self.x), DECK, layout=layout, scene=scene)
        self.scene = scene

    @property
    def frame(self) -> EntryFrame:
        return EntryFrame(self.family, self.x, self.knob.frame)

    def state(self) -> dict[str, Any]:
        return {"family": self.family, "x": self.x}

    def prepare(
        self, base: EntryFrame | None = None, family: str | None = None, x: float | None = None
    ) -> EntryFrame:
        base = self.frame if base is None else base
        family = base.family if family is None else family
        x = base.x if x is None else float(x)
        if family not in JUMP_FAMILIES:
            raise ValueError(f"family must be one of {list(JUMP_FAMILIES)}, got {family!r}")
        return EntryFrame(family, x, self.knob.prepare(base.knob, M=JUMP_FAMILIES[family](x)))

    def commit(self, frame: EntryFrame) -> None:
        self.knob.commit(frame.knob)
        self.family, self.x = frame.family, frame.x

    def shown(self) -> list[Declared]:
        return self.knob.shown()

    def at(self, frame: EntryFrame) -> EntryKnob:
        other = EntryKnob.__new__(EntryKnob)
        other.family, other.x, other.scene = frame.family, frame.x, self.scene
        other.knob = self.knob.at(frame.knob)
        return other


#: name -> the keyframe of the entry x
JUMP_FAMILIES: dict[str, Callable[[float], np.ndarray]] = {
    "[[m11, 0], [0, −1]]": lambda x: np.array([[x, 0.0], [0.0, -1.0]]),
    "[[1, 0], [0, m22]]": lambda x: np.array([[1.0, 0.0], [0.0, x]]),
}


def jump(name: str) -> Slide:
    scene = deck_scene()
    layout = KnobLayout(
        size=DECK_SIZE,
        shape=deck_rect(100, 600, 600),
        title_shape="F under M and R(θ*)",
        circle=deck_rect(820, 460, 460),
        title_circle="direction of v",
    )
    families = list(JUMP_FAMILIES)
    # each preset: a family, and the entry on one side of the jump, then on the other
    across = {"m11 across 1": (families[0], 0.999, 1.001)}
    across["m22 across 0"] = (families[1], -0.001, 0.001)
    model = EntryKnob(families[0], 0.999, layout, scene)
    panel = text_panel(scene, (1340, PANEL_TOP - 10, 560, 800), _jump_numbers)
    presets = {key: {"family": family, "x": x0} for key, (family, x0, _) in across.items()}
    asks = {"m11 across 1": "what happens to θ*?", "m22 across 0": "which form jumps now?"}
    questions = [
        Question(
            partial(_entry_moves, x0=x0, x1=x1, what=asks[key]),
            partial(_what_jumps, x0=x0, x1=x1),
            before={"preset": key},
            reveal={"x": x1},
        )
        for key, (_, x0, x1) in across.items()
    ]
    return Slide(name, model, questions, presets, {"entry"}, ("x", 0.99, 1.01),
                 texts=[panel])  # fmt: skip


def _entry(slide: Slide) -> str:
    """The entry that slides in the family shown (``m11``)."""
    found = re.search(r"m\d\d", slide.model.family)
    return found.group(0) if found else "the entry"


def _entry_moves(slide: Slide, x0: float, x1: float, what: str) -> str:
    """The jump slide's question: the entry's move, and what to look for."""
    return f"{_entry(slide)} goes from {num(x0)} to {num(x1)}: {what}"


def _q_is(Q: np.ndarray) -> str:
    if np.linalg.det(Q) < 0:
        return "a mirror"
    return "I" if np.allclose(Q, np.eye(2), atol=1e-9) else "a rotation"


def _what_jumps(slide: Slide, x0: float, x1: float) -> str:
    """What jumps between the entry at ``x0`` and at ``x1``, in the family shown: the
    knob's theta* (the rotation form) or the classical form's Q."""
    make = JUMP_FAMILIES[slide.model.family]
    M0, M1 = make(x0), make(x1)
    a, b = (float(np.degrees(knob_angle(M))) for M in (M0, M1))
    Q0, Q1 = (polar(M, allow_reflection=True)[0] for M in (M0, M1))
    d0, d1 = (num(np.linalg.det(Q), 0) for Q in (Q0, Q1))
    if abs(wrap_degrees(b - a)) > 1.0:
        turn = f"θ* jumps from {num(a, 1)}° to {num(b, 1)}°"
    else:
        turn = f"θ* stays at {num(b, 1)}°"
    if d0 != d1:
        q = f"Q jumps from {_q_is(Q0)} (det {d0}) to {_q_is(Q1)} (det {d1})"
    else:
        q = f"Q stays {_q_is(Q1)} (det {d1})"
    return f"{turn}; {q}."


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
def trs(name: str) -> Slide:
    layout = TRSLayout(
        size=DECK_SIZE,
        lerp=deck_rect(100, 600, 600),
        trs=deck_rect(790, 600, 600),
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
            _where_and_how_big,
            before={"preset": "rotation 90° + translation", "show_readoff": False, "t": 0.0},
            reveal={"t": 0.5},
        ),
        Question(
            "Can we read R and the scales off the columns of A1?",
            _read_off,
            before={"preset": "true TRS", "show_readoff": False, "t": 0.0},
            reveal={"show_readoff": True},
        ),
        Question(
            lambda s: "And for the shear?" if s.preset.startswith("shear") else "And this A1?",
            _read_off,
            before={"preset": "shear + translation", "show_readoff": False, "t": 0.0},
            reveal={"show_readoff": True},
        ),
    ]
    return Slide(name, model, questions, presets, {"t"},
                 ("t", 0.0, 1.0))  # fmt: skip


def _where_and_how_big(slide):
    half = slide.model.blend_at(0.5)
    T = ", ".join(num(v, 2) for v in half["T_t"])
    a, p = num(half["det_lerp"]), num(half["det_polar"])
    return f"Both at T = ({T}); the naive F has area {a}, the pipeline's {p}."


def _read_off(slide):
    m = slide.model
    apart = f"A1's columns are {num(m.columns_deg, 1)}° apart"
    if m.trs_is_rotation:
        return f"Yes: {apart}; their lengths are the scales."
    return f"No: {apart}. Normalised, they are no rotation."


@dataclass(frozen=True, slots=True, eq=False)
class MirrorFrame:
    """The det < 0 slide's model at one moment: both of its scenes' frames."""

    forms: Frame[Any, Any, Any]
    area: Frame[Any, Any, Any]


class MirrorScene(Model[MirrorFrame]):
    """det M < 0 two ways (:class:`ReflectionScene`) and the area from I to M
    (:class:`InterpScene`, its area panel alone), on one slide."""

    scene: Scene

    def __init__(self, M: npt.ArrayLike, scene: Scene) -> None:
        self.scene = scene
        self.forms = ReflectionScene(M, DECK, layout=_MIRROR, scene=scene)
        self.area = InterpScene(I2, M, 0.0, DECK, layout=_MIRROR_AREA, scene=scene)

    @property
    def frame(self) -> MirrorFrame:
        return MirrorFrame(self.forms.frame, self.area.frame)

    def state(self) -> dict[str, Any]:
        a = self.area.state()
        keep = ("t", "show_lerp", "show_polar")
        return {**self.forms.state(), **{k: a[k] for k in keep}}

    def prepare(
        self,
        base: MirrorFrame | None = None,
        M: npt.ArrayLike | None = None,
        show_factors: bool | None = None,
        **area: Any,
    ) -> MirrorFrame:
        """Both scenes' next frames: the forms of M and the area from I to M."""
        base = self.frame if base is None else base
        forms = self.forms.prepare(base.forms, M=M, show_factors=show_factors)
        return MirrorFrame(forms, self.area.prepare(base.area, M1=M, **area))

    def commit(self, frame: MirrorFrame) -> None:
        self.forms.commit(frame.forms)
        self.area.commit(frame.area)

    def shown(self) -> list[Declared]:
        return [*self.forms.shown(), *self.area.shown()]

    def at(self, frame: MirrorFrame) -> MirrorScene:
        other = MirrorScene.__new__(MirrorScene)
        other.scene = self.scene
        other.forms, other.area = self.forms.at(frame.forms), self.area.at(frame.area)
        return other


_MIRROR = ReflectionLayout(
    size=DECK_SIZE,
    rot=deck_rect(100, 500, 500),
    refl=deck_rect(720, 500, 500),
    rot_text=(40, 800),
    refl_text=(660, 800),
    short=True,
)
_MIRROR_AREA = InterpLayout(
    size=DECK_SIZE,
    det=deck_rect(1390, 500, 330),
    title_det="area from I to M",
    det_ticks=(0, 0.5, 1),
    readout=(1330, 630),
    readout_rows=3,
)


def mirror(name: str) -> Slide:
    model = MirrorScene(PRESETS["reflection"], deck_scene())
    presets = {"reflection": {"M": PRESETS["reflection"]}}
    hidden = {"show_lerp": False, "show_polar": False, "t": 0.0}
    questions = [
        Question(
            "R is a rotation, det R = 1. Where does the mirror go?",
            _where_the_mirror_goes,
            before={"preset": "reflection", "show_factors": False, **hidden},
            reveal={"show_factors": True},
        ),
        Question(
            "Blend I into this M: can the F keep its size all the way?",
            _through_zero,
            before={"preset": "reflection", "show_factors": True, **hidden},
            reveal={"show_lerp": True, "show_polar": True},
        ),
    ]
    return Slide(name, model, questions, presets, {"t"},
                 ("t", 0.0, 1.0))  # fmt: skip


def _where_the_mirror_goes(slide):
    f = slide.model.forms
    if f.det_M > 0:
        return f"There is none: det M = {num(f.det_M)} is positive, and Q = R."
    s1, s2 = (num(v) for v in f.eig_S)
    return f"Into S (eigenvalues {s1}, {s2}). In M = Q P, Q mirrors: det Q = {num(f.det_Q, 0)}."


def _through_zero(slide):
    a = slide.model.area
    ends = f"{num(a.det_M0)} to {num(a.det_M1)}"
    zeros = [blend_zeros(*(a.blend_at(t)[key] for t in (0.0, 0.5, 1.0)))
             for key in ("det_lerp", "det_polar")]  # fmt: skip
    if not all(zeros):
        return f"Its area goes from {ends} and never vanishes."
    naive, pol = (num(z[0]) for z in zeros)
    return f"No: det goes from {ends}, through 0 (t = {naive} naive, {pol} polar)."


def solid(name: str) -> Slide:
    layout = Layout3D(
        size=DECK_SIZE,
        area=(0, 132, 1920, 868),
        scale=230.0,
        centre_y=500.0,
        title_y=48,
        formula_y=104,
        t_y=66,
        det_y=66,
        divider=(100, 140),
        sizes=TextSizes3D(title=46, formula=38, note=36, axis=36, det=46, t=40),
        orbit=True,
    )
    presets: dict[str, dict[str, Any]] = {}
    for key in ("120° about a tilted axis", "180° about the vertical axis"):
        M0, M1, axis = PRESETS_3D[key]
        presets[key] = {"M0": M0, "M1": M1, "axis": axis}
    first = presets["120° about a tilted axis"]
    model = Interp3DScene(first["M0"], first["M1"], 0.0, axis=first["axis"], style=DECK,
                          layout=layout, scene=deck_scene())  # fmt: skip
    questions = [
        Question(
            lambda s: f"Halfway from I to {_turn_name(s.model)}: what volume has the naive F?",
            _halfway_volume,
            before={"preset": "120° about a tilted axis", "t": 0.0},
            reveal={"t": 0.5},
        ),
        Question(
            lambda s: f"And halfway through {_turn_name(s.model)}?",
            _halfway_volume,
            before={"preset": "180° about the vertical axis", "t": 0.0},
            reveal={"t": 0.5},
        ),
    ]
    return Slide(name, model, questions, presets,
                 {"t", "orbit"}, ("t", 0.0, 1.0))  # fmt: skip


def _turn_angle(m):
    """The angle (degrees) of the turn from M0 to M1 (3x3), or None if it is no turn."""
    R = m.M1 @ m.M0.T
    if not is_rotation(R):
        return None
    return float(np.degrees(np.arccos(np.clip(0.5 * (np.trace(R) - 1.0), -1.0, 1.0))))


def _turn_name(m):
    phi = _turn_angle(m)
    if phi is None:
        return "M1"
    return {180.0: "a half turn", 90.0: "a quarter turn"}.get(
        round(phi, 9), f"a {num(phi, 1)}° turn"
    )


def _halfway_volume(slide):
    m = slide.model
    naive, kept = (num(d) for d in m.dets_at(0.5))
    phi = _turn_angle(m)
    if phi is None:
        return f"{naive}; the polar F keeps {kept}."
    half = num(phi / 2, 1)
    return f"{naive} = cos²({half}°): only the axis keeps its length. The polar F keeps {kept}."

"""The nine slides of the lecture, in the order of the notes and the lessons.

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
8. 3D (the naive 3x3 blend against slerp and S, the camera orbits);
9. skinning (an elbow under the linear blend, which collapses, and the dual one).

Slides 2 and 3 are in :mod:`polar2d.scene.slides_knob`, slides 5 to 8 in
:mod:`polar2d.scene.slides_beyond`, slide 9 in :mod:`polar2d.scene.slides_skin`. Every
number a slide shows comes from its model (the maths layer); the text panels only write
those numbers down, and so do the captions: a question's answer is written from the
matrices the slide shows when it is revealed (:mod:`polar2d.scene.deck_text`), a
preset's or a pair of the lecturer's own.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ..polar import is_rotation
from ..presets import PRESETS
from ..rotation import rotation
from ..style import DECK
from .common import wrap_degrees
from .deck import (
    CUSTOM,
    DECK_SIZE,
    Question,
    Slide,
    Slides,
    SlideSpec,
    deck_rect,
    deck_scene,
)
from .deck_text import blend_least, blend_zeros, matrix_name, num, turn_of
from .interp import InterpLayout, InterpScene
from .slides_beyond import jump, mirror, solid, trs
from .slides_knob import LESSON2_M, knob, vector
from .slides_skin import skinning

__all__ = ["build_slides", "deck_slides", "SPECS", "LESSON2_M", "shrink", "knob", "vector"]
__all__ += ["polar_blend"]

I2 = np.eye(2)


def _pair(M1: npt.ArrayLike, M0: npt.ArrayLike = I2) -> dict[str, np.ndarray]:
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


def _two_turns(m: InterpScene) -> float | None:
    """The angle (degrees) from M0 to M1 when both are turns, else None."""
    s = m.frame.state
    if not all(is_rotation(M) for M in (s.M0, s.M1)):
        return None
    t0, t1 = turn_of(s.M0), turn_of(s.M1)
    if t0 is None or t1 is None:  # pragma: no cover - a rotation is a turn
        return None
    return wrap_degrees(t1[1] - t0[1])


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


def shrink(name: str, pair: tuple[npt.ArrayLike, npt.ArrayLike] | None = None) -> Slide:
    layout = InterpLayout(
        size=DECK_SIZE,
        lerp=deck_rect(100, 640, 640),
        title_lerp="naive lerp",
        polar=deck_rect(840, 640, 640),
        title_polar="polar interpolation",
        det=deck_rect(1560, 330, 300),
        title_det="area (det)",
        det_ticks=(0, 0.5, 1),
        readout=(1500, 610),
        readout_rows=3,
    )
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


def polar_blend(name: str, pair: tuple[npt.ArrayLike, npt.ArrayLike] | None = None) -> Slide:
    layout = InterpLayout(
        size=DECK_SIZE,
        polar=deck_rect(100, 640, 640),
        title_polar="polar: θₜ turns, Sₜ blends",
        det=deck_rect(870, 540, 330),
        title_det="area (det)",
        stretch=deck_rect(1500, 390, 390),
        det_ticks=(0, 0.5, 1),
        readout=(820, 640),
    )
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


def _pair_slide(
    name: str,
    model: InterpScene,
    questions: list[Question],
    presets: dict[str, dict[str, np.ndarray]],
    pair: tuple[npt.ArrayLike, npt.ArrayLike] | None,
) -> Slide:
    if pair is not None:
        presets = {**presets, CUSTOM: _pair(pair[1], pair[0])}
    slide = Slide(name, model, questions, presets, {"t"}, ("t", 0.0, 1.0), pair=True)
    if pair is not None:
        slide.update(preset=CUSTOM)
        slide.start = slide.state()
    return slide


#: the nine slides in order: each is built when it is first shown (the names are the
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
    SlideSpec("Skinning: the elbow under linear and dual blends", skinning),
)


def _pair_of(
    M0: npt.ArrayLike | None, M1: npt.ArrayLike | None
) -> tuple[npt.ArrayLike, npt.ArrayLike] | None:
    return None if M1 is None else (I2 if M0 is None else M0, M1)


def deck_slides(M0: npt.ArrayLike | None = None, M1: npt.ArrayLike | None = None) -> Slides:
    """The nine slides as :class:`~polar2d.scene.deck.Slides`, none built yet; ``M0, M1``
    (2x2) start the pair slides on that pair."""
    return Slides(SPECS, pair=_pair_of(M0, M1))


def build_slides(M0: npt.ArrayLike | None = None, M1: npt.ArrayLike | None = None) -> list[Slide]:
    """The nine slides, in order, all built now (see :func:`deck_slides`)."""
    pair = _pair_of(M0, M1)
    return [_build(spec, pair) for spec in SPECS]


def _build(spec: SlideSpec, pair: tuple[npt.ArrayLike, npt.ArrayLike] | None) -> Slide:
    build = spec.build
    assert build is not None  # every spec of the lecture has its build
    return build(spec.name, pair) if spec.pair else build(spec.name)

"""Slide 9 of the lecture: skinning, the elbow under the linear and the dual blend.

The skinned arm of lesson 8 (:class:`~polar2d.scene.skin.SkinScene`) on a deck slide:
the linear blend's arm beside the dual blend's, and the elbow's area against the bend
phi. While a question is asked the linear blend is hidden (its panel keeps the bones
and says "?"); the reveal shows it. The captions are written from the arm on screen:
its bend, the det of the elbow's middle vertex (weights 1/2, 1/2) and the elbow's area,
each blend's, as :func:`polar2d.scene.skin.skin_numbers` computes them.

See :mod:`polar2d.scene.slides` (the order of all nine).
"""

from __future__ import annotations

import numpy as np

from ..style import DECK
from .deck import DECK_SIZE, Question, Slide, deck_rect, deck_scene
from .deck_text import num
from .skin import SkinLayout, SkinScene

__all__ = ["skinning", "SKIN_POSES"]

#: name -> (phi in degrees, falloff width): the slide's presets, in the number keys' order
SKIN_POSES = {
    "folded (180°)": (180.0, 0.8),
    "right angle (90°)": (90.0, 0.8),
    "folded, wide falloff": (180.0, 2.0),
}

_LAYOUT = SkinLayout(
    size=DECK_SIZE,
    linear=deck_rect(100, 600, 520),
    dual=deck_rect(810, 600, 520),
    area=deck_rect(1530, 350, 400),
    text=770,
    readouts=("det", "area", "length"),
    arm_view=(0.72, 0.33, 0.78),  # the elbow close up: from the shoulder to a bent hand
    title_area="elbow area ÷ rest",
    phi_ticks=(0, 90, 180),
)


def skinning(name: str) -> Slide:
    presets = {
        key: {"phi": float(np.radians(deg)), "width": width}
        for key, (deg, width) in SKIN_POSES.items()
    }
    first = presets["folded (180°)"]
    model = SkinScene(DECK, layout=_LAYOUT, scene=deck_scene(), show_linear=False, **first)
    questions = [
        Question(
            lambda s: (
                f"The elbow bends to {_bend(s)}°: what is left of it under the linear blend?"
            ),
            _what_is_left,
            before={"preset": "folded (180°)", "show_linear": False},
            reveal={"show_linear": True},
        ),
        Question(
            lambda s: f"Bent {_bend(s)}°, the elbow's middle is ½ upper arm + ½ forearm: its det?",
            _cos_squared,
            before={"preset": "right angle (90°)", "show_linear": False},
            reveal={"show_linear": True},
        ),
    ]
    return Slide(name, model, questions, presets, {"bend"}, ("phi", 0.0, np.pi))


def _bend(slide: Slide) -> str:
    """The bend shown, in degrees (``180``, ``97.5``)."""
    return num(np.degrees(slide.model.s.phi), 1)


def _half(slide: Slide) -> str:
    return num(np.degrees(slide.model.s.phi) / 2, 2)


def _what_is_left(slide: Slide) -> str:
    n = slide.model.n
    what = "Collapsed" if n.collapsed else "It thins"
    det, area, dual = num(n.det_elbow["linear"]), num(n.area["linear"]), num(n.area["dual"])
    return (
        f"{what}: det = cos²({_half(slide)}°) = {det} at its middle; area {area} (dual: {dual})."
    )


def _cos_squared(slide: Slide) -> str:
    n = slide.model.n
    det, dual = num(n.det_elbow["linear"]), num(n.det_elbow["dual"])
    return (
        f"cos²({_half(slide)}°) = {det}: scene 1's halfway turn, at the elbow. Dual: det {dual}."
    )

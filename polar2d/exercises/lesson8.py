"""Self-checks for lesson 8 (skinning), with feedback that names the typical mistakes.

The three mistakes the lesson warns about each have a question that catches them:
weights that do not sum to 1 (:func:`check_falloff_weights`), forgetting the
translation of a bone that turns about its joint (:func:`check_skinned_vertex`,
:func:`check_dual_complex`) and blending angles the long way round
(:func:`check_short_way`). Each checker returns a :class:`~polar2d.exercises.Feedback`
and never raises on what a student types; it never states the expected value. The
expected answers are computed here with plain numpy from the lesson's formulas (no
:mod:`polar2d` maths), so a checker doubles as a second implementation.

Examples
--------
>>> check_short_way(...)
… Not answered yet: replace the ... in `my_angle = ...` with a number, then run the cell again.
>>> check_short_way(0).ok, check_short_way(180).ok, check_short_way(-180).ok
(False, True, True)
"""

import math
from typing import Any

import numpy as np
import numpy.typing as npt

from ._feedback import Feedback, check_answer, read_array, read_number, rot

__all__ = [
    "check_falloff_weights",
    "check_skinned_vertex",
    "check_short_way",
    "check_dual_complex",
]

#: the lesson's arm: the elbow at (1, 0), the upper arm still
ELBOW = np.array([1.0, 0.0])
#: self-check 1: the vertex at x = 0.9, the falloff 0.4 wide about the elbow
WEIGHTS_X, WEIGHTS_WIDTH = 0.9, 0.4
#: self-check 2: the vertex (1.2, 0.1) with weights (0.3, 0.7), the elbow bent by 90°
VERTEX, VERTEX_WEIGHTS, VERTEX_BEND = (1.2, 0.1), (0.3, 0.7), 90.0
#: self-check 3: two bones turned by 170° and -170°, weights 1/2, 1/2
SHORT_WAY = (170.0, -170.0)
#: self-check 4: the forearm bent by 90° about the elbow
DUAL_BEND = 90.0


def _smoothstep_weights(x, joint, width):
    v = min(max((x - joint) / width + 0.5, 0.0), 1.0)
    u = v * v * (3.0 - 2.0 * v)
    return np.array([1.0 - u, u]), v


def check_falloff_weights(
    my_w: Any,
    x: npt.ArrayLike = WEIGHTS_X,
    joint: float = float(ELBOW[0]),
    width: float = WEIGHTS_WIDTH,
) -> Feedback:
    """The two weights (upper arm, forearm) of the vertex at `x` for a falloff `width` wide.

    Examples
    --------
    >>> check_falloff_weights([0.84375, 0.15625]).ok
    True
    >>> check_falloff_weights([0.84375, 0.84375]).message[:28]
    'The two weights add up to 1.'
    """
    read = read_array(my_w, (2,), "my_w = ...", "two numbers (upper arm, forearm)")
    w, v = _smoothstep_weights(x, joint, width)
    total = float(np.sum(read[0])) if read[1] is None else 1.0
    cases = [
        (w, True, "u = 3v² − 2v³ of v = (x − joint) / width + 1/2; the upper arm keeps 1 − u."),
        (lambda a: bool(np.any(a < 0)), False,
         "A weight is never negative: a vertex would move against its bone."),
        (lambda a: abs(float(np.sum(a)) - 1.0) > 1e-3, False,
         f"The two weights add up to {total:.3f}, not 1: a vertex shares itself out among "
         "its bones, so its weights must sum to 1 (the upper arm 1 − u, the forearm u)."),
        (w[::-1], False,
         "Right numbers, wrong order: this vertex is before the elbow, so the upper arm "
         "(the first weight) has the larger share."),
        (np.array([1.0 - v, v]), False,
         "That is the straight ramp v. The lesson's falloff is smoothstep, u = 3v² − 2v³ "
         "of it, flat at both ends of the falloff."),
        (np.array([1.0, 0.0]), False,
         "That is a hard step (a falloff of width 0). This vertex is inside the falloff, "
         "where the weights blend."),
    ]  # fmt: skip
    return check_answer(
        read,
        cases,
        "Compute v = (x − joint) / width + 1/2, then u = 3v² − 2v³: the weights are (1 − u, u).",
    )


def _forearm(phi_deg, joint=ELBOW):
    """The forearm's rotation and translation: turned by `phi_deg` about `joint`."""
    R = rot(math.radians(phi_deg))
    return R, joint - R @ joint


def check_skinned_vertex(
    my_p: Any,
    p: npt.ArrayLike = VERTEX,
    weights: npt.ArrayLike = VERTEX_WEIGHTS,
    phi_deg: float = VERTEX_BEND,
) -> Feedback:
    """Where linear blend skinning moves the vertex `p`, the elbow bent by `phi_deg`.

    Examples
    --------
    >>> check_skinned_vertex([0.99, 0.17]).ok
    True
    >>> check_skinned_vertex([0.29, 0.87]).message[:36]
    'That turns the forearm about the ori'
    """
    read = read_array(my_p, (2,), "my_p = ...", "two numbers (x, y)")
    P = np.asarray(p, dtype=float)
    w0, w1 = np.asarray(weights, dtype=float)
    R, t = _forearm(phi_deg)
    moved = R @ P + t  # where the forearm alone takes the vertex
    R_rad = rot(phi_deg)  # degrees fed to cos and sin
    cases = [
        (w0 * P + w1 * moved, True,
         "p' = (w₀ M₀ + w₁ M₁) p: the still upper arm's share plus the turned forearm's."),
        (w0 * P + w1 * (R @ P), False,
         "That turns the forearm about the origin (the shoulder), not about the elbow: the "
         "forearm's transform T(c) R(φ) T(−c) has the translation c − R c in its last "
         "column. Forgetting the translation is the classic mistake."),
        (w1 * P + w0 * moved, False,
         "The weights are swapped: 0.3 belongs to the upper arm, which stays still, and "
         "0.7 to the forearm."),
        (moved, False,
         "That moves the vertex with the forearm alone. Linear blend skinning moves it by "
         "the weighted sum of both bones' transforms."),
        (P, False, "That is where the vertex is at rest: the forearm has turned."),
        (w0 * P + w1 * (R_rad @ P + ELBOW - R_rad @ ELBOW), False,
         "That looks like 90 fed to np.cos and np.sin, which take radians: use "
         "np.radians(90)."),
    ]  # fmt: skip
    return check_answer(
        read,
        cases,
        "Build M₁ = T(c) R(90°) T(−c) as a 3×3 matrix, then p' = (0.3 M₀ + 0.7 M₁) [x, y, 1].",
    )


def _wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0 if (a + 180.0) % 360.0 else 180.0


def check_short_way(my_angle: Any, angles: tuple[float, float] = SHORT_WAY) -> Feedback:
    """The angle (degrees) of the blend, weights 1/2, 1/2, of bones turned by `angles`.

    Either name of the answer is right (180° and −180° are the same turn).

    Examples
    --------
    >>> check_short_way(-180.0).ok, check_short_way(0.0).message[:28]
    (True, '0° is the long way round: av')
    """
    read = read_number(my_angle, "my_angle = ...")
    a, b = angles
    turn = _wrap_deg(b - a)  # the short way from a to b
    right = a + 0.5 * turn

    def same(x, y):
        return abs(_wrap_deg(float(x) - y)) <= 0.5

    cases = [
        (lambda x: same(x, right), True,
         "from 170° the short way to −170° is +20°, across 180°: halfway is 180° (or −180°, "
         "the same turn)."),
        (lambda x: same(x, 0.5 * (a + b)), False,
         "0° is the long way round: averaging the two angles as numbers turns through 0°, "
         "340° in all. Wrap the difference first: −170° − 170° = −340°, which is +20°."),
        (lambda x: same(x, a) or same(x, b), False,
         "That is one bone's own angle; with weights 1/2, 1/2 the blend is halfway between "
         "them."),
        (lambda x: same(x, 0.5 * turn) or same(x, -0.5 * turn), False,
         "That is half the turn between the bones, but measured from 0°, not from the "
         "first bone's 170°: add it to 170°."),
    ]  # fmt: skip
    return check_answer(
        read,
        cases,
        "θ = 170° + ½ · wrap(−170° − 170°), with wrap to (−180°, 180°].",
        atol=0.5,
    )


def check_dual_complex(
    my_q: Any, phi_deg: float = DUAL_BEND, joint: npt.ArrayLike = ELBOW
) -> Feedback:
    """The dual complex number ``(c, s, dx, dy)`` of the forearm turned by `phi_deg`.

    ``q`` and ``-q`` are both right: they are the same transform.

    Examples
    --------
    >>> h = np.sqrt(0.5)
    >>> check_dual_complex([h, h, 0, -h]).ok, check_dual_complex([-h, -h, 0, h]).ok
    (True, True)
    >>> check_dual_complex([h, h, 0, 0]).message[:32]
    'The dual part is zero: that forg'
    """
    read = read_array(my_q, (4,), "my_q = ...", "four numbers (c, s, dx, dy)")
    half = math.radians(phi_deg) / 2
    R, t = _forearm(phi_deg, joint)
    cs = np.array([math.cos(half), math.sin(half)])
    full = np.array([math.cos(2 * half), math.sin(2 * half)])

    def q(c_s, d):
        return lambda a: bool(
            np.allclose(a, np.r_[c_s, d], atol=5e-3) or np.allclose(a, -np.r_[c_s, d], atol=5e-3)
        )

    d = 0.5 * rot(-half) @ t
    cases = [
        (q(cs, d), True,
         "c + i s = e^{iφ/2} and d = R(−φ/2) t / 2 with t = c − R c (either sign is right: "
         "−q is the same transform)."),
        (lambda a: bool(np.allclose(np.abs(a[:2]), np.abs(full), atol=5e-3)), False,
         "That uses the full angle φ. The complex part holds half of it, "
         "(cos(φ/2), sin(φ/2)), as a quaternion does."),
        (q(cs, np.zeros(2)), False,
         "The dual part is zero: that forgets the translation. The forearm turns about the "
         "elbow, not about the origin: its translation is t = c − R c, and d = R(−φ/2) t / 2."),
        (q(cs, 0.5 * t), False,
         "That is t / 2 without turning it back by half the angle: d = R(−φ/2) t / 2."),
        (q(cs, 0.5 * rot(half) @ t), False,
         "That turns t by +φ/2; the dual part turns it back: d = R(−φ/2) t / 2."),
        (q(cs, 2 * d), False, "Twice too large: d is half of R(−φ/2) t."),
        (lambda a: abs(math.hypot(a[0], a[1]) - 1.0) > 5e-3, False,
         "The complex part (c, s) is e^{iφ/2}: its length is 1."),
    ]  # fmt: skip
    return check_answer(
        read,
        cases,
        "c + i s = e^{iφ/2}, t = c − R c for the elbow c, and d = R(−φ/2) t / 2.",
    )

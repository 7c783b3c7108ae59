"""The numbers a student reads agree with the picture, for every registered app.

For each app, in three states (as built, after its first slider moves, after a preset
or a new family of matrices), the numbers in its readout HTML and the numbers painted
on its picture (the Text items of the live layer) are read back and compared with the
model's attributes, and the shapes drawn with the matrices the model holds: one
computation of each quantity, shown twice. Each number is compared to the digits it
is shown with.
"""

import html
import re

import ipywidgets as W
import numpy as np
import pytest
from numpy.testing import assert_allclose

from polar2d import interp_polar3, lerp, shapes
from polar2d.apps import APPS
from polar2d.rotation import rotation, wrap_angle
from polar2d.scene.core import Dots, Poly, Text
from polar2d.style import ROLE

NUM = r"(-?\d+(?:\.\d+)?)"
F = shapes.letter_f()


# -- reading
def readout(app):
    """The readout's text, tags and entities gone, one space between words."""
    text = html.unescape(re.sub(r"<[^>]+>", " ", app.readout.value))
    return " ".join(text.split())


def painted(scene, *panels):
    """The live Text items of ``panels`` (all panels when none is named), one a line."""
    ps = [scene[p] for p in panels] if panels else scene.panels.values()
    return "\n".join(it.text for p in ps for it in p.live if isinstance(it, Text))


def shown(pattern, text):
    """The numbers (as strings) that ``pattern``'s NUM groups catch in ``text``.

    A space or a line break in ``pattern`` stands for any white space, or none.
    """
    m = re.search(re.sub(r"[ \n]+", r"\\s*", pattern).replace("NUM", NUM), text)
    assert m, f"{pattern!r} not in {text!r}"
    return m.groups()


def agree(strings, values):
    """Each shown number equals its value to the digits shown."""
    values = np.ravel(values)
    assert len(strings) == len(values)
    for s, v in zip(strings, values, strict=True):
        digits = len(s.split(".")[1]) if "." in s else 0
        assert abs(float(s) - float(v)) <= 0.5 * 10.0**-digits + 1e-9, (s, v)


def entries(n):
    return " ".join(["NUM"] * n)


def polys(panel, color, alpha=None):
    """The point arrays of the live polygons of ``panel`` outlined in ``color``."""
    return [
        it.points
        for it in panel.live
        if isinstance(it, Poly) and it.edge == color and (alpha is None or it.alpha == alpha)
    ]


def has_poly(panel, color, M, alpha=None):
    """``panel`` draws the F under ``M`` (linear or affine) in ``color``."""
    want = shapes.transform(np.asarray(M, dtype=float), F)
    assert any(
        P.shape == want.shape and np.allclose(P, want) for P in polys(panel, color, alpha)
    ), f"no F under {M.tolist()} in {color}"


def has_dot(panel, xy):
    dots = [it.points for it in panel.live if isinstance(it, Dots)]
    assert any(np.allclose(P, [xy]) for P in dots), f"no dot at {xy}"


# -- each app
def check_knob_picture(k):
    deg = np.degrees(wrap_angle(k.theta))
    text = painted(k.scene, "knob_residual")
    agree(shown("θ = NUM°", text), [deg])
    agree(shown(r"r\(θ\) = NUM", text), [k.residual])
    if k.show_answer and not k.degenerate:
        agree(shown("θ\\* = NUM°", text), [np.degrees(k.theta_star)])
    has_poly(k.p_shape, ROLE["M"], k.M, alpha=0.35)
    has_poly(k.p_shape, ROLE["rot"], rotation(k.theta))
    has_dot(k.p_res, [deg, k.residual])
    assert_allclose(k.A, rotation(k.theta).T @ k.M, atol=1e-12)
    assert_allclose(k.residual, k.A[0, 1] - k.A[1, 0], atol=1e-12)


def check_knob(app):
    k, text = app.model, readout(app)
    agree(shown(f"R\\(θ\\)ᵀM = {entries(4)} trace = NUM", text), [*k.A.ravel(), k.trace])
    agree(shown(r"r\(θ\) = NUM − NUM = NUM", text), [k.A[0, 1], k.A[1, 0], k.residual])
    if k.show_answer:
        agree(shown(r"atan2\(NUM, NUM\) = NUM°", text), [k.v[1], k.v[0], np.degrees(k.theta_star)])
    assert_allclose(k.v, [k.M[0, 0] + k.M[1, 1], k.M[1, 0] - k.M[0, 1]])
    check_knob_picture(k)


def check_jump(app):
    f, text = app.model, readout(app)
    agree(shown(f"θ\\* = NUM° R = {entries(4)} S = {entries(4)}", text),
          [np.degrees(f.theta_star), *f.R.ravel(), *f.S.ravel()])  # fmt: skip
    if f.q_unique:
        agree(shown(f"Q = {entries(4)} \\(det NUM\\) P = {entries(4)}", text.replace("+", "")),
              [*f.Q.ravel(), f.det_q, *f.P.ravel()])  # fmt: skip
        assert_allclose(f.Q @ f.P, f.M, atol=1e-12)
    agree(shown("polar interpolation: NUM°", text), [f.halfway])
    assert_allclose(f.R @ f.S, f.M, atol=1e-12)
    check_knob_picture(f)


def check_blend_picture(f, lerp_panel, polar_panel):
    """The shapes of a blend scene: both F's at t, and the parts compose to M_polar."""
    has_poly(lerp_panel, ROLE["lerp"], f.M_lerp, alpha=0.35)
    has_poly(polar_panel, ROLE["polar"], f.M_polar, alpha=0.35)
    M = np.asarray(f.M_polar)
    assert_allclose(M[:2, :2], rotation(f.theta_t) @ f.S_t, atol=1e-12)
    if M.shape == (3, 3):
        assert_allclose(M[:2, 2], f.T_t, atol=1e-12)


def check_interp_model(f, text_panel):
    text = painted(f.scene, text_panel)
    agree(shown("t = NUM", text), [f.t])
    agree(shown("lerp det = NUM", text), [f.det_lerp])
    agree(shown("polar det = NUM", text), [f.det_polar])
    agree(shown("θₜ = NUM°", text), [np.degrees(f.theta_t)])
    agree(shown("det Sₜ = NUM", text), [f.det_S_t])
    assert_allclose([f.det_lerp, f.det_polar, f.det_S_t],
                    [np.linalg.det(f.M_lerp[:2, :2]), np.linalg.det(f.M_polar[:2, :2]),
                     np.linalg.det(f.S_t)], atol=1e-12)  # fmt: skip
    check_blend_picture(f, f.p_lerp, f.p_polar)
    has_dot(f.p_det, [f.t, f.det_lerp])
    has_dot(f.p_det, [f.t, f.det_polar])


def check_interp(app):
    f, text = app.model, readout(app)
    agree(shown("det M0 = NUM, det M1 = NUM", text), [f.det_M0, f.det_M1])
    assert_allclose([f.det_M0, f.det_M1], [np.linalg.det(f.M0), np.linalg.det(f.M1)])
    agree(shown("lerp det = NUM , polar det = NUM", text), [f.det_lerp, f.det_polar])
    agree(shown(r"θₜ = NUM°, Sₜ = \[\[NUM, NUM\], \[NUM, NUM\]\]", text),
          [np.degrees(f.theta_t), *f.S_t.ravel()])  # fmt: skip
    check_interp_model(f, "det")


def check_trs(app):
    f, text = app.model, readout(app)
    agree(shown(r"\(TRS read-off\) \(NUM, NUM\)", text), f.A[:2, 2])
    agree(shown(r"polar decomposition \(NUM, NUM\)", text), f.A[:2, 2])
    agree(shown(f"R_trs = {entries(4)} R_trsᵀR_trs = {entries(4)}", text),
          [*f.R_trs.ravel(), *f.gram_trs.ravel()])  # fmt: skip
    assert ("read-off is a rotation" in text) == f.trs_is_rotation
    agree(shown(r"scales \(NUM, NUM\)", text), f.scales)
    agree(shown(f"R = {entries(4)} \\(NUM°\\) RᵀR = I always S = {entries(4)}", text),
          [*f.R_polar.ravel(), np.degrees(f.theta_polar), *f.S_polar.flat])  # fmt: skip
    assert_allclose(f.R_polar @ f.S_polar, f.A[:2, :2], atol=1e-12)
    parts = painted(f.scene, "trs_parts")
    agree(shown(r"Tₜ = \(NUM, NUM\)", parts), f.T_t)
    agree(shown("θₜ = NUM°", parts), [np.degrees(f.theta_t)])
    agree(shown(f"Sₜ = {entries(4)}", parts), f.S_t)
    agree(shown("naive blend NUM", parts), [f.det_lerp])
    agree(shown("TRS pipeline NUM", parts), [f.det_polar])
    check_blend_picture(f, f.p_lerp, f.p_trs)
    has_dot(f.p_trs, f.T_t)


def check_reflection(app):
    f, text = app.model, readout(app)
    four = entries(4)
    agree(shown(f"R = {four} S = {four} .* Q = {four} P = {four}", text),
          [*f.R.ravel(), *f.S.ravel(), *f.Q.ravel(), *f.P.ravel()])  # fmt: skip
    assert_allclose([f.R @ f.S, f.Q @ f.P], [f.M, f.M], atol=1e-12)
    pic = painted(f.scene)
    agree(shown("det R = NUM", pic), [f.det_R])
    agree(shown("rotation by NUM°", pic), [f.theta_R])
    agree(shown("eigenvalues of S:\nNUM, NUM", pic), f.eig_S)
    agree(shown("det Q = NUM", pic), [f.det_Q])
    agree(shown("eigenvalues of P:\nNUM, NUM", pic), f.eig_P)
    if f.mirror_deg is not None:
        agree(shown("mirror line: NUM°", pic), [f.mirror_deg])
    for panel, U in ((f.p_rot, f.R), (f.p_refl, f.Q)):
        has_poly(panel, ROLE["rot"], U)
        has_poly(panel, ROLE["M"], f.M, alpha=0.35)


def check_view3d(app):
    m, text = app.model, readout(app)
    agree(shown("at t = NUM: naive det = NUM , polar det = NUM", text),
          [m.t, m.det_lerp, m.det_polar])  # fmt: skip
    pic = painted(m.scene)
    dets = re.findall(r"det = " + NUM, pic)
    agree(dets, [m.det_lerp, m.det_polar])
    agree(shown("t = NUM", pic), [m.t])
    assert_allclose([m.det_lerp, m.det_polar],
                    [np.linalg.det(lerp(m.M0, m.M1, m.t)),
                     np.linalg.det(interp_polar3(m.M0, m.M1, m.t))], atol=1e-12)  # fmt: skip


def check_lecture(app):
    s = app.model
    k = s.knob
    numbers = re.findall(NUM, painted(s.scene, "matrices"))
    agree(numbers[:4], k.A)
    if k.show_answer:
        agree(numbers[4:], k.S)
    check_interp_model(s.interp, "det")
    check_knob_picture(k)


def check_deck(app):
    """The scene shown: its number in the caption, and its numbers and shapes as the
    app of that scene's model would show them."""
    slide = app.model.slide
    m = slide.model
    caption = painted(m.scene, "deck_caption")
    assert f"{slide.number} / {slide.count}" in caption, caption
    if getattr(m, "p_res", None) is not None:  # the knob's residual panel
        check_knob_picture(m)
    elif hasattr(m, "det_polar") and hasattr(m, "solid"):  # the 3D scene
        dets = re.findall(r"det = " + NUM, painted(m.scene))
        agree(dets, [m.det_lerp, m.det_polar])
    elif getattr(m, "M_polar", None) is not None and getattr(m, "p_polar", None) is not None:
        if getattr(m, "p_lerp", None) is not None:
            check_blend_picture(m, m.p_lerp, m.p_polar)


def check_skin(app):
    """Each blend's numbers, shown twice, are the maths layer's; its skin is the blend."""
    from polar2d import arm_strip, elbow_bones, falloff_weights, skin_dual, skin_linear, skin_polar
    from polar2d.scene.skin import ORIGINS

    m = app.model
    s, n = m.s, m.n
    text = readout(app)
    agree(shown("φ = NUM°, falloff width NUM", text), [np.degrees(s.phi), s.width])
    strip = arm_strip(2.0, 0.4, columns=81, rows=5)
    P = strip.reshape(-1, 2)
    w = falloff_weights(P[:, 0], 1.0, s.width)
    bones = elbow_bones(s.phi)
    skins = {
        "linear": skin_linear(P, w, bones),
        "polar": skin_polar(P, w, bones, origin=ORIGINS[s.origin]),
        "dual": skin_dual(P, w, bones),
    }
    for name, skin in skins.items():
        numbers = [n.det_elbow[name], n.area[name], n.length[name], n.moved[name]]
        agree(shown(f"{name} : elbow det = NUM , elbow area = NUM, length = NUM, "
                    "elbow moved NUM", text), numbers)  # fmt: skip
        pic = painted(m.scene, f"skin_{name}")
        agree(shown("elbow det = NUM\nelbow area = NUM\nlength = NUM\nelbow moved NUM", pic),
              numbers)  # fmt: skip
        assert_allclose(n.skin[name].reshape(-1, 2), skin, atol=1e-12)
        outline = np.concatenate([n.skin[name][0], n.skin[name][-1, ::-1]])
        drawn = [it.points for it in m.panels[name].live if isinstance(it, Poly)]
        assert any(p.shape == outline.shape and np.allclose(p, outline) for p in drawn), name
        if s.curves:
            deg = np.degrees(s.phi)
            has_dot(m.p_area, [deg, n.area[name]])
            has_dot(m.p_length, [deg, n.length[name]])
    assert_allclose(n.det_elbow["linear"], np.cos(s.phi / 2) ** 2, atol=1e-12)
    assert_allclose([n.det_elbow["polar"], n.det_elbow["dual"]], [1.0, 1.0], atol=1e-12)


CHECKS = {
    "knob": check_knob,
    "skin": check_skin,
    "deck": check_deck,
    "jump": check_jump,
    "interp": check_interp,
    "trs": check_trs,
    "reflection": check_reflection,
    "view3d": check_view3d,
    "lecture": check_lecture,
}


# -- the states
def move_first_slider(app):
    """The first slider moves; an app with none (reflection) gets a new m11 typed."""
    sliders = [w for w, _, _ in app._inputs if isinstance(w, W.FloatSlider)]
    if sliders:
        slider = sliders[0]
        slider.value = round(slider.min + 0.37 * (slider.max - slider.min), 3)
        return
    matrix = next(w for w, _, _ in app._inputs if hasattr(w, "set_value"))
    M = np.array(matrix.value, dtype=float)
    M[0, 0] += 0.5
    matrix.set_value(M)


def choose_preset(app):
    """The first menu among the app's inputs (a preset, a family) moves to another entry."""
    for w, _, _ in app._inputs:
        menu = w if isinstance(w, W.Dropdown) else getattr(w, "preset", None)
        if isinstance(menu, W.Dropdown):
            values = [o[1] if isinstance(o, tuple) else o for o in menu.options]
            options = [v for v in values if v not in (menu.value, "custom", "custom…")]
            menu.value = options[-1]
            return
    raise AssertionError(f"{type(app).__name__} has no menu of presets")


STATES = {"built": lambda app: None, "slider": move_first_slider, "preset": choose_preset}


def test_every_app_has_a_check():
    assert set(CHECKS) == set(APPS)


@pytest.mark.parametrize("state", list(STATES))
@pytest.mark.parametrize("name", list(APPS))
def test_readout_and_picture_show_the_models_numbers(name, state):
    app = APPS[name]()
    before = app.state()
    STATES[state](app)
    if state != "built":
        after = app.state()
        assert any(not _same(before[k], after[k]) for k in before), f"{state} changed nothing"
    CHECKS[name](app)


def _same(a, b):
    try:
        return np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    except (TypeError, ValueError):
        return a == b


@pytest.mark.parametrize(
    "name, attr",
    [
        ("knob", "residual"),
        ("knob", "A"),
        ("interp", "S_t"),
        ("interp", "det_M0"),
        ("trs", "T_t"),
        ("trs", "gram_trs"),
        ("reflection", "Q"),
        ("jump", "halfway"),
        ("view3d", "det_polar"),
    ],
)
def test_a_number_shown_from_elsewhere_is_caught(name, attr):
    """A model number that the readout or the picture does not show fails the check."""
    app = APPS[name]()
    CHECKS[name](app)
    setattr(app.model, attr, getattr(app.model, attr) + 1.0)
    with pytest.raises(AssertionError):
        CHECKS[name](app)

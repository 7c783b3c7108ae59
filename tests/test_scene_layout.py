"""What the pictures show and how they read (issue 16, items 10 and 12).

- Every text of every app's picture lies inside the picture and no two texts overlap,
  in the states a student reaches (presets, t, Snap, the other zero, orbiting), as
  measured by matplotlib's own text extents on the file painter.
- The knob: theta*'s labels keep clear of the current-theta line; theta* and theta
  point the same way after Snap (always, in the jump explorer) and both arrows show.
- The interpolation: the theta_t arc lies around the F, not under it; the area axis
  shows the polar bulges of lesson 3 (1.059 at t = 0.5, 1.0125 at t = 0.25) and has a
  legend.
"""

import numpy as np
import pytest
from matplotlib.path import Path as MplPath
from numpy.testing import assert_allclose

from polar2d import shapes
from polar2d.apps import APPS
from polar2d.paint import mpl
from polar2d.presets import PRESETS
from polar2d.scene.core import HOLLOW, Arrow, Dots, Path, Text
from polar2d.scene.interp import ARC_RADIUS, det_limits, polar_bulge
from polar2d.scene.knob import THETA_ARROW, label_extent, label_side
from polar2d.style import ROLE

# the texts are measured on figures made here (text_boxes); the apps' canvases need
# no real static picture: one small stand-in (matplotlib would paint every axis)
pytestmark = pytest.mark.usefixtures("quick_backgrounds")

#: the apps whose picture sits in a notebook column (not the slide and the deck, which
#: fill a window: App.full_window)
NOTEBOOK_APPS = sorted(name for name, cls in APPS.items() if not cls.full_window)


def make(name, *args, **kwargs):
    return APPS[name].factory_function()(*args, **kwargs)


def text_boxes(scene):
    """``[(text, bbox)]`` of every text matplotlib paints for ``scene`` (pixels, y up)."""
    fig = mpl.figure(scene, live=True)
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    out = [(t.get_text(), t.get_window_extent(r)) for t in fig._p2_overlay.texts]
    for ax in fig.axes:
        if ax is fig._p2_overlay or not ax.axison:
            continue
        labels = [ax.title, ax.xaxis.label, ax.yaxis.label]
        labels += [*ax.get_xticklabels(), *ax.get_yticklabels()]
        out += [(t.get_text(), t.get_window_extent(r)) for t in labels if t.get_visible()]
    return [(text, b) for text, b in out if text.strip()]


def layout_problems(scene, where):
    boxes, problems = text_boxes(scene), []
    W, H = scene.width, scene.height
    for text, b in boxes:
        if b.x0 < -0.5 or b.x1 > W + 0.5 or b.y0 < -0.5 or b.y1 > H + 0.5:
            problems.append(f"{where}: {text!r} is cut off ({b.x0:.0f}..{b.x1:.0f} of {W})")
    for i, (s, a) in enumerate(boxes):
        for t, b in boxes[i + 1 :]:
            if min(a.x1, b.x1) - max(a.x0, b.x0) > 1 and min(a.y1, b.y1) - max(a.y0, b.y0) > 1:
                problems.append(f"{where}: {s!r} overlaps {t!r}")
    return problems


def states(name):
    """``(label, app)`` in the states a student reaches (``App.layout_states``), one app
    moved step by step."""
    app = make(name)
    for label in app.layout_states():
        yield label, app


@pytest.mark.slow
@pytest.mark.parametrize("name", NOTEBOOK_APPS)
def test_no_text_cut_off_or_overlapping(name):
    problems = []
    for label, app in states(name):
        assert app.message.value == "", (label, app.message.value)
        problems += layout_problems(app.model.scene, f"{name}, {label}")
    assert not problems, "\n".join(problems)


def test_chord_picture_texts_fit():
    from polar2d import figures

    for deg in (30, 90, 150, 180):
        pic = figures.chord_and_arc(np.deg2rad(deg))
        assert not layout_problems(pic.scene, f"chord {deg}°")


# --------------------------------------------------------------------------- the knob


def _line_and_labels(model):
    p = model.p_res
    (line,) = [it for it in p.live if isinstance(it, Path) and it.color == ROLE["rot"]]
    labels = [it for it in p.live if isinstance(it, Text) and it.text.startswith("θ*")]
    return p, line, [it for it in labels if not it.frame]


def _text_extent(panel, item):
    """The pixel x extent of a data-placed label, as :func:`label_side` estimates it."""
    return label_extent(panel, item.x, item.text, item.size, item.ha, item.offset[0])


@pytest.mark.parametrize("seed", range(4))
def test_theta_star_labels_keep_clear_of_the_theta_line(seed):
    rng = np.random.default_rng(seed)
    app = make("knob")
    matrices = [[[2.0, -1.0], [0.5, 1.0]], *PRESETS.values(), *rng.normal(size=(6, 2, 2))]
    checked = 0
    for M in matrices:
        if not app.matrix.set_value(M) or app.model.degenerate:
            continue
        star = np.degrees(app.model.theta_star)
        for theta in (star, star - 180.0 if star > 0 else star + 180.0, star + 20.0, 0.0):
            app.theta.value = float(np.clip(theta, -180.0, 180.0))
            p, line, labels = _line_and_labels(app.model)
            x_line = float(p.to_pixels(line.points[0])[0])
            assert len(labels) == 2
            for it in labels:
                x0, x1 = _text_extent(p, it)
                assert not (x0 - 4 < x_line < x1 + 4), (M, theta, it.text, it.ha)
                checked += 1
            (a0, a1), (b0, b1) = (_text_extent(p, it) for it in labels)
            assert a1 < b0 or b1 < a0, (M, theta, "the two labels meet")
    assert checked >= 40


def test_label_side_prefers_centre_then_the_side_away_from_the_line():
    app = make("knob")
    p = app.model.p_res
    assert label_side(p, 0.0, "θ* = 0.0°", 24, avoid=90.0) == ("center", 0.0)
    assert label_side(p, 0.0, "θ* = 0.0°", 24, avoid=0.0)[0] in ("left", "right")
    assert label_side(p, 0.0, "θ* = 0.0°", 24, avoid=-5.0) == ("left", 12.0)
    assert label_side(p, 0.0, "θ* = 0.0°", 24, avoid=5.0) == ("right", -12.0)
    # at the panel's left edge with the line just right of the mark: past the line
    ha, dx = label_side(p, -150.0, "θ* = -150.0°", 24, avoid=-130.0)
    assert ha == "left" and dx > p.to_pixels([-130.0, 0])[0] - p.to_pixels([-150.0, 0])[0]
    # at the right edge the text stays inside the panel
    assert label_side(p, 179.0, "θ*±180°", 24, avoid=-170.0)[0] == "right"


@pytest.mark.parametrize("app_name", ["knob", "jump"])
def test_theta_star_and_theta_arrows_both_show_where_they_coincide(app_name):
    app = make(app_name)
    if app_name == "knob":
        app.snap.click()
    c = app.model.p_circ
    star, theta = [it for it in c.live if isinstance(it, Arrow)]
    assert (star.color, theta.color) == (ROLE["star"], ROLE["rot"])
    assert_allclose(star.tip / np.linalg.norm(star.tip), theta.tip / np.linalg.norm(theta.tip))
    # the green arrow reaches the circle, wider, under the shorter orange one
    assert np.linalg.norm(star.tip) == pytest.approx(1.0)
    assert np.linalg.norm(theta.tip) == pytest.approx(THETA_ARROW) and THETA_ARROW < 0.8
    assert star.lw > 1.5 * theta.lw and star.head > theta.head
    assert c.live.index(star) < c.live.index(theta)


# --------------------------------------------------------------------------- interpolation


@pytest.mark.parametrize("preset", ["rotation 90°", "rotation + stretch", "shear"])
@pytest.mark.parametrize("t", [0.25, 0.5, 0.9])
def test_theta_arc_lies_around_the_F(preset, t):
    app = make("interp", np.eye(2), PRESETS[preset])
    app.t.value = t
    f = app.model
    arcs = [it for it in f.p_polar.live if isinstance(it, Path) and it.color == ROLE["stretch"]]
    arc = max(arcs, key=lambda it: len(it.points))
    r = np.hypot(*arc.points.T)
    assert_allclose(r, ARC_RADIUS * f.half)
    F = MplPath(shapes.transform(f.M_polar, shapes.letter_f()))
    under = F.contains_points(arc.points)
    assert under.mean() < 0.15, under.mean()  # around the F, not under it
    assert r[0] > 0.8 * f.half  # and not tiny
    assert np.degrees(np.arctan2(*arc.points[-1][::-1])) == pytest.approx(
        np.degrees(f.theta_t), abs=1e-6
    )
    assert any(isinstance(it, Text) and it.text == "θₜ" for it in f.p_polar.live)


def test_det_limits():
    assert det_limits(1.0, 1.059) == (1.0, 1.06)
    assert det_limits(0.73, 1.0125) == (0.7, 1.05)
    assert det_limits(0.5, 1.0) == (0.0, 1.0)  # between rotations 90° apart
    assert det_limits(-1.0, 1.0) == (-1.0, 1.0)
    assert det_limits(-1.0, -0.9)[1] < 0  # all negative, a narrow range: zoomed too
    lo, hi = det_limits(2e6, 2.1e6)
    assert lo <= 2e6 and hi >= 2.1e6 and hi - lo < 0.5e6


@pytest.mark.parametrize(
    "preset, peak_t, peak", [("shear", 0.5, 1.059), ("rotation + stretch", 0.25, 1.0125)]
)
def test_the_area_plot_shows_the_polar_bulge(preset, peak_t, peak):
    app = make("interp", np.eye(2), PRESETS[preset])
    f = app.model
    tb, db = f.bulge
    assert (tb, round(db, 4)) == (peak_t, peak)  # the numbers lesson 3 quotes
    lo, hi = f.p_det.ylim
    ends = max(f.det_lerp, 1.0)
    # the rise above the ends is a visible share of the panel's height
    px = (db - ends) / (hi - lo) * f.p_det.rect[3]
    assert px > (30 if preset == "shear" else 5), px
    ring = [
        it
        for it in f.p_det.live
        if isinstance(it, Dots) and it.face == HOLLOW and it.edge == ROLE["polar"]
    ]
    assert_allclose(ring[0].points, [[tb, db]])
    rows = [it.text for it in f.p_det.live if isinstance(it, Text)]
    assert f"○ polar max {peak:g}" in rows and f"    at t = {peak_t:.2f}" in rows
    # no bulge between two rotations: polar keeps 1
    app.end.set_value(PRESETS["rotation 90°"])
    assert app.model.bulge is None
    assert polar_bulge([0, 0.5, 1], [1.0, 1.0005, 1.0]) is None


def test_the_area_plot_has_a_legend():
    f = make("interp").model
    legend = {it.text: it.color for it in f.p_det.static if isinstance(it, Text)}
    assert legend == {"— lerp": ROLE["lerp"], "— polar": ROLE["polar"]}
    curves = [it.color for it in f.p_det.live if isinstance(it, Path) and len(it.points) > 2]
    assert curves == [ROLE["lerp"], ROLE["polar"]]

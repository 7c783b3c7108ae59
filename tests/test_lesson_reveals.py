"""A lesson's app does not show what a question of the lesson is about to ask.

Lesson 1 asks for the area halfway between R(0°) and R(90°): its explorer starts
with the areas hidden (no curve, no dot, "?" in the readouts) until the box
"area against t" is ticked. Lesson 2 asks how many angles make R(θ)ᵀM symmetric: its
knob explorer shows the residual only as the dot at the current θ, never the curve
with its two zeros, until Snap or the box "r(θ) over a full turn". The apps are built
by running the lessons' own cells; each check is also shown to fail once the answer is
revealed, so it can tell.
"""

import re

import numpy as np
import pytest

from polar2d.exercises import check_halfway_area
from polar2d.scene.core import Dots, Path, Text

from .lesson_figures import build_apps, is_app_cell
from .lesson_text import read
from .test_notebooks_clean import NB_DIR


def _first_app(name):
    nb = read(NB_DIR / name)
    i = next(k for k, c in enumerate(nb.cells) if is_app_cell(c))
    return build_apps(nb, [i])[i]


def _texts(app):
    """Every text the app shows: the canvas's text items and the readouts' HTML."""
    out = [
        it.text for p in app.model.scene.panels.values() for it in p.live if isinstance(it, Text)
    ]
    return out + [re.sub(r"<[^>]+>", " ", app.readout.value)]


# -- lesson 1: the area halfway


def _lesson1_answer():
    (answer,) = [v for v in np.round(np.linspace(0, 1, 201), 3) if check_halfway_area(v).ok]
    return answer


def _area_shown(app, answer):
    """Where the app shows the area ``answer`` at t = 1/2, if anywhere."""
    found = []
    for it in app.model.p_det.live:
        if isinstance(it, (Path, Dots)):
            pts = np.asarray(it.points, dtype=float)
            at_half = np.isclose(pts[:, 0], 0.5, atol=1e-9)
            if np.isclose(pts[at_half, 1], answer, atol=5e-3).any():
                found.append(type(it).__name__)
    found += [t for t in _texts(app) if re.search(rf"\b{answer:.3f}|\b{answer:g}\b", t)]
    return found


def test_lesson_1_keeps_the_area_halfway_hidden_until_asked():
    app = _first_app("01_the_problem.ipynb")
    answer = _lesson1_answer()
    assert answer == 0.5
    assert not app.area.value
    for t in np.linspace(0, 1, 21):  # wherever the student drags t
        app.t.value = float(t)
        assert _area_shown(app, answer) == [], t
    app.t.value = 0.5
    assert "?" in app.readout.value
    app.area.value = True  # the reveal: now it shows, so the check above could tell
    shown = _area_shown(app, answer)
    assert "Path" in shown and "Dots" in shown and any("0.500" in t for t in shown)
    app.reset()
    assert not app.area.value and _area_shown(app, answer) == []


# -- lesson 2: how many angles?


def _residual_curve(app):
    """The residual panel's paths that run across theta (more than a vertical line)."""
    return [
        it
        for it in app.model.p_res.live
        if isinstance(it, Path) and np.ptp(np.asarray(it.points)[:, 0]) > 1.0
    ]


def _zero_marks(app):
    """The marks of the residual's zeros (the dot of the current theta is a disc)."""
    star = np.degrees(app.model.theta_star)
    other = star - 180.0 if star > 0 else star + 180.0
    marks = []
    for it in app.model.p_res.live:
        if isinstance(it, Dots) and it.marker != "o":
            for x, y in np.asarray(it.points, dtype=float):
                if abs(y) < 1e-9 and min(abs(x - star), abs(x - other)) < 1e-6:
                    marks.append((x, y))
    return marks


def test_lesson_2_does_not_show_how_many_angles_work_until_asked():
    app = _first_app("02_the_knob.ipynb")
    assert not app.curve.value and not app.show_answer
    for deg in np.arange(-180, 181, 15):  # turning the knob, as the lesson says
        app.theta.value = float(deg)
        assert _residual_curve(app) == [] and _zero_marks(app) == [], deg
        assert not any("θ*" in t and "?" not in t for t in _texts(app)), deg
    # the dot of the current theta is there: turning finds the zeros
    dots = [it for it in app.model.p_res.live if isinstance(it, Dots)]
    assert len(dots) == 1 and dots[0].marker == "o"
    app.curve.value = True  # the reveal shows the curve (so the check above can tell)
    assert len(_residual_curve(app)) == 1
    app.snap.click()
    assert len(_zero_marks(app)) == 2
    # a new matrix hides theta* and the curve again
    app.matrix.set_value(np.array([[1.0, -2.0], [3.0, 1.0]]))
    assert _residual_curve(app) == [] and _zero_marks(app) == [] and not app.curve.value


@pytest.mark.parametrize("name", ["02_the_knob.ipynb"])
def test_the_knob_page_stops_at_both_zeros(name):
    app = _first_app(name)
    plan = app.sweep_frames()
    thetas = np.array([changes["theta"] for _, changes in plan])
    star = float(app.model.theta_star)
    for zero in (star, star - np.pi if star > 0 else star + np.pi):
        assert np.isclose(thetas, zero, atol=1e-12).sum() == 1
    assert np.all(np.diff(thetas) > 0)
    labels = [label for label, _ in plan]
    assert sum("θ*" in label for label in labels) == 2


# -- the text of a lesson: what follows a "Predict" in its cell


def _after_predict(source):
    """What a cell says after its "Predict", outside blockquotes and folded details."""
    after = source.split("**Predict.**", 1)[1]
    after = re.sub(r"<details>.*?</details>", "", after, flags=re.S)
    return [line for line in after.splitlines()[1:] if line.strip() and not line.startswith(">")]


@pytest.mark.parametrize("name", sorted(p.name for p in NB_DIR.glob("*.ipynb")))
def test_a_prediction_is_not_answered_in_its_own_cell(name):
    # after a Predict a cell may only lead on to the cell or app that answers it (one
    # short line); an answer it gives (a table, numbers) waits in a fold
    for cell in read(NB_DIR / name).cells:
        if cell.cell_type == "markdown" and "**Predict.**" in cell.source:
            rest = _after_predict(cell.source)
            assert len(rest) <= 2, rest
            assert not any(re.search(r"\d\.\d", line) for line in rest), rest


def test_the_prediction_check_can_tell():
    planted = "> **Predict.** Will it grow?\n\n| a | b |\n|---|---|\n| 1.059 | 1 |\n"
    assert len(_after_predict(planted)) == 3
    folded = "> **Predict.** Will it grow?\n\n<details><summary>x</summary>\n\n1.059\n</details>\n"
    assert _after_predict(folded) == []

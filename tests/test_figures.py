"""The lessons' still pictures: the chord under the arc, the S ellipse and Newton's
convergence, as scenes and PNGs."""

import base64
import io
import os
import subprocess
import sys

import numpy as np
import pytest
from numpy.testing import assert_allclose
from PIL import Image

import polar2d as p2
from polar2d import figures
from polar2d.newton import newton_errors
from polar2d.paint import mpl
from polar2d.paint.palette import themed
from polar2d.scene.core import Dots, Path, Text
from polar2d.scene.figures import ChordArcScene, NewtonScene, StretchEllipseScene
from polar2d.style import NOTEBOOK, ROLE

from .painters import assert_same_primitives, paint_both_ways


def _paths(panel, color):
    return [it for it in panel.static if isinstance(it, Path) and it.color == color]


def _texts(panel):
    return [it.text for it in panel.static if isinstance(it, Text)]


def test_ellipse_is_the_unit_circle_under_S_with_its_principal_axes():
    S = np.array([[2.0, 1.0], [1.0, 2.0]])
    view = StretchEllipseScene(S, NOTEBOOK)
    assert_allclose(view.eigenvalues, [3.0, 1.0])
    p = view.scene["S"]
    ellipse, *axes = _paths(p, ROLE["stretch"])
    # every ellipse point x satisfies x^T S^-2 x = 1
    Si = np.linalg.inv(S)
    E = ellipse.points
    assert_allclose(np.einsum("ni,ij,nj->n", E, Si @ Si, E), 1.0)
    u, w = np.array([1.0, 1.0]) / np.sqrt(2), np.array([1.0, -1.0]) / np.sqrt(2)
    ends = sorted(sorted(map(tuple, np.round(a.points, 12))) for a in axes)
    want = sorted(sorted(map(tuple, np.round(e, 12))) for e in ([-3 * u, 3 * u], [-w, w]))
    assert_allclose(ends, want, atol=1e-12)
    assert all(a.dash is None for a in axes)  # both eigenvalues positive: solid
    # the grey dashed unit circle as the reference, and the eigenvalues read out
    (circle,) = _paths(p, ROLE["ref"])
    assert_allclose(np.hypot(*circle.points.T), 1.0)
    assert circle.dash
    texts = _texts(p)
    assert "λ₁" in texts and "λ₂" in texts
    assert any("λ₁ = 3.00" in t and "λ₂ = 1.00" in t for t in texts)
    assert not any("flips" in t for t in texts)


def test_ellipse_axes_are_equal_and_hold_the_ellipse():
    view = StretchEllipseScene([[2.0, 1.0], [1.0, 2.0]], NOTEBOOK)
    p = view.scene["S"]
    one_x = p.to_pixels([1.0, 0.0]) - p.to_pixels([0.0, 0.0])
    one_y = p.to_pixels([0.0, 1.0]) - p.to_pixels([0.0, 0.0])
    assert_allclose(np.hypot(*one_x), np.hypot(*one_y))  # equal aspect
    (ellipse, *_), half = _paths(p, ROLE["stretch"]), p.xlim[1]
    assert np.abs(ellipse.points).max() < half  # nothing touches the frame
    assert (p.xlabel, p.ylabel) == ("x", "y") and p.title
    assert p.xticks and p.xticks == p.yticks


def test_ellipse_flip_is_dashed_and_said():
    view = StretchEllipseScene(np.diag([2.0, -0.5]), NOTEBOOK)
    assert_allclose(view.eigenvalues, [2.0, -0.5])
    _, *axes = _paths(view.scene["S"], ROLE["stretch"])
    dashed = [a for a in axes if a.dash]
    assert len(dashed) == 1
    assert_allclose(np.abs(dashed[0].points), [[0.0, 0.5], [0.0, 0.5]], atol=1e-12)
    assert any("λ₂ = -0.50" in t and "flips" in t for t in _texts(view.scene["S"]))
    with pytest.raises(ValueError, match="S is 3x3, but it must be 2x2"):
        StretchEllipseScene(np.eye(3), NOTEBOOK)
    with pytest.raises(ValueError, match="S has an entry that is not a finite number"):
        StretchEllipseScene([[1.0, np.nan], [0.0, 1.0]], NOTEBOOK)


def test_newton_errors_against_the_singular_values(rng):
    M = rng.normal(size=(3, 3)) + 2 * np.eye(3)
    R, S, H = p2.polar_newton(M, history=True)
    distance, defect = newton_errors(H)
    # |X^T X - I|_F from the singular values: sqrt(sum (sigma^2 - 1)^2)
    sv = np.linalg.svd(H, compute_uv=False)
    assert_allclose(defect, np.sqrt(((sv**2 - 1) ** 2).sum(axis=1)), rtol=1e-9, atol=1e-15)
    assert_allclose(distance, [np.linalg.norm(X - R) for X in H], atol=1e-15)
    assert distance[-1] == 0.0
    # quadratic convergence: once small, the next defect is about the square
    small = np.flatnonzero((defect[:-1] < 0.1) & (defect[1:] > 1e-14))
    assert len(small) >= 1
    for j in small:
        assert defect[j + 1] <= 2.0 * defect[j] ** 2
    for bad in (np.zeros((3, 2)), np.zeros((2, 3, 2)), np.full((1, 2, 2), np.inf)):
        with pytest.raises(ValueError, match="history"):
            newton_errors(bad)


def test_newton_scene_is_log10_with_power_of_ten_ticks():
    R, S, H = p2.polar_newton([[3.0, 1.0], [0.5, 0.2]], history=True)
    view = NewtonScene(H, NOTEBOOK)
    p = view.scene["newton"]
    assert view.steps == len(H) - 1
    dist_path, def_path = (_paths(p, c)[0] for c in (ROLE["polar"], ROLE["lerp"]))
    # the distance's last value is 0 by definition (R is the last iterate): not drawn
    assert len(dist_path.points) == len(H) - 1 and len(def_path.points) == len(H)
    assert_allclose(dist_path.points[:, 1], np.log10(view.distance[:-1]))
    assert_allclose(def_path.points[:, 1], np.log10(np.maximum(view.defect, 1e-17)))
    assert_allclose(def_path.points[:, 0], np.arange(len(H)))
    assert def_path.dash and dist_path.dash is None
    assert [d.marker for d in p.static if isinstance(d, Dots)] == ["D", "o"]
    assert p.yticks[0] == -16.0 and 0.0 in p.yticks and p.ylim[0] < -16 < 0 < p.ylim[1]
    labels = [p.ytick_format.format(v + 0.0) for v in p.yticks]
    assert labels[0] == "$10^{-16}$" and "$10^{0}$" in labels
    # matplotlib typesets them as powers of ten: the painted figure carries them
    fig = mpl.figure(view.scene)
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_yticklabels()] == labels
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("step k", "error (log scale)")
    legend = " ".join(_texts(p))
    assert "|Xₖ − R|" in legend and "|XₖᵀXₖ − I|" in legend and "machine precision" in legend


def test_newton_scene_with_many_steps_keeps_the_ticks_readable():
    R, S, H = p2.polar_newton([[300.0, 1.0], [0.0, 0.01]], history=True)
    p = NewtonScene(H, NOTEBOOK).scene["newton"]
    assert len(H) > 13 and len(p.xticks) <= 12
    assert p.yticks[-1] >= np.log10(newton_errors(H)[1].max()) - 8 and len(p.yticks) <= 6


@pytest.mark.parametrize("which", ["chord", "ellipse", "newton"])
def test_both_painters_paint_the_same_still_picture(monkeypatch, which):
    view = _views()[which]
    file_static, file_live, canvas_live, background = paint_both_ways(monkeypatch, view.scene)
    assert len(file_static) > 5 and file_live == [] and canvas_live == []
    assert_same_primitives(background, file_static)
    assert_same_primitives(file_static, themed(view.scene, "static"))


def _views():
    H = p2.polar_newton([[2.0, 1.0], [0.0, 1.0]], history=True)[2]
    return {
        "chord": ChordArcScene(np.pi / 2, NOTEBOOK),
        "ellipse": StretchEllipseScene([[2.0, 1.0], [1.0, 2.0]], NOTEBOOK),
        "newton": NewtonScene(H, NOTEBOOK),
    }


@pytest.mark.parametrize("deg", [30.0, 90.0, 150.0, 180.0, -90.0])
def test_chord_under_the_arc(deg):
    """Lesson 1, section 5: one point's path is a chord under the naive blend, an arc under
    polar interpolation; halfway the chord's point is cos(phi / 2) from the origin."""
    phi = np.radians(deg)
    view = ChordArcScene(phi, NOTEBOOK)
    ts = np.linspace(0.0, 1.0, 101)
    # the arc: on the unit circle, turning evenly from 0 to phi
    assert_allclose(np.hypot(*view.arc.T), 1.0, atol=1e-12)
    assert_allclose(np.unwrap(np.arctan2(view.arc[:, 1], view.arc[:, 0])), ts * phi, atol=1e-12)
    # the chord: a straight segment from p to R(phi) p, inside the circle in between
    p0, p1 = view.chord[0], view.chord[-1]
    assert_allclose(view.chord, (1 - ts)[:, None] * p0 + ts[:, None] * p1, atol=1e-12)
    assert (np.hypot(*view.chord[1:-1].T) < 1.0).all()
    assert_allclose(view.halfway, (abs(np.cos(phi / 2)), 1.0), atol=1e-12)
    p = view.scene["path"]
    paths = {it.color: it for it in p.static if isinstance(it, Path) and len(it.points) == 101}
    assert set(paths) == {ROLE["lerp"], ROLE["polar"]} and not paths[ROLE["polar"]].dash
    dots = [it for it in p.static if isinstance(it, Dots) and len(it.points) == 5]
    assert {d.face for d in dots} == {ROLE["lerp"], ROLE["polar"]}  # t = 0, 1/4, ... 1
    texts = _texts(p)
    assert f"{abs(np.cos(phi / 2)):.2f}" in texts and "1.00" in texts
    assert "◆ lerp: the chord" in texts and "● polar: along the arc" in texts
    assert f"R({deg:.0f}°)" in p.title


def test_chord_picture_for_lesson_1(tmp_path):
    pic = figures.chord_and_arc(np.deg2rad(90))
    data, meta = pic._repr_mimebundle_()
    assert "chord (0.71 from the origin halfway)" in data["text/plain"]
    assert "\n" not in data["text/plain"]
    assert _decode(data["image/png"]).shape[:2] == (pic.scene.height, pic.scene.width)
    assert meta["image/png"]["width"] == pic.scene.width // 2
    with pytest.raises(ValueError, match="phi"):
        figures.chord_and_arc(0.0)
    # the lesson shows it right after the sentence about the chord
    import nbformat

    nb = nbformat.read(os.path.join(os.path.dirname(__file__), "..", "notebooks",
                                    "01_the_problem.ipynb"), 4)  # fmt: skip
    ids = [c.id for c in nb.cells]
    k = ids.index("l1-chord")
    assert "straight **chord**" in nb.cells[k - 1].source
    assert "figures.chord_and_arc(np.deg2rad(90))" in nb.cells[k].source


def _decode(b64):
    return np.asarray(Image.open(io.BytesIO(base64.b64decode(b64))).convert("RGBA"))


def test_picture_shows_as_a_png_with_a_one_line_description(tmp_path):
    pic = figures.stretch_ellipse([[2.0, 1.0], [1.0, 2.0]])
    data, meta = pic._repr_mimebundle_()
    assert set(data) == {"image/png", "text/html", "text/plain"}  # the <img> has the alt
    assert "\n" not in data["text/plain"] and "3.00" in data["text/plain"]
    img = _decode(data["image/png"])
    assert img.shape == (pic.scene.height, pic.scene.width, 4)
    # the PNG is the scene as matplotlib paints it
    assert_allclose(img, mpl.rgba(pic.scene), atol=2)
    # shown at half its painted size: sharp on HiDPI screens
    half = {"width": pic.scene.width // 2, "height": pic.scene.height // 2}
    assert meta["image/png"] == {**half, "alt": data["text/plain"]}  # its alt says what it is
    # the ellipse is drawn where S takes e1: the pixel there has the stretch colour
    x, y = np.round(pic.scene["S"].to_pixels([2.0, 1.0])).astype(int)
    want = np.array([int(ROLE["stretch"][i : i + 2], 16) for i in (1, 3, 5)])
    patch = img[y - 2 : y + 3, x - 2 : x + 3, :3].reshape(-1, 3).astype(int)
    assert np.abs(patch - want).sum(axis=1).min() < 40
    path = pic.savefig(tmp_path / "ellipse.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "Picture" in repr(pic)


def test_newton_picture_and_its_file(tmp_path):
    R, S, H = p2.polar_newton([[2.0, 1.0], [0.0, 1.0]], history=True)
    pic = figures.newton_convergence(H)
    data, _ = pic._repr_mimebundle_()
    assert data["text/plain"].startswith(f"Newton convergence over {len(H) - 1} steps")
    assert _decode(data["image/png"]).shape[:2] == (pic.scene.height, pic.scene.width)
    pic.savefig(tmp_path / "newton.svg")
    assert "<svg" in (tmp_path / "newton.svg").read_text()[:500]


def test_pictures_are_not_registered_with_pyplot():
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    figures.stretch_ellipse(np.eye(2)).png()
    figures.newton_convergence(p2.polar_newton(2 * np.eye(2), history=True)[2]).png()
    assert plt.get_fignums() == before


def test_pictures_need_no_widgets():
    code = (
        "import sys, polar2d.scene, polar2d.figures\n"
        "pic = polar2d.figures.stretch_ellipse([[2.0, 1.0], [1.0, 2.0]])\n"
        "pic._repr_mimebundle_()\n"
        "print([m for m in ('ipympl', 'ipywidgets', 'ipycanvas') if m in sys.modules])\n"
    )
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["[]"]


def test_no_lesson_needs_ipympl():
    import json
    from pathlib import Path as FilePath

    notebooks = sorted((FilePath(__file__).parents[1] / "notebooks").glob("*.ipynb"))
    assert notebooks
    for nb in notebooks:
        cells = json.loads(nb.read_text(encoding="utf-8"))["cells"]
        src = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
        assert "%matplotlib" not in src and "polar2d.plotting" not in src, nb.name
        assert "import plotting" not in src, nb.name

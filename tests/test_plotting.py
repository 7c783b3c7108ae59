"""The figures: built once, updated in place, showing the right numbers."""

import os
import subprocess
import sys

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import plotting, shapes

from .conftest import needs_ipympl

R90 = np.array([[0.0, -1.0], [1.0, 0.0]])
M_KNOB = np.array([[0.8, -1.3], [1.0, 0.5]])


pytestmark = pytest.mark.usefixtures("agg_canvas")


def _count_draws(fig):
    calls = []
    original = fig.canvas.draw_idle
    fig.canvas.draw_idle = lambda *a, **k: (calls.append(1), original(*a, **k))
    return calls


def _pixels(fig):
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba()).copy()


# --------------------------------------------------------------------------- knob


def test_knob_theta_moves_only_the_rotated_shape_and_markers():
    k = plotting.KnobFigure(M_KNOB, 0.0)
    draws = _count_draws(k.fig)
    before_R = k.shape_R.points()
    before_M = k.shape_M.points()
    before_dot = np.array(k.res_now.get_xydata())
    lims = [ax.get_xlim() + ax.get_ylim() for ax in (k.ax_shape, k.ax_res, k.ax_circ)]
    k.update(theta=np.radians(40.0))
    assert not np.allclose(k.shape_R.points(), before_R)
    assert_allclose(k.shape_M.points(), before_M)  # M did not change: not redrawn
    assert not np.allclose(k.res_now.get_xydata(), before_dot)
    assert_allclose(k.res_now.get_xydata(), [[40.0, p2.knob_residual(M_KNOB, np.radians(40))]])
    assert_allclose(k.vec_now.get_xydata()[1], [np.cos(np.radians(40)), np.sin(np.radians(40))])
    assert [ax.get_xlim() + ax.get_ylim() for ax in (k.ax_shape, k.ax_res, k.ax_circ)] == lims
    assert draws == [1]
    assert "40.0°" in k.res_text.get_text()


def test_knob_rotated_shape_is_the_letter_under_R_theta():
    k = plotting.KnobFigure(M_KNOB, 0.3)
    assert_allclose(k.shape_R.points(), shapes.letter_f() @ p2.rotation(0.3).T)
    assert_allclose(k.shape_M.points(), shapes.letter_f() @ M_KNOB.T)


def test_knob_marks_atan2_solution_and_the_other_zero():
    k = plotting.KnobFigure(M_KNOB, 0.0)
    m11, m12, m21, m22 = M_KNOB.ravel()
    star = np.degrees(np.arctan2(m21 - m12, m11 + m22))
    assert_allclose(k.res_star.get_xydata(), [[star, 0.0]])
    other = k.res_other.get_xydata()[0, 0]
    assert_allclose(abs(other - star), 180.0)
    assert -180.0 <= other <= 180.0
    # the curve is r(theta) over a full turn and vanishes at both marks
    x, y = k.res_curve.get_data()
    assert x[0] == -180.0 and x[-1] == 180.0
    assert_allclose(y, p2.knob_residual(M_KNOB, np.radians(x)))
    assert_allclose(p2.knob_residual(M_KNOB, np.radians([star, other])), 0.0, atol=1e-12)
    # the unit vector is (m11 + m22, m21 - m12) normalised
    v = np.array([m11 + m22, m21 - m12])
    assert_allclose(k.vec_star.get_xydata()[1], v / np.linalg.norm(v))


def test_knob_update_matrix_changes_curve_and_marks():
    k = plotting.KnobFigure(M_KNOB, 0.0)
    y_before = k.res_curve.get_ydata().copy()
    k.update(M=R90)
    assert not np.allclose(k.res_curve.get_ydata(), y_before)
    assert_allclose(k.res_star.get_xydata(), [[90.0, 0.0]])
    assert_allclose(k.shape_M.points(), shapes.letter_f() @ R90.T)


def test_knob_degenerate_shows_the_note_and_hides_theta_star():
    k = plotting.KnobFigure(M_KNOB, 0.0)
    assert not k.degenerate and not k.degenerate_text.get_visible()
    k.update(M=[[1.0, 0.0], [0.0, -1.0]])
    assert k.degenerate
    assert k.degenerate_text.get_visible()
    assert not k.res_star.get_visible() and not k.vec_star.get_visible()
    assert_allclose(k.res_curve.get_ydata(), 0.0, atol=1e-15)


def test_knob_pixels_change_with_theta():
    k = plotting.KnobFigure(M_KNOB, 0.0)
    a = _pixels(k.fig)
    k.update(theta=1.0)
    b = _pixels(k.fig)
    assert a.shape == b.shape == (360, 800, 4)
    assert (a != b).any(axis=-1).sum() > 500


def test_figures_do_not_autoscale():
    k = plotting.KnobFigure(M_KNOB, 0.0)
    f = plotting.InterpFigure(np.eye(2), R90, 0.0)
    for ax in k.fig.axes + f.fig.axes:
        assert not ax.get_autoscale_on()
    assert k.ax_shape.get_aspect() == 1.0 and f.ax_lerp.get_aspect() == 1.0


# --------------------------------------------------------------------------- interpolation


def test_interp_t_moves_both_shapes_and_keeps_limits():
    f = plotting.InterpFigure(np.eye(2), R90, 0.0)
    draws = _count_draws(f.fig)
    lerp0 = f.panels["lerp"]["now"].points()
    polar0 = f.panels["polar"]["now"].points()
    start0 = f.panels["lerp"]["start"].points()
    lims = (f.ax_lerp.get_xlim(), f.ax_lerp.get_ylim())
    f.update(t=0.5)
    assert not np.allclose(f.panels["lerp"]["now"].points(), lerp0)
    assert not np.allclose(f.panels["polar"]["now"].points(), polar0)
    assert_allclose(f.panels["lerp"]["start"].points(), start0)
    assert (f.ax_lerp.get_xlim(), f.ax_lerp.get_ylim()) == lims
    assert f.ax_polar.get_xlim() == f.ax_lerp.get_xlim()  # same limits side by side
    assert draws == [1]


def test_interp_shrink_is_in_the_drawn_shapes_and_the_area_plot():
    f = plotting.InterpFigure(np.eye(2), R90, 0.5)
    area_f = shapes.polygon_area(shapes.letter_f())
    assert_allclose(shapes.polygon_area(f.panels["lerp"]["now"].points()), 0.5 * area_f)
    assert_allclose(shapes.polygon_area(f.panels["polar"]["now"].points()), area_f)
    assert_allclose([f.det_lerp, f.det_polar], [0.5, 1.0])
    assert_allclose(f.det_lerp_dot.get_xydata(), [[0.5, 0.5]])
    assert_allclose(f.det_polar_dot.get_xydata(), [[0.5, 1.0]])
    assert_allclose(f.t_line.get_xdata(), [0.5, 0.5])
    ts, dets = f.det_lerp_curve.get_data()
    assert_allclose(dets, (1 - ts) ** 2 + ts**2, atol=1e-12)  # det((1-t) I + t R90)
    assert_allclose(f.det_polar_curve.get_ydata(), 1.0)


def test_interp_half_turn_collapses_the_lerp_to_a_point():
    f = plotting.InterpFigure(np.eye(2), -np.eye(2), 0.5)
    assert_allclose(f.panels["lerp"]["now"].points(), 0.0, atol=1e-15)
    assert_allclose(f.det_polar, 1.0)


def test_interp_ghosts_toggle():
    f = plotting.InterpFigure(np.eye(2), R90, 0.0)
    ghosts = f.panels["lerp"]["ghosts"] + f.panels["polar"]["ghosts"]
    assert len(ghosts) == 6 and not any(g.artist.get_visible() for g in ghosts)
    f.update(ghosts=True)
    assert all(g.artist.get_visible() for g in ghosts)
    half = f.panels["lerp"]["ghosts"][1].points()
    assert_allclose(half, shapes.letter_f() @ p2.lerp(np.eye(2), R90, 0.5).T)
    f.set_ghosts(False)
    assert not any(g.artist.get_visible() for g in ghosts)


def test_interp_new_end_moves_outlines_and_curves():
    f = plotting.InterpFigure(np.eye(2), R90, 0.3)
    end0 = f.panels["polar"]["end"].points()
    f.update(M1=np.diag([2.0, 0.5]))
    assert not np.allclose(f.panels["polar"]["end"].points(), end0)
    assert_allclose(f.det_polar_curve.get_ydata()[-1], 1.0)
    assert_allclose(f.t, 0.3)


def test_interp_affine_grid_and_translation():
    A1 = np.array([[0.0, -2.0, 3.0], [2.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    f = plotting.InterpFigure(np.eye(3), A1, 1.0, shape=shapes.unit_grid())
    pts = f.panels["polar"]["now"].points()
    ok = np.isfinite(pts).all(axis=1)
    assert_allclose(pts[ok], shapes.transform(A1, np.vstack(shapes.unit_grid())), atol=1e-12)
    x0, x1 = f.ax_lerp.get_xlim()
    y0, y1 = f.ax_lerp.get_ylim()
    assert x0 <= pts[ok, 0].min() and pts[ok, 0].max() <= x1
    assert y0 <= pts[ok, 1].min() and pts[ok, 1].max() <= y1


def test_interp_rejects_bad_shape():
    with pytest.raises(ValueError, match="shape"):
        plotting.InterpFigure(np.eye(2), R90, 0.0, shape="star")


# --------------------------------------------------------------------------- S, TRS, Newton


def test_symmetric_ellipse_has_the_principal_axes():
    art = plotting.draw_symmetric([[2.0, 1.0], [1.0, 2.0]])
    assert_allclose(art.eigenvalues, [3.0, 1.0])
    u = np.array([1.0, 1.0]) / np.sqrt(2)
    w = np.array([1.0, -1.0]) / np.sqrt(2)
    ends0 = art.axes[0].get_xydata()
    ends1 = art.axes[1].get_xydata()
    assert_allclose(sorted(map(tuple, ends0)), sorted(map(tuple, [-3 * u, 3 * u])), atol=1e-12)
    assert_allclose(sorted(map(tuple, ends1)), sorted(map(tuple, [-w, w])), atol=1e-12)
    # every ellipse point x satisfies x^T S^-2 x = 1
    S = np.array([[2.0, 1.0], [1.0, 2.0]])
    E = art.ellipse.get_xydata()
    Si = np.linalg.inv(S)
    assert_allclose(np.einsum("ni,ij,nj->n", E, Si @ Si, E), 1.0)


def test_symmetric_negative_eigenvalue_is_dashed_and_updates_in_place():
    art = plotting.draw_symmetric(np.diag([2.0, 1.0]))
    line = art.axes[1]
    assert art.axes[0].get_linestyle() == "-" and line.get_linestyle() == "-"
    art.update(np.diag([2.0, -0.5]))
    assert art.axes[1] is line
    assert line.get_linestyle() == "--"
    assert_allclose(np.abs(line.get_xydata()), [[0.0, 0.5], [0.0, 0.5]], atol=1e-12)
    assert "-0.50" in art.labels[1].get_text()


def test_trs_figure_shows_the_read_off_failing_on_a_shear():
    f = plotting.TRSFigure([[1.0, 1.0, 1.5], [0.0, 1.0, 0.5], [0.0, 0.0, 1.0]])
    assert abs(f.orthogonality) > 0.5
    assert "not a rotation" in f.trs_text.get_text()
    assert_allclose(f.shape_trs.points(), shapes.letter_f() @ f.R_trs.T)
    assert p2.is_rotation(f.R_polar)
    f.update([[0.0, -2.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # rotation, scale, move
    assert abs(f.orthogonality) < 1e-12
    assert_allclose(f.R_trs, R90, atol=1e-12)


def test_newton_convergence_plot():
    R, S, H = p2.polar_newton([[3.0, 1.0], [0.5, 0.2]], history=True)
    view = plotting.newton_convergence(H)
    k, d = view.def_line.get_data()
    assert len(k) == len(H)
    assert d[0] > 1.0 and d[-1] < 1e-12
    assert view.errors[-1] <= 1e-16 and view.errors[0] > 1.0
    with pytest.raises(ValueError, match="history"):
        plotting.newton_convergence(np.zeros((3, 2)))


# --------------------------------------------------------------------------- canvases


def test_figures_draw_into_given_axes():
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3)
    k = plotting.KnobFigure(M_KNOB, 0.4, ax=axes)
    assert k.fig is fig and k.ax_res is axes[1]
    assert_allclose(k.shape_R.points(), shapes.letter_f() @ p2.rotation(0.4).T)
    fig2, axes2 = plt.subplots(1, 3)
    f = plotting.InterpFigure(np.eye(2), R90, 0.5, ax=axes2)
    assert f.fig is fig2 and len(fig2.axes) == 3
    fig3, axes3 = plt.subplots(1, 2)
    t = plotting.TRSFigure(np.eye(3), ax=axes3)
    assert t.ax_R is axes3[1]
    fig4, ax4 = plt.subplots()
    art = plotting.draw_symmetric(np.eye(2), ax=ax4)
    assert art.fig is fig4 and not art.own_figure
    plt.close("all")


def test_figures_are_not_registered_with_pyplot():
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    plotting.KnobFigure(M_KNOB, 0.0)
    plotting.InterpFigure(np.eye(2), R90, 0.0)
    assert plt.get_fignums() == before


def test_ipympl_canvas_is_a_quiet_widget(monkeypatch):
    needs_ipympl()
    fig = plotting.new_figure(canvas="ipympl")
    Canvas = plotting._ipympl_backend().Canvas  # a plain import would switch pyplot's backend

    assert isinstance(fig.canvas, Canvas)
    assert plotting.figure_widget(fig) is fig.canvas
    c = fig.canvas
    assert (c.header_visible, c.footer_visible, c.toolbar_visible, c.resizable) == (
        False,
        False,
        False,
        False,
    )
    assert tuple(c.get_width_height()) == (800, 360)
    monkeypatch.setenv("POLAR2D_CANVAS", "ipympl")
    k = plotting.KnobFigure(M_KNOB, 0.0)
    assert isinstance(k.fig.canvas, Canvas)
    assert k.fig.canvas._data_url is None
    # placed in a layout, it carries a first picture a browser view can show at once
    assert plotting.figure_widget(k.fig) is k.fig.canvas
    assert k.fig.canvas._data_url.startswith("data:image/png;base64,iVBOR")
    assert k.fig.canvas._size == (800.0, 360.0)
    k.update(theta=0.5)  # draw_idle only sends a message; no front end needed
    # a draw before any browser view keeps a picture a later view can load
    k.fig.canvas.draw()
    assert k.fig.canvas._data_url.startswith("data:image/png;base64,iVBOR")
    k.update(theta=0.9)
    k.fig.canvas.draw()  # the fast path too
    assert k.fig.canvas._data_url.startswith("data:image/png;base64,iVBOR")
    # the first picture came from savefig, not from a canvas draw: the first canvas
    # draw above was the full one, the second the fast one
    assert k.draw_counts == {"full": 1, "fast": 1}


def test_ipympl_canvas_leaves_the_pyplot_backend_and_figures_alone():
    needs_ipympl()
    code = (
        "import matplotlib.pyplot as plt\n"
        "fig = plt.figure()\n"
        "from polar2d import plotting\n"
        "f = plotting.new_figure(canvas='ipympl')\n"
        "import matplotlib, sys\n"
        "assert 'ipympl' in type(f.canvas).__module__, type(f.canvas)\n"
        "print(matplotlib.get_backend(), plt.get_fignums())\n"
    )
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env=env,
        check=True,
        timeout=120,
    )
    assert out.stdout.split() == ["Agg", "[1]"]


def test_agg_canvas_widget_gets_new_pictures():
    k = plotting.KnobFigure(M_KNOB, 0.0)
    w = plotting.figure_widget(k.fig)
    w.add_class("p2-knob-figure")
    assert "p2-knob-figure" in k.fig.canvas._dom_classes
    first = w.value
    assert first[:8] == b"\x89PNG\r\n\x1a\n"
    k.update(theta=1.2)
    assert w.value != first


def test_presentation_makes_fonts_and_lines_bigger():
    small = plotting.InterpFigure(np.eye(2), R90, 0.0)
    plotting.set_presentation(True)
    big = plotting.InterpFigure(np.eye(2), R90, 0.0)
    assert big.ax_area.title.get_fontsize() > small.ax_area.title.get_fontsize()
    assert (
        big.panels["lerp"]["now"].artist.get_linewidth()
        > small.panels["lerp"]["now"].artist.get_linewidth()
    )
    w, h = big.fig.canvas.get_width_height()
    assert w <= 1000 and h <= 450  # still a modest pixel size


# --------------------------------------------------------------------------- fast redraws


@pytest.mark.parametrize("which", ["knob", "interp"])
def test_fast_redraw_matches_a_full_redraw(which):
    if which == "knob":
        view = plotting.KnobFigure(M_KNOB, 0.0)
        move = {"theta": 1.1}
    else:
        view = plotting.InterpFigure(np.eye(2), R90, 0.0, ghosts=True)
        move = {"t": 0.6}
    canvas = view.fig.canvas
    canvas.draw()
    first = np.asarray(canvas.buffer_rgba()).copy()
    full_before = view.draw_counts["full"]
    events = []
    canvas.mpl_connect("draw_event", events.append)
    view.update(**move)  # Agg: draw_idle draws now, by the fast path
    assert view.draw_counts["full"] == full_before
    assert len(events) == 1  # a fast draw still announces itself
    fast = np.asarray(canvas.buffer_rgba()).copy()
    view.static_dirty = True
    canvas.draw()
    full = np.asarray(canvas.buffer_rgba()).copy()
    assert (fast != first).any(axis=-1).sum() > 300  # the picture moved
    # the same picture (up to where a moving artist now lies over a static one)
    differ = (fast != full).any(axis=-1).mean()
    assert differ < 0.005


def test_changing_the_matrix_triggers_a_full_redraw():
    view = plotting.KnobFigure(M_KNOB, 0.0)
    view.fig.canvas.draw()
    full = view.draw_counts["full"]
    view.update(theta=0.2)
    assert view.draw_counts["full"] == full
    view.update(M=R90)
    assert view.draw_counts["full"] == full + 1
    y = view.res_curve.get_ydata()
    assert_allclose(y, p2.knob_residual(R90, np.radians(view.res_curve.get_xdata())))


def test_savefig_still_draws_the_moving_artists(tmp_path):
    view = plotting.InterpFigure(np.eye(2), R90, 0.5)
    view.update(t=0.5)
    from PIL import Image

    view.savefig(tmp_path / "a.png")
    view.panels["lerp"]["now"].artist.set_visible(False)
    view.panels["polar"]["now"].artist.set_visible(False)
    view.savefig(tmp_path / "b.png")
    a = np.asarray(Image.open(tmp_path / "a.png"))
    b = np.asarray(Image.open(tmp_path / "b.png"))
    assert (a != b).any(axis=-1).sum() > 1000

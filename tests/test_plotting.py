"""The figures students keep (matplotlib, ipympl or Agg): built once, updated in place."""

import os
import subprocess
import sys

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import _figure_canvas, plotting

from .conftest import needs_ipympl

pytestmark = pytest.mark.usefixtures("agg_canvas")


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


def test_newton_convergence_plot():
    R, S, H = p2.polar_newton([[3.0, 1.0], [0.5, 0.2]], history=True)
    view = plotting.newton_convergence(H)
    k, d = view.def_line.get_data()
    assert len(k) == len(H)
    assert d[0] > 1.0 and d[-1] < 1e-12
    assert view.errors[-1] <= 1e-16 and view.errors[0] > 1.0
    with pytest.raises(ValueError, match="history"):
        plotting.newton_convergence(np.zeros((3, 2)))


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


def test_figures_draw_into_given_axes():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    art = plotting.draw_symmetric(np.eye(2), ax=ax)
    assert art.fig is fig and not art.own_figure
    fig2, ax2 = plt.subplots()
    view = plotting.newton_convergence(p2.polar_newton(np.eye(2) * 2, history=True)[2], ax=ax2)
    assert view.fig is fig2
    plt.close("all")


def test_figures_are_not_registered_with_pyplot():
    import matplotlib.pyplot as plt

    before = plt.get_fignums()
    plotting.draw_symmetric([[2.0, 1.0], [1.0, 2.0]])
    plotting.newton_convergence(p2.polar_newton([[2.0, 1.0], [0.0, 1.0]], history=True)[2])
    assert plt.get_fignums() == before


def test_ipympl_canvas_is_a_quiet_widget_with_a_first_picture():
    needs_ipympl()
    fig = plotting.new_figure(canvas="ipympl")
    Canvas = (
        _figure_canvas._ipympl_backend().Canvas
    )  # a plain import would switch pyplot's backend

    c = fig.canvas
    assert isinstance(c, Canvas)
    assert (c.header_visible, c.footer_visible, c.toolbar_visible, c.resizable) == (
        False,
        False,
        False,
        False,
    )
    assert tuple(c.get_width_height()) == (800, 360)
    assert c._data_url is None
    # placed in a layout, it carries a first picture a browser view can show at once
    assert plotting.figure_widget(fig) is c
    assert c._data_url.startswith("data:image/png;base64,iVBOR")
    assert c._size == (800.0, 360.0)


def test_agg_canvas_widget_gets_new_pictures():
    art = plotting.draw_symmetric(np.diag([2.0, 1.0]))
    w = plotting.figure_widget(art.fig)
    w.add_class("p2-symmetric")
    assert "p2-symmetric" in art.fig.canvas._dom_classes
    first = w.value
    assert first[:8] == b"\x89PNG\r\n\x1a\n"
    art.update(np.diag([2.0, -0.5]))
    assert w.value != first


def test_presentation_makes_fonts_and_lines_bigger():
    H = p2.polar_newton([[2.0, 1.0], [0.0, 1.0]], history=True)[2]
    small = plotting.newton_convergence(H)
    plotting.set_presentation(True)
    big = plotting.newton_convergence(H)
    assert big.ax.title.get_fontsize() > small.ax.title.get_fontsize()
    assert big.err_line.get_linewidth() > small.err_line.get_linewidth()

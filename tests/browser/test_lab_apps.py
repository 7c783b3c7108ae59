"""The live apps in JupyterLab: hotkeys that leave Lab's shortcuts alone, and dragging.

- The lecture demo's keys work while the pointer is over it, and then Lab's command
  mode shortcuts ("1" makes a markdown heading, "r" a raw cell) must not fire;
  with the pointer elsewhere the keys do nothing to the demo.
- Hands on the picture (issue 10, point 8): dragging the tip of a column arrow of M
  (knob explorer) or M1 (interpolation explorer) changes the matrix entries and the
  readouts. Tip positions come from the app's own scene (``figure.handle_at`` /
  ``p_shape.to_pixels``), built here in Python for the matrix the boxes show.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from . import harness
from .conftest import require_widgets
from .test_lab import assert_clean, run_notebook, shooter

pytestmark = pytest.mark.browser


def cell_types(page) -> list[str]:
    return page.evaluate(
        """() => [...document.querySelectorAll(
                '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook .jp-Cell')]
            .map(c => c.classList.contains('jp-MarkdownCell') ? 'markdown'
                 : c.classList.contains('jp-RawCell') ? 'raw'
                 : c.classList.contains('jp-CodeCell') ? 'code' : 'other')"""
    )


def command_mode(page) -> None:
    """Select the first cell in command mode (where Lab's one-key shortcuts live)."""
    page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Cell .jp-InputPrompt").first.click()
    page.keyboard.press("Escape")
    page.wait_for_function(
        """() => { const nb = document.querySelector(
                '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook');
            return nb && nb.classList.contains('jp-mod-commandMode')
                && !document.activeElement.closest('.cm-editor'); }""",
        timeout=5_000,
    )


def t_shown(app) -> float:
    return float(app.locator(".p2-t .widget-readout").first.inner_text().strip())


def preset_shown(app) -> str:
    return app.locator(".p2-preset select").first.evaluate(
        "s => s.options[s.selectedIndex].text.replace(/\\u00a0/g, ' ')"
    )


def wait_for(fn, want, timeout=5.0):
    deadline = time.monotonic() + timeout
    got = fn()
    while time.monotonic() < deadline and got != want:
        time.sleep(0.05)
        got = fn()
    return got


def test_lecture_demo_keys_in_lab(lab_page, lab_server, shots):
    from polar2d.presets import PRESETS

    names = list(PRESETS)
    page = lab_page
    run_notebook(page, lab_server, "zz_browser_lecture.ipynb")
    assert_clean(page, "lecture demo in Lab", console=False)
    app = page.locator(".p2-lecture").first
    canvas = app.locator("canvas.p2-lecture-figure").first
    canvas.scroll_into_view_if_needed()
    harness.wait_canvases_painted(page)
    shoot = shooter(page, shots, "lab-lecture-demo", app)
    command_mode(page)
    types = cell_types(page)
    assert wait_for(lambda: t_shown(app), 0.0) == 0.0

    # pointer over the demo: its keys
    canvas.hover()
    before = harness.wait_pixels_stable(canvas)
    page.keyboard.press("ArrowRight")
    assert wait_for(lambda: t_shown(app), 0.05) == pytest.approx(0.05), (
        f"→ with the pointer over the demo: t shows {t_shown(app)}, not 0.05"
    )
    assert harness.wait_pixels_change(canvas, before) != before, "→ did not redraw the demo"

    page.keyboard.press("3")
    assert wait_for(lambda: preset_shown(app), names[2]) == names[2], "3: no preset change"
    page.keyboard.press("1")
    assert wait_for(lambda: preset_shown(app), names[0]) == names[0], (
        f"1 over the demo chose {preset_shown(app)!r}, not {names[0]!r}"
    )
    page.wait_for_timeout(300)
    assert cell_types(page) == types, f"1 set off Lab's 'markdown heading': {cell_types(page)}"
    px = harness.wait_pixels_stable(canvas)
    page.keyboard.press("s")
    assert harness.wait_pixels_change(canvas, px) != px, "s over the demo did not snap θ"
    shoot("keys")
    page.keyboard.press("r")
    assert wait_for(lambda: t_shown(app), 0.0) == 0.0, "r over the demo did not reset t"
    assert wait_for(lambda: preset_shown(app), "rotation 180°") == "rotation 180°"
    page.wait_for_timeout(300)
    assert cell_types(page) == types, f"r set off Lab's 'raw cell': {cell_types(page)}"
    # Lab never saw the keys: still in command mode, no cell was added or changed
    assert page.evaluate(
        """() => document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook')
                 .classList.contains('jp-mod-commandMode')"""
    ), "the notebook left command mode"

    # pointer away from the demo (over the notebook's first cell): the keys do nothing
    page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Cell .jp-InputPrompt").first.hover()
    page.keyboard.press("ArrowRight")
    page.keyboard.press("ArrowRight")
    page.wait_for_timeout(1000)
    assert t_shown(app) == 0.0, f"→ with the pointer away from the demo moved t to {t_shown(app)}"
    assert cell_types(page) == types

    # a click on the demo (not on a control) gives it focus: then the keys work with
    # the pointer elsewhere
    app.locator(".p2-keys-legend").first.click()
    assert page.evaluate("() => !!document.activeElement.closest('.p2-app')"), (
        "a click on the demo did not focus it"
    )
    page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Cell .jp-InputPrompt").first.hover()
    page.keyboard.press("ArrowRight")
    assert wait_for(lambda: t_shown(app), 0.05) == pytest.approx(0.05), (
        f"→ with the demo focused (pointer away): t shows {t_shown(app)}, not 0.05"
    )
    page.keyboard.press("1")
    assert wait_for(lambda: preset_shown(app), names[0]) == names[0]
    page.wait_for_timeout(300)
    assert cell_types(page) == types, f"1 (demo focused) changed a cell: {cell_types(page)}"
    assert_clean(page, "lecture demo in Lab")


def read_matrix(values, offset=0) -> np.ndarray:
    return np.array(values[offset : offset + 4], dtype=float).reshape(2, 2)


def drag_tip(page, canvas, panel, tip, target) -> None:
    """Drag from data point ``tip`` to data point ``target`` of ``panel``."""
    start = panel.to_pixels(np.asarray(tip, dtype=float))
    end = panel.to_pixels(np.asarray(target, dtype=float))
    harness.drag_on_canvas(page, canvas, start, end)


def open_app(page, lab_server, notebook, figure_cls, name):
    """Run ``notebook`` in Lab; the app holding ``figure_cls`` and its painted canvas."""
    run_notebook(page, lab_server, notebook)
    assert_clean(page, name, console=False)
    app = harness.app_root(page, figure_cls)
    canvas = harness.figure_canvas(app, figure_cls)
    canvas.scroll_into_view_if_needed()
    harness.wait_canvases_painted(page)
    return app, canvas


def test_drag_knob_explorer(lab_page, lab_server, shots):
    """Drag the tip of Me₁: m11 and m21 follow, m12 and m22 stay, r(θ) changes."""
    require_widgets()
    from polar2d.apps.knob import knob_explorer

    page = lab_page
    app, canvas = open_app(
        page, lab_server, "zz_browser_knob.ipynb", "p2-knob-figure", "knob explorer"
    )
    shoot = shooter(page, shots, "lab-knob-drag", app)
    M = read_matrix(harness.matrix_entries(app))
    scene = knob_explorer(M).model  # the same picture, in Python: where the tips are
    assert canvas.evaluate("c => [c.width, c.height]") == [scene.scene.width, scene.scene.height]
    residual = app.locator(".p2-residual").first.inner_text()
    before_px = harness.wait_pixels_stable(canvas)
    shoot("before")

    # a press far from both tips drags nothing
    centre = scene.p_shape.to_pixels(np.zeros(2))
    assert scene.handle_at(*centre) is None
    harness.drag_on_canvas(page, canvas, centre, centre + [60, -60], steps=5)
    page.wait_for_timeout(800)
    assert np.allclose(read_matrix(harness.matrix_entries(app)), M), "a drag off the tips moved M"

    target = np.array([1.0, 0.5])
    tip = M[:, 0]
    assert scene.handle_at(*scene.p_shape.to_pixels(tip)) == 0
    drag_tip(page, canvas, scene.p_shape, tip, target)
    took = harness.wait_kernel_quiet(page)
    after = read_matrix(harness.matrix_entries(app))
    print(f"knob drag: the kernel was done after {took:.1f}s")
    print(f"knob drag: M {M.tolist()} -> {after.tolist()} (aimed at m11, m21 = {target})")
    assert not np.allclose(after[:, 0], M[:, 0]), "dragging Me₁'s tip did not change m11, m21"
    assert np.allclose(after[:, 0], target, atol=0.051), (
        f"Me₁ was dropped at {target} but the entries say {after[:, 0]}"
    )
    assert np.allclose(after[:, 1], M[:, 1]), f"dragging Me₁ changed m12, m22: {after}"
    new_residual = harness.wait_text_change(app.locator(".p2-residual").first, residual)
    assert new_residual != residual, f"r(θ) stayed {residual} after the drag"
    assert harness.wait_pixels_change(canvas, before_px) != before_px
    shoot("after")
    assert_clean(page, "knob explorer drag")


def drag_interp_m1(page, lab_server, shots, target, label) -> tuple:
    """Open the interpolation explorer, drag M1e₁'s tip in the polar panel to data
    point ``target`` (in the panel's limits at mouse down); returns the ends before
    and after and the readouts."""
    require_widgets()
    from polar2d.apps.interp import interp_explorer

    app, canvas = open_app(
        page, lab_server, "zz_browser_interp.ipynb", "p2-interp-figure", "interp explorer"
    )
    shoot = shooter(page, shots, f"lab-interp-drag-{label}", app)
    values = harness.matrix_entries(app)
    assert len(values) == 8, f"expected M0 and M1 boxes (8), found {len(values)}"
    M0, M1 = read_matrix(values), read_matrix(values, 4)
    scene = interp_explorer(M0, M1).model
    readout = app.locator(".p2-readout").first.inner_text()
    before_px = harness.wait_pixels_stable(canvas)
    tip = M1[:, 0]
    assert scene.handle_at(*scene.p_polar.to_pixels(tip)) == 0
    drag_tip(page, canvas, scene.p_polar, tip, target)
    took = harness.wait_kernel_quiet(page)
    after = harness.matrix_entries(app)
    print(f"interp drag: the kernel was done after {took:.1f}s")
    A0, A1 = read_matrix(after), read_matrix(after, 4)
    print(f"interp drag: M1 {M1.tolist()} -> {A1.tolist()} (aimed at {target})")
    new = harness.wait_text_change(app.locator(".p2-readout").first, readout)
    after_px = harness.wait_pixels_change(canvas, before_px)
    shoot("after")
    return M0, M1, A0, A1, readout, new, before_px, after_px


def test_drag_interp_explorer(lab_page, lab_server, shots):
    """Drag the tip of M1e₁ in the polar panel: M1's first column follows, M0 stays,
    the readout (det M1, and the blends) follows."""
    target = np.array([0.4, 1.1])  # inside the panel's start limits (no rescale)
    M0, M1, A0, A1, readout, new, before_px, after_px = drag_interp_m1(
        lab_page, lab_server, shots, target, "near"
    )
    assert not np.allclose(A1, M1), "dragging M1e₁'s tip did not change M1"
    assert np.allclose(A0, M0), f"dragging M1e₁ changed M0: {A0}"
    assert np.allclose(A1[:, 0], target, atol=0.051), (
        f"M1e₁ was dropped at {target} but M1's first column says {A1[:, 0]}"
    )
    assert np.allclose(A1[:, 1], M1[:, 1]), f"dragging M1e₁ changed M1's second column: {A1}"
    assert harness.numbers_in(new) != harness.numbers_in(readout), "the readout did not follow"
    assert after_px != before_px, "the picture did not follow the drag"
    assert_clean(lab_page, "interp explorer drag")


def test_drag_interp_tip_stays_under_the_pointer(lab_page, lab_server, shots):
    """A drag that needs more room: the tip must still end where it was dropped (the
    axes hold still during a drag and fit the new matrix when the button is let go)."""
    target = np.array([0.6, 1.2])  # the F under this M1 needs limits ±2
    _, _, _, A1, *_ = drag_interp_m1(lab_page, lab_server, shots, target, "far")
    assert np.allclose(A1[:, 0], target, atol=0.051), (
        f"M1e₁ was dropped at {target} but M1's first column says {A1[:, 0]}"
    )

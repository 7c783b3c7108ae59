"""The skinning explorer in JupyterLab: drag the hand, fold the arm, play the bend.

The hand's position comes from the app's own scene, built here in Python for the same
state. Keys go to the app (the pointer over it) and never to the notebook: the cells
stay as they were.
"""

from __future__ import annotations

import numpy as np
import pytest

from . import harness
from .test_lab import assert_clean, run_notebook, shooter
from .test_lab_apps import cell_types, wait_for

pytestmark = pytest.mark.browser


def phi_shown(app) -> float:
    return float(app.locator(".p2-phi .widget-readout").first.inner_text().strip())


def test_skin_explorer_drag_fold_and_play_in_lab(lab_page, lab_server, shots):
    from polar2d.apps.skin import skin_explorer

    page = lab_page
    name = "zz_browser_skin.ipynb"
    harness.write_notebook(
        lab_server.root / name, ["from polar2d.apps.skin import skin_explorer", "skin_explorer()"]
    )
    run_notebook(page, lab_server, name)
    assert_clean(page, "skin explorer", console=False)
    app = harness.app_root(page, "p2-skin-figure")
    canvas = harness.figure_canvas(app, "p2-skin-figure")
    canvas.scroll_into_view_if_needed()
    harness.wait_canvases_painted(page)
    shoot = shooter(page, shots, "lab-skin", app)
    model = skin_explorer().model  # the same picture in Python: where the hand is
    assert canvas.evaluate("c => [c.width, c.height]") == [model.scene.width, model.scene.height]
    assert phi_shown(app) == 90.0
    before = harness.wait_pixels_stable(canvas)
    shoot("90")

    # drag the hand in the dual panel from straight up to up-and-back (135 degrees)
    p = model.panels["dual"]
    target = model.n.hand + 0.0
    aim = np.array([1.0, 0.0]) + [np.cos(np.radians(135)), np.sin(np.radians(135))]
    harness.drag_on_canvas(page, canvas, p.to_pixels(target), p.to_pixels(aim))
    harness.wait_kernel_quiet(page, quiet=0.8)
    assert wait_for(lambda: phi_shown(app), 135.0) == pytest.approx(135.0, abs=1.0)
    dragged = harness.wait_pixels_change(canvas, before)
    assert dragged != before, "the picture did not follow the drag"
    shoot("dragged")

    # F over the app folds the arm to 180 degrees; the notebook's cells do not change
    types = cell_types(page)
    canvas.hover()
    page.keyboard.press("f")
    assert wait_for(lambda: phi_shown(app), 180.0) == 180.0
    readout = app.locator(".p2-readout").first
    assert "collapsed the elbow to a point" in harness.wait_text_change(readout, "")
    harness.wait_kernel_quiet(page, quiet=0.8)
    shoot("folded")
    page.keyboard.press("c")  # the curves hidden
    page.wait_for_timeout(500)
    assert not app.locator(".p2-curves input").first.is_checked()
    assert cell_types(page) == types, f"a key changed the notebook: {cell_types(page)}"

    # Space plays from the start: phi moves on its own; Space again stops it
    page.keyboard.press("Space")
    page.wait_for_timeout(1500)
    page.keyboard.press("Space")
    harness.wait_kernel_quiet(page, quiet=0.8)
    shown = phi_shown(app)
    assert 0.0 < shown < 180.0, f"Play did not sweep phi from 0 (it shows {shown})"
    page.wait_for_timeout(600)
    assert phi_shown(app) == shown, "Space did not stop Play"
    assert cell_types(page) == types
    assert_clean(page, "skin explorer in Lab")

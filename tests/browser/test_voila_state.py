"""In the browser: a refused custom M1 leaves picture, numbers, menu and box as they were.

Issue 17 ("The slide's state"). The served notebook makes the slide's knob fail to draw
one fine matrix, ``3, 0; 0, 3``, as a huge matrix made it fail (MemoryError after the
numbers were computed); typing it must change nothing that the audience sees but the
message line.
"""

from __future__ import annotations

import pytest

from . import harness
from .test_held_keys import kernel_state
from .test_voila import Demo, assert_console_clean

pytestmark = pytest.mark.browser

NOTEBOOK = "zz_voila_state.ipynb"
CELLS = [
    "import numpy as np\nfrom polar2d.apps.lecture import lecture_demo",
    "demo = lecture_demo('shear')\n"
    "knob, build = demo.model.knob, demo.model.knob._build_live\n\n"
    "def failing(state, numbers, fit, panels):\n"
    "    if np.allclose(state.M, [[3, 0], [0, 3]]):\n"
    "        raise MemoryError('injected: Unable to allocate 33.4 GiB')\n"
    "    return build(state, numbers, fit, panels)\n\n"
    "knob._build_live = failing\ndemo",
]


@pytest.fixture
def demo(browser):
    opened = harness.voila_page(
        NOTEBOOK, lambda server: Demo(browser, server, "1080p"), extra={NOTEBOOK: CELLS}
    )
    with opened as d:
        yield d


def test_a_refused_custom_m1_changes_nothing_but_the_message(demo):
    page = demo.page
    page.locator(".p2-preset select").first.select_option(label="custom…")
    box = page.locator(".p2-custom-m1 input").first
    box.wait_for(state="visible")
    demo.unfocus()
    demo.key("ArrowUp", 2)
    harness.wait_for(lambda: (kernel_state(demo.canvas) or (0, 0))[1] == 10.0)
    good_text, good_px = box.input_value(), demo.digest()
    good_state = kernel_state(demo.canvas)
    assert good_state == (0.0, 10.0), good_state
    box.fill("3, 0; 0, 3")
    box.press("Enter")
    text = harness.wait_message(page)
    print(f"refused custom M1 says: {text!r}")
    assert "MemoryError" in text and "last good" in text, text
    harness.settle(page, 0.8)
    assert demo.digest() == good_px, "the refused M1 changed the slide"
    assert kernel_state(demo.canvas) == good_state, "the refused M1 moved t or θ"
    assert harness.wait_for(lambda: box.input_value() == good_text), box.input_value()
    assert demo.preset_shown() == "custom…"
    box.fill("0, -2; 2, 0")  # the next good matrix shows, and the message goes
    box.press("Enter")
    assert harness.wait_pixels_change(demo.canvas, good_px) != good_px
    assert harness.wait_for(lambda: not page.locator(".p2-message").first.inner_text().strip())
    assert demo.preset_shown() == "custom…"
    assert_console_clean(demo)

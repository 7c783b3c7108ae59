"""Every app as a student sees it in JupyterLab at 1280x800: checked by bounding boxes.

For every registered app (:data:`polar2d.apps.APPS`, but the lecture slide and the
deck, which fill the window) and lesson 2's exercise after Snap, in Lab's default
layout (file browser open):

- nothing is cut off: every control, the canvas and the readouts lie inside the
  output area, which has no horizontal scrollbar; the app fits the notebook's
  visible height (it can be seen whole, without scrolling);
- no two sibling controls overlap; no label wraps ("M =" on one line); no entry box,
  menu or key legend clips its text;
- in Lab's dark theme the highlighted matrix entries, the key legend and the message
  line reach a contrast of 4.5:1 (WCAG), computed from the browser's computed styles;
- Tab and Shift+Tab move the focus out of a focused canvas;
- at 200 % zoom (a 640x400 CSS window at device scale 2, which is what Chromium's
  zoom does to a 1280x800 window) the canvas is at least as wide in device pixels as
  at 100 %, so the picture's text does not shrink.

Screenshots of every app in the light and the dark theme go to
``artifacts/screenshots/layout-*.png``.
"""

from __future__ import annotations

import pytest

from polar2d.apps import APPS

from . import harness
from .test_lab import assert_clean, run_notebook

pytestmark = pytest.mark.browser

#: the apps that sit in a notebook column (the lecture slide and the deck fill the
#: window: App.full_window)
COLUMN_APPS = sorted(name for name, cls in APPS.items() if not cls.full_window)
#: name -> (the cell that shows it, what to do first in the browser, or None)
CASES = {name: (f"APPS[{name!r}].factory_function()()", None) for name in COLUMN_APPS}
# lesson 2's exercise, where "M =" wrapped after Snap
CASES["knob-lesson2"] = (
    "APPS['knob'].factory_function()([[2.0, -1.0], [0.5, 1.0]], show_answer=False)",
    "snap",
)
WINDOW = {"width": 1280, "height": 800}
MIN_CONTRAST = 4.5

# -- what the page measures ---------------------------------------------------------------

GEOMETRY_JS = r"""app => {
  const out = { problems: [] };
  const say = m => out.problems.push(m);
  const box = e => e.getBoundingClientRect();
  const name = e => (e.className && e.className.baseVal === undefined ? e.className : e.tagName)
      .toString().split(/\s+/).filter(c => c.startsWith('p2-') || c.startsWith('widget-'))
      .slice(0, 3).join('.') || e.tagName.toLowerCase();
  const shown = e => { const r = box(e); const s = getComputedStyle(e);
      return r.width > 0 && r.height > 0 && s.visibility !== 'hidden' && s.display !== 'none'; };
  const area = app.closest('.jp-OutputArea-output');
  const A = box(area);
  out.area = [A.left, A.top, A.width, A.height];
  out.app = [box(app).left, box(app).top, box(app).width, box(app).height];
  // nothing cut off: every widget, canvas, entry, menu, button and table inside the area
  const parts = app.querySelectorAll(
      '.jupyter-widgets, canvas, input, select, button, table, .p2-keys-legend');
  for (const e of parts) {
    if (!shown(e)) continue;
    const r = box(e);
    if (r.left < A.left - 1 || r.right > A.right + 1)
      say(`${name(e)} is cut off: ${r.left.toFixed(0)}..${r.right.toFixed(0)} ` +
          `outside the output area ${A.left.toFixed(0)}..${A.right.toFixed(0)}`);
  }
  for (const e of [area, app, ...app.querySelectorAll('.p2-picture, .p2-readout')]) {
    if (e.scrollWidth > e.clientWidth + 1)
      say(`${name(e)} scrolls sideways (${e.scrollWidth} > ${e.clientWidth})`);
  }
  // no overlap between the children of any box of the app
  for (const b of [app, ...app.querySelectorAll(
      '.widget-hbox, .widget-vbox, .widget-gridbox, .widget-box')]) {
    const kids = [...b.children].filter(shown).filter(k => k.tagName !== 'STYLE');
    for (let i = 0; i < kids.length; i++) for (let j = i + 1; j < kids.length; j++) {
      const p = box(kids[i]), q = box(kids[j]);
      const w = Math.min(p.right, q.right) - Math.max(p.left, q.left);
      const h = Math.min(p.bottom, q.bottom) - Math.max(p.top, q.top);
      if (w > 1 && h > 1) say(`${name(kids[i])} overlaps ${name(kids[j])} by ${w.toFixed(0)}` +
                              `x${h.toFixed(0)} px in ${name(b)}`);
    }
  }
  // labels on one line
  // the lines a label's text runs over: its text fragments, grouped by their top
  const lines = e => {
    const walk = document.createTreeWalker(e, NodeFilter.SHOW_TEXT);
    const frags = [];
    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
      if (!n.textContent.trim()) continue;
      const rg = document.createRange(); rg.selectNodeContents(n);
      frags.push(...[...rg.getClientRects()].filter(r => r.width > 0));
    }
    frags.sort((p, q) => p.top - q.top);
    let count = 0, last = -1e9;
    for (const r of frags) { if (r.top > last + 0.5 * r.height) count++; last = r.top; }
    return count;
  };
  const labels = app.querySelectorAll(
      '.p2-matrix-label, .widget-label, .widget-button, .widget-checkbox label, ' +
      '.widget-readout, .p2-keys-legend');
  out.labels = 0;
  for (const e of labels) {
    if (!shown(e) || !e.textContent.trim()) continue;
    out.labels++;
    if (lines(e) > 1) say(`label ${JSON.stringify(e.textContent.trim())} wraps`);
  }
  // text that does not fit its box: entries, menus, the key legend (it has an ellipsis)
  const ctx = document.createElement('canvas').getContext('2d');
  for (const e of app.querySelectorAll('input[type=text], input:not([type]), select')) {
    if (!shown(e)) continue;
    const s = getComputedStyle(e);
    ctx.font = `${s.fontWeight} ${s.fontSize} ${s.fontFamily}`;
    const text = e.tagName === 'SELECT' ? e.options[e.selectedIndex].text : e.value;
    const pad = parseFloat(s.paddingLeft) + parseFloat(s.paddingRight)
        + (e.tagName === 'SELECT' ? 16 : 0);  // the menu's arrow
    const need = ctx.measureText(text).width + pad, have = e.clientWidth;
    if (need > have + 1) say(`${JSON.stringify(text)} is clipped in its ` +
                             `${e.tagName.toLowerCase()} (${need.toFixed(0)} > ${have} px)`);
  }
  for (const e of app.querySelectorAll('.p2-keys-legend'))
    if (e.scrollWidth > e.clientWidth + 1) say(`the key legend is cut: ${e.textContent}`);
  // the app fits the notebook's visible height
  let sc = app.parentElement;
  while (sc && !(sc.scrollHeight > sc.clientHeight + 1
                 && /(auto|scroll)/.test(getComputedStyle(sc).overflowY))) sc = sc.parentElement;
  out.visible_height = sc ? sc.clientHeight : window.innerHeight;
  if (box(app).height > out.visible_height)
    say(`the app is ${box(app).height.toFixed(0)} px tall, the notebook shows ` +
        `${out.visible_height} px: it cannot be seen whole`);
  const c = app.querySelector('canvas.p2-canvas');
  out.canvas_css = box(c).width;
  out.dpr = window.devicePixelRatio;
  return out;
}"""

CONTRAST_JS = r"""app => {
  const rgba = s => { const m = s.match(/[\d.]+/g).map(Number);
      return [m[0], m[1], m[2], m.length > 3 ? m[3] : 1]; };
  const over = (top, bottom) => top.slice(0, 3).map((c, i) =>
      c * top[3] + bottom[i] * (1 - top[3])).concat([1]);
  function background(e) {
    const layers = [];
    for (let n = e; n; n = n.parentElement) {
      const c = rgba(getComputedStyle(n).backgroundColor);
      if (c[3] > 0) layers.push(c);
      if (c[3] >= 1) break;
    }
    let bg = [255, 255, 255, 1];
    for (const c of layers.reverse()) bg = over(c, bg);
    return bg;
  }
  const lum = c => { const v = c.slice(0, 3).map(x => { x /= 255;
      return x <= 0.03928 ? x / 12.92 : Math.pow((x + 0.055) / 1.055, 2.4); });
      return 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2]; };
  const ratio = (a, b) => { const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p);
      return (x + 0.05) / (y + 0.05); };
  const out = [];
  for (const e of app.querySelectorAll('.p2-highlight, .p2-keys-legend, .p2-message')) {
    const bg = background(e);
    const fg = over(rgba(getComputedStyle(e).color), bg);
    out.push({ what: e.classList.contains('p2-highlight') ? 'highlighted entry'
                   : e.classList.contains('p2-keys-legend') ? 'key legend' : 'message line',
               text: e.textContent.trim().slice(0, 40), ratio: ratio(fg, bg),
               fg: getComputedStyle(e).color, bg: `rgb(${bg.slice(0, 3).map(Math.round)})` });
  }
  return out;
}"""


# -- the pages ---------------------------------------------------------------------------


@pytest.fixture
def window_page(browser, lab_server):
    """A page in a 1280x800 window; the kernels it started are stopped after."""
    pages = []

    def make(viewport=WINDOW, scale=1):
        context = browser.new_context(viewport=viewport, device_scale_factor=scale)
        page = context.new_page()
        page.set_default_timeout(60_000)
        page.console = harness.ConsoleLog(page)
        pages.append(context)
        return page

    try:
        yield make
    finally:
        for context in pages:
            context.close()
        try:
            lab_server.shutdown_kernels()
        except OSError:
            pass


def open_case(page, lab_server, case, tag=""):
    """Write the case's notebook into the server's folder, run it; the app's root.

    ``tag`` names a notebook (and so a Lab workspace) of the test's own: opened again
    after the 200 % zoom test opened it, the view3d notebook never showed an idle kernel
    (CI, and the two tests run in that order).
    """
    source, action = CASES[case]
    notebook = f"zz_layout_{case}{tag}.ipynb"
    path = lab_server.root / notebook
    if not path.exists():
        harness.write_notebook(path, ["from polar2d.apps import APPS", f"app = {source}\napp"])
    run_notebook(page, lab_server, notebook)
    assert_clean(page, case, console=False)
    harness.wait_canvases_painted(page)
    app = page.locator(".p2-app").first
    if action == "snap":
        readout = app.locator(".p2-readout").first
        before = readout.inner_text()
        app.locator(".p2-snap button, button.p2-snap").first.click()
        harness.wait_text_change(readout, before)
        harness.wait_kernel_quiet(page, quiet=0.8)
    # the app at the top of the notebook's view, as a student scrolls to it
    app.evaluate("a => a.scrollIntoView({block: 'start'})")
    page.wait_for_timeout(400)
    return app


def set_theme(page, theme):
    """Lab's theme through its Settings menu (``"JupyterLab Dark"`` / ``"JupyterLab Light"``)."""
    if page.evaluate("() => document.body.dataset.jpThemeName") == theme:
        return
    page.locator(".lm-MenuBar-itemLabel", has_text="Settings").click()
    page.locator(".lm-Menu-itemLabel", has_text="Theme").first.hover()
    page.locator(".lm-Menu-itemLabel", has_text=theme).first.click()
    page.wait_for_function(f"() => document.body.dataset.jpThemeName === {theme!r}")
    page.wait_for_timeout(600)


def shoot(page, shots, case, theme):
    path = shots / f"layout-{case}-{theme}.png"
    page.screenshot(path=str(path))
    print(f"screenshot: {path}")


def focus_leaves_canvas(page, app, key):
    """Focus the app's canvas, press ``key``; where the focus went (None: still there)."""
    canvas = app.locator("canvas.p2-canvas").first
    canvas.evaluate("c => { if (c.tabIndex < 0) c.tabIndex = 0; c.focus(); }")
    assert canvas.evaluate("c => document.activeElement === c"), "the canvas took no focus"
    page.keyboard.press(key)
    page.wait_for_timeout(200)
    return canvas.evaluate(
        """c => { const a = document.activeElement;
            if (a === c) return null;
            const order = c.compareDocumentPosition(a);
            return { tag: a.tagName, cls: String(a.className).slice(0, 60),
                     after: !!(order & Node.DOCUMENT_POSITION_FOLLOWING),
                     before: !!(order & Node.DOCUMENT_POSITION_PRECEDING) }; }"""
    )


# -- the tests ---------------------------------------------------------------------------


@pytest.mark.parametrize("case", sorted(CASES))
def test_app_fits_and_reads_at_1280x800(window_page, lab_server, shots, case):
    page = window_page()
    app = open_case(page, lab_server, case)
    g = app.evaluate(GEOMETRY_JS)
    print(
        f"{case}: output area {g['area'][2]:.0f}x{g['area'][3]:.0f} px, app height "
        f"{g['app'][3]:.0f} of {g['visible_height']} visible, canvas {g['canvas_css']:.0f} "
        f"CSS px, {g['labels']} labels checked"
    )
    shoot(page, shots, case, "light")
    assert not g["problems"], f"{case}:\n  " + "\n  ".join(g["problems"])

    # Tab and Shift+Tab leave a focused canvas, forwards and backwards
    went = focus_leaves_canvas(page, app, "Tab")
    assert went is not None, f"{case}: Tab left the focus on the canvas"
    assert went["after"], f"{case}: Tab moved the focus backwards: {went}"
    went = focus_leaves_canvas(page, app, "Shift+Tab")
    assert went is not None, f"{case}: Shift+Tab left the focus on the canvas"
    assert went["before"], f"{case}: Shift+Tab moved the focus forwards: {went}"

    # the dark theme: contrast of the highlighted entries, the legend, the message line
    try:
        set_theme(page, "JupyterLab Dark")
        app.evaluate("a => a.scrollIntoView({block: 'start'})")
        page.wait_for_timeout(300)
        found = app.evaluate(CONTRAST_JS)
        shoot(page, shots, case, "dark")
        for f in found:
            print(f"{case} dark: {f['what']} {f['text']!r}: {f['ratio']:.2f}:1 "
                  f"({f['fg']} on {f['bg']})")  # fmt: skip
        assert {f["what"] for f in found} >= {"key legend", "message line"}
        if case.startswith("knob") or case == "trs":
            assert any(f["what"] == "highlighted entry" for f in found), found
        low = [f for f in found if f["ratio"] < MIN_CONTRAST]
        assert not low, f"{case}: contrast below {MIN_CONTRAST}:1 in the dark theme: {low}"
    finally:
        set_theme(page, "JupyterLab Light")
    assert_clean(page, case)


ZOOM_JS = """a => { const c = a.querySelector('canvas.p2-canvas');
    const b = a.querySelector('.p2-picture');
    return { css: c.getBoundingClientRect().width, dpr: window.devicePixelRatio,
             column: a.closest('.jp-OutputArea-output').clientWidth,
             scrolls: !!b && b.scrollWidth > b.clientWidth }; }"""


@pytest.mark.parametrize("case", ["knob", "trs", "view3d"])
def test_picture_text_does_not_shrink_at_200_percent_zoom(window_page, lab_server, case):
    """Chromium's 200 % zoom of a 1280x800 window: 640x400 CSS px at device scale 2.

    The notebook runs at 100 %; then the page is zoomed (the Chrome DevTools Protocol's
    device metrics, which is what browser zoom does to the CSS window and the
    device-pixel ratio) and Lab lays itself out again.
    """
    page = window_page()
    app = open_case(page, lab_server, case)
    cdp = page.context.new_cdp_session(page)
    widths = {}
    for zoom in (1, 2):
        if zoom > 1:
            cdp.send(
                "Emulation.setDeviceMetricsOverride",
                {
                    "width": WINDOW["width"] // zoom,
                    "height": WINDOW["height"] // zoom,
                    "deviceScaleFactor": zoom,
                    "mobile": False,
                },
            )
            page.wait_for_function(f"() => window.devicePixelRatio === {zoom}")
            page.wait_for_timeout(1500)  # Lab lays out again
        g = app.evaluate(ZOOM_JS)
        widths[zoom] = g["css"] * g["dpr"]
        print(
            f"{case} at {100 * zoom} %: output column {g['column']} CSS px, canvas "
            f"{g['css']:.0f} CSS px x {g['dpr']} = {widths[zoom]:.0f} device px"
            + (", its box scrolls sideways" if g["scrolls"] else "")
        )
    assert widths[2] >= widths[1], (
        f"{case}: at 200 % the canvas is {widths[2]:.0f} device px wide, at 100 % "
        f"{widths[1]:.0f}: its text shrinks"
    )


def test_orbit_the_3d_view_in_lab(window_page, lab_server, shots):
    """Issue 16.11: drag on the 3D view's picture, or press J/L and I/K over it, and the
    view turns; R turns it back (the view angle is the model's state)."""
    page = window_page()
    app = open_case(page, lab_server, "view3d", tag="_orbit")
    canvas = app.locator("canvas.p2-canvas").first
    start = harness.wait_pixels_stable(canvas)
    # a drag across the polar panel (picture pixels of the 1600 x 700 canvas)
    harness.drag_on_canvas(page, canvas, (1100, 350), (1300, 330), steps=10)
    harness.wait_kernel_quiet(page, quiet=0.8)
    dragged = harness.wait_pixels_stable(canvas)
    assert dragged != start, "a drag on the 3D view did not turn it"
    page.screenshot(path=str(shots / "layout-view3d-orbited.png"))
    canvas.hover()
    for key in ("l", "l", "i"):
        page.keyboard.press(key)
    keyed = harness.wait_pixels_change(canvas, dragged)
    assert keyed != dragged, "J/L, I/K over the 3D view did not turn it"
    page.keyboard.press("r")
    harness.wait_pixels_change(canvas, keyed)
    harness.wait_kernel_quiet(page, quiet=0.8)
    assert harness.wait_pixels_stable(canvas) == start, "R did not turn the view back"
    assert_clean(page, "3D view orbit")

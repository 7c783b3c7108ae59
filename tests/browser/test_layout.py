"""Every app as a student sees it in JupyterLab at 1280x800: checked by bounding boxes.

For every registered app (:data:`polar2d.apps.APPS`, but the lecture slide and the
deck, which fill the window) and lesson 2's exercise after Snap, in Lab's default
layout (file browser open):

- nothing is cut off: every control, the canvas and the readouts lie inside the
  output area, which has no horizontal scrollbar; the app fits the notebook's
  visible height (it can be seen whole, without scrolling);
- no two sibling controls overlap; no label wraps ("M =" on one line); no entry box,
  menu or key legend clips its text;
- the picture's tick labels are at least 11 CSS px (they were 10.4);
- every text of the app (readouts, labels, entries, menus, the key legend, the message
  line) reaches a contrast of 4.5:1 (WCAG) in Lab's light and dark theme, computed
  from the browser's computed styles; in the dark theme the canvas is dark too (its
  background is the dark palette's), and light again in the light theme;
- axe-core finds no critical or serious violation in the app, in either theme (every
  control named: entry boxes, slider handles, Play's buttons, menus);
- Tab and Shift+Tab move the focus out of a focused canvas;
- at 200 % zoom (a 640x400 CSS window at device scale 2, which is what Chromium's
  zoom does to a 1280x800 window) with the file browser open, the app reflows to its
  column: nothing of it is wider than the column (the picture scales down with its
  aspect, the rows of controls wrap; a wide table scrolls inside its own box).

Screenshots of every app in the light and the dark theme go to
``artifacts/screenshots/layout-*.png``.
"""

from __future__ import annotations

import pytest

from polar2d.apps import APPS
from polar2d.style import DARK, rgb

from . import harness
from .conftest import skip_or_fail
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
#: the least size of the picture's tick labels on a 1280 px window, CSS px
MIN_TICK_CSS = 11.0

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

# colours as the browser computes them: over what they are painted on, and WCAG's ratio
_COLOUR_JS = r"""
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
  const measure = (e, what) => { const bg = background(e);
      const fg = over(rgba(getComputedStyle(e).color), bg);
      return { what, text: (e.value || e.textContent).trim().slice(0, 40), ratio: ratio(fg, bg),
               fg: getComputedStyle(e).color, bg: `rgb(${bg.slice(0, 3).map(Math.round)})` }; };
"""

# the highlighted matrix entries, the key legend and the message line
CONTRAST_JS = (
    "app => {"
    + _COLOUR_JS
    + r"""
  return [...app.querySelectorAll('.p2-highlight, .p2-keys-legend, .p2-message')].map(e =>
      measure(e, e.classList.contains('p2-highlight') ? 'highlighted entry'
                 : e.classList.contains('p2-keys-legend') ? 'key legend' : 'message line'));
}"""
)

# every element that shows text of its own (a text node, an entry's value, a menu's
# choice), its colour over its background
TEXT_CONTRAST_JS = (
    "app => {"
    + _COLOUR_JS
    + r"""
  const own = e => [...e.childNodes].some(n => n.nodeType === 3 && n.textContent.trim())
      || (/^(INPUT|SELECT|TEXTAREA)$/.test(e.tagName) && (e.value || '').trim());
  const seen = e => { const r = e.getBoundingClientRect(), s = getComputedStyle(e);
      return r.width > 0 && r.height > 0 && s.visibility !== 'hidden' && s.opacity !== '0'; };
  const name = e => e.tagName.toLowerCase() + '.' + (String(e.className).split(' ')
      .filter(c => c.startsWith('p2-') || c.startsWith('widget-'))[0] || '');
  return [...app.querySelectorAll('*')]
      .filter(e => own(e) && seen(e) && !e.closest('canvas, style, script'))
      .map(e => measure(e, name(e)));
}"""
)

# the colour of the canvas's corner (its background), as the browser shows it
CANVAS_CORNER_JS = """a => { const c = a.querySelector('canvas.p2-canvas');
  const small = document.createElement('canvas'); small.width = 4; small.height = 4;
  const ctx = small.getContext('2d');
  ctx.drawImage(c, 0, 0, 4, 4, 0, 0, 4, 4);
  return [...ctx.getImageData(1, 1, 1, 1).data].slice(0, 3); }"""


def text_contrast(app):
    """``(measured, low)``: every text of the app with its contrast, and those < 4.5:1."""
    found = app.evaluate(TEXT_CONTRAST_JS)
    return found, [f for f in found if f["ratio"] < MIN_CONTRAST]


def axe_in(page, app, case, theme):
    """axe-core's critical and serious violations inside the app."""
    problem = harness.axe_problem()
    if problem:
        skip_or_fail(problem)
    app.evaluate("a => a.setAttribute('data-p2-axe', '1')")
    found = harness.axe_violations(page, include=["[data-p2-axe]"])
    ours, _ = harness.blocking(found)
    print(f"{case} {theme}: axe-core, {len(found)} rules violated, "
          f"{sum(len(v['nodes']) for v in ours)} critical or serious nodes")  # fmt: skip
    return ours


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
    scene = APPS[case.split("-")[0]].factory_function()().model.scene
    tick = scene.style.tick * g["canvas_css"] / scene.width
    print(f"{case}: tick labels {tick:.1f} CSS px")
    assert tick >= MIN_TICK_CSS, f"{case}: tick labels are {tick:.1f} CSS px"
    found, low = text_contrast(app)
    print(f"{case} light: {len(found)} texts, the least contrast "
          f"{min(f['ratio'] for f in found):.2f}:1")  # fmt: skip
    assert not low, f"{case}: contrast below {MIN_CONTRAST}:1 in the light theme: {low}"
    ours = axe_in(page, app, case, "light")
    assert not ours, f"{case} (light):\n" + harness.axe_report(ours)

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
        # every text of the app, not only those, and the canvas itself: dark
        found, low = text_contrast(app)
        print(f"{case} dark: {len(found)} texts, the least contrast "
              f"{min(f['ratio'] for f in found):.2f}:1")  # fmt: skip
        assert not low, f"{case}: contrast below {MIN_CONTRAST}:1 in the dark theme: {low}"
        corner = harness.wait_until(
            lambda: app.evaluate(CANVAS_CORNER_JS),
            lambda c: c == list(rgb(DARK.background)),
            timeout=15,
        )
        assert corner == list(rgb(DARK.background)), f"{case}: the canvas is {corner} in the dark"
        ours = axe_in(page, app, case, "dark")
        assert not ours, f"{case} (dark):\n" + harness.axe_report(ours)
    finally:
        set_theme(page, "JupyterLab Light")
    corner = harness.wait_until(
        lambda: app.evaluate(CANVAS_CORNER_JS), lambda c: c == [255] * 3, timeout=15
    )
    assert corner == [255, 255, 255], f"{case}: the canvas stayed {corner} in the light theme"
    assert_clean(page, case)


# what of the app lies outside its column: every element's box, unless it is inside a box
# that scrolls sideways and that box itself fits (a wide table in its readout)
REFLOW_JS = r"""a => {
  const col = a.closest('.jp-OutputArea-output').getBoundingClientRect();
  const wide = [], scrolled = [];
  const tag = e => e.tagName.toLowerCase() + '.' + String(e.className).split(' ')
      .filter(c => c.startsWith('p2-') || c.startsWith('widget-')).slice(0, 2).join('.');
  const scroller = e => { for (let p = e.parentElement; p && p !== a; p = p.parentElement)
      if (/(auto|scroll)/.test(getComputedStyle(p).overflowX)) return p; return null; };
  for (const e of [a, ...a.querySelectorAll('*')]) {
    const r = e.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    if (r.left >= col.left - 1 && r.right <= col.right + 1) continue;
    const box = scroller(e);
    if (box) { const q = box.getBoundingClientRect();
      if (q.left >= col.left - 1 && q.right <= col.right + 1) {
        if (!scrolled.includes(tag(box))) scrolled.push(tag(box)); continue; } }
    wide.push(`${tag(e)} ${r.left.toFixed(0)}..${r.right.toFixed(0)}`);
  }
  const c = a.querySelector('canvas.p2-canvas').getBoundingClientRect();
  const cv = a.querySelector('canvas.p2-canvas');
  return { column: [col.left, col.right], wide, scrolled, canvas: [c.width, c.height],
           aspect: cv.width / cv.height, dpr: window.devicePixelRatio,
           browser_open: !!document.querySelector('.jp-FileBrowser:not(.lm-mod-hidden)') };
}"""


@pytest.mark.parametrize("case", COLUMN_APPS)
def test_the_app_reflows_at_200_percent_zoom_with_the_file_browser_open(
    window_page, lab_server, shots, case
):
    """Chromium's 200 % zoom of a 1280x800 window: 640x400 CSS px at device scale 2.

    The notebook runs at 100 %; then the page is zoomed (the Chrome DevTools Protocol's
    device metrics, which is what browser zoom does to the CSS window and the
    device-pixel ratio) and Lab lays itself out again, the file browser still open.
    Nothing of the app may then be wider than its column (about 270 CSS px): the picture
    scales down to the column and keeps its aspect, the controls wrap.
    """
    page = window_page()
    app = open_case(page, lab_server, case, tag="_zoom")
    cdp = page.context.new_cdp_session(page)
    cdp.send(
        "Emulation.setDeviceMetricsOverride",
        {"width": WINDOW["width"] // 2, "height": WINDOW["height"] // 2,
         "deviceScaleFactor": 2, "mobile": False},
    )  # fmt: skip
    page.wait_for_function("() => window.devicePixelRatio === 2")
    page.wait_for_timeout(1500)  # Lab lays out again
    g = app.evaluate(REFLOW_JS)
    left, right = g["column"]
    w, h = g["canvas"]
    print(
        f"{case} at 200 %: column {right - left:.0f} CSS px (file browser open: "
        f"{g['browser_open']}), canvas {w:.0f}x{h:.0f} CSS px"
        + (f", scrolling inside their own box: {g['scrolled']}" if g["scrolled"] else "")
    )
    app.evaluate("a => a.scrollIntoView({block: 'start'})")
    page.wait_for_timeout(300)
    import base64

    shot = cdp.send("Page.captureScreenshot", {"format": "png"})
    (shots / f"layout-{case}-zoom200.png").write_bytes(base64.b64decode(shot["data"]))
    assert g["browser_open"], "the file browser is not open"
    assert right - left < 400, f"{case}: the column is {right - left:.0f} CSS px: no zoom?"
    assert not g["wide"], f"{case}: wider than its column at 200 %:\n  " + "\n  ".join(
        g["wide"][:12]
    )
    assert w <= right - left + 1 and abs(w / h - g["aspect"]) < 0.02, (
        f"{case}: the picture is {w:.0f}x{h:.0f} CSS px in a {right - left:.0f} px column "
        f"(its aspect is {g['aspect']:.3f})"
    )
    assert_clean(page, f"{case} at 200 %")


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

"""Every app's keys in JupyterLab: they act on the app, never on the notebook.

One notebook holds every app of the registry (:data:`polar2d.apps.APPS`). For each app,
each of its controls is focused in turn (slider handles and their readouts, menus,
buttons, entry boxes, the canvas), with the pointer away from the app, and then the
pointer rests on the canvas with a notebook cell selected in command mode. Each time
every key the app advertises is pressed, and then A, B, M, Y, R, D D and the digits
(JupyterLab's one-key commands). Afterwards:

- the notebook's cells (their number, types and sources, from Lab's model) are as
  before;
- the kernel received every key of the app that the focused control does not use
  itself (a slider keeps its arrows, a menu its arrows and Space, a button Space, an
  entry box every key): the app's hotkey widget logs each key it acts on;
- the app reacted: its canvas showed more than one picture, or the entry box holds what
  was typed.

Before each round the app is moved off its start (the middle of its sweep, or its
matrices doubled) so that R has something to undo. Then Lab still has its keys: with a
cell selected and the pointer away from the apps, B inserts a cell and D D deletes it;
Ctrl+Shift+C opens the command palette from a focused slider and the canvas; with the
file browser focused, ↓ moves its selection even with the pointer on an app. A control
the app hides while it has the focus (the deck's t slider on a scene without t) leaves
the keys with the app.

In Voila (the deck of ``make demo``) the keys are the page's: with the scene menu, the t
slider or the canvas focused, B still blanks the picture and brings it back, PageDown
on the menu is the deck's next step, and ArrowDown there the menu's next scene.
"""

from __future__ import annotations

import time
from collections import Counter

import pytest

from polar2d.apps import APPS

from . import harness
from .test_lab import assert_clean, run_notebook

pytestmark = pytest.mark.browser

NOTEBOOK = "zz_keys_every_app.ipynb"
# JupyterLab's one-key notebook commands, as a student might press them by mistake
LAB_KEYS = ["a", "b", "m", "y", "r", "d", "d", *"0123456789"]

SETUP = '''\
from polar2d.apps import APPS

apps = {}


def zz_pressed(name, start):
    return list(apps[name].hotkey_widget.pressed[start:])


def zz_nudge(name):
    """Move the app off its start: the middle of its sweep, or its matrices doubled."""
    app = apps[name]
    frames = app.sweep_frames(5)
    changes = frames[min(1, len(frames) - 1)][1]
    if not changes:
        changes = {k: 2 * v for k, v in app.state().items() if getattr(v, "shape", None)}
    return app.apply(**changes)
'''

# Every control a student can focus in an app (tagged data-zz-control = its index),
# and its kind: what the front end leaves to it.
CONTROLS_JS = r"""host => {
    const sel = '.noUi-handle, select, button, input, textarea, [contenteditable="true"],'
        + ' canvas.p2-canvas';
    const notText = /^(checkbox|radio|button|submit|reset|range|color|file|image)$/i;
    return [...host.querySelectorAll(sel)].map((c, i) => {
        c.setAttribute('data-zz-control', String(i));
        const kind = c.tagName === 'CANVAS' ? 'canvas'
            : c.matches('.noUi-handle') ? 'slider'
            : c.tagName === 'SELECT' ? 'select'
            : c.isContentEditable || c.tagName === 'TEXTAREA'
              || (c.tagName === 'INPUT' && !notText.test(c.type)) ? 'text'
            : 'button';
        const owner = c.closest('[class*="p2-"]');
        const cls = owner ? (owner.className.match(/p2-[\w-]+/g) || []).join('.') : '';
        return {index: i, kind: kind, name: `${c.tagName.toLowerCase()} ${cls}`};
    });
}"""

# Every picture the canvas shows from now on (a hash of a small copy, each frame),
# until stop() says how many different ones there were.
WATCH_JS = """c => {
    const s = document.createElement('canvas'); s.width = 160; s.height = 80;
    const x = s.getContext('2d', {willReadFrequently: true});
    const seen = new Set();
    let on = true;
    const look = () => {
        x.clearRect(0, 0, s.width, s.height);
        x.drawImage(c, 0, 0, s.width, s.height);
        const d = x.getImageData(0, 0, s.width, s.height).data;
        let h = 0;
        for (let i = 0; i < d.length; i++) h = (Math.imul(h, 31) + d[i]) >>> 0;
        seen.add(h);
        if (on) requestAnimationFrame(look);
    };
    look();
    window.zzWatch = {stop: () => { on = false; look(); return seen.size; }};
}"""

ACTIVE_JS = """() => { const a = document.activeElement;
    return a ? `${a.tagName.toLowerCase()}.${[...a.classList].join('.')}` : 'none'; }"""


def owned(kind: str, key: str) -> bool:
    """Whether a focused control of ``kind`` keeps ``key`` (the app does not get it)."""
    arrow = key.startswith("Arrow")
    return {
        "text": True,
        "slider": arrow,
        "select": arrow or key == "Space",
        "button": key == "Space",
        "canvas": False,
        "pointer": False,
    }[kind]


@pytest.fixture(scope="module")
def lab(browser, lab_server):
    """One page with the notebook of every app, run; the kernel stopped after."""
    cells = [SETUP] + [
        f"apps[{name!r}] = APPS[{name!r}].factory_function()()\napps[{name!r}]" for name in APPS
    ]
    cells.append("# a cell of the notebook's own, for its keys")
    harness.write_notebook(lab_server.root / NOTEBOOK, cells)
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    page.set_default_timeout(30_000)
    page.console = harness.ConsoleLog(page)
    try:
        took = run_notebook(page, lab_server, NOTEBOOK)
        print(f"\n{NOTEBOOK}: {len(APPS)} apps opened and ran in {took:.1f}s")
        assert_clean(page, "every app", console=False)
        yield page
    finally:
        context.close()
        try:
            lab_server.shutdown_kernels_of(NOTEBOOK)
        except OSError:
            pass


def app_host(page, name):
    return page.locator(f".p2-app.{APPS[name].css_class}").first


def command_mode_on(page, cell: int) -> None:
    """Select notebook cell ``cell`` in command mode (a click on its prompt, Escape)."""
    prompt = page.locator(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Cell .jp-InputPrompt")
    prompt.nth(cell).click()
    page.keyboard.press("Escape")
    page.wait_for_function(
        """() => { const nb = document.querySelector(
                '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook');
            return nb && nb.classList.contains('jp-mod-commandMode')
                && document.activeElement.closest('.jp-Cell')
                && !document.activeElement.closest('.cm-editor'); }""",
        timeout=5_000,
    )


def pointer_away(page) -> None:
    """The pointer on the menu bar, away from every app."""
    page.mouse.move(400, 12)


class Round:
    """Press every key of the app and Lab's one-key commands into one control."""

    def __init__(self, page, name, host, keys):
        self.page, self.name, self.host, self.keys = page, name, host, keys
        self.canvas = host.locator("canvas.p2-canvas").first

    def start(self, nudge=True):
        if nudge:
            assert harness.kernel_eval(self.page, f"zz_nudge({self.name!r})") is True
            harness.wait_pixels_stable(self.canvas, quiet=0.3)
        self.cells = harness.notebook_cells(self.page)
        self.n0 = harness.kernel_eval(self.page, f"len(apps[{self.name!r}].hotkey_widget.pressed)")
        self.canvas.evaluate(WATCH_JS)

    def press(self, kind, after_space=None):
        """Every key; returns the keys the app should have received."""
        expected = []
        for key in [*self.keys, *LAB_KEYS]:
            self.page.keyboard.press(key)
            if key in self.keys and not owned(kind, key):
                expected.append(key)
            if key == "Space" and after_space:
                after_space()
        return expected

    def finish(self, what, kind, expected):
        got = harness.kernel_eval(self.page, f"zz_pressed({self.name!r}, {self.n0})")
        harness.settle(self.page, 0.3)
        pictures = self.page.evaluate("() => window.zzWatch.stop()")
        cells = harness.notebook_cells(self.page)
        print(f"  {what}: the app got {got}, {pictures} pictures, {len(cells)} cells")
        assert cells == self.cells, (
            f"{self.name}, keys into {what}: the notebook changed\n"
            f"before: {self.cells}\nafter:  {cells}"
        )
        missing = Counter(expected) - Counter(got)
        assert not missing, (
            f"{self.name}, keys into {what}: the app did not get {sorted(missing.elements())}"
            f" (it got {got})"
        )
        assert set(got) <= set(self.keys), f"{self.name}: unknown keys {got}"
        if expected:
            assert pictures > 1, f"{self.name}, keys into {what}: the picture never changed"
        return got, pictures


def test_every_app_is_in_the_notebook(lab):
    hosts = {name: app_host(lab, name).count() for name in APPS}
    assert all(hosts.values()), f"apps not shown: {hosts}"


@pytest.mark.parametrize("name", list(APPS))
def test_keys_into_every_control_act_on_the_app_not_the_notebook(lab, name):
    page = lab
    host = app_host(page, name)
    host.scroll_into_view_if_needed()
    keys = harness.kernel_eval(page, f"list(apps[{name!r}].hotkey_widget.key_names)")
    controls = host.evaluate(CONTROLS_JS)
    kinds = Counter(c["kind"] for c in controls)
    print(f"\n{name}: keys {keys}; controls {dict(kinds)}")
    assert kinds["canvas"] == 1, f"{name}: {controls}"
    checked = []
    t0 = time.monotonic()
    for c in controls:
        control = host.locator(f'[data-zz-control="{c["index"]}"]')
        if not control.is_visible():  # a control its app hides (the deck's other scenes)
            continue
        what = f"{c['kind']} #{c['index']} ({c['name']})"
        r = Round(page, name, host, keys)
        r.start(nudge=c["kind"] != "text")  # an entry box keeps every key
        pointer_away(page)
        control.focus()
        active = page.evaluate(ACTIVE_JS)
        assert control.evaluate("e => e === document.activeElement"), f"{what}: {active}"
        typed = control.evaluate("e => e.isContentEditable ? e.textContent : e.value")
        after_space = None
        if c["kind"] == "select":  # Space opens the menu: close it, as a person would
            after_space = lambda: page.keyboard.press("Escape")  # noqa: E731
        expected = r.press(c["kind"], after_space)
        got, pictures = r.finish(what, c["kind"], expected)
        if c["kind"] == "text":
            now = control.evaluate("e => e.isContentEditable ? e.textContent : e.value")
            assert now != typed, f"{name}: typing into {what} did not reach it"
            control.fill(typed)  # as it was: leaving the box changes nothing
            page.keyboard.press("Tab")
        checked.append(f"{what}: {len(got)} keys to the app, {pictures} pictures")
    # the pointer on the canvas, a notebook cell selected in command mode
    r = Round(page, name, host, keys)
    r.start()
    command_mode_on(page, len(APPS) + 1)
    r.canvas.hover()
    expected = r.press("pointer")
    got, pictures = r.finish("the page, pointer over the canvas", "pointer", expected)
    checked.append(f"pointer over the canvas: {len(got)} keys to the app, {pictures} pictures")
    took = time.monotonic() - t0
    print(f"{name}: {len(checked)} rounds in {took:.1f}s\n  " + "\n  ".join(checked))
    assert len(checked) >= 2
    assert_clean(page, f"{name} keys")


def test_a_control_the_app_hides_leaves_the_keys_with_the_app(lab):
    """The deck's t slider has the focus when the deck goes to a scene without it: the
    browser drops the focus, and the deck's keys still go to the deck, not to Lab."""
    page = lab
    host = app_host(page, "deck")
    handle = host.locator(".p2-t .noUi-handle").first
    harness.kernel_eval(page, "apps['deck'].go(0) or 1")
    handle.wait_for(state="visible")
    pointer_away(page)
    handle.focus()
    cells = harness.notebook_cells(page)
    n0 = harness.kernel_eval(page, "len(apps['deck'].hotkey_widget.pressed)")
    harness.kernel_eval(page, "apps['deck'].go(1) or 1")  # "The knob": no t slider
    handle.wait_for(state="hidden")
    assert page.evaluate("() => document.activeElement === document.body")
    for key in ("b", "a", "d", "d", "b"):
        page.keyboard.press(key)
    assert harness.kernel_eval(page, f"zz_pressed('deck', {n0})") == ["b", "b"]
    assert harness.notebook_cells(page) == cells, "a key after the hidden control hit Lab"
    harness.kernel_eval(page, "apps['deck'].go(0) or 1")


def palette_open(page) -> bool:
    return page.locator(".lm-CommandPalette").first.is_visible()


def test_lab_keeps_its_own_keys(lab):
    """Outside the apps the notebook's keys work; Ctrl+Shift+C works from inside one."""
    page = lab
    last = len(APPS) + 1
    cells = harness.notebook_cells(page)
    command_mode_on(page, last)
    pointer_away(page)
    page.keyboard.press("b")
    page.wait_for_function(
        "n => window.jupyterapp.shell.currentWidget.content.widgets.length === n",
        arg=len(cells) + 1,
        timeout=5_000,
    )
    page.keyboard.press("d")
    page.keyboard.press("d")
    page.wait_for_function(
        "n => window.jupyterapp.shell.currentWidget.content.widgets.length === n",
        arg=len(cells),
        timeout=5_000,
    )
    assert harness.notebook_cells(page) == cells
    host = app_host(page, "knob")
    host.scroll_into_view_if_needed()
    for what in (".noUi-handle", "canvas.p2-canvas"):
        host.locator(what).first.focus()
        assert not palette_open(page)
        page.keyboard.press("Control+Shift+C")
        page.wait_for_timeout(500)
        opened = palette_open(page)
        page.keyboard.press("Escape")
        assert opened, f"Ctrl+Shift+C from the knob explorer's {what} did not reach Lab"
        page.wait_for_timeout(300)
    assert harness.notebook_cells(page) == cells
    # the file browser focused, the pointer on an app: the arrows move the file browser
    files = page.locator(".jp-DirListing-item")
    if not files.first.is_visible():
        page.locator('[data-id="filebrowser"]').first.click()  # open the side bar
    files.first.click()
    selected = ".jp-DirListing-item.jp-mod-selected"
    first = page.locator(selected).first.inner_text()
    n0 = harness.kernel_eval(page, "len(apps['knob'].hotkey_widget.pressed)")
    host.locator("canvas.p2-canvas").first.hover()
    page.keyboard.press("ArrowDown")
    page.wait_for_timeout(500)
    assert page.locator(selected).first.inner_text() != first, "↓ did not reach the files"
    assert harness.kernel_eval(page, f"zz_pressed('knob', {n0})") == []


@pytest.fixture(scope="module")
def deck_voila(browser):
    """The deck served by Voila (``make demo``), one page at 1280x720."""
    from .test_deck import DEMO, Deck

    with harness.voila_page(DEMO, lambda server: Deck(browser, server, 1280, 720)) as d:
        yield d


def test_voila_deck_keys_work_with_a_control_focused(deck_voila, shots):
    """In Voila the deck's keys work on the whole page; with one of its controls
    focused they still do, and the control keeps its own keys (a menu its arrows)."""
    from .test_deck import BRIGHTEST_JS

    d = deck_voila
    page = d.page
    menu = page.locator(".p2-scene select").first
    for what in (".p2-scene select", ".p2-t .noUi-handle", "canvas.p2-deck-figure"):
        page.locator(what).first.focus()
        before = d.digest()
        page.keyboard.press("b")
        harness.wait_pixels_change(d.canvas, before)
        d.digest()
        dark = d.canvas.evaluate(BRIGHTEST_JS)
        assert dark <= 8, f"B with {what} focused: the canvas is not black ({dark})"
        page.keyboard.press("b")
        harness.wait_pixels_change(d.canvas, harness.canvas_digest(d.canvas))
        assert d.digest() == before, f"B again with {what} focused: not the picture before"
    d.shoot(shots, "keys-canvas-focused")
    menu.focus()
    before = d.digest()
    page.keyboard.press("PageDown")  # the deck's key: the next step, not the next option
    assert harness.wait_pixels_change(d.canvas, before) != before, "PageDown: no next step"
    assert d.scene() == 0, "PageDown on the scene menu moved the menu"
    page.keyboard.press("ArrowDown")  # the menu's own key: the next scene
    page.wait_for_function(
        "() => document.querySelector('.p2-scene select').selectedIndex === 1", timeout=15_000
    )
    assert not d.console_problems(), d.console_problems()

"""Both painters draw the same picture: matplotlib against Chromium, for every app.

Each registered app is built and painted as it paints itself (``LiveCanvas``); what
the canvas painter sends over ipycanvas' wire is recorded (:mod:`tests.painted`) and
replayed on plain ``<canvas>`` elements in headless Chromium, by a replay that
follows ipycanvas' front end (``canvas_replay.js``). The picture that comes back is
compared with matplotlib's file of the same scene (``paint.mpl.rgba``):

- the whole picture, at a quarter of its size: the mean difference is small;
- item by item: each live item is painted alone by both painters, in its own box,
  so that an item drawn differently, or not at all, cannot hide behind another.

The two rasterisers differ in anti-aliasing and text hinting (Chromium's glyphs are a
little heavier and their advances a little different), which the limits allow; a
missing or resized item is far outside them (the planted failures below).
"""

import base64
import io

import ipycanvas.canvas as ipc
import numpy as np
import pytest
from matplotlib.figure import Figure
from PIL import Image

from polar2d.apps import APPS
from polar2d.paint import canvas as canvas_paint
from polar2d.paint import mpl
from polar2d.scene.primitives import primitives

from ..painted import record, to_json
from .harness import REPO

pytestmark = pytest.mark.browser

SMALL = 4  # the whole picture is compared at 1/SMALL of its size
WHOLE_LIMIT = 1.0  # mean |difference| of the small pictures, 0..255 (measured <= 0.53)
# an item alone: how far apart its two pictures are, and how much more ink one has,
# as fractions of its ink (measured, every app as built: apart <= 0.39, balance <= 0.09;
# an item left out: both > 0.9)
APART_LIMIT, BALANCE_LIMIT = 0.5, 0.2

_NAMES = sorted(ipc.COMMANDS, key=ipc.COMMANDS.get)
_ATTRS = [
    name.split("_")[0] + "".join(w.title() for w in name.split("_")[1:])
    for name in sorted(ipc.Canvas.ATTRS, key=ipc.Canvas.ATTRS.get)
]


def _ref(widget):
    return ipc.widget_serialization["to_json"](widget, None)


@pytest.fixture(scope="module")
def page(browser):
    context = browser.new_context(viewport={"width": 800, "height": 600})
    page = context.new_page()
    page.add_script_tag(path=str(REPO / "tests" / "browser" / "canvas_replay.js"))
    yield page
    context.close()


def _png(url):
    data = base64.b64decode(url.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGBA")).astype(float)


def _on_white(rgba):
    a = rgba[..., 3:] / 255.0
    return rgba[..., :3] * a + 255.0 * (1.0 - a)


def _small(img, k):
    h, w = img.shape[0] // k, img.shape[1] // k
    return img[: h * k, : w * k].reshape(h, k, w, k, -1).mean(axis=(1, 3))


def browser_picture(page, live):
    """The app's picture as Chromium paints it from the recorded wire: (H, W, 3)."""
    live._decoded.clear()  # so the static picture is decoded again, on the wire recorded
    with record() as messages:
        live._on_client_ready()  # what a new browser view gets: both layers
    data = dict(
        width=live.scene.width,
        height=live.scene.height,
        names=_NAMES,
        attrs=_ATTRS,
        layers={_ref(live.widget[0]): 0, _ref(live.widget[1]): 1},
        # the static pictures (Image widgets) and the canvases that hold them decoded
        images={_ref(im): base64.b64encode(im.value).decode() for im in live._images.values()},
        offscreen=[_ref(c) for c in live._decoded.values()],
        messages=to_json(messages),
    )
    return _on_white(_png(page.evaluate("d => polar2dReplay(d)", data)))


def _box(p, width, height):
    """A pixel box (x, y, w, h) around what primitive ``p`` can cover, or None."""
    if p.kind == "text":
        w = 0.7 * p.size * max(len(line) for line in p.lines) + 8
        x0 = {"left": p.x - 4, "center": p.x - w / 2, "right": p.x - w + 4}[p.ha]
        x1, y0, y1 = x0 + w, min(p.ys) - 1.1 * p.size, max(p.ys) + 0.4 * p.size
    else:
        pad = p.lw / 2 + getattr(p, "r", 0.0) + 3
        (x0, y0), (x1, y1) = p.pts.min(axis=0) - pad, p.pts.max(axis=0) + pad
        cx, cy, cw, ch = p.clip
        x0, y0, x1, y1 = (
            max(x0, cx - 1),
            max(y0, cy - 1),
            min(x1, cx + cw + 1),
            min(y1, cy + ch + 1),
        )
    x0, y0 = int(np.floor(max(x0, 0))), int(np.floor(max(y0, 0)))
    x1, y1 = int(np.ceil(min(x1, width))), int(np.ceil(min(y1, height)))
    return (x0, y0, x1 - x0, y1 - y0) if x1 - x0 >= 2 and y1 - y0 >= 2 else None


def _mpl_item(p, box):
    x, y, w, h = box
    fig = Figure(figsize=(w / mpl.DPI, h / mpl.DPI), dpi=mpl.DPI)
    mpl._Canvas(fig)  # the painter's own Agg (unhinted text)
    fig.patch.set_alpha(0.0)
    ov = fig.add_axes([0, 0, 1, 1])
    ov.set_xlim(x, x + w)
    ov.set_ylim(y + h, y)
    ov.set_axis_off()
    mpl._paint(ov, [p], [])
    fig.canvas.draw()
    return _on_white(np.asarray(fig.canvas.buffer_rgba()).astype(float))


def item_differences(page, scene):
    """``[(k, primitive, apart, balance), ...]``: how far each live item alone differs.

    Both pictures of the item are compared at half size as ink (255 minus the grey
    value on white): ``apart`` is their summed difference over the summed ink of the
    heavier one at each pixel (0: the same, 1: no ink in common), ``balance`` how much
    more ink one has than the other (0: as much, 1: one of them is blank).
    """
    c = ipc.Canvas(width=scene.width, height=scene.height)
    items, kept = [], []
    for k, p in enumerate(primitives(scene, "live")):
        box = _box(p, scene.width, scene.height)
        if box is None:
            continue
        with record() as messages:
            canvas_paint.paint_primitives(c, [p])
        items.append(dict(box=box, messages=to_json(messages)))
        kept.append((k, p, box))
    data = dict(names=_NAMES, attrs=_ATTRS, layer=_ref(c), items=items)
    out = []
    urls = page.evaluate("d => polar2dReplayItems(d)", data)
    for (k, p, box), url in zip(kept, urls, strict=True):
        a = 255.0 - _small(_on_white(_png(url)), 2).mean(axis=-1)  # ink, at half size
        b = 255.0 - _small(_mpl_item(p, box), 2).mean(axis=-1)
        most = max(float(np.maximum(a, b).sum()), 1e-9)
        apart = float(np.abs(a - b).sum()) / most
        balance = abs(float(a.sum() - b.sum())) / max(float(a.sum()), float(b.sum()), 1e-9)
        out.append((k, p, apart, balance))
    return out


def _describe(p):
    return p.lines[0] if p.kind == "text" else f"{p.kind} at {np.round(p.pts.mean(0))}"


@pytest.mark.parametrize("name", list(APPS))
def test_the_browser_paints_what_matplotlib_paints(page, name):
    app = APPS[name]()
    scene = app.model.scene
    seen = browser_picture(page, app.live)
    want = mpl.rgba(scene)[..., :3].astype(float)
    assert seen.shape == want.shape
    whole = float(np.abs(_small(seen, SMALL) - _small(want, SMALL)).mean())
    items = item_differences(page, scene)
    worst = np.max([(a, b) for *_, a, b in items], axis=0)
    print(f"{name}: whole {whole:.2f}, {len(items)} items, worst apart, balance {worst.round(2)}")
    assert whole < WHOLE_LIMIT
    assert len(items) >= 10
    assert _bad(items) == []


def _bad(items):
    return [
        f"#{k} {_describe(p)}: apart {a:.2f}, balance {b:.2f}"
        for k, p, a, b in items
        if a > APART_LIMIT or b > BALANCE_LIMIT
    ]


@pytest.mark.parametrize("kind", ["dots", "text", "poly"])
def test_an_item_the_canvas_leaves_out_is_caught(page, monkeypatch, kind):
    app = APPS["knob"]()
    monkeypatch.setitem(canvas_paint._PAINT, kind, lambda c, pen, p: None)
    items = item_differences(page, app.model.scene)
    left_out = [(a, b) for _, p, a, b in items if p.kind == kind]
    assert left_out and np.min(left_out) > 0.9  # each is blank in the browser
    assert len(_bad(items)) == len(left_out)


def test_a_diamond_of_another_size_is_caught(page, monkeypatch):
    """matplotlib's diamonds as they were (tips at 1.77 r, the canvas's at 1.25 r)."""
    app = APPS["knob"]()
    monkeypatch.setitem(mpl._MARKER_SIZE, "D", 2.5 * mpl._PT / 1.25)
    items = item_differences(page, app.model.scene)
    diamonds = [(k, p, a, b) for k, p, a, b in items if p.kind == "dots" and p.marker == "D"]
    assert len(diamonds) == 2 and len(_bad(diamonds)) == 2 and len(_bad(items)) == 2

"""The HTML export in a real browser: opened from a file:// URL with the network cut.

The page must show a frame, scrub when the slider moves, play when Play is pressed,
and ask for nothing outside the file (any request that is not file: or data: fails
the test).
"""

from __future__ import annotations

import base64
import hashlib
import os
import subprocess
import sys

import pytest

from .harness import wait_for

pytestmark = pytest.mark.browser

FRAMES = 21  # t = 0, 0.05, ..., 1; frame 10 is t = 0.5


@pytest.fixture(scope="module")
def export_page(tmp_path_factory):
    """The rot180 HTML export, written by the command line as a user would."""
    out = tmp_path_factory.mktemp("export") / "half_turn.html"
    run = subprocess.run(
        [sys.executable, "-m", "polar2d", "animate", "--preset", "rot180",
         "--frames", str(FRAMES), "--fps", "10", "--hold", "0.3", "-o", str(out)],
        capture_output=True, text=True, timeout=300, env=dict(os.environ, MPLBACKEND="Agg"),
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    return out


def shown_frame(page) -> str:
    """A digest of the picture the page shows now (its data: URL)."""
    src = page.locator("#p2-frame").get_attribute("src") or ""
    assert src.startswith("data:image/png;base64,"), src[:40]
    return hashlib.sha1(src.encode()).hexdigest()


def label(page) -> str:
    return page.locator("#p2-label").inner_text()


def test_html_export_scrubs_and_plays_offline(offline_page, export_page, shots):
    page = offline_page
    page.goto(export_page.resolve().as_uri())
    img = page.locator("#p2-frame")
    page.wait_for_function("() => document.getElementById('p2-frame').complete")
    # the frame is shown: a decoded picture of the export's size, drawn at t = 0
    natural = page.evaluate(
        "() => { const i = document.getElementById('p2-frame');"
        " return [i.naturalWidth, i.naturalHeight]; }"
    )
    assert natural == [800, 320]
    assert img.bounding_box()["width"] > 600  # visible, not collapsed
    assert label(page) == "t = 0.000"
    first = shown_frame(page)

    # scrub: the slider moves to the middle, the picture and the label follow
    slider = page.locator("#p2-t")
    slider.focus()
    for _ in range(FRAMES // 2):
        page.keyboard.press("ArrowRight")
    assert label(page) == "t = 0.500"
    middle = shown_frame(page)
    assert middle != first
    slider.evaluate("(s) => { s.value = '3'; s.dispatchEvent(new Event('input')); }")
    assert label(page) == "t = 0.150" and shown_frame(page) not in (first, middle)
    slider.evaluate("(s) => { s.value = '10'; s.dispatchEvent(new Event('input')); }")
    assert shown_frame(page) == middle  # the same t, the same picture
    page.wait_for_timeout(200)
    img.screenshot(path=str(shots / "export_html_t050.png"))
    slider.evaluate("(s) => { s.value = '6'; s.dispatchEvent(new Event('input')); }")
    assert label(page) == "t = 0.300"
    page.screenshot(path=str(shots / "export_html_t030_page.png"), full_page=True)

    # play: the frames advance by themselves; pause stops them
    page.locator("#p2-play").click()
    assert wait_for(lambda: label(page) != "t = 0.500", 5.0), "Play did not advance"
    seen = {label(page)}
    wait_for(lambda: len(seen.add(label(page)) or seen) >= 4, 5.0)
    assert len(seen) >= 4, seen
    assert "Pause" in page.locator("#p2-play").inner_text()
    page.locator("#p2-play").click()
    stopped = label(page)
    page.wait_for_timeout(600)
    assert label(page) == stopped and "Play" in page.locator("#p2-play").inner_text()

    assert page.outside == [], f"the page asked the network for {page.outside}"
    assert page.console.errors == [], page.console.errors


@pytest.mark.asks_another_machine
def test_the_network_guard_sees_requests(offline_page, tmp_path):
    """The guard above is real: a page that asks the network is caught."""
    page = tmp_path / "leaky.html"
    page.write_text('<!DOCTYPE html><img src="https://example.invalid/x.png">')
    offline_page.goto(page.as_uri())
    assert wait_for(lambda: offline_page.outside, 5.0)
    assert offline_page.outside[0].startswith("https://example.invalid/")


# A second decoder: Chromium's own (WebCodecs ImageDecoder), frames composited as a
# browser shows them; pixels returned as base64, durations in microseconds.
DECODE_GIF_JS = """async ([b64, wanted]) => {
  const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const dec = new ImageDecoder({ data: bytes, type: "image/gif" });
  await dec.tracks.ready;
  const n = dec.tracks.selectedTrack.frameCount;
  const durations = [], pixels = [];
  for (let i = 0; i < n; i++) {
    const { image } = await dec.decode({ frameIndex: i });
    durations.push(image.duration);
    if (wanted.includes(i)) {
      const c = new OffscreenCanvas(image.displayWidth, image.displayHeight);
      const ctx = c.getContext("2d");
      ctx.drawImage(image, 0, 0);
      const px = ctx.getImageData(0, 0, c.width, c.height).data;
      let s = "";
      for (let k = 0; k < px.length; k += 0x8000) {
        s += String.fromCharCode.apply(null, px.subarray(k, k + 0x8000));
      }
      pixels.push([c.width, c.height, btoa(s)]);
    }
    image.close();
  }
  return { n, durations, pixels };
}"""


def test_gif_export_plays_in_chromium_as_pillow_decodes_it(offline_page, tmp_path):
    """The delta-coded GIF (changed rectangle, transparent unchanged pixels) composites
    in the browser to exactly the frames Pillow decodes, with the held ends."""
    np = pytest.importorskip("numpy")
    from PIL import Image

    out = tmp_path / "half_turn.gif"
    run = subprocess.run(
        [sys.executable, "-m", "polar2d", "animate", "--preset", "rot180", "--frames", "21",
         "--fps", "10", "--hold", "0.3", "-o", str(out)],
        capture_output=True, text=True, timeout=300, env=dict(os.environ, MPLBACKEND="Agg"),
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    wanted = [0, 1, 10, 19, 20]
    offline_page.goto(out.as_uri())
    got = offline_page.evaluate(
        DECODE_GIF_JS, [base64.b64encode(out.read_bytes()).decode("ascii"), wanted]
    )
    assert got["n"] == 21
    assert got["durations"] == [400_000] + [100_000] * 19 + [400_000]
    with Image.open(out) as im:
        for (w, h, b64), i in zip(got["pixels"], wanted, strict=True):
            im.seek(i)
            pillow = np.asarray(im.convert("RGB"))
            chromium = np.frombuffer(base64.b64decode(b64), np.uint8).reshape(h, w, 4)
            np.testing.assert_array_equal(chromium[..., :3], pillow, err_msg=f"frame {i}")
    assert offline_page.outside == []


def _app_names():
    from polar2d.apps import APPS

    return list(APPS)


@pytest.fixture(scope="module")
def app_pages(tmp_path_factory):
    """Every app's page, written by ``python -m polar2d page APP`` (7 frames each)."""
    folder = tmp_path_factory.mktemp("pages")
    pages = {}
    for name in _app_names():
        out = folder / f"{name}.html"
        run = subprocess.run(
            [sys.executable, "-m", "polar2d", "page", name, "--frames", "7", "-o", str(out)],
            capture_output=True, text=True, timeout=300, env=dict(os.environ, MPLBACKEND="Agg"),
        )  # fmt: skip
        assert run.returncode == 0, run.stderr
        pages[name] = out
    return pages


@pytest.mark.parametrize("name", _app_names())
def test_every_app_page_scrubs_and_plays_offline(offline_page, app_pages, shots, name):
    """``app.save_html``'s page (through the command line): a picture, a slider over the
    app's own sweep that changes it, Play, and nothing asked of the network."""
    page = offline_page
    page.goto(app_pages[name].resolve().as_uri())
    page.wait_for_function("() => document.getElementById('p2-frame').complete")
    w, h = page.evaluate(
        "() => { const i = document.getElementById('p2-frame');"
        " return [i.naturalWidth, i.naturalHeight]; }"
    )
    assert w >= 900 and h >= 300, (w, h)
    slider = page.locator("#p2-t")
    if slider.count() == 0:  # nothing to sweep: the picture, and no control that does nothing
        from polar2d.apps import APPS

        assert APPS[name].sweep is None, f"{name} sweeps, but its page has no slider"
        assert page.locator("button, input, #p2-label").count() == 0
    elif int(slider.get_attribute("max")) > 0:  # a sweep: the slider moves the picture
        first, first_label = shown_frame(page), label(page)
        mid = int(slider.get_attribute("max")) // 2  # (the knob's ±180° show one picture)
        slider.evaluate(f"(s) => {{ s.value = '{mid}'; s.dispatchEvent(new Event('input')); }}")
        assert shown_frame(page) != first and label(page) != first_label
        at = label(page)
        page.locator("#p2-play").click()
        assert wait_for(lambda: label(page) != at, 5.0), "Play did not advance"
        page.locator("#p2-play").click()
    page.screenshot(path=str(shots / f"page_{name}.png"))
    assert page.outside == [], f"the page asked the network for {page.outside}"
    assert page.console.errors == [], page.console.errors


@pytest.mark.parametrize("name", ["knob", "interp", "skin", "reflection", "deck"])
def test_an_app_page_is_described_frame_by_frame_and_named_for_axe(offline_page, app_pages, name):
    """The page's picture says what each frame shows (its alt follows the slider), and
    axe-core finds nothing critical or serious on it."""
    from .conftest import skip_or_fail
    from .harness import axe_problem, axe_report, axe_violations, blocking

    page = offline_page
    page.goto(app_pages[name].resolve().as_uri())
    page.wait_for_function("() => document.getElementById('p2-frame').complete")
    img, slider = page.locator("#p2-frame"), page.locator("#p2-t")
    first = img.get_attribute("alt")
    assert first.startswith(name_title(name)) and len(first) > 40, first
    if slider.count():  # a page of one frame has no slider: its one alt is checked above
        last = int(slider.get_attribute("max"))
        slider.evaluate(f"(s) => {{ s.value = '{last}'; s.dispatchEvent(new Event('input')); }}")
        assert img.get_attribute("alt") not in (first, "", None)
    problem = axe_problem()
    if problem:
        skip_or_fail(problem)
    ours, _ = blocking(axe_violations(page))
    assert not ours, f"{name}'s page:\n" + axe_report(ours)


def name_title(name):
    from polar2d.apps import APPS

    return APPS[name].title

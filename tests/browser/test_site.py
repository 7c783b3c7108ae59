"""The course site (``make site``) in a real browser, opened from file:// with the network cut.

The site is built once per session, as ``make site`` builds it (Sphinx with ``-W``, every
lesson executed), into a temporary folder. Every page is then opened from ``file://``
in headless Chromium; every request that is not ``file:`` or ``data:`` is aborted and
recorded, and none may be attempted. A lesson page shows its mathematics (MathJax, from
the site's own copy), a loaded picture for every app the lesson displays, and, for its
main app, a player whose slider moves the picture and whose Play button runs it.

Two things the site cannot do alone are reported as expected failures, naming the app:
an app whose display bundle holds no ``image/png`` yet (issue 15 item 1), and an app
with no ``save_html`` yet (issue 15 item 6); they pass by themselves once the apps have
both. Screenshots of every page go to ``artifacts/screenshots/site_*.png``.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from . import harness
from .conftest import skip_or_fail

pytestmark = [pytest.mark.browser, pytest.mark.site]

SITE = harness.REPO / "site"
GENERATED = ("lessons", "_extra", "_players_missing")  # what the build writes into site/
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
LESSONS = sorted(p.stem for p in harness.notebooks_dir().glob("*.ipynb"))


def sphinx_build(src: Path, out: Path, notebooks: Path, strict: bool = True):
    """Build the site sources ``src`` into ``out``/html, with ``make site``'s options."""
    for mod in ("sphinx", "myst_nb", "furo", "mathjax"):
        if importlib.util.find_spec(mod) is None:
            skip_or_fail(f"{mod} is not installed: pip install -e '.[site]'")
    cmd = [sys.executable, "-m", "sphinx", "-b", "html", "-d", str(out / "doctrees")]
    cmd += ["-W", "--keep-going"] if strict else []
    env = dict(os.environ, MPLBACKEND="Agg", POLAR2D_SITE_NOTEBOOKS=str(notebooks))
    started = time.monotonic()
    run = subprocess.run(
        [*cmd, str(src), str(out / "html")], capture_output=True, text=True, env=env,
        timeout=1800,
    )  # fmt: skip
    took = time.monotonic() - started
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-5000:]
    return run, took


@pytest.fixture(scope="session")
def site(tmp_path_factory):
    """The built site: a copy of site/ built into a temporary folder, once."""
    root = tmp_path_factory.mktemp("site")
    shutil.copytree(SITE, root / "src", ignore=shutil.ignore_patterns(*GENERATED))
    run, took = sphinx_build(root / "src", root, harness.notebooks_dir())
    print(f"\nthe site built in {took:.0f}s into {root / 'html'}")
    missing = {p.name: p.read_text().strip() for p in (root / "src/_players_missing").iterdir()}
    return {"html": root / "html", "executed": root / "jupyter_execute", "missing": missing}


def apps_in(executed: Path) -> list[dict]:
    """The app outputs (widget views) of an executed lesson, in order."""
    nb = json.loads(executed.read_text(encoding="utf-8"))
    return [
        out["data"]
        for cell in nb["cells"]
        for out in cell.get("outputs", [])
        if WIDGET_VIEW in out.get("data", {})
    ]


def open_page(page, path: Path) -> None:
    """Open ``path`` and wait for it, its pictures and its mathematics."""
    page.set_viewport_size({"width": 1400, "height": 1000})
    page.goto(path.resolve().as_uri(), wait_until="load")
    page.wait_for_function("() => [...document.images].every((i) => i.complete)")
    if page.locator(".math").count():
        page.wait_for_function(
            "() => window.MathJax && MathJax.startup && MathJax.startup.promise",
            timeout=20_000,
        )
        page.evaluate("() => MathJax.startup.promise")


def loaded_output_images(page) -> list[dict]:
    """The pictures in cell outputs: their source (kind) and their decoded size."""
    return page.evaluate(
        """() => [...document.querySelectorAll('.cell_output img')].map((i) => ({
            src: i.getAttribute('src').slice(0, 40), w: i.naturalWidth, h: i.naturalHeight,
            shown: i.getBoundingClientRect().width }))"""
    )


# The page's prose with code, typeset mathematics and scripts taken out: what is left
# holds no TeX delimiter unless a formula failed to parse.
UNTYPESET_JS = """() => {
  const a = document.querySelector('article').cloneNode(true);
  a.querySelectorAll('pre, code, mjx-container, script, style, iframe').forEach((e) => e.remove());
  return a.textContent;
}"""


def test_no_page_names_a_remote_resource(site):
    """No script, stylesheet, picture, font or frame of any page comes from a server."""
    remote = re.compile(
        r"""<(?:script|link|img|iframe|source)\b[^>]*?(?:src|href)=["']?(https?:)?//"""
    )
    pages = sorted(site["html"].rglob("*.html"))
    assert len(pages) >= len(LESSONS) + 2
    for path in pages:
        text = path.read_text(encoding="utf-8")
        assert not remote.search(text), f"{path.name} loads {remote.search(text).group()}"
        assert "widget-state+json" not in text, f"{path.name} carries the widget state"
        assert "require.js" not in text and "embed-amd" not in text, path.name
    for css in site["html"].rglob("*.css"):
        assert not re.search(r"url\(\s*['\"]?(https?:)?//", css.read_text()), css.name
    assert (site["html"] / "_static/mathjax/tex-svg.js").is_file()


@pytest.mark.parametrize("name", ["index", "live", *(f"lessons/{n}" for n in LESSONS)])
def test_page_offline(offline_page, site, shots, name):
    """Every page opens from file:// asking the network for nothing, with no JS error;
    its mathematics is typeset and no widget is shown as its text repr."""
    page = offline_page
    open_page(page, site["html"] / f"{name}.html")
    math = page.locator(".math").count()
    if math:
        typeset = page.locator("mjx-container svg").count()
        assert typeset >= math, f"{typeset} of {math} formulas typeset"
    stray = page.evaluate(UNTYPESET_JS)
    assert "$" not in stray and "\\begin" not in stray, f"TeX left as text: {stray[:300]}"
    body = page.locator("article").inner_text()
    assert not harness.WIDGET_REPR.search(body), harness.WIDGET_REPR.search(body).group()
    assert not harness.TRACEBACK.search(body), "a traceback on the page"
    if name.startswith("lessons/"):
        player = page.locator(".p2-player iframe")
        if player.count():
            page.frame_locator(".p2-player iframe").locator("#p2-frame").wait_for()
            player.scroll_into_view_if_needed()
            page.wait_for_timeout(300)
    page.screenshot(path=str(shots / f"site_{name.replace('/', '_')}.png"), full_page=True)
    assert page.outside == [], f"{name} asked the network for {page.outside}"
    assert page.console.errors == [], page.console.errors


def test_search_works_offline(offline_page, site):
    """The site's search finds the lessons from file://, fetching nothing it may not."""
    page = offline_page
    page.goto((site["html"] / "search.html").as_uri() + "?q=knob")
    found = page.locator("#search-results li a")
    found.first.wait_for()
    titles = found.all_inner_texts()
    assert any("The knob" in t for t in titles), titles
    assert page.outside == [] and page.console.errors == [], page.console.errors


@pytest.mark.parametrize("lesson", LESSONS)
def test_lesson_shows_a_picture_per_app(offline_page, site, lesson):
    """Each app the lesson displays is on the page as a loaded picture (its image/png)."""
    apps = apps_in(site["executed"] / "lessons" / f"{lesson}.ipynb")
    with_png = sum("image/png" in data for data in apps)
    open_page(offline_page, site["html"] / "lessons" / f"{lesson}.html")
    images = loaded_output_images(offline_page)
    assert all(i["w"] > 0 and i["h"] > 0 and i["shown"] > 100 for i in images), images
    assert len(images) >= with_png, f"{len(images)} pictures for {with_png} apps with one"
    views = offline_page.locator(f'script[type="{WIDGET_VIEW}"]').count()
    assert views == len(apps) - with_png, "a widget view where a picture was given"
    assert apps, f"{lesson} displays no app"
    missing = ["".join(d["text/plain"])[:60] for d in apps if "image/png" not in d]
    assert not missing, f"apps with no image/png in their bundle: {missing}"


def frame_digest(frame) -> str:
    src = frame.locator("#p2-frame").get_attribute("src") or ""
    assert src.startswith("data:image/png;base64,"), src[:40]
    return hashlib.sha1(src.encode()).hexdigest()


# The player's content: from the top of its page to the bottom margin of its body.
PLAYER_HEIGHT_JS = """(b) => b.getBoundingClientRect().bottom
    + parseFloat(getComputedStyle(b).marginBottom)"""


def check_player(page, shot: Path) -> None:
    """The page's one player, in its iframe: a picture that fits, that the slider moves
    and Play runs, at a desktop width and at a phone's."""
    iframe = page.locator(".p2-player iframe")
    assert iframe.count() == 1
    iframe.scroll_into_view_if_needed()
    frame = page.frame_locator(".p2-player iframe")
    picture = frame.locator("#p2-frame")
    picture.wait_for()
    size = picture.evaluate("(i) => [i.complete, i.naturalWidth, i.naturalHeight]")
    assert size[0] and size[1] > 200 and size[2] > 50, size
    for width in (1400, 400):  # the player fits its iframe: nothing cut off, no scroll bar
        page.set_viewport_size({"width": width, "height": 1000})
        inner = frame.locator("body").evaluate(PLAYER_HEIGHT_JS)
        outer = iframe.evaluate("(f) => f.clientHeight")
        assert inner <= outer, f"at {width}px the player is {inner:.0f}px in {outer}px"
    page.set_viewport_size({"width": 1400, "height": 1000})

    # scrub: moving the slider shows another picture, and back shows the first again
    slider, label = frame.locator("#p2-t"), frame.locator("#p2-label")
    first, first_label = frame_digest(frame), label.inner_text()
    last = int(slider.get_attribute("max"))
    slider.evaluate(f"(s) => {{ s.value = '{last // 2}'; s.dispatchEvent(new Event('input')); }}")
    middle = frame_digest(frame)
    assert middle != first and label.inner_text() != first_label
    iframe.scroll_into_view_if_needed()
    iframe.screenshot(path=str(shot))
    slider.focus()
    slider.press("Home")
    assert frame_digest(frame) == first and label.inner_text() == first_label

    # play runs the frames by itself; pause stops them
    play = frame.locator("#p2-play")
    play.click()
    seen = {label.inner_text()}
    harness.wait_for(lambda: len(seen.add(label.inner_text()) or seen) >= 4, 8.0)
    assert len(seen) >= 4, f"Play showed only {seen}"
    play.click()
    stopped = label.inner_text()
    page.wait_for_timeout(500)
    assert label.inner_text() == stopped
    assert page.outside == [], f"the player asked the network for {page.outside}"
    assert page.console.errors == [], page.console.errors


@pytest.mark.parametrize("lesson", LESSONS)
def test_lesson_player_scrubs_and_plays(offline_page, site, shots, lesson):
    """The main app's player, framed in the lesson page."""
    assert lesson not in site["missing"], f"{site['missing'][lesson]}: no player"
    open_page(offline_page, site["html"] / "lessons" / f"{lesson}.html")
    check_player(offline_page, shots / f"site_player_{lesson}.png")


# A stand-in for an app as issue 15 items 1 and 6 describe it: its display bundle holds
# a widget view, a picture of its scene and a line of text, and save_html(path) writes its
# player. The site must show the picture (not the dead view, not the text) and the player.
STAND_IN_CELL = """\
import base64, io
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import polar2d as p2
from polar2d.export import export_animation

fig, ax = plt.subplots(figsize=(4, 2), dpi=50)
ax.plot([0, 1], [0, 1])
buf = io.BytesIO()
fig.savefig(buf, format="png")
open("bundle.png", "wb").write(buf.getvalue())


class StandIn:
    def _repr_mimebundle_(self, **kwargs):
        return {
            "application/vnd.jupyter.widget-view+json":
                {"model_id": "0123456789abcdef", "version_major": 2, "version_minor": 0},
            "image/png": base64.b64encode(buf.getvalue()).decode(),
            "text/plain": "Stand-in explorer: run the notebook in JupyterLab to drag it",
        }

    def save_html(self, path):
        export_animation(np.eye(2), p2.rotation(np.pi), path, frames=9, dpi=60)


def knob_explorer():  # the site finds the lesson's main app by its factory's name
    return StandIn()


knob = knob_explorer()
knob
"""


def test_an_app_shows_by_its_picture_and_its_player(offline_page, tmp_path, shots):
    """With the site's configuration, the bundle shows as its PNG, and save_html's page
    is framed after it as the lesson's player."""
    lessons = tmp_path / "notebooks"
    lessons.mkdir()
    harness.write_notebook(lessons / "02_the_knob.ipynb", [STAND_IN_CELL])
    shutil.copytree(SITE, tmp_path / "src", ignore=shutil.ignore_patterns(*GENERATED))
    sphinx_build(tmp_path / "src", tmp_path, lessons, strict=False)  # the index misses lessons
    page = offline_page
    open_page(page, tmp_path / "html/lessons/02_the_knob.html")
    images = loaded_output_images(page)
    assert len(images) == 1 and images[0]["w"] == 200, images
    src = page.locator(".cell_output img").get_attribute("src")
    shown = (tmp_path / "html/lessons" / src).resolve()
    given = tmp_path / "src/lessons/bundle.png"  # written by the cell as it ran
    assert shown.read_bytes() == given.read_bytes()
    assert page.locator(f'script[type="{WIDGET_VIEW}"]').count() == 0
    assert "Stand-in explorer" not in page.locator(".cell_output").first.inner_text()
    check_player(page, shots / "site_player_stand_in.png")


@pytest.mark.asks_another_machine
def test_the_guard_sees_a_framed_page_ask_the_network(offline_page, tmp_path):
    """The network guard covers the players' iframes too."""
    (tmp_path / "inner.html").write_text('<img src="https://example.invalid/x.png">')
    (tmp_path / "outer.html").write_text('<iframe src="inner.html"></iframe>')
    offline_page.goto((tmp_path / "outer.html").as_uri())
    assert harness.wait_for(lambda: offline_page.outside, 5.0)
    assert offline_page.outside[0].startswith("https://example.invalid/")


def self_check_count(lesson: str) -> int:
    """How many self-check cells the lesson has (a cell that ends by calling check_...)."""
    nb = json.loads((harness.notebooks_dir() / f"{lesson}.ipynb").read_text(encoding="utf-8"))
    ends = ["".join(c["source"]).strip().splitlines()[-1] for c in nb["cells"] if c["source"]]
    return sum(bool(re.match(r"check_\w+\(", e)) for e in ends)


@pytest.mark.parametrize("lesson", [n for n in LESSONS if self_check_count(n)])
def test_each_self_check_folds_its_answer(offline_page, site, shots, lesson):
    """Under each question a closed fold holds its worked answer: no dead "not answered
    yet" box, nothing of the answer shown until the fold is opened, its formulas typeset."""
    page = offline_page
    open_page(page, site["html"] / "lessons" / f"{lesson}.html")
    folds = page.locator("details.p2-reveal")
    assert folds.count() == self_check_count(lesson)
    assert page.evaluate("() => [...document.querySelectorAll('details')].every(d => !d.open)")
    assert "Not answered yet" not in page.locator("article").inner_text()
    first = folds.first
    accepted = first.get_by_text("Accepted", exact=False).first
    assert not accepted.is_visible() and not first.locator("table").first.is_visible()
    first.locator("summary").click()
    accepted.wait_for(state="visible")
    assert first.locator("mjx-container svg").count() > 0  # the worked solution's formulas
    first.scroll_into_view_if_needed()
    first.screenshot(path=str(shots / f"site_reveal_{lesson}.png"))
    # the "Try it" of a static page: what it can do, and the live one folded
    told = page.locator("blockquote", has_text="Try it on this page")
    live = page.locator("details.p2-live")
    assert told.count() + page.locator("blockquote", has_text="Try it in the live lesson").count()
    assert live.count() >= 1 and not live.first.locator("blockquote").is_visible()
    assert page.outside == [] and page.console.errors == [], page.console.errors


def test_the_knob_player_stops_at_both_zeros(offline_page, site):
    """The knob's player reaches theta* and theta* + 180 (9-degree steps step over both)."""
    page = offline_page
    open_page(page, site["html"] / "lessons" / "02_the_knob-player.html")
    slider, label = page.locator("#p2-t"), page.locator("#p2-label")
    seen = []
    for k in range(int(slider.get_attribute("max")) + 1):
        slider.evaluate(f"(s) => {{ s.value = '{k}'; s.dispatchEvent(new Event('input')); }}")
        seen.append(label.inner_text())
    assert [s for s in seen if "θ*" in s] == ["θ = -153.4° = θ* ± 180°", "θ = 26.6° = θ*"]


# -- what a screen reader gets: pictures that say what they show, named controls --------


@pytest.mark.parametrize("lesson", LESSONS)
def test_every_picture_of_a_lesson_says_what_it_shows(offline_page, site, lesson):
    """Each picture's alt is the description its app (or figure) gave, never its file's
    path: read from the PNG by the site's build (MyST-NB writes no alt)."""
    apps = apps_in(site["executed"] / "lessons" / f"{lesson}.ipynb")
    said = {"".join(d["text/plain"]) for d in apps}
    open_page(offline_page, site["html"] / "lessons" / f"{lesson}.html")
    alts = offline_page.evaluate(
        "() => [...document.querySelectorAll('.cell_output img')].map(i => i.alt)"
    )
    assert alts, f"{lesson} shows no picture"
    paths = [a for a in alts if a.endswith(".png") or "_images/" in a]
    assert not paths, f"{lesson}: pictures described by their file: {paths}"
    assert all(len(a) > 30 for a in alts), alts
    assert said <= set(alts), f"{lesson}: apps whose description is no alt: {said - set(alts)}"


#: pages of the site that axe-core checks: the front page, the page on running the
#: lessons, lessons with a lot of code and folded outputs, and a lesson's player
AXE_PAGES = ["index", "live", "lessons/02_the_knob", "lessons/05_edge_cases_and_3d",
             "lessons/08_skinning", "lessons/03_polar_interpolation-player"]  # fmt: skip


@pytest.mark.parametrize("width", [1400, 480])
@pytest.mark.parametrize("name", AXE_PAGES)
def test_axe_finds_nothing_critical_or_serious_on_the_site(offline_page, site, name, width):
    """No critical or serious violation, at a desktop's width and a phone's. What the
    theme (Furo) and MyST-NB get wrong is fixed by the site's build
    (``polar2d_site.ACCESSIBLE``): this test fails when one of those fixes stops working."""
    problem = harness.axe_problem()
    if problem:
        skip_or_fail(problem)
    page = offline_page
    open_page(page, site["html"] / f"{name}.html")
    page.set_viewport_size({"width": width, "height": 1000})
    found = harness.axe_violations(page)
    ours, _ = harness.blocking(found)
    others = sorted({f"{v['impact']} {v['id']}" for v in found})
    print(f"{name} at {width}px: {others or 'no violation'}")
    assert not ours, f"{name} at {width}px:\n" + harness.axe_report(ours)
    assert page.outside == [], page.outside

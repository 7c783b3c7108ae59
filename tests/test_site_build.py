"""The course site's build steps (site/_ext), without building the site.

The build itself and the pages in a browser: tests/browser/test_site.py (marker ``site``).
"""

from __future__ import annotations

import importlib.util
import json
import re
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sphinx")
from sphinx.errors import ExtensionError  # noqa: E402

import polar2d as p2  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
EXT = REPO / "site" / "_ext"


def load_site_ext():
    if str(EXT) not in sys.path:  # as site/conf.py puts it, for the extension's own modules
        sys.path.insert(0, str(EXT))
    spec = importlib.util.spec_from_file_location("polar2d_site", EXT / "polar2d_site.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


site = load_site_ext()


def player_namespace(shown: list) -> dict:
    """The player cell's text run as the lesson's kernel runs it, its display caught."""
    ns: dict = {}
    exec(compile(site.PLAYER_CELL.read_text(), str(site.PLAYER_CELL), "exec"), ns)
    ns["_display"] = shown.append
    return ns


def lesson(stem: str) -> dict:
    return json.loads((REPO / "notebooks" / f"{stem}.ipynb").read_text(encoding="utf-8"))


def test_every_lesson_names_its_main_app():
    stems = sorted(p.stem for p in (REPO / "notebooks").glob("*.ipynb"))
    assert sorted(site.LESSON_APPS) == stems


@pytest.mark.parametrize("stem", sorted(site.LESSON_APPS))
def test_the_player_cell_follows_the_app(tmp_path, stem):
    nb = lesson(stem)
    n = len(nb["cells"])
    out = site.with_player(nb, stem, tmp_path / "players", tmp_path / "missing")
    assert len(out["cells"]) == n + 1
    i = next(k for k, c in enumerate(out["cells"]) if c["id"].startswith("p2-site-player"))
    before = site._source(out["cells"][i - 1]).strip().splitlines()[-1]
    assert before == site.LESSON_APPS[stem]  # right after the cell that shows the app
    cell = out["cells"][i]
    assert cell["cell_type"] == "code" and cell["metadata"]["tags"] == ["remove-input"]
    call = cell["source"].strip().splitlines()[-1]
    assert call.startswith(f"show_player({site.LESSON_APPS[stem]}, ")
    assert str(tmp_path / "players" / f"{stem}-player.html") in call
    compile(cell["source"], stem, "exec")  # it parses


def test_a_lesson_without_its_app_cell_fails_the_build(tmp_path):
    nb = lesson("02_the_knob")
    nb["cells"] = [c for c in nb["cells"] if "knob_explorer" not in site._source(c)]
    with pytest.raises(ExtensionError, match=r"02_the_knob.*'knob'"):
        site.with_player(nb, "02_the_knob", tmp_path, tmp_path)
    other = {"cells": [], "metadata": {}}
    assert site.with_player(other, "zz_not_a_lesson", tmp_path, tmp_path) is other


def test_an_app_with_save_html_gets_its_page_framed(tmp_path):
    class App:
        def save_html(self, path):
            Path(path).write_text('<img id="p2-frame" alt="x" width="600" height="300">')

    shown: list = []
    page = tmp_path / "02_the_knob-player.html"
    player_namespace(shown)["show_player"](App(), str(page), str(tmp_path / "missing"))
    assert page.is_file() and not (tmp_path / "missing").exists()
    (html,) = [s.data for s in shown]
    assert '<iframe src="02_the_knob-player.html"' in html
    assert 'style="--p2-aspect: 0.5000"' in html  # the picture's height / width
    assert not re.search(r"(src|href)=\"https?:", html)


@pytest.mark.slow
def test_every_lesson_app_is_framed_from_its_own_save_html(tmp_path):
    from polar2d.widgets import interp_explorer

    app = interp_explorer(np.eye(2), p2.rotation(np.deg2rad(90)))
    shown: list = []
    page = tmp_path / "01_the_problem-player.html"
    player_namespace(shown)["show_player"](app, str(page), str(tmp_path / "missing"))
    text = page.read_text()
    assert text.count("data:image/png;base64,") == len(app.sweep_frames())
    assert "http" not in text.split("<script")[0]
    assert len(shown) == 1 and "01_the_problem-player.html" in shown[0].data


def test_an_app_with_no_html_export_says_so(tmp_path):
    shown: list = []
    player_namespace(shown)["show_player"](object(), str(tmp_path / "p.html"), str(tmp_path / "m"))
    assert shown == [] and not (tmp_path / "p.html").exists()
    assert (tmp_path / "m").read_text().strip() == "object has no save_html(path)"


# -- the lessons' words for a static page (site/_ext/site_text.py, self_checks.py)

self_checks = sys.modules["self_checks"]
site_text = sys.modules["site_text"]
SECTIONS = self_checks.read()
FOLDS = re.compile(r'<details class="p2-(?:live|reveal)">.*?</details>', re.S)


def site_copy(stem: str) -> dict:
    return site.for_the_site(lesson(stem), stem, SECTIONS)


def test_every_self_check_is_followed_by_its_folded_solution():
    for stem in sorted(site.LESSON_APPS):
        cells = site_copy(stem)["cells"]
        for i, cell in enumerate(cells):
            checker = cell["cell_type"] == "code" and site_text._checker_call(site._source(cell))
            if not checker:
                continue
            assert "remove-output" in cell["metadata"]["tags"]  # no "not answered yet"
            fold = site._source(cells[i + 1])
            assert fold.startswith('<details class="p2-reveal">'), (stem, checker)
            (section,) = [
                s for s in SECTIONS if (s.notebook, s.checker) == (f"{stem}.ipynb", checker)
            ]
            for entry in section.entries:
                if entry.kind == "answer" or entry.kind == "mistake":
                    assert entry.typed.splitlines()[0] in fold, (checker, entry.typed)
            assert "For the lecturer" not in fold and "- Computed:" not in fold
            assert "*Solution.*" in fold and "not told apart" not in fold


def _live_words_left(nb: dict) -> list:
    """Sentences outside the folds that ask for what only a running lesson does, and do
    not say so (naming the player or the live lesson)."""
    left = []
    for cell in nb["cells"]:
        if cell["cell_type"] != "markdown":
            continue
        text = FOLDS.sub("", site._source(cell))
        for sentence in re.split(r"(?<=[.?!])\s+", text):
            if site_text.LIVE_ONLY.search(sentence) and not re.search(r"player|live", sentence):
                left.append(sentence.strip()[:120])
    return left


@pytest.mark.parametrize("stem", sorted(site.LESSON_APPS))
def test_the_site_asks_for_nothing_a_static_page_cannot_do(stem):
    assert _live_words_left(lesson(stem)), "the notebook itself asks to drag and type"
    assert _live_words_left(site_copy(stem)) == []


def test_a_try_it_is_told_for_the_page_and_kept_in_a_fold():
    text = (
        "Intro.\n\n> **Predict.** How much?\n>\n> **Try it.** Drag **t** to 0.5.\n"
        "> Then press Play.\n\nAfter."
    )
    out = site_text.try_it(text, "> **Try it on this page.** HERE")
    assert out.startswith("Intro.\n\n> **Predict.** How much?\n\n> **Try it on this page.** HERE")
    fold = FOLDS.search(out).group()
    assert "> **Try it.** Drag **t** to 0.5.\n> Then press Play." in fold
    assert out.endswith("</details>\n\nAfter.")
    # a bold word inside the try-it does not end it; the next labelled paragraph does
    text = "> **Try it.** Tick\n> **ghost frames** and look.\n>\n> **Predict.** Next?"
    out = site_text.try_it(text, "HERE")
    assert "> **ghost frames** and look." in FOLDS.search(out).group()
    assert out.rstrip().endswith("> **Predict.** Next?")


def test_the_player_is_offered_only_where_the_try_it_is_about_the_main_app():
    nb = site_copy("02_the_knob")
    texts = [site._source(c) for c in nb["cells"] if c["cell_type"] == "markdown"]
    with_player = [t for t in texts if "**Try it on this page.**" in t]
    without = [t for t in texts if "**Try it in the live lesson.**" in t]
    assert len(with_player) == 1 and "sweeps θ from −180° to 180°" in with_player[0]
    assert "## 2. Turn the knob" in with_player[0] and "## 5. On your own matrix" in without[0]


def test_a_prediction_s_output_waits_in_a_fold():
    cells = site_copy("01_the_problem")["cells"]
    hidden = [site._source(c) for c in cells if "hide-output" in c["metadata"].get("tags", [])]
    assert any("M1 = p2.rotation(np.deg2rad(60))" in h for h in hidden)
    assert all("print(" in h for h in hidden)


def test_a_cell_s_site_wording_must_still_fit_the_cell():
    nb = lesson("01_the_problem")
    copy = site_copy("01_the_problem")
    assert "Shift + Enter" in site._source(nb["cells"][0])
    assert "Shift + Enter" not in site._source(copy["cells"][0])
    nb["cells"][0]["source"] = "The lesson, reworded."
    with pytest.raises(ExtensionError, match="no\\s+longer says"):
        site.for_the_site(nb, "01_the_problem", SECTIONS)


def test_a_self_check_without_a_worked_solution_fails_the_build():
    nb = lesson("01_the_problem")
    nb["cells"].append({"cell_type": "code", "metadata": {}, "source": "check_nothing(...)"})
    with pytest.raises(ExtensionError, match="check_nothing"):
        site.for_the_site(nb, "01_the_problem", SECTIONS)

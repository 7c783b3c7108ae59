"""The course site's build steps (site/_ext), without building the site.

The build itself and the pages in a browser: tests/browser/test_site.py (marker ``site``).
"""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sphinx")
from sphinx.errors import ExtensionError  # noqa: E402

import polar2d as p2  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
EXT = REPO / "site" / "_ext"


def load_site_ext():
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

"""The course site's build steps (site/_ext), without building the course site.

One test (marker ``site``) builds a tiny site of two broken lessons, to read what the
build says. The course site itself and its pages in a browser: tests/browser/test_site.py.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import shutil
import subprocess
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


STEMS = sorted(p.stem for p in (REPO / "notebooks").glob("*.ipynb"))


def test_every_lesson_is_some_apps_main_lesson():
    """``App.lessons`` names every lesson once, and only lessons there are."""
    from polar2d.apps import APPS

    assert all(site.lesson_app(stem) is not None for stem in STEMS)
    named = sorted(n for cls in APPS.values() for n in cls.lessons)
    assert named == sorted(site.lesson_number(stem) for stem in STEMS)


@pytest.mark.parametrize("stem", STEMS)
def test_the_player_cell_follows_the_app(tmp_path, stem):
    nb = lesson(stem)
    n = len(nb["cells"])
    app = site.lesson_app(stem)
    out = site.with_player(nb, stem, tmp_path / "players", tmp_path / "missing")
    assert len(out["cells"]) == n + 1
    i = next(k for k, c in enumerate(out["cells"]) if c["id"].startswith("p2-site-player"))
    shows = site._source(out["cells"][i - 1])
    assert f"{app.factory}(" in shows  # right after the cell that shows the app
    expr = shows.strip().splitlines()[-1]
    assert not any(f"{app.factory}(" in site._source(c) for c in out["cells"][: i - 1])
    cell = out["cells"][i]
    assert cell["cell_type"] == "code" and cell["metadata"]["tags"] == ["remove-input"]
    call = cell["source"].strip().splitlines()[-1]
    assert call.startswith(f"show_player({expr}, ")
    assert str(tmp_path / "players" / f"{stem}-player.html") in call
    compile(cell["source"], stem, "exec")  # it parses


def test_the_main_apps_are_the_ones_the_site_has_always_shown():
    expr = {stem: site.main_app_cell(lesson(stem), stem)[1] for stem in STEMS}
    assert expr == {
        "01_the_problem": "explorer",
        "02_the_knob": "knob",
        "03_polar_interpolation": "explorer",
        "04_affine_and_trs": "trs",
        "05_edge_cases_and_3d": "flip",
        "06_lecture_demo": "widgets.deck()",
        "07_polar_in_3d": "view",
        "08_skinning": "arm",
    }


def test_a_lesson_without_its_app_cell_fails_the_build(tmp_path):
    nb = lesson("02_the_knob")
    nb["cells"] = [c for c in nb["cells"] if "knob_explorer" not in site._source(c)]
    with pytest.raises(ExtensionError, match=r"02_the_knob.*knob_explorer.*Knob explorer"):
        site.with_player(nb, "02_the_knob", tmp_path, tmp_path)
    other = lesson("02_the_knob")
    assert site.with_player(other, "zz_not_a_lesson", tmp_path, tmp_path) is other


def test_a_lesson_two_apps_name_fails_the_build(monkeypatch):
    from polar2d.apps import APPS

    monkeypatch.setattr(APPS["reflection"], "lessons", (5,))
    with pytest.raises(ExtensionError, match=r"05_edge_cases_and_3d: the main lesson of 2 apps"):
        site.lesson_app("05_edge_cases_and_3d")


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
    for stem in STEMS:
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


@pytest.mark.parametrize("stem", STEMS)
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


# --------------------------------------------------------------------------- a lesson fails


def code_cell(source, outputs=(), count=None):
    return {"cell_type": "code", "source": source, "outputs": list(outputs),
            "execution_count": count, "metadata": {}}  # fmt: skip


RAISED = {
    "output_type": "error",
    "ename": "ValueError",
    "evalue": "the lesson is broken",
    "traceback": ["\x1b[31mValueError\x1b[39m Traceback", "Cell In[2], line 2", "----> 2 raise"],
}


def test_a_raising_cell_is_named_with_its_text_and_error():
    nb = {"cells": [code_cell("x = 1", count=1),
                    {"cell_type": "markdown", "source": "text"},
                    code_cell("y = 2\nraise ValueError('the lesson is broken')", [RAISED], 2),
                    code_cell("z = 3")]}  # fmt: skip
    text = site.failure_report(nb, "CellExecutionError", "notebooks/02_x.ipynb", 180)
    head, *rest = text.splitlines()
    assert head == "notebooks/02_x.ipynb: code cell 2 of 3 raised ValueError: the lesson is broken"
    assert "    raise ValueError('the lesson is broken')" in rest
    assert "    ----> 2 raise" in rest  # the traceback, without its colour codes
    assert "\x1b" not in text


def test_a_cell_past_the_limit_is_named_with_the_limit():
    nb = {"cells": [code_cell("x = 1", count=1), code_cell("while True:\n    pass", count=2),
                    code_cell("z = 3")]}  # fmt: skip
    text = site.failure_report(nb, "CellTimeoutError", "notebooks/03_y.ipynb", 7)
    head = text.splitlines()[0]
    assert head.startswith("notebooks/03_y.ipynb: code cell 2 of 3 was stopped after running")
    assert "for 7 s, the limit for one cell" in head and site.TIME_LIMIT_ENV in head
    assert "    while True:" in text


def test_a_long_cell_is_shown_in_part():
    source = "\n".join(f"line_{i} = {i}" for i in range(40))
    text = site.failure_report({"cells": [code_cell(source, [RAISED], 1)]}, "E", "l", 1)
    assert "line_0 = 0" in text and "line_39 = 39" in text and "line_20 = 20" not in text


def test_the_time_limit_comes_from_the_environment(monkeypatch):
    monkeypatch.delenv(site.TIME_LIMIT_ENV, raising=False)
    assert site.cell_time_limit(180) == 180
    monkeypatch.setenv(site.TIME_LIMIT_ENV, "5")
    assert site.cell_time_limit(180) == 5
    for bad in ("0", "-3", "soon", "1.5"):
        monkeypatch.setenv(site.TIME_LIMIT_ENV, bad)
        assert site.cell_time_limit(180) == 180


def test_the_configured_limit_is_stated_and_the_errors_shown():
    conf = (REPO / "site" / "conf.py").read_text()
    assert "nb_execution_raise_on_error = False" in conf  # Sphinx would only name the file
    limit = int(re.search(r"^nb_execution_timeout = (\d+)", conf, re.M).group(1))
    assert 60 <= limit <= 300, limit


BROKEN_LESSONS = {
    "zz_raises": ["x = 1", "y = x + 1\nraise ValueError('the lesson is broken')"],
    "zz_hangs": ["import time\nwhile True:\n    time.sleep(0.1)", "never = 1"],
}


@pytest.mark.site
def test_a_broken_lesson_stops_the_build_with_its_cell_and_error(tmp_path):
    """A tiny site of two lessons, one that raises and one that hangs, built as
    ``make site`` builds (``-W --keep-going``) with a 5 s limit per cell."""
    from .browser.harness import write_notebook

    for mod in ("myst_nb", "furo", "mathjax"):
        pytest.importorskip(mod)
    lessons = tmp_path / "notebooks"
    lessons.mkdir()
    for stem, cells in BROKEN_LESSONS.items():
        path = write_notebook(lessons / f"{stem}.ipynb", cells)
        nb = json.loads(path.read_text(encoding="utf-8"))  # a title, for the toctree
        nb["cells"].insert(0, {"cell_type": "markdown", "id": "t", "metadata": {},
                               "source": f"# {stem}"})  # fmt: skip
        path.write_text(json.dumps(nb), encoding="utf-8")
    src = tmp_path / "src"
    shutil.copytree(REPO / "site", src, ignore=shutil.ignore_patterns("lessons", "_extra"))
    toc = "\n".join(f"lessons/{stem}" for stem in BROKEN_LESSONS)
    (src / "index.md").write_text(f"# Tiny\n\n```{{toctree}}\n{toc}\nlive\n```\n")
    env = dict(os.environ, MPLBACKEND="Agg", POLAR2D_SITE_NOTEBOOKS=str(lessons))
    env[site.TIME_LIMIT_ENV] = "5"
    run = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html",
         "-d", str(tmp_path / "doctrees"), str(src), str(tmp_path / "html")],
        capture_output=True, text=True, env=env, timeout=300,
    )  # fmt: skip
    err = run.stderr
    assert run.returncode == 1, run.stdout[-2000:] + err[-3000:]
    raised = f"{lessons / 'zz_raises.ipynb'}: code cell 2 of 2 raised ValueError: the lesson is"
    assert raised in err, err[-3000:]
    assert "    raise ValueError('the lesson is broken')" in err
    hung = f"{lessons / 'zz_hangs.ipynb'}: code cell 1 of 2 was stopped after running for 5 s"
    assert hung in err, err[-3000:]
    assert "2 lesson(s) failed" in err
    assert "a lesson's cell may run for 5 s at most" in run.stdout
    # (the kernel stopped in its loop may still print its own ZMQError on the way out)
    assert "report this" not in err.lower() and "sphinx-doc/sphinx/issues" not in err

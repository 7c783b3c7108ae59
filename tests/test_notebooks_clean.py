"""The lessons are committed clean, and each one has the parts a lesson needs.

Outputs
-------
Notebooks are committed with their outputs as pictures and text: every app's output
holds the picture it painted (``image/png``, its description as the ``alt`` in the
output's metadata and in an ``<img>`` of ``text/html``) and a line of ``text/plain``,
and no widget view or widget state. So GitHub, nbviewer and plain ``jupyter nbconvert``
show a lesson's pictures before anybody runs it; running it in JupyterLab replaces each
with the live app. Outputs are written by one command, which runs every lesson in a
fresh kernel (in a temporary folder) and writes it back in that form::

    make outputs        # .venv/bin/python -m tests.test_notebooks_clean notebooks/*.ipynb

``tests/test_travel.py`` runs the lessons again and fails when a committed output is not
what the code shows now (its text, its description, its picture): after a change that
shows differently, run the command.

The *checked* cells print deterministic text, and what they must print is kept beside
the tests, in ``tests/notebook_outputs.json`` (notebook name -> cell id -> expected
stdout), which the same command refreshes.

A checked cell carries the cell tag ``nbval-check-output`` in its metadata
(``"metadata": {"tags": ["nbval-check-output"]}``; in JupyterLab: the property
inspector, "Cell Tags"). nbval 0.11 reads it like the ``# NBVAL_CHECK_OUTPUT`` comment
(``find_metadata_tags`` in ``nbval/plugin.py`` lower-cases the comment markers and
turns ``_`` into ``-``), but a student never sees it in the code; the comment form is
refused below.

``pytest --nbval-lax`` compares a checked cell's new output with the output stored in
the notebook, but only if the stored cell counts as *run*: nbval 0.11
(``IPyNbCell.runtest`` in ``nbval/plugin.py``) sets ``unrun = self.cell.execution_count
is None`` and compares only when ``not unrun`` (:func:`test_checked_cells_are_really_compared`
shows both halves of this). ``tests/test_notebooks.py`` runs nbval on temporary copies
into which the expected outputs are put back, so the comparison never rests on what a
notebook happened to be saved with; the tests below keep the expected outputs honest:
text on stdout only, one entry for every checked cell and none for any other.

Checked cells print deterministic text only, with ``np.set_printoptions(precision=6,
suppress=True)`` set in the first checked cell of each notebook and explicit f-string
formats elsewhere, so their output is the same on every platform.

Lesson structure
----------------
Lessons 1-5, 7 and 8 each have: a title ``# Lesson N · ...``; "After this lesson you will
be able to"; links to the previous lesson and to the next notebook (if any); the
standard first code cell (lesson 7 imports its 3D view instead of the 2D apps); at
least one "Try it" prompt; at least one self-check (a ``my_... = ...`` placeholder and a
checker from :mod:`polar2d.exercises`); at least one checked numeric cell; a pointer
to the widget source (``??``); and a "Summary" with what comes next. Lesson 6 is the
lecture demo, also served by Voila with code hidden: a title, one short markdown cell
(with a "Try it") and the app cell -- no self-check and no summary, on purpose.
"""

import html
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from .lazy import lazy_import

nbformat = lazy_import("nbformat")


ROOT = Path(__file__).resolve().parents[1]
NB_DIR = ROOT / "notebooks"
TAG = "nbval-check-output"  # the cell tag that makes nbval compare a cell's output
COMMENT_MARKER = "NBVAL_CHECK_OUTPUT"  # the same mark as a code comment: not in lessons
EXPECTED = ROOT / "tests" / "notebook_outputs.json"
LESSONS = [
    "01_the_problem.ipynb",
    "02_the_knob.ipynb",
    "03_polar_interpolation.ipynb",
    "04_affine_and_trs.ipynb",
    "05_edge_cases_and_3d.ipynb",
]
DEMO = "06_lecture_demo.ipynb"
LESSON_7 = "07_polar_in_3d.ipynb"
LESSON_8 = "08_skinning.ipynb"
ALL = [*LESSONS, DEMO, LESSON_7, LESSON_8]
SETUP = "import numpy as np\n\nimport polar2d as p2\nfrom polar2d import widgets"
# the lessons with the full structure: all but the lecture demo
STRUCTURED = [*LESSONS, LESSON_7, LESSON_8]


def run_nbval(paths, cwd, *options, timeout=900):
    """Run nbval as the suite does (lax, current environment) on `paths`, in a fresh
    pytest process with none of this project's pytest options."""
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "--nbval-lax",
            "--nbval-current-env",
            "-q",
            "-p",
            "no:cacheprovider",
            "-o",
            "addopts=",
            *options,
            *map(str, paths),
        ],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=dict(os.environ, MPLBACKEND="Agg"),
        timeout=timeout,
    )


def _read(name):
    return nbformat.read(NB_DIR / name, as_version=4)


def _is_checked(cell):
    return cell.cell_type == "code" and TAG in cell.metadata.get("tags", [])


def _markdown(nb):
    return "\n\n".join(c.source for c in nb.cells if c.cell_type == "markdown")


def _code_cells(nb):
    return [c for c in nb.cells if c.cell_type == "code"]


#: a code cell that shows an app: it calls a factory of polar2d.widgets
APP_CALL = re.compile(r"\bwidgets\.\w+\(")
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


NO_DESCRIPTION = "No description has been provided for this image"


def app_images(body):
    """``[(alt or None), ...]`` of every PNG ``<img>`` in nbconvert's HTML."""
    tags = re.findall(r'<img[^>]+src="data:image/png;base64,[^>]*>', body)
    return [m.group(1) if (m := re.search(r'alt="([^"]*)"', tag)) else None for tag in tags]


def committed_outputs(outputs, where=""):
    """A cell's outputs as they are committed: each display without its widget view
    (the picture, its ``<img>`` and its line of text stay); a display that was nothing
    but a widget view goes; the text a cell prints in a row is one output. An error is
    refused: a lesson is committed as it runs."""
    out = []
    for o in outputs:
        if o.output_type == "error":
            raise ValueError(f"{where}: {o.ename}: {o.evalue}")
        if (
            o.output_type == "stream"
            and out
            and out[-1].output_type == "stream"
            and out[-1].name == o.name
        ):  # one cell's prints may come in one message or several, as the kernel flushes
            out[-1] = nbformat.from_dict({**out[-1], "text": out[-1].text + o.text})
            continue
        if o.output_type in ("display_data", "execute_result"):
            data = {k: v for k, v in o.data.items() if k != WIDGET_VIEW}
            if not data or set(data) == {"text/plain"} and WIDGET_VIEW in o.data:
                continue  # a widget with no picture: its repr says nothing useful
            meta = {k: v for k, v in o.get("metadata", {}).items() if k in data}
            o = nbformat.from_dict({**o, "data": data, "metadata": meta})
        out.append(o)
    return out


def test_the_lessons_are_there():
    assert sorted(p.name for p in NB_DIR.glob("*.ipynb")) == ALL
    assert ALL[:6] == [*LESSONS, DEMO]


@pytest.mark.parametrize("name", ALL)
def test_valid_notebook(name):
    nb = _read(name)
    nbformat.validate(nb)
    assert nb.metadata.get("kernelspec", {}).get("name") == "python3"
    assert "widgets" not in nb.metadata, "saved widget state: strip it"


def load_expected():
    """Expected stdout of the checked cells: {notebook: {cell id: text}}."""
    return json.loads(EXPECTED.read_text(encoding="utf-8"))


@pytest.mark.parametrize("name", ALL)
def test_committed_with_pictures_and_text_only(name):
    """What GitHub and nbconvert show: no widget view or state (they would show a dead
    box), no error, no timing; each cell counted in order, as a run from the top."""
    nb = _read(name)
    assert "widgets" not in nb.metadata
    for i, cell in enumerate(_code_cells(nb), start=1):
        where = f"{name}, code cell {i}: {cell.source[:40]!r}"
        assert cell.execution_count == i, f"{where}: not run in order (make outputs)"
        assert not cell.metadata.get("execution"), f"{where}: timing metadata"
        assert cell.outputs == committed_outputs(cell.outputs, where), where
        if COMMENT_MARKER in cell.source:
            pytest.fail(
                f"{where}: a student would see the # {COMMENT_MARKER} comment; "
                f'remove it and tag the cell "{TAG}" instead'
            )
    pictures = [o for c in _code_cells(nb) for o in c.outputs if "image/png" in o.get("data", {})]
    apps = [c for c in _code_cells(nb) if APP_CALL.search(c.source)]
    assert len(pictures) >= len(apps) > 0, f"{name}: {len(apps)} apps, {len(pictures)} pictures"
    for out in pictures:
        alt = out.metadata["image/png"]["alt"]
        assert len(alt) > 40 and html.escape(alt) in "".join(out.data["text/html"]), alt


@pytest.mark.parametrize("name", ALL)
def test_checked_cells_are_committed_with_their_expected_text(name):
    expected = load_expected().get(name, {})
    for cell in _code_cells(_read(name)):
        if _is_checked(cell):
            text = "".join(o.text for o in cell.outputs if o.output_type == "stream")
            assert text == expected[cell.id], f"{name} {cell.id}: run make outputs"


def test_plain_nbconvert_shows_every_apps_picture_with_its_description():
    """``jupyter nbconvert --to html`` with no configuration of ours, as nbviewer does:
    an ``<img>`` with the picture's own description for every app a lesson shows."""
    from jupyter_core.paths import jupyter_path
    from nbconvert import HTMLExporter

    if not any(Path(d, "lab").is_dir() for d in jupyter_path("nbconvert", "templates")):
        pytest.skip("nbconvert's templates are not installed here (a venv that borrows it)")
    for name in ALL:
        nb = _read(name)
        body, _ = HTMLExporter().from_notebook_node(nb)
        alts = app_images(body)
        apps = [c for c in _code_cells(nb) if APP_CALL.search(c.source)]
        assert len(alts) >= len(apps) > 0, f"{name}: {len(alts)} pictures for {len(apps)} apps"
        assert NO_DESCRIPTION not in body, name
        for alt in alts:
            assert alt is not None and len(alt) > 40 and "run the notebook" not in alt.lower(), alt


@pytest.mark.parametrize("name", ALL)
def test_expected_outputs_match_the_checked_cells(name):
    checked = {c.id for c in _code_cells(_read(name)) if _is_checked(c)}
    expected = load_expected().get(name, {})
    assert set(expected) == checked, (
        f"{name}: checked cells {sorted(checked)} but expected outputs for {sorted(expected)}; "
        "refresh with: .venv/bin/python tests/test_notebooks_clean.py notebooks/*.ipynb"
    )
    for cell_id, text in expected.items():
        where = f"{name}, cell {cell_id}"
        assert text.strip(), f"{where}: nothing to compare"
        assert "0x" not in text, f"{where}: memory address in output"
        assert not re.search(r"-0\.0*(?![0-9])", text), (
            f"{where}: a signed zero in the output is not platform-stable"
        )


def test_no_expected_outputs_for_missing_notebooks():
    assert set(load_expected()) <= set(ALL)


@pytest.mark.parametrize("name", ALL)
def test_printoptions_set_before_checked_output(name):
    checked = [c for c in _code_cells(_read(name)) if _is_checked(c)]
    if checked:
        assert "np.set_printoptions(precision=6, suppress=True)" in checked[0].source


@pytest.mark.parametrize("name", STRUCTURED)
def test_lesson_structure(name):
    nb = _read(name)
    n = int(name[:2])
    first = nb.cells[0]
    assert first.cell_type == "markdown"
    assert first.source.startswith(f"# Lesson {n} · "), "title"
    assert "After this lesson you will be able to" in first.source
    i, k = STRUCTURED.index(name), ALL.index(name)
    if i > 0:
        assert f"]({STRUCTURED[i - 1]})" in first.source, "link to the previous lesson"
    if k + 1 < len(ALL):
        assert f"]({ALL[k + 1]})" in first.source, "link to the next lesson"
    code = _code_cells(nb)
    setup = SETUP
    assert code[0].source == setup, "the standard first code cell"
    md = _markdown(nb)
    assert "**Try it.**" in md
    assert "??" in md, "tell students where the plumbing lives"
    assert re.search(r"^## Summary", md, re.M)
    assert "**Next:**" in md.split("## Summary")[-1]
    assert any(_is_checked(c) for c in code), "at least one checked numeric cell"
    # the self-checks: a placeholder and a checker from polar2d.exercises
    checks = [c.source for c in code if re.search(r"\bcheck_\w+\(", c.source)]
    assert checks, "no self-check"
    assert all(re.search(r"^my_\w+ = \.\.\.|= \.\.\., \.\.\.", s, re.M) for s in checks)
    src = "\n".join(c.source for c in code)
    assert re.search(r"from polar2d\.exercises(\.lesson\d+)? import", src)


def test_key_formulas_are_visible():
    # the formula each lesson is about appears in a code cell, computed with numpy
    expect = {
        "01_the_problem.ipynb": "M_t = (1 - t) * M0 + t * M1",
        "02_the_knob.ipynb": "theta = np.arctan2(m21 - m12, m11 + m22)",
        "03_polar_interpolation.ipynb": "theta_t = theta0 + t * p2.wrap_angle(theta1 - theta0)",
        "04_affine_and_trs.ipynb": "scales = np.linalg.norm(L, axis=0)",
        "05_edge_cases_and_3d.ipynb": "X = 0.5 * (X + np.linalg.inv(X).T)",
        LESSON_7: "q_t = (np.sin((1 - t) * Omega) * q0 + np.sin(t * Omega) * q1s) / np.sin(Omega)",
        LESSON_8: "M_w = w[0] * M0 + w[1] * M1",
    }
    for name, formula in expect.items():
        if name not in ALL:
            continue
        src = "\n".join(c.source for c in _code_cells(_read(name)))
        assert formula in src, (name, formula)


def test_lesson_2_hides_the_knob_angle_until_snap():
    # the explorer must not give theta* away before the student turns the knob and
    # before section 3 derives it; Snap reveals it
    nb = _read("02_the_knob.ipynb")
    apps = [c.source for c in _code_cells(nb) if "knob_explorer(" in c.source]
    assert apps and all("show_answer=False" in a for a in apps), apps
    assert "Snap to atan2" in _markdown(nb)


def test_self_checks_are_not_answered_above_them():
    # the prose before a question must not state its answer
    nb = _read("05_edge_cases_and_3d.ipynb")
    before = []
    for cell in nb.cells:
        if "check_negative_eigenvalues(" in cell.source:
            break
        before.append(cell.source)
    text = "\n".join(before[:-1]).lower()  # all but the question itself
    assert "self-check 1" in before[-1].lower()
    assert "eigenvector" not in text and "negative eigenvalue" not in text, "gives it away"
    assert "one of" not in text


def test_lesson_2_says_what_turns_nothing():
    md = _markdown(_read("02_the_knob.ipynb"))
    first = md.split("## 2.")[0]
    assert "positive semi-definite" in first and "-I" in first
    assert "trace" in md and "half a turn off" in md


def test_lecture_demo_is_title_markdown_and_app():
    nb = _read(DEMO)
    kinds = [c.cell_type for c in nb.cells]
    assert kinds == ["markdown", "markdown", "code"]
    assert nb.cells[0].source.startswith("# Lesson 6 · ")
    assert "Try it" in nb.cells[1].source
    app = nb.cells[2].source
    assert app.rstrip().endswith("widgets.deck()")  # make demo opens the deck
    # served by Voila too: no links (relative notebook links are forbidden there) and
    # no instructions for whoever runs the notebook
    text = _markdown(nb)
    assert not re.findall(r"\]\(([^)]+)\)", text), "links break under Voila"
    for words in ("Run All", "make demo", "Run ▸"):
        assert words not in text


@pytest.mark.parametrize("name", ALL)
def test_links_point_to_existing_lessons(name):
    for target in re.findall(r"\]\(([^)]+\.ipynb)\)", _markdown(_read(name))):
        assert (NB_DIR / target).is_file(), target


def test_lesson_5_links_to_lesson_7():
    assert f"]({LESSON_7})" in _markdown(_read("05_edge_cases_and_3d.ipynb"))


def test_lesson_8_hides_the_curves_until_they_are_asked_for():
    # its predict step asks what the fold to 180 degrees does: the explorer must not
    # draw the curves against phi (which reach 180 degrees) before the student ticks them
    apps = [c.source for c in _code_cells(_read(LESSON_8)) if "skin_explorer(" in c.source]
    assert apps and all("curves=False" in a for a in apps), apps
    assert "tick **curves**" in _markdown(_read(LESSON_8))


@pytest.mark.parametrize("name", STRUCTURED)
def test_placeholders_are_the_committed_state(name):
    # every self-check is committed unanswered, so a fresh run says "not answered yet"
    src = "\n".join(c.source for c in _code_cells(_read(name)))
    answers = re.findall(r"^(my_\w+) = (.*?)(?:\s*#.*)?$", src, re.M)
    assert answers, "no placeholders"
    for a, rhs in answers:
        assert rhs == "...", f"{a} is committed with an answer: {rhs}"


@pytest.mark.notebook  # an nbval run in a fresh kernel
def test_checked_cells_are_really_compared(tmp_path):
    """A tagged cell whose stored output differs from what it prints fails nbval;
    the same cell without the tag is not compared (``--nbval-lax``)."""
    nb = nbformat.v4.new_notebook()
    tagged = {"tags": [TAG]}
    good = nbformat.v4.new_code_cell("print(6 * 7)", execution_count=1, metadata=tagged)
    good.outputs = [nbformat.v4.new_output("stream", name="stdout", text="42\n")]
    bad = nbformat.v4.new_code_cell("print(6 * 9)", execution_count=2, metadata=tagged)
    bad.outputs = [nbformat.v4.new_output("stream", name="stdout", text="42\n")]
    untagged = nbformat.v4.new_code_cell("print(6 * 9)", execution_count=3)
    untagged.outputs = [nbformat.v4.new_output("stream", name="stdout", text="42\n")]
    unrun = nbformat.v4.new_code_cell("print('anything')", metadata=tagged)
    nb.cells = [good, bad, untagged, unrun]
    assert [_is_checked(c) for c in nb.cells] == [True, True, False, True]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    path = tmp_path / "probe.ipynb"
    nbformat.write(nb, path)
    out = run_nbval([path], tmp_path, "-rA", timeout=120).stdout
    assert "1 failed, 3 passed" in out, out
    assert "Cell 1" in out.split("FAILED")[-1], out  # the wrong stored output
    # the untagged cell with the same wrong output passed: only the tag makes nbval
    # compare; and the unrun tagged cell passed without any comparison: the trap above


# --------------------------------------------------------------------------- refresh


def run_lesson(path, timeout=300):
    """``path`` run top to bottom in a fresh kernel, in a temporary folder (what a
    lesson writes stays out of the repository); its cells in the committed form."""
    import tempfile

    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    with tempfile.TemporaryDirectory(prefix="polar2d-outputs-") as work:
        NotebookClient(
            nb, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": work}}
        ).execute()
    count = 0
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
        if cell.cell_type == "code":
            count += 1
            cell.execution_count = count
            cell.outputs = committed_outputs(cell.outputs, f"{Path(path).name}, cell {count}")
    nb.metadata.pop("widgets", None)
    nb.metadata["language_info"] = {"name": "python"}
    return nb


def refresh_expected_outputs(paths, timeout=300):
    """Run each notebook in a fresh kernel; write it back with its outputs in the
    committed form, and store its checked cells' stdout in ``tests/notebook_outputs.json``."""
    expected = load_expected() if EXPECTED.exists() else {}
    for path in map(Path, paths):
        nb = run_lesson(path, timeout)
        texts = {}
        for cell in _code_cells(nb):
            if _is_checked(cell):
                others = [
                    o
                    for o in cell.outputs
                    if not (o.output_type == "stream" and o.name == "stdout")
                ]
                if others:
                    raise RuntimeError(
                        f"{path.name}: a checked cell printed more than text: "
                        f"{others[0].output_type}\n{cell.source}"
                    )
                texts[cell.id] = "".join(o.text for o in cell.outputs)
        nbformat.validate(nb)
        nbformat.write(nb, path)
        expected[path.name] = texts
        print(f"{path.name}: outputs written ({len(texts)} checked cells)")
    text = json.dumps(expected, indent=1, ensure_ascii=False, sort_keys=True)
    EXPECTED.write_text(text + "\n", encoding="utf-8")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: python -m tests.test_notebooks_clean notebooks/*.ipynb  (make outputs)")
    refresh_expected_outputs(sys.argv[1:])


def test_no_tex_in_a_folded_section_title():
    """A <summary> line is HTML: TeX there is shown as dollars on GitHub and the site."""
    for name in ALL:
        nb = nbformat.read(NB_DIR / name, as_version=4)
        for cell in nb.cells:
            for line in cell.source.splitlines():
                if "<summary>" in line:
                    assert "$" not in line, f"{name}: {line}"

"""The lessons travel: executed outside a live front-end, every app leaves a picture.

Each lesson is executed with nbclient (no browser, no widget manager), as nbconvert,
a book or a course server do. Every output that holds an app's widget view must also
hold an ``image/png`` of the app's picture and a one-line ``text/plain`` that says
what the picture shows, which is also the picture's ``alt`` (its output metadata).
Then nbconvert's HTML of the executed lesson, with the configuration that ``make lab``
installs (``etc/jupyter_nbconvert_config.json``: pictures before widget views, no
widget state), shows an ``<img>`` with that ``alt`` for every app and loads no widget
manager (nbconvert's own template still links require.js and MathJax). Plain
nbconvert, with no configuration at all, of a lesson whose outputs are pictures (as
GitHub and nbviewer show the lessons) gives every app's ``<img>`` its description too.

The lessons are committed with their outputs in that form (pictures and text, no
widget view): the same run says whether each committed output is still what the code
shows (:func:`test_the_committed_outputs_are_what_the_lessons_show_now`).
"""

import base64
import json
import re
from pathlib import Path

import pytest

from .lazy import lazy_import
from .test_notebooks_clean import (
    ALL,
    NB_DIR,
    NO_DESCRIPTION,
    WIDGET_VIEW,
    app_images,
    committed_outputs,
)

nbformat = lazy_import("nbformat")
nbclient = lazy_import("nbclient")


ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.notebook


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """Every lesson, executed once in a fresh kernel in a temporary folder."""
    work = tmp_path_factory.mktemp("travel")
    out = {}
    for name in ALL:
        nb = nbformat.read(NB_DIR / name, as_version=4)
        resources = {"metadata": {"path": str(work)}}
        nbclient.NotebookClient(nb, timeout=300, resources=resources).execute()
        out[name] = nb
    return out


def app_outputs(nb):
    return [
        (cell.id, out)
        for cell in nb.cells
        if cell.cell_type == "code"
        for out in cell.get("outputs", [])
        if WIDGET_VIEW in out.get("data", {})
    ]


@pytest.mark.parametrize("name", ALL)
def test_every_app_output_has_a_picture_and_a_line_of_text(executed, name):
    outs = app_outputs(executed[name])
    assert outs, f"{name} displays no app"
    for cell, out in outs:
        data = out["data"]
        assert "image/png" in data, f"{name} {cell}: no picture"
        png = base64.b64decode(data["image/png"])
        assert png[:8] == b"\x89PNG\r\n\x1a\n", f"{name} {cell}: not a PNG"
        text = "".join(data["text/plain"])
        assert "\n" not in text.strip() and "children=" not in text, text[:120]
        assert "run the notebook in JupyterLab" not in text, text  # true of no front-end
        assert out["metadata"]["image/png"]["alt"] == text, f"{name} {cell}: no alt"


def nbconvert_html(nb):
    """The HTML that ``jupyter nbconvert --to html`` writes with the shipped config."""
    from nbconvert import HTMLExporter
    from traitlets.config import Config

    config = Config(json.loads((ROOT / "etc" / "jupyter_nbconvert_config.json").read_text()))
    body, _ = HTMLExporter(config=config).from_notebook_node(nb)
    return body


@pytest.mark.parametrize("name", ALL)
def test_nbconvert_html_shows_a_figure_for_every_app(executed, name):
    nb = nbformat.from_dict(json.loads(json.dumps(executed[name])))
    nb.metadata.pop("widgets", None)  # the shipped config does not store widget state
    body = nbconvert_html(nb)
    images = re.findall(r'<img[^>]+src="data:image/png;base64,', body)
    pictures = sum(
        "image/png" in out.get("data", {})
        for cell in nb.cells
        if cell.cell_type == "code"
        for out in cell.get("outputs", [])
    )
    assert len(images) == pictures >= len(app_outputs(nb))
    assert f'type="{WIDGET_VIEW}"' not in body  # no dead widget view in place of a picture
    assert "html-manager" not in body and "widget-state+json" not in body


def _png_pixels(b64):
    """A PNG (base64) as grey levels in [0, 1], a little smaller (4 x 4 blocks averaged):
    the same picture painted by another build of the same fonts compares equal."""
    import io

    import matplotlib.image as mpimg

    img = mpimg.imread(io.BytesIO(base64.b64decode(b64)), format="png")
    grey = img[..., :3].mean(axis=2) if img.ndim == 3 else img
    h, w = (grey.shape[0] // 4) * 4, (grey.shape[1] // 4) * 4
    return grey[:h, :w].reshape(h // 4, 4, w // 4, 4).mean(axis=(1, 3))


#: how far (mean of |grey level difference|, of 1) a committed picture may be from a new
#: painting of it: far below what any change of state, colour or layout does
PICTURE_TOLERANCE = 0.004


def output_differences(committed, fresh, where):
    """What differs between the outputs committed for a cell and a new run's."""
    import numpy as np

    if len(committed) != len(fresh):
        return [f"{where}: {len(committed)} outputs committed, {len(fresh)} now"]
    out = []
    for k, (old, new) in enumerate(zip(committed, fresh, strict=True)):
        at = f"{where}, output {k}"
        if old.output_type != new.output_type:
            out.append(f"{at}: {old.output_type} committed, {new.output_type} now")
            continue
        if old.output_type == "stream":
            if old.text != new.text:
                out.append(f"{at}: printed {new.text[:80]!r}, committed {old.text[:80]!r}")
            continue
        if set(old.data) != set(new.data):
            out.append(f"{at}: {sorted(old.data)} committed, {sorted(new.data)} now")
            continue
        for mime in old.data:
            a, b = "".join(old.data[mime]), "".join(new.data[mime])
            if mime == "image/png":
                pa, pb = _png_pixels(a), _png_pixels(b)
                if pa.shape != pb.shape:
                    out.append(f"{at}: picture {pa.shape} committed, {pb.shape} now")
                elif (d := float(np.abs(pa - pb).mean())) > PICTURE_TOLERANCE:
                    out.append(f"{at}: the picture changed (mean difference {d:.4f})")
            elif mime == "text/html":  # the <img> of the same picture: its words only
                strip = lambda h: re.sub(r"base64,[^\"]+", "base64,", h)  # noqa: E731
                if strip(a) != strip(b):
                    out.append(f"{at}: text/html {strip(b)[:100]!r} now")
            elif a != b:
                out.append(f"{at}: {mime} {b[:100]!r} now, committed {a[:100]!r}")
        alt = lambda o: o.get("metadata", {}).get("image/png", {}).get("alt")  # noqa: E731
        if alt(old) != alt(new):
            out.append(f"{at}: described as {alt(new)!r} now, committed {alt(old)!r}")
    return out


@pytest.mark.parametrize("name", ALL)
def test_the_committed_outputs_are_what_the_lessons_show_now(executed, name):
    """A lesson whose committed pictures or text are stale fails: ``make outputs``."""
    committed = nbformat.read(NB_DIR / name, as_version=4)
    fresh = [c for c in executed[name].cells if c.cell_type == "code"]
    cells = [c for c in committed.cells if c.cell_type == "code"]
    assert [c.source for c in cells] == [c.source for c in fresh]
    problems = []
    for i, (old, new) in enumerate(zip(cells, fresh, strict=True), start=1):
        where = f"{name}, code cell {i}"
        problems += output_differences(old.outputs, committed_outputs(new.outputs, where), where)
    assert not problems, "stale outputs (run `make outputs`):\n" + "\n".join(problems[:12])


def descriptions(nb):
    """The ``text/plain`` of every app output, HTML-escaped as nbconvert writes an alt."""
    import html

    return [html.escape("".join(out["data"]["text/plain"])) for _, out in app_outputs(nb)]


@pytest.mark.parametrize("name", ALL)
def test_nbconvert_html_gives_every_app_picture_its_description(executed, name):
    nb = nbformat.from_dict(json.loads(json.dumps(executed[name])))
    nb.metadata.pop("widgets", None)
    body = nbconvert_html(nb)
    alts = app_images(body)
    assert NO_DESCRIPTION not in body
    for text in descriptions(nb):
        assert text in alts, f"{name}: no <img> has the alt {text[:80]!r}"


@pytest.mark.parametrize("name", ALL)
def test_plain_nbconvert_of_the_pictures_gives_every_app_its_alt(executed, name):
    """GitHub, nbviewer and ``jupyter nbconvert --to html`` with no configuration: the
    outputs as the committed lessons keep them (the picture and the text, no widget
    view or state) show every app as an ``<img>`` whose alt is its description."""
    from nbconvert import HTMLExporter

    nb = nbformat.from_dict(json.loads(json.dumps(executed[name])))
    nb.metadata.pop("widgets", None)
    want = descriptions(nb)
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            out.get("data", {}).pop(WIDGET_VIEW, None)
    body, _ = HTMLExporter().from_notebook_node(nb)  # no config: nbconvert's defaults
    alts = app_images(body)
    assert want, f"{name} shows no app"
    assert NO_DESCRIPTION not in body, f"{name}: a picture has no description"
    assert all(a is not None and len(a) > 40 for a in alts), alts
    for text in want:
        assert text in alts, f"{name}: no <img> has the alt {text[:80]!r}"

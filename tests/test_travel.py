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
"""

import base64
import json
import re
from pathlib import Path

import pytest

from .lazy import lazy_import
from .test_notebooks_clean import ALL, NB_DIR

nbformat = lazy_import("nbformat")
nbclient = lazy_import("nbclient")


ROOT = Path(__file__).resolve().parents[1]
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"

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


NO_DESCRIPTION = "No description has been provided for this image"


def app_images(body):
    """``[(alt or None), ...]`` of every PNG ``<img>`` in nbconvert's HTML."""
    tags = re.findall(r'<img[^>]+src="data:image/png;base64,[^>]*>', body)
    return [m.group(1) if (m := re.search(r'alt="([^"]*)"', tag)) else None for tag in tags]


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

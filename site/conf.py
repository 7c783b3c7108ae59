"""Sphinx + MyST-NB configuration of the polar2d course site (``make site``).

The site is built offline and loads nothing from the network when it is read:

- the lessons are executed at build time (a lesson that fails fails the build) and the
  apps are shown by the ``image/png`` in their display bundle, not by the Jupyter widget
  manager (which comes from a CDN, and would only show dead controls with no kernel);
- each lesson's main app also gets a self-contained player (see ``_ext/polar2d_site.py``);
- MathJax is a local copy (``_static/mathjax``), the theme (Furo) ships its own assets.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent / "_ext"))  # the site's own extension

project = "polar2d"
author = "The polar2d team"
copyright = "the polar2d team"

# githubpages writes .nojekyll, so that GitHub Pages serves the folders named _static etc.
extensions = ["myst_nb", "sphinx.ext.mathjax", "sphinx.ext.githubpages", "polar2d_site"]
exclude_patterns = ["_build", "_extra", "_players_missing", "**.ipynb_checkpoints"]

# --- the lessons: executed at every build, a broken lesson fails it. It does not raise
# (Sphinx would name the notebook only, and ask for a bug report): MyST-NB goes on, and
# polar2d_site names the lesson, its failing cell and the error, and ends the build
# with exit status 1.
nb_execution_mode = "force"
nb_execution_timeout = 180  # seconds per cell; POLAR2D_SITE_CELL_TIMEOUT overrides it
nb_execution_raise_on_error = False
nb_execution_show_tb = False  # polar2d_site shows the cell and its error instead
nb_execution_in_temp = False  # run in the lesson's folder, as in JupyterLab
nb_merge_streams = True
# An app's bundle holds a widget view, an image/png of its scene and a text/plain line:
# the page shows the picture. (A widget view ranks just below image/png, so a widget
# without a picture stays an empty view rather than its repr.)
# An app's bundle also holds its picture as an <img> in text/html (with its alt, for
# nbconvert's default template): the site shows the PNG, as a file of its own (the
# build reads its alt from the PNG: polar2d_site.describe_pictures).
nb_mime_priority_overrides = [
    ("html", "application/vnd.jupyter.widget-view+json", 55),
    ("html", "image/png", 25),
]
nb_ipywidgets_js = {}  # no widget manager, no require.js: nothing from a CDN

myst_enable_extensions = ["dollarmath", "amsmath"]
myst_dmath_double_inline = True  # $$...$$ inside a paragraph, as JupyterLab shows it
myst_heading_anchors = 3

# --- MathJax 3, SVG output, from _static/mathjax (copied there by polar2d_site)
mathjax_path = "mathjax/tex-svg.js"
mathjax3_config = {"svg": {"fontCache": "global"}}

# --- HTML
html_theme = "furo"
html_title = "polar2d: the polar decomposition, in eight lessons"
html_static_path = ["_static"]
html_extra_path = ["_extra"]  # the players, next to the lesson pages
html_css_files = ["site.css"]
html_copy_source = False  # the lesson copies carry a build-only cell; see "Run the lessons"
html_show_sourcelink = False
# search results without a summary: the summary is fetched from each page, which a
# browser refuses to a page opened from file://
html_show_search_summary = False

"""Every user's Jupyter server on the class hub (the spawner puts this folder on
JUPYTER_CONFIG_PATH).

The deck (06_lecture_demo.ipynb) opens as a Voila page from the lecturer's own server,
at /user/lecturer/voila/render/polar2d-lessons/06_lecture_demo.ipynb: only the lecturer
(logged in to the hub) can open it. It gets the settings of `make demo` (etc/voila.json):
no code shown, and only the lab extensions the deck needs.
"""

import json
import os
from pathlib import Path

c = get_config()  # noqa: F821 (jupyter_server provides it)

REPO = Path(__file__).resolve().parents[2]
voila = json.loads((REPO / "etc" / "voila.json").read_text(encoding="utf-8"))
for name, value in voila["VoilaConfiguration"].items():
    setattr(c.VoilaConfiguration, name, value)
# ...and its page template, which links nothing from another machine (Font Awesome comes
# with Voila's own bundle), found among Jupyter's data directories as `make demo` finds it
DATA = REPO / "etc" / "jupyter-data"
if str(DATA) not in os.environ.get("JUPYTER_PATH", "").split(os.pathsep):
    os.environ["JUPYTER_PATH"] = os.pathsep.join(
        filter(None, [str(DATA), os.environ.get("JUPYTER_PATH")])
    )
c.VoilaConfiguration.template = "polar2d"
# Standalone Voila gives its page no MathJax address (Voila.mathjax_url is None); served
# from a Jupyter server, its page would ask cdnjs for MathJax 3 unless told the same.
c.ServerApp.tornado_settings = {"mathjax_url": None, "mathjax_config": None}

# No language servers: the lessons use none, and looking for them starts npm at every
# spawn (jupyter_lsp runs `npm prefix -g`), which twenty students logging in at once feel.
off = {"jupyter_lsp": False}
# Only the lecturer grades: a student's server has no formgrader (its lab menu entries
# are switched off in student/labconfig/page_config.json).
if os.environ.get("POLAR2D_ROLE") != "lecturer":
    off["nbgrader.server_extensions.formgrader"] = False
c.ServerApp.jpserver_extensions = off

# A terminal runs bash as an interactive shell, not a login shell (jupyter_server's
# default): a login shell reads /etc/profile, which sets PATH anew and loses the
# environment the lessons run in, so `nbgrader` and `python` would not be found.
c.ServerApp.terminado_settings = {"shell_command": [os.environ.get("SHELL") or "/bin/bash", "-i"]}

"""Real-browser tests: JupyterLab and Voilà in headless Chromium (marker ``browser``).

What they do: start ``jupyter lab`` (and, for the lecture demo, ``voila``) on a free
localhost port with a generated token, over a temporary copy of ``notebooks/``; open
every notebook in Debian's Chromium through Python playwright, run all cells from the
Run menu and look for what a student would see go wrong (see ``harness.py``); drive the
knob and interpolation explorers with the keyboard. Screenshots go to
``artifacts/screenshots/`` (git-ignored); each path is printed (``pytest -s``).

Run them::

    .venv/bin/python -m pytest tests/browser -s        # only these (about 2 minutes)
    .venv/bin/python -m pytest -m "not browser"        # everything else

Locally they skip, saying how to install the browser, when ``/usr/bin/chromium`` or
playwright is missing (``apt-get install -y chromium``; never ``playwright install``).
Under ``CI=true`` a missing browser fails them instead.

Environment knobs (for developing the harness itself):

- ``POLAR2D_BROWSER_NOTEBOOKS``: test the notebooks of another directory.
- ``POLAR2D_BROWSER_WIDGETS``: import the explorers from another module.
- ``POLAR2D_SCREENSHOTS``: where screenshots go.
- ``POLAR2D_CHROMIUM``: another Chromium binary.
"""

"""Real-browser tests: JupyterLab and Voilà in headless Chromium (marker ``browser``).

What they do: start ``jupyter lab`` (and, for the lecture demo, ``voila``) on a free
localhost port with a generated token, over a temporary copy of ``notebooks/``; open
every notebook in Debian's Chromium through Python playwright, run all cells from the
Run menu and look for what a student would see go wrong (see ``harness.py``); drive the
knob and interpolation explorers with the keyboard and by dragging the tips of M's
column arrows (``test_lab_apps.py``); check that the lecture demo's keys work over it
in Lab without setting off Lab's shortcuts; and serve the lecture demo with Voilà at
1280x720, 1920x1080 and 1440x900 at device scale 2 (``test_voila.py``: it fits, the keys,
Play, custom M0/M1, a drag, a clean console). The apps paint on a canvas
(``canvas.p2-canvas``): the tests compare its pixels (a small copy of them), not
screenshots. Screenshots go to ``artifacts/screenshots/`` (git-ignored), the Voilà ones
also at a quarter of their size ("the back of the hall"); each path is printed
(``pytest -s``).

Run them::

    .venv/bin/python -m pytest tests/browser -s        # only these (about 8 minutes)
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

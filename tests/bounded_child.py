"""The extremes of every app's inputs, run in a child process (see tests/test_bounded.py).

``python -m tests.bounded_child APP`` builds the app ``APP`` of
:data:`polar2d.apps.APPS`, drives its real controls through the ends of what they
accept, as the app declares them (``app.extremes()``: entries of 1e6 and 1e-6, both in
one matrix, the slide's custom entry at its limit and beyond, four drags to the edge,
the 3D presets ...) and prints one JSON line: for each step its wall time, the most
ticks on an axis, the longest tick label, the notes that say a reference is drawn
rescaled, the message lines, and the notes and messages the step asks for.

``python -m tests.bounded_child cli ARG...`` runs the command line's ``main`` on ARG
and prints the seconds it took and its exit status.

The parent runs these with a time limit and an address-space limit, so that a
regression fails instead of hanging or swapping the machine.
"""

import json
import sys
import time

import numpy as np


def _panels(app):
    return app.model.scene.panels.values()


def _texts(app):
    return [it.text for p in _panels(app) for it in (*p.static, *p.live) if hasattr(it, "text")]


def _messages(app):
    """Every non-empty message line of the app and of its matrix inputs."""
    found = []
    for w in [app, *vars(app).values()]:
        m = getattr(w, "message", None)
        value = getattr(m, "value", "")
        if isinstance(value, str) and value and value not in found:
            found.append(value)
    return found


def _look(app):
    """What the picture shows now: tick counts, label lengths, rescale notes, messages."""
    from polar2d.scene.ticks import tick_labels

    ticks, labels = 0, 0
    for p in _panels(app):
        ticks = max(ticks, len(p.xticks), len(p.yticks))
        for values, fmt in ((p.xticks, p.tick_format), (p.yticks, p.ytick_format)):
            labels = max([labels, *(len(s) for s in tick_labels(values, fmt))])
    notes = [t.replace("\n", " ") for t in _texts(app) if "×1e" in t]
    return dict(ticks=ticks, label=labels, notes=notes, messages=_messages(app))


def run_app(name):
    import polar2d.apps as apps

    cls = apps.APPS[name]
    t0 = time.perf_counter()
    app = cls.factory_function()()
    out = {"build": time.perf_counter() - t0, "steps": []}
    for step in app.extremes():
        t0 = time.perf_counter()
        step.do()
        seconds = time.perf_counter() - t0
        state = app.model.state()
        matrix = next((state[k] for k in ("M1", "A1", "M") if k in state), None)
        out["steps"].append(
            dict(
                step=step.label,
                want_notes=None if step.notes is None else list(step.notes),
                want_says=None if step.says is None else list(step.says),
                seconds=seconds,
                matrix=None if matrix is None else np.asarray(matrix).tolist(),
                **_look(app),
            )
        )
    return out


def run_cli(argv):
    import matplotlib  # noqa: F401 - imported before the clock starts, as a warm CLI has it
    import PIL.Image  # noqa: F401

    from polar2d.__main__ import main

    t0 = time.perf_counter()
    try:
        status = main(argv)
    except SystemExit as exc:  # argparse's refusals
        status = exc.code
    return {"seconds": time.perf_counter() - t0, "status": status}


def main(argv):
    if argv[0] == "cli":
        result = run_cli(argv[1:])
    else:
        result = run_app(argv[0])
    print(json.dumps(result))


if __name__ == "__main__":
    main(sys.argv[1:])

"""The extremes of every app's inputs, run in a child process (see tests/test_bounded.py).

``python -m tests.bounded_child APP`` builds the app ``APP`` of
:data:`polar2d.apps.APPS`, drives its real controls through the ends of what they
accept (entries of 1e6 and 1e-6, both in one matrix, the slide's custom entry at its
limit and beyond, four drags to the edge, the 3D presets) and prints one JSON line:
for each step its wall time, the most ticks on an axis, the longest tick label, the
notes that say a reference is drawn rescaled, and the message lines.

``python -m tests.bounded_child cli ARG...`` runs the command line's ``main`` on ARG
and prints the seconds it took and its exit status.

The parent runs these with a time limit and an address-space limit, so that a
regression fails instead of hanging or swapping the machine.
"""

import json
import sys
import time

import numpy as np

BIG = 1e6  # the largest entry the matrix inputs take
SMALL = 1e-6

#: name -> 2x2 matrix at the ends of the inputs' range (all accepted by every input)
EXTREMES = {
    "±1e6": [[BIG, -BIG], [BIG, BIG]],
    "-1e6 I": [[-BIG, 0.0], [0.0, -BIG]],
    "1e-6 I": [[SMALL, 0.0], [0.0, SMALL]],
    "mixed 1e6/1e-6": [[BIG, SMALL], [-SMALL, 0.1]],
}
TOO_LARGE = [[1.5 * BIG, 0.0], [0.0, 1.0]]
#: det 1, a fine stretch: not singular (issue 17), and drawn 1000 wide and 0.001 high
FINE_STRETCH = [[1000.0, 0.0], [0.0, 0.001]]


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


def _type(case, matrix_input, M):
    """Type ``M`` into the boxes of ``matrix_input``, one box a step (what a student does)."""
    M = np.asarray(M, dtype=float)
    flat = M.ravel() if M.shape == (2, 2) else M[:2, :].ravel()
    for name, box, x in zip(matrix_input._names, matrix_input.entries, flat, strict=True):
        label = f"{case}: {matrix_input.description}.{name} = {x:g}"
        yield label, lambda box=box, x=x: setattr(box, "value", f"{x:g}")


def _affine(M, t=(0.0, 0.0)):
    A = np.eye(3)
    A[:2, :2] = M
    A[:2, 2] = t
    return A


def _drags(case, app, panel, matrix, n=4):
    """``n`` drags of the first column's tip to the top right corner of ``panel``.

    The axes fit the new matrix when the button is let go, so each drag reaches
    further, until the input refuses an entry beyond 1e6.
    """
    for k in range(n):

        def drag():
            p = panel()
            M = np.asarray(matrix(), dtype=float)
            o = M[:2, 2] if M.shape == (3, 3) else np.zeros(2)
            x, y = p.to_pixels(o + M[:2, 0])
            app.drag.down(x, y)
            assert app.drag.column == 0, "the drag did not find the tip"
            corner = (p.rect[0] + p.rect[2] - 2, p.rect[1] + 2)
            app.drag.move(*corner)
            app.drag.up(*corner)

        yield f"{case}: drag {k + 1} to the corner", drag


def _drag_series(app, preset, big, panel, matrix):
    """Four drags from a preset (``preset()`` shows it), then four from 5e5 I (``big()``)."""
    yield "preset", preset
    yield from _drags("preset", app, panel, matrix)
    yield "5e5", big
    yield from _drags("5e5", app, panel, matrix)


def _t_steps(case, app):
    for t in (0.5, 1.0, 0.0):
        yield f"{case}: t = {t}", lambda t=t: setattr(app.t, "value", t)


def steps_knob(app):
    for name, M in [*EXTREMES.items(), ("zero", [[0, 0], [0, 0]]), ("flat", [[BIG, 0], [0, 0]])]:
        yield from _type(name, app.matrix, M)
        yield f"{name}: theta + 5", lambda: app.hotkey_widget.press("ArrowUp")
        yield f"{name}: snap", lambda: app.hotkey_widget.press("s")
    yield from _type("too large", app.matrix, TOO_LARGE)
    yield from _drag_series(
        app,
        lambda: setattr(app.matrix.preset, "value", "rotation + stretch"),
        lambda: app.matrix.set_value(5e5 * np.eye(2)),
        lambda: app.model.p_shape,
        lambda: app.model.M,
    )


def steps_interp(app):
    yield "1000: M1.m11 = 1000", lambda: setattr(app.end.entries[0], "value", "1000")
    yield "1000: M1.m22 = 1000", lambda: setattr(app.end.entries[3], "value", "1000")
    yield from _t_steps("1000", app)
    for name, M in EXTREMES.items():
        yield f"{name}: M1", lambda M=M: app.end.set_value(M)
        yield from _t_steps(name, app)
    yield from _type("M0 1e-6 I", app.start, EXTREMES["1e-6 I"])
    yield "M0 1e-6 I: M1 ±1e6", lambda: app.end.set_value(EXTREMES["±1e6"])
    yield from _t_steps("M0 1e-6 I", app)
    yield "identity", lambda: app.start.set_value(np.eye(2))
    yield "fine stretch: M1", lambda: app.end.set_value(FINE_STRETCH)
    yield from _t_steps("fine stretch", app)
    yield from _type("too large", app.end, TOO_LARGE)
    yield from _drag_series(
        app,
        lambda: setattr(app.end.preset, "value", "rotation 90°"),
        lambda: app.end.set_value(5e5 * np.eye(2)),
        lambda: app.model.p_polar,
        lambda: app.model.M1,
    )


def steps_trs(app):
    cases = {
        "±1e6 moved 1e6": _affine(EXTREMES["±1e6"], (BIG, -BIG)),
        "1e-6 moved 1e6": _affine(EXTREMES["1e-6 I"], (BIG, BIG)),
        "mixed moved 1e-6": _affine(EXTREMES["mixed 1e6/1e-6"], (SMALL, 0.0)),
    }
    for name, A in cases.items():
        yield from _type(name, app.matrix, A)
        yield from _t_steps(name, app)
    yield from _type("A0 1e-6 I", app.start, _affine(EXTREMES["1e-6 I"]))
    yield from _t_steps("A0 1e-6 I", app)
    yield from _type("too large", app.matrix, _affine(TOO_LARGE))


def steps_reflection(app):
    for name, M in [*EXTREMES.items(), ("flip 1e6", [[BIG, 0.0], [0.0, -BIG]])]:
        yield name, lambda M=M: app.matrix.set_value(M)
    yield from _type("typed 1e-6", app.matrix, [[-SMALL, SMALL], [SMALL, SMALL]])
    yield from _type("too large", app.matrix, TOO_LARGE)


def _custom(app, m0, m1):
    def show():
        app.quietly(app.custom_m0, m0)
        app.custom_m1.value = m1  # Enter in the box: the slide shows the pair

    return show


def steps_lecture(app):
    pairs = {
        "limit": ("1, 0; 0, 1", "1e6, 0; 0, 1e6"),
        "±1e6": ("1, 0; 0, 1", "1e6, -1e6; 1e6, 1e6"),
        "1e-6 pair": ("1e-6, 0; 0, 1e-6", "0, -1e-6; 1e-6, 0"),
        "mixed pair": ("1e-6, 0; 0, 1e-6", "1e6, 1e-6; -1e-6, 0.1"),
        "fine stretch": ("1, 0; 0, 1", "1000, 0; 0, 0.001"),
        "1e10": ("1, 0; 0, 1", "1e10, 0; 0, 1e10"),
    }
    for name, (m0, m1) in pairs.items():
        yield f"{name}: custom", _custom(app, m0, m1)
        yield from _t_steps(name, app)
        yield f"{name}: theta + 5", lambda: app.hotkey_widget.press("ArrowUp")
        yield f"{name}: snap", lambda: app.hotkey_widget.press("s")
    yield from _drag_series(
        app,
        lambda: app.hotkey_widget.press("3"),
        _custom(app, "1, 0; 0, 1", "5e5, 0; 0, 5e5"),
        lambda: app.model.knob.p_shape,
        lambda: app.M,
    )


def steps_deck(app):
    pairs = {
        "limit": ("1, 0; 0, 1", "1e6, 0; 0, 1e6"),
        "1e-6 pair": ("1e-6, 0; 0, 1e-6", "0, -1e-6; 1e-6, 0"),
        "1e10": ("1, 0; 0, 1", "1e10, 0; 0, 1e10"),
    }
    for name, (m0, m1) in pairs.items():
        yield f"{name}: custom", _custom(app, m0, m1)
        for k in range(12):  # through the steps of the first scenes, with the pair
            yield f"{name}: PageDown {k + 1}", lambda: app.hotkey_widget.press("PageDown")
        yield f"{name}: Home", lambda: app.hotkey_widget.press("Home")


def steps_jump(app):
    for family in app.family.options:
        name = family.split(":")[0]
        yield name, lambda f=family: setattr(app.family, "value", f)
        for end in ("min", "max"):
            yield (
                f"{name}: entry at its {end}",
                lambda end=end: setattr(app.entry, "value", getattr(app.entry, end)),
            )


def steps_skin(app):
    for pose in app.pose.options[1:]:
        yield pose, lambda p=pose: setattr(app.pose, "value", p)
    for width in (app.width.min, app.width.max):
        for deg in (app.phi.min, app.phi.max, 179.5):
            yield (
                f"width {width:g}, phi {deg:g}",
                lambda w=width, d=deg: (
                    setattr(app.width, "value", w),
                    setattr(app.phi, "value", d),
                ),  # fmt: skip
            )
    yield "origin: elbow", lambda: setattr(app.origin, "value", "elbow")
    yield "curves off", lambda: setattr(app.curves, "value", False)
    for corner in ("top left", "bottom right", "far away"):

        def drag(corner=corner):
            p = app.model.panels["dual"]
            x, y = p.to_pixels(app.model.n.hand)
            app.drag.down(x, y)
            assert app.drag.active, "the drag did not find the hand"
            x0, y0, w, h = p.rect
            to = {"top left": (x0 + 2, y0 + 2), "bottom right": (x0 + w - 2, y0 + h - 2),
                  "far away": (1e6, -1e6)}[corner]  # fmt: skip
            app.drag.move(*to)
            app.drag.up(*to)

        yield f"drag the hand: {corner}", drag


def steps_view3d(app):
    for preset in app.preset.options:
        yield preset, lambda p=preset: setattr(app.preset, "value", p)
        yield from _t_steps(preset, app)


def run_app(name):
    import polar2d.apps as apps

    cls = apps.APPS[name]
    t0 = time.perf_counter()
    app = cls.factory_function()()
    out = {"build": time.perf_counter() - t0, "steps": []}
    for label, action in globals()[f"steps_{name}"](app):
        t0 = time.perf_counter()
        action()
        seconds = time.perf_counter() - t0
        state = app.model.state()
        matrix = next((state[k] for k in ("M1", "A1", "M") if k in state), None)
        out["steps"].append(
            dict(
                step=label,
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

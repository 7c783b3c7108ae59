"""What the two painters are given, for tests: one scene painted both ways.

:func:`paint_both_ways` paints a scene with matplotlib (as ``savefig`` does) and on a
live canvas, spying on what each painter receives; :func:`assert_same_primitives`
compares two primitive lists entry by entry.
"""

from dataclasses import fields

import numpy as np
from numpy.testing import assert_allclose

from polar2d.paint import canvas as canvas_paint
from polar2d.paint import mpl


def paint_both_ways(monkeypatch, scene):
    """``(file_static, file_live, canvas_live, background)``: the primitive lists the
    matplotlib figure painted (static then live), the live canvas painted, and the
    static list matplotlib painted for the canvas's background picture."""
    seen = {"mpl": [], "canvas": []}
    real_mpl, real_canvas = mpl._paint, canvas_paint.paint_primitives

    def spy_mpl(ov, prims, keep):
        seen["mpl"].append(prims)
        return real_mpl(ov, prims, keep)

    def spy_canvas(c, prims):
        seen["canvas"].append(prims)
        return real_canvas(c, prims)

    monkeypatch.setattr(mpl, "_BACKGROUNDS", {})  # the background is painted, not recalled
    monkeypatch.setattr(mpl, "_paint", spy_mpl)
    monkeypatch.setattr(canvas_paint, "paint_primitives", spy_canvas)
    mpl.figure(scene, live=True)  # what savefig paints: static, then live
    canvas_paint.LiveCanvas(scene).paint()  # its background is matplotlib's static layer
    file_static, file_live, background = seen["mpl"]
    (canvas_live,) = seen["canvas"]
    return file_static, file_live, canvas_live, background


def assert_same_primitives(a, b):
    """Two primitive lists are the same: kinds, styles and pixel arrays."""
    assert len(a) == len(b)
    for p, q in zip(a, b, strict=True):
        assert type(p) is type(q)
        for f in fields(p):
            u, v = getattr(p, f.name), getattr(q, f.name)
            if isinstance(u, np.ndarray):
                assert_allclose(u, v)
            else:
                assert u == v, f"{type(p).__name__}.{f.name}: {u!r} != {v!r}"

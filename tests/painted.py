"""What each painter draws, for tests: the canvas's wire messages and matplotlib's artists.

:func:`record` runs a paint with ipycanvas' canvas manager's ``send`` replaced by a
recorder, so it keeps the messages exactly as the browser would receive them (JSON
metadata and binary buffers). :func:`commands` reads them as ipycanvas' front end
does (``CanvasManagerModel.processCommand`` in ipycanvas 0.14), and
:func:`canvas_marks` follows the 2D context's state through them to the marks the
browser makes: fills, strokes and text with their colour, width, dash and clip.
:func:`mpl_marks` reads the same marks off matplotlib's artists. Two painters that
agree make the same marks.
"""

import base64
import contextlib
import json
import re
from dataclasses import dataclass

import ipycanvas.canvas as ipc
import numpy as np
from matplotlib.colors import to_rgba

from polar2d.paint import mpl

_NAMES = sorted(ipc.COMMANDS, key=ipc.COMMANDS.get)
_ATTRS = sorted(ipc.Canvas.ATTRS, key=ipc.Canvas.ATTRS.get)
_PT = mpl._PT


# -- the wire
@contextlib.contextmanager
def record():
    """``with record() as messages:`` -- the ``(content, buffers)`` the canvas sends."""
    manager, messages = ipc._CANVAS_MANAGER, []
    manager._current_canvas = None  # the first command names its canvas
    manager.send = lambda content, buffers=None: messages.append((content, list(buffers or [])))
    try:
        yield messages
    finally:
        del manager.send
        manager._current_canvas = None


def to_json(messages):
    """The messages for a page: metadata as it is, buffers as base64."""
    return [
        {"content": c, "buffers": [base64.b64encode(bytes(b)).decode() for b in bufs]}
        for c, bufs in messages
    ]


def _array(meta, buf):
    return np.frombuffer(bytes(buf), dtype=meta["dtype"])


def commands(messages):
    """``[(name, args), ...]``: every command, a buffer argument as a flat array."""
    out = []
    for content, buffers in messages:
        batch = json.loads(_array(content, buffers[0]).tobytes().decode("utf-8"))
        _walk(batch, buffers[1:], out)
    return out


def _walk(cmd, buffers, out):
    if isinstance(cmd, list) and cmd and isinstance(cmd[0], list):  # a batch (hold_canvas)
        rest = buffers
        for c in cmd:
            n = c[2] if len(c) > 2 else 0
            mine, rest = (rest[:n], rest[n:]) if n else ([], rest)
            _walk(c, mine, out)
        return
    args = [
        _array(a, buffers[a["idx"]]) if isinstance(a, dict) and "idx" in a else a for a in cmd[1]
    ]
    out.append((_NAMES[cmd[0]], args))


# -- marks
@dataclass
class Mark:
    """One thing drawn: ``op`` "fill", "stroke" or "text", its colour (RGBA), ``lw``
    (pixels), ``dash`` (pixels or None), ``shape`` (an (N, 2) polygon, ("disc", x, y, r)
    or the text's (text, x, y, size, bold, ha, va)) and ``clip`` (x, y, w, h) or None."""

    op: str
    rgba: tuple
    shape: object
    lw: float = 0.0
    dash: tuple | None = None
    clip: tuple | None = None

    def key(self):
        """Where it is, to sort marks that the two painters make in another order."""
        if self.op == "text":
            return (self.op, *self.shape[:3])
        if isinstance(self.shape, tuple):
            return (self.op, *self.shape[1:])
        return (self.op, *np.round(self.shape.mean(axis=0), 3))


_START = dict(
    fill_style="#000000",
    stroke_style="#000000",
    global_alpha=1.0,
    line_width=1.0,
    line_dash=(),
    font="10px sans-serif",
    text_align="start",
    text_baseline="alphabetic",
    clip=None,
)


def canvas_marks(cmds):
    """The marks a 2D context makes from ``cmds`` (from :func:`commands`), per canvas.

    Returns ``{canvas id: [Mark, ...]}``; ``clear`` empties a canvas's list. A
    ``lineWidth`` <= 0 and a ``globalAlpha`` outside [0, 1] are ignored, as the
    canvas standard says.
    """
    marks, states, stacks, canvas = {}, {}, {}, None
    for name, args in cmds:
        if name == "switchCanvas":
            canvas = args[0]
            marks.setdefault(canvas, [])
            states.setdefault(canvas, dict(_START))
            stacks.setdefault(canvas, [])
            continue
        st, out = states[canvas], marks[canvas]
        if name == "set":
            attr, value = _ATTRS[args[0]], args[1]
            if attr == "line_width" and not value > 0:
                continue
            if attr == "global_alpha" and not 0 <= value <= 1:
                continue
            st[attr] = value
        elif name == "setLineDash":
            st["line_dash"] = tuple(float(d) for d in args[0])
        elif name == "save":
            stacks[canvas].append(dict(st))
        elif name == "restore":
            states[canvas] = stacks[canvas].pop()
        elif name == "rect":
            st["_rect"] = tuple(float(a) for a in args)
        elif name == "clip":
            st["clip"] = st.pop("_rect")
        elif name == "clear":
            out.clear()
        elif name in _DRAW:
            out += _DRAW[name](st, args)
        elif name not in ("beginPath", "drawImage"):
            raise AssertionError(f"the canvas painter sent {name!r}, which the marks do not know")
    return marks


def _closed(P):
    """A closed polygon's vertices, without a last one that repeats the first."""
    return P[:-1] if len(P) > 1 and np.array_equal(P[0], P[-1]) else P


def _colour(style, alpha):
    r, g, b, a = to_rgba(style)
    return (r, g, b, a * alpha)


def _stroke(st, shape):
    dash = tuple(st["line_dash"]) or None
    rgba = _colour(st["stroke_style"], st["global_alpha"])
    return Mark("stroke", rgba, shape, st["line_width"], dash, st["clip"])


def _fill(st, shape):
    return Mark("fill", _colour(st["fill_style"], st["global_alpha"]), shape, clip=st["clip"])


def _circles(st, args, make):
    x, y, r = (np.broadcast_to(np.asarray(a, dtype=float), np.shape(args[0])) for a in args)
    discs = zip(x, y, r, strict=True)
    return [make(st, ("disc", float(a), float(b), float(c))) for a, b, c in discs]


def _text(st, args):
    m = re.match(r"(bold )?([\d.]+)px ", st["font"])
    size, bold = float(m.group(2)), m.group(1) is not None
    shape = (args[0], float(args[1]), float(args[2]), size, bold, st["text_align"])
    baseline = {"alphabetic": "baseline"}.get(st["text_baseline"], st["text_baseline"])
    return [Mark("text", _colour(st["fill_style"], 1.0), (*shape, baseline))]


_DRAW = {
    "fillPolygon": lambda st, a: [_fill(st, _closed(a[0].reshape(-1, 2)))],
    "strokePolygon": lambda st, a: [_stroke(st, _closed(a[0].reshape(-1, 2)))],
    "strokeLines": lambda st, a: [_stroke(st, ("open", *a[0].round(6)))],
    "fillCircles": lambda st, a: _circles(st, a, _fill),
    "strokeCircles": lambda st, a: _circles(st, a, _stroke),
    "fillText": _text,
}


def mpl_marks(artists):
    """The marks that matplotlib's ``artists`` (those :func:`polar2d.paint.mpl._paint`
    keeps) make, in picture pixels."""
    out = []
    for art in artists:
        clip = _clip_of(art)
        kind = type(art).__name__
        if kind == "Polygon":
            face, edge = art.get_facecolor(), art.get_edgecolor()
            xy = _closed(art.get_xy())
            if face[3] > 0:
                out.append(Mark("fill", tuple(face), xy, clip=clip))
            if edge[3] > 0 and art.get_linewidth() > 0:
                lw = art.get_linewidth() / _PT
                out.append(Mark("stroke", tuple(edge), xy, lw, _dash_of(art), clip))
        elif kind == "Line2D":
            out += _line_marks(art, clip)
        elif kind == "Text":
            x, y = art.get_position()
            bold = art.get_fontweight() == "bold"
            shape = (art.get_text(), x, y, art.get_fontsize() / _PT, bold)
            out.append(
                Mark("text", to_rgba(art.get_color()), (*shape, art.get_ha(), art.get_va()))
            )
        else:  # pragma: no cover - the painter makes only these
            raise AssertionError(f"unexpected artist {art!r}")
    return out


def _clip_of(art):
    """The clip rectangle in picture pixels (matplotlib keeps a Rectangle as a clip box)."""
    if art.get_clip_path() is not None:  # pragma: no cover - mpl._clip makes a Rectangle
        raise AssertionError(f"{art!r} is clipped to a path, not a rectangle")
    box = art.get_clip_box()
    if box is None or not art.get_clip_on():
        return None
    (x0, y0), (x1, y1) = art.axes.transData.inverted().transform(box.get_points())
    return (min(x0, x1), min(y0, y1), abs(x1 - x0), abs(y1 - y0))


def _dash_of(art):
    _, seq = art._dash_pattern
    return None if seq is None else tuple(d / _PT for d in seq)


def _line_marks(line, clip):
    out = []
    xy = line.get_xydata()
    if line.get_linestyle() not in ("None", "none", ""):
        rgba = to_rgba(line.get_color(), line.get_alpha())
        lw = line.get_linewidth() / _PT
        out.append(Mark("stroke", rgba, ("open", *xy.ravel().round(6)), lw, _dash_of(line), clip))
    if line.get_marker() in (None, "None", "none", ""):
        return out
    ms = line.get_markersize() / _PT  # pixels
    face, edge = to_rgba(line.get_markerfacecolor()), to_rgba(line.get_markeredgecolor())
    mew = line.get_markeredgewidth() / _PT
    style = line._marker
    unit = style.get_path().transformed(style.get_transform()).vertices[:-1] * ms
    for x, y in xy:
        if style.get_marker() == "o":
            shape = ("disc", float(x), float(y), ms / 2.0)
        else:  # y down on the page: the marker's own y is up
            shape = np.column_stack([x + unit[:, 0], y - unit[:, 1]])
        if face[3] > 0:
            out.append(Mark("fill", face, shape, clip=clip))
        if edge[3] > 0 and mew > 0:
            out.append(Mark("stroke", edge, shape, mew, None, clip))
    return out


def same_marks(a, b, px=0.01):
    """A list of the differences between two lists of marks (empty when they agree).

    The marks are compared sorted by place (matplotlib draws each marker's ring
    after its disc, the canvas all discs then all rings); geometry to ``px`` pixels,
    colours to 1/512, widths and dashes to 1e-6 pixels.
    """
    if len(a) != len(b):
        return [f"{len(a)} marks against {len(b)}: {_ops(a)} / {_ops(b)}"]
    out = []
    for m, n in zip(sorted(a, key=Mark.key), sorted(b, key=Mark.key), strict=True):
        why = _differ(m, n, px)
        if why:
            out.append(f"{m.op} at {m.key()[1:3]}: {why}")
    return out


def _ops(marks):
    return [m.op for m in marks]


def _differ(m, n, px):
    if m.op != n.op:
        return f"{m.op} against {n.op}"
    if not np.allclose(m.rgba, n.rgba, atol=1 / 512):
        return f"colour {np.round(m.rgba, 3)} against {np.round(n.rgba, 3)}"
    if m.op == "text":
        a, b = m.shape, n.shape
        if a[0] != b[0] or a[4:] != b[4:] or not np.allclose(a[1:4], b[1:4], atol=px):
            return f"text {a} against {b}"
        return None
    if not _same_shape(m.shape, n.shape, px):
        return f"shape {_short(m.shape)} against {_short(n.shape)}"
    if m.op == "stroke":
        if abs(m.lw - n.lw) > 1e-6:
            return f"line width {m.lw:.3f} against {n.lw:.3f}"
        if (m.dash is None) != (n.dash is None) or (
            m.dash is not None and not np.allclose(m.dash, n.dash, atol=1e-6)
        ):
            return f"dash {m.dash} against {n.dash}"
    if (m.clip is None) != (n.clip is None) or (
        m.clip is not None and not np.allclose(m.clip, n.clip)
    ):
        return f"clip {m.clip} against {n.clip}"
    return None


def _same_shape(s, t, px):
    if isinstance(s, tuple) or isinstance(t, tuple):
        if not (isinstance(s, tuple) and isinstance(t, tuple)) or s[0] != t[0]:
            return False
        return len(s) == len(t) and np.allclose(s[1:], t[1:], atol=px)
    if s.shape != t.shape:
        return False
    # the same closed polygon, whichever vertex it starts from and whichever way round
    return any(
        np.allclose(np.roll(u, k, axis=0), t, atol=px) for u in (s, s[::-1]) for k in range(len(s))
    )


def _short(shape):
    return shape[:4] if isinstance(shape, tuple) else np.round(shape, 2).tolist()


def painter_differences(scene, layer="live"):
    """What differs, primitive by primitive, between the marks of the two painters.

    Each primitive of ``layer`` is painted alone by matplotlib (on the figure's
    overlay, as :func:`polar2d.paint.mpl.figure` does) and by the canvas painter on
    an ipycanvas canvas, recorded off the wire. Returns a list of the differences.
    """
    from polar2d.paint import canvas as canvas_paint
    from polar2d.scene.primitives import primitives

    ov = mpl.figure(scene)._p2_overlay
    c = ipc.Canvas(width=scene.width, height=scene.height)
    problems = []
    for k, p in enumerate(primitives(scene, layer)):
        keep = []
        mpl._paint(ov, [p], keep)
        with record() as messages:
            canvas_paint.paint_primitives(c, [p])
        (drawn,) = canvas_marks(commands(messages)).values()
        problems += [f"#{k} {type(p).__name__}: {d}" for d in same_marks(drawn, mpl_marks(keep))]
        for art in keep:
            art.remove()
    return problems

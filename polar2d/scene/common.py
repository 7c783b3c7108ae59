"""Pieces that several scenes use: shapes as items, limits, legends, number formats."""

import numpy as np

from .. import shapes
from ..linalg2 import det2 as _det2
from ..polar import knob_vector
from ..rotation import wrap_angle
from ..style import ROLE
from .core import Panel, Path, Poly, Text

__all__ = [
    "as_shape",
    "shape_items",
    "nice_limit",
    "fmt",
    "legend",
    "wrap_degrees",
    "det2",
    "knob_vector",
    "UNIT_CIRCLE",
    "BlendScene",
]

#: the unit circle as a closed (97, 2) path
UNIT_CIRCLE = shapes.circle(97)
#: the blend's sample times, and the times of the faint ghost frames among them
BLEND_TS = np.linspace(0.0, 1.0, 101)
GHOSTS = (0.25, 0.5, 0.75)


def det2(M):
    """Determinant of the linear part of ``(..., 2, 2)`` or ``(..., 3, 3)`` matrices."""
    return _det2(np.asarray(M, dtype=float)[..., :2, :2])


def wrap_degrees(deg):
    """An angle in degrees to (-180, 180], as :func:`polar2d.wrap_angle` does radians."""
    return float(np.degrees(wrap_angle(np.radians(float(deg)))))


def as_shape(shape):
    """A shape argument as ``("polygon", (N, 2))`` or ``("lines", [(k, 2), ...])``."""
    if shape is None:
        shape = "letter"
    if isinstance(shape, str):
        name = shape.lower()
        if name in ("letter", "f", "letter_f"):
            return "polygon", shapes.letter_f()
        if name == "circle":
            return "polygon", shapes.circle()
        if name == "grid":
            return "lines", shapes.unit_grid()
        raise ValueError(f"shape must be 'letter', 'circle', 'grid' or points, got {shape!r}")
    if isinstance(shape, (list, tuple)) and shape and np.ndim(shape[0]) == 2:
        return "lines", [np.asarray(p, dtype=float) for p in shape]
    P = np.asarray(shape, dtype=float)
    if P.ndim != 2 or P.shape[1] != 2 or len(P) < 2:
        raise ValueError(f"shape points must have shape (N, 2), got {P.shape}")
    return "polygon", P


def shape_items(shape, A, color, lw, fill_alpha=None, dash=None):
    """The items that draw ``shape`` (from :func:`as_shape`) mapped by ``A``.

    ``fill_alpha`` fills a polygon shape (None: outline only).
    """
    kind, base = shape
    if kind == "polygon":
        P = shapes.transform(A, base)
        face = None if fill_alpha is None else color
        return [Poly(P, face=face, edge=color, alpha=fill_alpha or 1.0, lw=lw, dash=dash)]
    return [Path(shapes.transform(A, p), color, lw, dash=dash) for p in base]


def shape_extent(shape, A):
    kind, base = shape
    pts = base if kind == "polygon" else np.vstack(base)
    return float(np.abs(shapes.transform(A, pts)).max(initial=0.0))


def nice_limit(r, step=0.5, minimum=1.2):
    """A half-width with room to spare, rounded up to ``step`` (limits rarely change)."""
    r = max(float(r) * 1.12, minimum)
    return step * np.ceil(r / step - 1e-9)


def tick_step(half):
    return 0.5 if half <= 1.6 else (1.0 if half <= 4 else 2.0 if half <= 8 else 5.0)


def fmt(x, digits=2):
    """A readout number: fixed digits, no ``-0.00``."""
    x = float(x)
    if abs(x) < 0.5 * 10.0**-digits:
        x = 0.0
    return f"{x:.{digits}f}"


def legend(panel, entries, size, y=-0.10, x=0.0, gap=0.06):
    """Static legend texts below a panel: ``entries`` is ``[(text, colour), ...]``.

    Each entry starts with a coloured mark, so colour and words say the same thing.
    """
    items, pos = [], x
    width = panel.rect[2]
    for text, color in entries:
        items.append(Text(pos, y, text, color, size, ha="left", va="top", frame=True))
        pos += (0.56 * size * (len(text) + 1)) / width + gap
    panel.static.extend(items)
    return items


def grey_text(x, y, text, size, **kw):
    return Text(x, y, text, ROLE["ref"], size, **kw)


def frame_of(panel, px, py):
    """Picture pixels as fractions of ``panel`` (for text placed outside it)."""
    x, y, w, h = panel.rect
    return (px - x) / w, 1.0 - (py - y) / h


def titled_panel(scene, name, layout, key, title, **kw):
    """Add panel ``name`` at ``layout[key]``, titled ``layout["title_" + key]`` or ``title``."""
    return scene.add(name, Panel(layout[key], title=layout.get("title_" + key, title), **kw))


def collapsed_text(x, y, kind, style):
    """The bold label over where a blend squashed the F (``kind`` "point" or "line")."""
    word = "collapsed to a point" if kind == "point" else "collapsed onto a line"
    return Text(
        x,
        y,
        word,
        ROLE["lerp"],
        style.readout,
        ha="center",
        va="bottom",
        bold=True,
        offset=(0, 22),
    )


class BlendScene:
    """What the two blend scenes (interpolation, TRS) share: the state and ``update``.

    The state is the two ends (named by ``END_NAMES``), ``t`` and ``ghosts``. An
    update computes first and commits last: a subclass gives ``_as_end(E)``,
    ``_compute_ends(E0, E1)`` and ``_compute_t(attrs, E0, E1, t)`` (dicts of new
    attributes; ``attrs`` holds the end quantities, new or kept), ``_fit_axes()`` and
    ``_build_live()`` (both from the kept attributes).
    When a computation fails, the scene is as it was.
    """

    END_NAMES = ("M0", "M1")

    def state(self):
        """What the picture shows: a dict that :meth:`update` takes back."""
        n0, n1 = self.END_NAMES
        return {
            n0: getattr(self, n0).copy(),
            n1: getattr(self, n1).copy(),
            "t": self.t,
            "ghosts": self.ghosts,
        }

    def update(self, t=None, ghosts=None, **ends):
        """Move to new ends, ``t`` or ``ghosts``; None keeps what is there."""
        unknown = set(ends) - set(self.END_NAMES)
        if unknown:
            raise TypeError(f"unknown end {sorted(unknown)}; the ends are {self.END_NAMES}")
        n0, n1 = self.END_NAMES
        first = getattr(self, n0, None) is None
        changed = first or any(ends.get(n) is not None for n in self.END_NAMES)
        E0, E1 = (
            self._as_end(ends[n]) if ends.get(n) is not None else getattr(self, n)
            for n in self.END_NAMES
        )
        t = self.t if t is None else min(max(float(t), 0.0), 1.0)
        new = self._compute_ends(E0, E1) if changed else {}
        new.update(self._compute_t({**self.__dict__, **new}, E0, E1, t))
        self.__dict__.update(new)
        setattr(self, n0, E0)
        setattr(self, n1, E1)
        self.t = t
        if ghosts is not None:
            self.ghosts = bool(ghosts)
        if changed:
            self._fit_axes()
        self._build_live()
        return self

    def set_ends(self, E0=None, E1=None):
        n0, n1 = self.END_NAMES
        return self.update(**{n0: E0, n1: E1})

    def set_t(self, t):
        return self.update(t=t)

    def set_ghosts(self, on=True):
        return self.update(ghosts=on)

    def release_limits(self):
        """After a drag: fit the axes to the ends again."""
        self.hold_limits = False
        self._fit_axes()
        self._build_live()

    def ends_and_ghosts(self, ends, frames, color):
        """Both ends dashed grey and, with ghosts on, faint frames of the blend."""
        st, items = self.style, []
        for A in ends:
            items += shape_items(self.shape, A, ROLE["ref"], st.lw_ref, dash=(14, 9))
        if self.ghosts:
            for g in GHOSTS:
                A = frames[int(round(g * (len(BLEND_TS) - 1)))]
                items += shape_items(self.shape, A, color, 0.5 * st.lw, fill_alpha=0.06)
        return items


def column_label_sides(tips_px, near=90.0):
    """``[(ha, dx), ...]``: where the labels of two column arrows go, given their tips in
    picture pixels. Beside each tip on the right; when the tips are within ``near``
    pixels of each other, the label of the tip further left goes on its left side.
    """
    (x0, y0), (x1, y1) = np.asarray(tips_px, dtype=float)
    sides = [("left", 10.0), ("left", 10.0)]
    if np.hypot(x1 - x0, y1 - y0) < near:
        sides[0 if x0 < x1 or (x0 == x1 and y0 > y1) else 1] = ("right", -10.0)
    return sides

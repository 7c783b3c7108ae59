"""Pieces that several scenes use: shapes as items, limits, number formats.

Legends and labels are in :mod:`polar2d.scene.labels` (``legend`` and
``column_label_sides`` are imported here too). The scene models' base is in
:mod:`polar2d.scene.model`, the blends' in :mod:`polar2d.scene.blend`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Union

import numpy as np
import numpy.typing as npt

from .. import shapes
from ..entry import checked_matrix
from ..knob import knob_vector
from ..linalg2 import det2 as _det2
from ..linalg2 import singular_kind
from ..rotation import wrap_angle
from ..style import ROLE
from .core import Panel, Path, Poly, Text
from .labels import column_label_sides, legend
from .ticks import nice_limit, reference_scale, rescaled_text, short_number, tick_step

if TYPE_CHECKING:
    from ..style import Style

__all__ = [
    "as_shape",
    "shape_items",
    "nice_limit",
    "tick_step",
    "reference_scale",
    "rescaled_note",
    "fmt",
    "legend",
    "column_label_sides",
    "wrap_degrees",
    "det2",
    "collapse_kind",
    "knob_vector",
    "UNIT_CIRCLE",
    "matrix_text",
    "Shape",
    "ShapeLike",
]

#: a shape as :func:`as_shape` gives it: ``("polygon", (N, 2))`` or ``("lines", [(k, 2), ...])``
Shape = tuple[str, Union[np.ndarray, list[np.ndarray]]]
#: what :func:`as_shape` takes: a name, points ``(N, 2)`` or a list of polylines
ShapeLike = Union[str, npt.ArrayLike]

#: the unit circle as a closed (97, 2) path
UNIT_CIRCLE = shapes.circle(97)
#: the blend's sample times, and the times of the faint ghost frames among them
BLEND_TS = np.linspace(0.0, 1.0, 101)
GHOSTS = (0.25, 0.5, 0.75)


def det2(M: npt.ArrayLike) -> np.ndarray:
    """Determinant of the linear part of ``(..., 2, 2)`` or ``(..., 3, 3)`` matrices."""
    return _det2(np.asarray(M, dtype=float)[..., :2, :2])


def collapse_kind(L: npt.ArrayLike, size: float = 1.0) -> str | None:
    """``"point"``, ``"line"`` or None: what a 2x2 map squashes the plane to.

    The maths layer's one notion of singular (:func:`polar2d.linalg2.singular_kind`):
    ``"line"`` where ``sigma2 / sigma1 <= SINGULAR_RTOL``; ``"point"`` where even
    ``sigma1`` is that small against `size`, the size of the shape drawn (the F is
    about 1 across).
    """
    kind = str(singular_kind(np.asarray(L, dtype=float)[:2, :2], size=size))
    return {"zero": "point", "singular": "line"}.get(kind)


def finite_2x2(M: npt.ArrayLike, name: str = "M") -> np.ndarray:
    """``M`` as a new float array; a ValueError unless it is a finite 2x2 matrix
    (:func:`polar2d.entry.matrix_message`, any size of entry)."""
    return checked_matrix(M, name, [(2, 2)], max_entry=None)


def wrap_degrees(deg: float) -> float:
    """An angle in degrees to (-180, 180], as :func:`polar2d.wrap_angle` does radians."""
    return float(np.degrees(wrap_angle(np.radians(float(deg)))))


def as_shape(shape: ShapeLike | None) -> Shape:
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


def shape_items(
    shape: Shape,
    A: npt.ArrayLike,
    color: str,
    lw: float,
    fill_alpha: float | None = None,
    dash: tuple[float, ...] | None = None,
) -> list[Poly | Path]:
    """The items that draw ``shape`` (from :func:`as_shape`) mapped by ``A``.

    ``fill_alpha`` fills a polygon shape (None: outline only).
    """
    kind, base = shape
    if isinstance(base, np.ndarray):  # a polygon
        P = shapes.transform(A, base)
        face = None if fill_alpha is None else color
        return [Poly(P, face=face, edge=color, alpha=fill_alpha or 1.0, lw=lw, dash=dash)]
    return [Path(shapes.transform(A, p), color, lw, dash=dash) for p in base]


def circle_reference(size: float, style: Style) -> tuple[list[Path | Text], float]:
    """The grey unit circle behind an ellipse of radius ``size``, and its scale.

    Where the ellipse is more than 100 times larger or smaller, the circle is drawn
    rescaled by a power of ten, and a note says so. Returns ``(items, scale)``.
    """
    k = reference_scale(size)
    items: list[Path | Text] = [Path(k * UNIT_CIRCLE, ROLE["grid"], style.lw_ref)]
    if k != 1.0:
        items.append(rescaled_note("circle", k, style, why=False))
    return items, k


def shape_extent(shape: Shape, A: npt.ArrayLike) -> float:
    """How far ``shape`` mapped by ``A`` reaches from the origin (the largest |coordinate|)."""
    kind, base = shape
    pts = base if isinstance(base, np.ndarray) else np.vstack(base)
    return float(np.abs(shapes.transform(A, pts)).max(initial=0.0))


def shape_reference(shape: Shape, M: npt.ArrayLike) -> tuple[float, float, float]:
    """``(size, ref, k)``: how far ``shape`` reaches under ``M`` and on its own, and the
    power of ten ``k`` that the shape itself (and its turned copies) are drawn at beside
    M's image (:func:`~polar2d.scene.ticks.reference_scale`)."""
    size, ref = shape_extent(shape, M), shape_extent(shape, np.eye(2))
    return size, ref, reference_scale(size, ref)


def factor_items(
    shape: Shape,
    M: npt.ArrayLike,
    U: npt.ArrayLike | None,
    k: float,
    name: str,
    style: Style,
) -> list[Poly | Path | Text]:
    """The shape three ways: itself (grey), under ``M`` (filled) and under the orthogonal
    factor ``U`` (outlined); the first and the last at ``k`` times their size, and then a
    note says so (``name`` is U's image: ``"R F"``). ``U=None`` leaves the outline out."""
    items: list[Poly | Path | Text] = []
    items += shape_items(shape, k * np.eye(2), ROLE["ref"], style.lw_ref, fill_alpha=0.15)
    items += shape_items(shape, M, ROLE["M"], style.lw, fill_alpha=0.35)
    if U is not None:
        items += shape_items(shape, k * np.asarray(U, dtype=float), ROLE["rot"], style.lw)
    if k != 1.0:
        items.append(rescaled_note("F" if U is None else f"F, {name}", k, style))
    return items


def fmt(x: float, digits: int = 2) -> str:
    """A readout number: fixed digits, no ``-0.00``; from 10000 on as ``1.235e6``.

    >>> fmt(-0.001), fmt(2.5, 3), fmt(1234567.0, 3), fmt(-25000.0)
    ('0.00', '2.500', '1.235e6', '-2.50e4')
    """
    x = float(x)
    if abs(x) < 0.5 * 10.0**-digits:
        x = 0.0
    if abs(x) >= 1e4:  # a readout stays as short as a small number's
        return short_number(x, digits, strip=False)
    return f"{x:.{digits}f}"


def rescaled_note(what: str, factor: float, style: Style, why: bool = True) -> Text:
    """The panel's note that a reference (``what``) is drawn ``factor`` times its size.

    Bottom right, inside the panel; see :func:`polar2d.scene.ticks.reference_scale`.
    """
    return Text(
        0.98,
        0.03,
        rescaled_text(what, factor, why),
        ROLE["text"],
        style.tick,
        ha="right",
        va="bottom",
        bold=True,
        frame=True,
    )


def grey_text(x: float, y: float, text: str, size: float, **kw: Any) -> Text:
    return Text(x, y, text, ROLE["ref"], size, **kw)


def frame_of(panel: Panel, px: float, py: float) -> tuple[float, float]:
    """Picture pixels as fractions of ``panel`` (for text placed outside it)."""
    x, y, w, h = panel.rect
    return (px - x) / w, 1.0 - (py - y) / h


def collapsed_text(x: float, y: float, kind: str, style: Style) -> Text:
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


def matrix_text(
    panel: Panel,
    fx: float,
    fy: float,
    label: str,
    A: np.ndarray,
    st: Style,
    colors: Mapping[tuple[int, int], str],
    color: str = "black",
) -> None:
    """A labelled 2x2 matrix as live text of ``panel``, from the fraction ``(fx, fy)``:
    the label on one line, two rows of entries below; ``colors`` maps (i, j) to the
    colour of an entry to pick out (bold)."""
    size = st.readout
    h = panel.rect[3]
    panel.live.append(Text(fx, fy, label, color, size, va="top", frame=True, bold=True))
    for i in range(2):
        y = fy - (1.35 + 1.25 * i) * size / h
        panel.live.append(Text(fx + 0.02, y, "[", "black", 1.2 * size, va="top", frame=True))
        for j in range(2):
            x = fx + 0.40 + 0.33 * j
            c = colors.get((i, j), color)
            panel.live.append(
                Text(
                    x,
                    y,
                    fmt(A[i, j], 3),
                    c,
                    size,
                    ha="right",
                    va="top",
                    frame=True,
                    bold=c != color,
                )
            )
        panel.live.append(Text(fx + 0.80, y, "]", "black", 1.2 * size, va="top", frame=True))

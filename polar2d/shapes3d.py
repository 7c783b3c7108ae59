"""A solid that shows its orientation: the block letter F, extruded into 3D.

An F has no mirror symmetry, so a student can tell its front from its back and a
turn from a mirror image. The solid is a closed prism: the F outline of the 2D
lessons (:func:`polar2d.shapes.letter_f`) at the front (``z = +depth / 2``), the
same outline reversed at the back, and one rectangle per outline edge around the
side. Numpy only.
"""

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from .shapes import letter_f

__all__ = ["Solid", "block_f"]


class Solid:
    """A polyhedron as vertices and faces.

    Attributes
    ----------
    vertices : ndarray, shape (V, 3)
    faces : list of ndarray of int
        Vertex indices of each face, counter-clockwise seen from outside.
    normals : ndarray, shape (F, 3)
        Outward unit normal of each face (before any transformation).
    kinds : list of str
        ``"front"``, ``"back"`` or ``"side"`` per face; the painters colour by kind.
    outline : ndarray of int
        Indices of the front face, for the reference outlines of the start and end.
    """

    def __init__(
        self,
        vertices: npt.ArrayLike,
        faces: Sequence[npt.ArrayLike],
        normals: npt.ArrayLike,
        kinds: Sequence[str],
        outline: npt.ArrayLike,
    ) -> None:
        self.vertices = np.asarray(vertices, dtype=float)
        self.faces = [np.asarray(f, dtype=int) for f in faces]
        self.normals = np.asarray(normals, dtype=float)
        self.kinds = list(kinds)
        self.outline = np.asarray(outline, dtype=int)

    def __repr__(self) -> str:
        return f"Solid({len(self.vertices)} vertices, {len(self.faces)} faces)"


def block_f(height: float = 2.0, depth: float = 0.5) -> "Solid":
    """The letter F as a solid, centred on the origin.

    Parameters
    ----------
    height : float
        Height of the letter (along y); the width is 0.625 of it, as in the 2D F.
    depth : float
        Thickness along z.

    Returns
    -------
    Solid
        20 vertices and 12 faces: front, back and 10 sides.

    Examples
    --------
    >>> f = block_f()
    >>> f
    Solid(20 vertices, 12 faces)
    >>> np.ptp(f.vertices, axis=0).round(3)           # width, height, depth
    array([1.25, 2.  , 0.5 ])
    >>> f.kinds[:3], f.normals[0], f.normals[1]
    (['front', 'back', 'side'], array([0., 0., 1.]), array([ 0.,  0., -1.]))
    """
    # the 2D F (2 units high, counter-clockwise), without its closing point
    xy = letter_f()[:-1] * (height / 2.0)
    # centre the bounding box on the origin, so that a turn spins the letter in place
    xy = xy - 0.5 * (xy.min(axis=0) + xy.max(axis=0))
    n = len(xy)
    front = np.column_stack([xy, np.full(n, depth / 2)])
    back = np.column_stack([xy, np.full(n, -depth / 2)])
    vertices = np.vstack([front, back])
    faces = [np.arange(n), np.arange(2 * n - 1, n - 1, -1)]
    normals = [np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])]
    kinds = ["front", "back"]
    for i in range(n):
        j = (i + 1) % n
        # the side of edge i -> j; counter-clockwise from outside: front i, back i,
        # back j, front j
        faces.append(np.array([i, n + i, n + j, j]))
        dx, dy = xy[j] - xy[i]
        # outward normal of a counter-clockwise outline: the edge turned clockwise
        normals.append(np.array([dy, -dx, 0.0]) / np.hypot(dx, dy))
        kinds.append("side")
    return Solid(vertices, faces, normals, kinds, outline=np.arange(n))

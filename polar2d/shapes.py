"""The shapes students watch: an asymmetric letter F, a unit grid and a circle.

A rotation turns the F, a reflection mirrors it (the bars then point left), a stretch
changes the proportions of the grid and turns the circle into an ellipse. All shapes
are plain numpy arrays of points ``(x, y)`` in rows, so that a 2x2 matrix ``M`` maps
them with ``P @ M.T``; :func:`transform` does that (and 3x3 affine matrices too).
"""

import numpy as np
import numpy.typing as npt

__all__ = ["letter_f", "unit_grid", "circle", "transform", "polygon_area"]

# The outline of the F, counter-clockwise from the bottom-left corner of the stem.
# The stem is on the left, the two bars point right and the top bar is longer than
# the middle one, so neither a rotation nor a mirror image maps the F onto itself.
_F_OUTLINE = np.array(
    [
        [-0.55, -1.00],  # stem, bottom left
        [-0.15, -1.00],  # stem, bottom right
        [-0.15, -0.05],  # up the stem to the middle bar
        [0.40, -0.05],
        [0.40, 0.30],
        [-0.15, 0.30],
        [-0.15, 0.62],  # up to the top bar
        [0.70, 0.62],
        [0.70, 1.00],
        [-0.55, 1.00],  # top left corner
    ]
)


def letter_f() -> np.ndarray:
    """The outline of an asymmetric letter F, as a closed polygon.

    Returns
    -------
    P : ndarray, shape (11, 2)
        Vertices ``(x, y)`` counter-clockwise, the last equal to the first; inside
        ``[-1, 1]^2``, with the stem on the left and the bars pointing right.

    Examples
    --------
    >>> P = letter_f()
    >>> P.shape
    (11, 2)
    >>> bool(np.array_equal(P[0], P[-1]))
    True
    >>> round(polygon_area(P), 4)          # counter-clockwise: positive area
    1.3155
    """
    return np.vstack([_F_OUTLINE, _F_OUTLINE[:1]])


def unit_grid(n: int = 5, points: int = 2) -> list[np.ndarray]:
    """Lines of a grid over ``[-1, 1]^2``: ``n`` vertical and ``n`` horizontal.

    Parameters
    ----------
    n : int
        Lines in each direction (at least 2), evenly spaced from -1 to 1.
    points : int
        Points per line (2 suffice for linear maps, which keep lines straight).

    Returns
    -------
    lines : list of ndarray, each shape (points, 2)
        The vertical lines first (x fixed), then the horizontal ones.

    Examples
    --------
    >>> lines = unit_grid(3)
    >>> len(lines), lines[0].shape
    (6, (2, 2))
    >>> lines[0]
    array([[-1., -1.],
           [-1.,  1.]])
    """
    n = int(n)
    points = int(points)
    if n < 2 or points < 2:
        raise ValueError(f"unit_grid needs n >= 2 and points >= 2, got n={n}, points={points}")
    ticks = np.linspace(-1.0, 1.0, n)
    run = np.linspace(-1.0, 1.0, points)
    vertical = [np.column_stack([np.full(points, x), run]) for x in ticks]
    horizontal = [np.column_stack([run, np.full(points, y)]) for y in ticks]
    return vertical + horizontal


def circle(n: int = 128) -> np.ndarray:
    """The unit circle as a closed polyline of ``n`` points.

    Returns
    -------
    P : ndarray, shape (n, 2)
        ``(cos a, sin a)`` for ``n`` angles from 0 to ``2 pi`` inclusive, so the last
        point equals the first.

    Examples
    --------
    >>> P = circle(5)
    >>> P.round(12) + 0.0
    array([[ 1.,  0.],
           [ 0.,  1.],
           [-1.,  0.],
           [ 0., -1.],
           [ 1.,  0.]])
    """
    n = int(n)
    if n < 3:
        raise ValueError(f"circle needs n >= 3 points, got {n}")
    a = np.linspace(0.0, 2.0 * np.pi, n)
    return np.column_stack([np.cos(a), np.sin(a)])


def transform(A: npt.ArrayLike, P: npt.ArrayLike) -> np.ndarray:
    """Apply a 2x2 matrix or a 3x3 affine matrix to points.

    Parameters
    ----------
    A : array_like, shape (2, 2) or (3, 3)
        Linear map, or homogeneous affine ``[[L, t], [0, 0, 1]]``.
    P : array_like, shape (..., 2)
        Points in rows.

    Returns
    -------
    ndarray, shape (..., 2)
        ``P @ L.T + t``.

    Examples
    --------
    >>> transform([[0, -1], [1, 0]], [[1.0, 0.0]])          # a quarter turn
    array([[0., 1.]])
    >>> transform([[2, 0, 1], [0, 2, 0], [0, 0, 1]], [1.0, 1.0])
    array([3., 2.])
    """
    A = np.asarray(A, dtype=float)
    P = np.asarray(P, dtype=float)
    if A.shape == (2, 2):
        return P @ A.T
    if A.shape == (3, 3):
        return P @ A[:2, :2].T + A[:2, 2]
    raise ValueError(f"A must have shape (2, 2) or (3, 3), got {A.shape}")


def polygon_area(P: npt.ArrayLike) -> float:
    """Signed area of a closed polygon by the shoelace formula.

    Counter-clockwise vertices give a positive area; a map with ``det M < 0`` turns
    them clockwise. ``polygon_area(transform(M, P)) == det(M) * polygon_area(P)``.

    Examples
    --------
    >>> polygon_area([[0, 0], [2, 0], [2, 1], [0, 1], [0, 0]])
    2.0
    """
    P = np.asarray(P, dtype=float)
    x, y = P[:, 0], P[:, 1]
    return float(0.5 * (np.dot(x[:-1], y[1:]) - np.dot(x[1:], y[:-1])))

"""The shapes: closed, the right size, and asymmetric enough to show rotations and flips."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import shapes


def _centred_vertices(P):
    V = P[:-1]
    return V - V.mean(axis=0)


def _same_point_set(A, B, atol=1e-9):
    d = np.linalg.norm(A[:, None, :] - B[None, :, :], axis=-1)
    return bool((d.min(axis=1) < atol).all() and (d.min(axis=0) < atol).all())


def test_letter_f_is_closed_and_inside_the_unit_square():
    P = shapes.letter_f()
    assert P.ndim == 2 and P.shape[1] == 2
    assert_allclose(P[0], P[-1])
    assert np.abs(P).max() <= 1.0
    assert shapes.polygon_area(P) > 0.5  # counter-clockwise and not thin


@pytest.mark.parametrize(
    "Q",
    [
        p2.rotation(np.pi / 2),
        p2.rotation(np.pi),
        p2.rotation(-np.pi / 2),
        np.diag([-1.0, 1.0]),  # mirror in the y axis
        np.diag([1.0, -1.0]),  # mirror in the x axis
        np.array([[0.0, 1.0], [1.0, 0.0]]),  # mirror in the diagonal
    ],
)
def test_letter_f_is_not_mapped_onto_itself(Q):
    V = _centred_vertices(shapes.letter_f())
    assert _same_point_set(V, V)  # the comparison itself works
    assert not _same_point_set(V @ Q.T, V)


def test_polygon_area_scales_with_det():
    rng = np.random.default_rng(3)
    P = shapes.letter_f()
    for M in rng.normal(size=(20, 2, 2)):
        got = shapes.polygon_area(shapes.transform(M, P))
        assert_allclose(got, np.linalg.det(M) * shapes.polygon_area(P), rtol=1e-10, atol=1e-12)


def test_unit_grid_lines():
    lines = shapes.unit_grid(5)
    assert len(lines) == 10
    vertical, horizontal = lines[:5], lines[5:]
    assert_allclose([ln[0, 0] for ln in vertical], np.linspace(-1, 1, 5))
    assert all(np.ptp(ln[:, 0]) == 0 for ln in vertical)
    assert all(np.ptp(ln[:, 1]) == 0 for ln in horizontal)
    assert shapes.unit_grid(3, points=7)[0].shape == (7, 2)
    with pytest.raises(ValueError, match="n >= 2"):
        shapes.unit_grid(1)


def test_circle_is_closed_and_on_the_unit_circle():
    C = shapes.circle(64)
    assert C.shape == (64, 2)
    assert_allclose(np.hypot(C[:, 0], C[:, 1]), 1.0)
    assert_allclose(C[0], C[-1], atol=1e-12)
    with pytest.raises(ValueError):
        shapes.circle(2)


def test_transform_linear_and_affine():
    P = np.array([[1.0, 0.0], [0.0, 2.0]])
    assert_allclose(shapes.transform([[0, -1], [1, 0]], P), [[0, 1], [-2, 0]])
    A = [[2, 0, 1], [0, 3, -1], [0, 0, 1]]
    assert_allclose(shapes.transform(A, P), [[3, -1], [1, 5]])
    with pytest.raises(ValueError, match="shape"):
        shapes.transform(np.eye(4), P)


def test_one_unit_circle_and_one_letter_f():
    from polar2d import shapes3d
    from polar2d.scene import common
    from polar2d.scene import knob as scene_knob

    assert np.array_equal(common.UNIT_CIRCLE, shapes.circle(97))
    assert np.array_equal(scene_knob._CIRCLE, shapes.circle(361))
    # the 3D F is the 2D F extruded: its front face is the outline, scaled and centred
    f = shapes3d.block_f(height=2.0, depth=0.5)
    front = f.vertices[f.faces[0]]
    F = shapes.letter_f()[:-1]
    centre = 0.5 * (F.min(axis=0) + F.max(axis=0))
    assert_allclose(front[:, :2], F - centre, atol=1e-15)
    assert_allclose(front[:, 2], 0.25)
    assert not hasattr(shapes3d, "F_OUTLINE")

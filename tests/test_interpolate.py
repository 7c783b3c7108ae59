"""Naive lerp against polar interpolation, on hand-worked cases."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2

R90 = p2.rotation(np.pi / 2)


def test_lerp_halfway_between_identity_and_quarter_turn_halves_the_area():
    M = p2.lerp(np.eye(2), R90, 0.5)
    assert_allclose(M, [[0.5, -0.5], [0.5, 0.5]], atol=1e-16)
    assert_allclose(np.linalg.det(M), 0.5)
    # the right direction with the wrong size: cos(45 degrees) times R(45 degrees)
    assert_allclose(M, np.cos(np.pi / 4) * p2.rotation(np.pi / 4), atol=1e-16)


def test_lerp_through_a_half_turn_passes_through_zero():
    M = p2.lerp(np.eye(2), p2.rotation(np.pi), 0.5)
    assert_allclose(M, 0, atol=1e-16)


def test_lerp_area_follows_cos_squared(rng):
    phi = rng.uniform(-np.pi, np.pi, size=20)
    M = p2.lerp(np.eye(2), p2.rotation(phi), 0.5)
    assert_allclose(np.linalg.det(M), np.cos(phi / 2) ** 2, atol=1e-14)


def test_lerp_endpoints_are_exact(rng):
    A0, A1 = rng.normal(size=(2, 7, 3, 3))
    assert np.array_equal(p2.lerp(A0, A1, 0.0), A0)
    assert np.array_equal(p2.lerp(A0, A1, 1.0), A1)


def test_polar_interpolation_keeps_rotations_rotations():
    t = np.linspace(0, 1, 21)
    M = p2.interp_polar(np.eye(2), R90, t)
    assert M.shape == (21, 2, 2)
    assert p2.is_rotation(M).all()
    assert_allclose(p2.angle(M), t * np.pi / 2, atol=1e-15)


def test_polar_interpolation_halfway_by_hand():
    M0 = np.diag([1.0, 1.0])
    M1 = p2.rotation(np.pi / 2) @ np.diag([3.0, 1.0])
    M = p2.interp_polar(M0, M1, 0.5)
    assert_allclose(M, p2.rotation(np.pi / 4) @ np.diag([2.0, 1.0]), atol=1e-15)


def test_polar_interpolation_of_affine_lerps_translation():
    A0 = p2.compose([0.0, 0.0], np.eye(2), np.eye(2))
    A1 = p2.compose([4.0, 2.0], R90, 2 * np.eye(2))
    A = p2.interp_polar(A0, A1, [0.0, 0.5, 1.0])
    assert A.shape == (3, 3, 3)
    assert_allclose(A[1], p2.compose([2.0, 1.0], p2.rotation(np.pi / 4), 1.5 * np.eye(2)))
    assert_allclose(A[0], A0, atol=1e-15)
    assert_allclose(A[2], A1, atol=1e-15)


def test_polar_interpolation_shortest_arc_across_plus_minus_180():
    A0, A1 = p2.rotation(np.radians(170)), p2.rotation(np.radians(-170))
    M = p2.interp_polar(A0, A1, 0.5)
    assert_allclose(M, -np.eye(2), atol=1e-15)


def test_t_shape_rule_scalar_vector_and_batch(rng):
    A0, A1 = rng.normal(size=(2, 5, 2, 2))
    for fn in (p2.lerp, p2.interp_polar):
        assert fn(A0[0], A1[0], 0.3).shape == (2, 2)
        assert fn(A0[0], A1[0], np.linspace(0, 1, 9)).shape == (9, 2, 2)
        assert fn(A0, A1, 0.3).shape == (5, 2, 2)
        out = fn(A0, A1, np.linspace(0, 1, 5))  # one t per matrix
        assert_allclose(out[2], fn(A0[2], A1[2], 0.5), atol=1e-15)
        assert fn(A0, A1, np.linspace(0, 1, 4)[:, None]).shape == (4, 5, 2, 2)


@pytest.mark.parametrize("fn", [p2.lerp, p2.interp_polar])
def test_interpolation_rejects_bad_input(fn):
    with pytest.raises(ValueError, match="A0 and A1 must have the same matrix size"):
        fn(np.eye(2), np.eye(3), 0.5)
    with pytest.raises(ValueError, match="t must be numeric"):
        fn(np.eye(2), np.eye(2), "half")
    with pytest.raises(ValueError, match="t contains NaN"):
        fn(np.eye(2), np.eye(2), np.nan)
    with pytest.raises(ValueError, match="A1 must be numeric"):
        fn(np.eye(2), [["1", "0"], ["0", "x"]], 0.5)


def test_interp_polar_rejects_non_affine():
    bad = np.eye(3)
    bad[2, 1] = 1.0
    with pytest.raises(ValueError, match="A1 must be affine"):
        p2.interp_polar(np.eye(3), bad, 0.5)

"""Affine T R S: compose, decompose, and the column-norm read-off."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2


def test_compose_decompose_round_trip(rng):
    t = rng.normal(size=(40, 2))
    R = p2.rotation(rng.uniform(-np.pi, np.pi, size=40))
    B = rng.normal(size=(40, 2, 2))
    S = B @ np.swapaxes(B, -1, -2) + 0.1 * np.eye(2)  # symmetric positive definite
    A = p2.compose(t, R, S)
    assert A.shape == (40, 3, 3)
    assert_allclose(A[..., 2, :], np.broadcast_to([0, 0, 1], (40, 3)))
    t2, R2, S2 = p2.decompose(A)
    assert_allclose(t2, t, atol=1e-14)
    assert_allclose(R2, R, atol=1e-12)
    assert_allclose(S2, S, atol=1e-12)


def test_translation_is_read_off_the_last_column():
    A = [[0.0, -1.0, 3.0], [1.0, 0.0, -2.0], [0.0, 0.0, 1.0]]
    t, R, S = p2.decompose(A)
    assert_allclose(t, [3.0, -2.0])
    assert_allclose(R, p2.rotation(np.pi / 2), atol=1e-15)
    assert_allclose(S, np.eye(2), atol=1e-15)


def test_decompose_linear_2x2_has_zero_translation():
    t, R, S = p2.decompose(np.diag([2.0, 3.0]))
    assert np.array_equal(t, [0.0, 0.0])
    assert_allclose(S, np.diag([2.0, 3.0]))


def test_decompose_passes_reflection_option():
    A = p2.compose([1.0, 1.0], np.eye(2), np.diag([1.0, -2.0]))
    _, R, S = p2.decompose(A, allow_reflection=True)
    assert_allclose(np.linalg.det(R), -1.0)
    assert np.linalg.eigvalsh(S).min() >= 0


def test_trs_read_off_is_exact_for_true_trs(rng):
    t = rng.normal(size=(25, 2))
    R = p2.rotation(rng.uniform(-np.pi, np.pi, size=25))
    scales = rng.uniform(0.1, 5.0, size=(25, 2))
    A = p2.compose(t, R, scales[..., None, :] * np.eye(2))
    t2, R2, s2 = p2.decompose_trs(A)
    assert_allclose(t2, t, atol=1e-14)
    assert_allclose(R2, R, atol=1e-14)
    assert_allclose(s2, scales, atol=1e-14)


def test_trs_read_off_fails_on_a_shear_where_polar_does_not():
    shear = np.array([[1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    _, R_trs, scales = p2.decompose_trs(shear)
    assert not p2.is_rotation(R_trs)
    assert_allclose(R_trs.T @ R_trs, [[1, np.sqrt(0.5)], [np.sqrt(0.5), 1]])
    assert_allclose(scales, [1.0, np.sqrt(2.0)])
    _, R, S = p2.decompose(shear)
    assert p2.is_rotation(R) and p2.is_symmetric(S)
    assert_allclose(R @ S, shear[:2, :2], atol=1e-15)


def test_trs_zero_column_uses_the_axis():
    _, R, s = p2.decompose_trs([[0.0, 0.0], [0.0, 2.0]])
    assert_allclose(s, [0.0, 2.0])
    assert_allclose(R, np.eye(2))


@pytest.mark.parametrize("fn", [p2.decompose, p2.decompose_trs])
def test_affine_rejects_bad_last_row_and_shapes(fn):
    with pytest.raises(ValueError, match=r"A must be affine: its last row must be \[0, 0, 1\]"):
        fn([[1, 0, 0], [0, 1, 0], [1, 0, 1]])
    with pytest.raises(ValueError, match=r"A must have shape \(\.\.\., 3, 3\)"):
        fn(np.eye(4))
    with pytest.raises(ValueError, match="A must be numeric"):
        fn([["a", "b"], ["c", "d"]])
    with pytest.raises(ValueError, match="A contains NaN"):
        fn([[np.nan, 0], [0, 1]])
    batch = np.stack([np.eye(3), np.eye(3)])
    batch[1, 2, 0] = 0.5
    with pytest.raises(ValueError, match=r"got \[0.5, 0.0, 1.0\]"):
        fn(batch)


def test_compose_validates_parts():
    with pytest.raises(ValueError, match=r"t must have shape \(\.\.\., 2\)"):
        p2.compose([1.0, 2.0, 3.0], np.eye(2), np.eye(2))
    with pytest.raises(ValueError, match=r"S must have shape \(\.\.\., 2, 2\)"):
        p2.compose([1.0, 2.0], np.eye(2), np.eye(3))
    with pytest.raises(ValueError, match="R contains NaN"):
        p2.compose([1.0, 2.0], [[np.nan, 0], [0, 1]], np.eye(2))

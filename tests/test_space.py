"""3D polar factors and interpolation: R S gives M back, R is a rotation, and between
two rotations the polar blend keeps det = 1 while the naive lerp shrinks."""

import numpy as np
import pytest
import scipy.linalg
from numpy.testing import assert_allclose

import polar2d as p2

from .reference import svd_polar
from .test_quaternion import random_rotations, rodrigues


def random_matrices(rng, k, det_sign=1):
    M = rng.normal(size=(k, 3, 3))
    flip = np.sign(np.linalg.det(M)) != det_sign
    M[flip, :, 0] *= -1
    return M


def test_polar3_factors():
    M = random_matrices(np.random.default_rng(20), 100)
    R, S = p2.polar3(M)
    assert_allclose(R @ S, M, atol=1e-12)
    assert p2.is_rotation(R).all()
    assert_allclose(S, np.swapaxes(S, -1, -2), atol=0)
    assert (np.linalg.eigvalsh(S) > 0).all()
    # agrees with scipy (det M > 0: the classical and the rotation form coincide)
    for Mi, Ri in zip(M[:10], R[:10], strict=True):
        assert_allclose(Ri, scipy.linalg.polar(Mi)[0], atol=1e-12)


def test_polar3_matches_newton_iteration():
    M = random_matrices(np.random.default_rng(21), 20)
    R, S = p2.polar3(M)
    Rn, Sn = p2.polar_newton(M)
    assert_allclose(R, Rn, atol=1e-10)
    assert_allclose(S, Sn, atol=1e-10)


def test_polar3_negative_det_is_the_rotation_form():
    M = random_matrices(np.random.default_rng(22), 50, det_sign=-1)
    R, S = p2.polar3(M)
    Rr, Sr = svd_polar(M)
    assert p2.is_rotation(R).all()
    assert_allclose(R @ S, M, atol=1e-12)
    assert_allclose(R, Rr, atol=1e-12)
    assert_allclose(S, Sr, atol=1e-12)
    assert ((np.linalg.eigvalsh(S) < 0).sum(axis=-1) == 1).all()


def test_interp_polar3_between_rotations_keeps_det_one():
    rng = np.random.default_rng(23)
    R0, _, _ = random_rotations(rng, 30)
    R1, _, _ = random_rotations(rng, 30)
    t = np.linspace(0, 1, 11)[:, None]
    M = p2.interp_polar3(R0, R1, t)
    assert M.shape == (11, 30, 3, 3)
    assert_allclose(np.linalg.det(M), 1.0, atol=1e-12)
    assert p2.is_rotation(M, atol=1e-10).all()
    assert_allclose(M[0], R0, atol=1e-12)
    assert_allclose(M[-1], R1, atol=1e-12)


def test_naive_lerp_shrinks_by_cos_squared_half_angle():
    """det((I + R) / 2) = cos^2(phi / 2) for a turn by phi about any axis."""
    for phi_deg in (30, 90, 120, 179, 180):
        phi = np.radians(phi_deg)
        R = rodrigues([1, 1, 1], phi)
        d_naive = np.linalg.det(p2.lerp(np.eye(3), R, 0.5))
        assert_allclose(d_naive, np.cos(phi / 2) ** 2, atol=1e-12)
        assert d_naive < 1 - 1e-3
        assert_allclose(np.linalg.det(p2.interp_polar3(np.eye(3), R, 0.5)), 1, atol=1e-12)


def test_interp_polar3_is_the_half_angle_rotation():
    R = rodrigues([0, 1, 1], np.radians(120))
    assert_allclose(p2.interp_polar3(np.eye(3), R, 0.5), rodrigues([0, 1, 1], np.radians(60)))
    # 240 degrees is -120 the short way: halfway is -60, not +120
    R = rodrigues([0, 1, 1], np.radians(240))
    assert_allclose(
        p2.interp_polar3(np.eye(3), R, 0.5), rodrigues([0, 1, 1], np.radians(-60)), atol=1e-12
    )


def test_interp_polar3_blends_stretch_entrywise():
    rng = np.random.default_rng(24)
    M0, M1 = random_matrices(rng, 2)
    (R0, R1), (S0, S1) = p2.polar3(np.stack([M0, M1]))
    for t in (0.0, 0.25, 0.5, 0.9, 1.0):
        M = p2.interp_polar3(M0, M1, t)
        R, S = p2.polar3(M)
        assert_allclose(S, (1 - t) * S0 + t * S1, atol=1e-10)
        assert (np.linalg.eigvalsh(S) > 0).all(), "a blend of SPD matrices is SPD"
    assert_allclose(p2.interp_polar3(M0, M1, 0.0), M0, atol=1e-12)
    assert_allclose(p2.interp_polar3(M0, M1, 1.0), M1, atol=1e-12)


def test_t_shape_rule():
    M0, M1 = np.eye(3), rodrigues([0, 0, 1], 1.0)
    assert p2.interp_polar3(M0, M1, 0.5).shape == (3, 3)
    assert p2.interp_polar3(M0, M1, np.linspace(0, 1, 5)).shape == (5, 3, 3)
    assert p2.interp_polar3(np.stack([M0] * 4), M1, 0.5).shape == (4, 3, 3)


def test_bad_input():
    with pytest.raises(ValueError, match="M0 must have shape"):
        p2.interp_polar3(np.eye(2), np.eye(3), 0.5)
    with pytest.raises(ValueError, match="M must have shape"):
        p2.polar3(np.eye(4))
    with pytest.raises(ValueError, match="NaN"):
        p2.interp_polar3(np.eye(3), np.full((3, 3), np.nan), 0.5)


# ------------------------------------------------- scaled like 2D; agreement with scipy

RZ90 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("k", [1e308, 1e300, 1e-300, 1e-310])
def test_polar3_across_the_float_range(k):
    M = k * RZ90 @ np.diag([1.0, 0.5, 0.25])
    R, S = p2.polar3(M)
    assert_allclose(R, RZ90, atol=1e-15)
    assert np.isfinite(S).all()
    assert_allclose(S / k, np.diag([1.0, 0.5, 0.25]), atol=1e-15 if k > 1e-300 else 1e-7)


@pytest.mark.filterwarnings("error")
def test_polar3_stretch_beyond_float64_is_a_clear_error():
    R, S = p2.polar3(1e308 * RZ90)
    assert_allclose(S, 1e308 * np.eye(3))
    with pytest.raises(ValueError, match="the stretch S of M overflows float64"):
        p2.polar3(np.full((3, 3), 1.7e308) * [[1, 1, 1], [1, -1, 1], [1, 1, -1]])


def test_polar3_agrees_with_scipy_near_and_at_half_turns():
    rng = np.random.default_rng(25)
    for eps in (0.0, 1e-9, 1e-6, 1e-3):
        for axis in ([0, 0, 1], [1, 2, 2], rng.normal(size=3)):
            M = rodrigues(axis, np.pi - eps) @ np.diag([2.0, 1.0, 0.5])
            R, S = p2.polar3(M)
            Rs, Ss = scipy.linalg.polar(M)
            assert_allclose(R, Rs, atol=1e-12)
            assert_allclose(S, Ss, atol=1e-12)


def test_interp_polar3_names_mismatched_batches():
    with pytest.raises(ValueError, match=r"M0 \(3,\), M1 \(2,\) and t \(\)"):
        p2.interp_polar3(np.tile(np.eye(3), (3, 1, 1)), np.tile(np.eye(3), (2, 1, 1)), 0.5)
    with pytest.raises(ValueError, match=r"M0 \(3,\), M1 \(\) and t \(4,\)"):
        p2.interp_polar3(np.tile(np.eye(3), (3, 1, 1)), np.eye(3), np.linspace(0, 1, 4))


def test_interp_polar3_agrees_with_scipy_slerp_and_polar():
    from scipy.spatial.transform import Rotation, Slerp

    rng = np.random.default_rng(26)
    t = np.linspace(0, 1, 6)
    for M0, M1 in zip(random_matrices(rng, 10), random_matrices(rng, 10), strict=True):
        (R0, S0), (R1, S1) = scipy.linalg.polar(M0), scipy.linalg.polar(M1)
        R_t = Slerp([0, 1], Rotation.from_matrix(np.stack([R0, R1])))(t).as_matrix()
        S_t = (1 - t)[:, None, None] * S0 + t[:, None, None] * S1
        assert_allclose(p2.interp_polar3(M0, M1, t), R_t @ S_t, atol=1e-10)

"""The polar decomposition on hand-worked cases, against scipy, and bad input."""

import numpy as np
import pytest
import scipy.linalg
from numpy.testing import assert_allclose

import polar2d as p2

from .reference import svd_polar

METHODS = ["atan2", "normalize"]


def test_knob_of_pure_rotation_is_its_angle():
    for deg in [-170, -90, -1, 0, 1, 33, 90, 179.5]:
        theta = np.radians(deg)
        assert_allclose(p2.knob_angle(p2.rotation(theta)), theta, atol=1e-15)


def test_knob_of_half_turn_is_plus_pi():
    assert p2.knob_angle(-np.eye(2)) == np.pi
    assert p2.knob_angle([[-1.0, 0.0], [-0.0, -1.0]]) == np.pi


def test_knob_residual_by_hand():
    M = np.array([[1.0, 2.0], [3.0, 4.0]])
    # r(theta) = cos(theta) (m12 - m21) + sin(theta) (m11 + m22) = -cos + 5 sin
    theta = np.linspace(-np.pi, np.pi, 9)
    assert_allclose(p2.knob_residual(M, theta), -np.cos(theta) + 5 * np.sin(theta))
    # and it is the asymmetry of R^T M
    for th in theta:
        RtM = p2.rotation(th).T @ M
        assert_allclose(p2.knob_residual(M, th), RtM[0, 1] - RtM[1, 0], atol=1e-14)


def test_knob_residual_vanishes_at_knob_and_half_a_turn_later(rng):
    M = rng.normal(size=(50, 2, 2))
    th = p2.knob_angle(M)
    assert_allclose(p2.knob_residual(M, th), 0, atol=1e-14)
    assert_allclose(p2.knob_residual(M, th + np.pi), 0, atol=1e-14)
    # the atan2 zero is the one with non-negative trace of S
    R, S = p2.polar(M)
    assert (np.trace(S, axis1=-2, axis2=-1) >= 0).all()


@pytest.mark.parametrize("method", METHODS)
def test_rotation_times_stretch_by_hand(method):
    # rotate 30 degrees after scaling by 3 along the x axis
    M = p2.rotation(np.pi / 6) @ np.diag([3.0, 1.0])
    R, S = p2.polar(M, method=method)
    assert_allclose(R, p2.rotation(np.pi / 6), atol=1e-15)
    assert_allclose(S, np.diag([3.0, 1.0]), atol=1e-15)


@pytest.mark.parametrize("method", METHODS)
def test_degenerate_knob_gives_identity(method):
    for M in ([[1.0, 0.0], [0.0, -1.0]], [[2.0, 3.0], [3.0, -2.0]], np.zeros((2, 2))):
        R, S = p2.polar(M, method=method)
        assert np.array_equal(R, np.eye(2))
        assert_allclose(S, M)


@pytest.mark.parametrize("method", METHODS)
def test_zero_matrix_with_negative_zeros(method):
    R, S = p2.polar(-np.zeros((3, 2, 2)), method=method)
    assert np.array_equal(R, np.broadcast_to(np.eye(2), (3, 2, 2)))
    assert not S.any()


def test_reflection_rotation_form_and_classical_form():
    F = np.array([[1.0, 0.0], [0.0, -1.0]]) @ np.diag([2.0, 1.0])  # det < 0
    M = p2.rotation(0.7) @ np.array([[0.0, 1.0], [1.0, 0.0]]) @ np.diag([2.0, 0.5])
    for A in (F, M):
        R, S = p2.polar(A)
        assert p2.is_rotation(R) and p2.is_symmetric(S)
        assert np.linalg.eigvalsh(S).min() < 0  # the flip lives in S
        Rc, Sc = p2.polar(A, allow_reflection=True)
        assert_allclose(np.linalg.det(Rc), -1.0)
        assert_allclose(Rc.T @ Rc, np.eye(2), atol=1e-15)
        assert np.linalg.eigvalsh(Sc).min() > 0
        assert_allclose(Rc @ Sc, A, atol=1e-15)
        Rs, Ss = scipy.linalg.polar(A)
        assert_allclose(Rc, Rs, atol=1e-14)
        assert_allclose(Sc, Ss, atol=1e-14)


def test_allow_reflection_matches_scipy_on_random_invertible(rng):
    M = rng.normal(size=(200, 2, 2))
    for method in METHODS:
        R, S = p2.polar(M, method=method, allow_reflection=True)
        for k in range(len(M)):
            Rs, Ss = scipy.linalg.polar(M[k])
            assert_allclose(R[k], Rs, atol=1e-12)
            assert_allclose(S[k], Ss, atol=1e-12)


def test_allow_reflection_single_matrix_and_mixed_batch():
    A = np.array([[[1.0, 2.0], [3.0, 4.0]], [[2.0, 0.0], [0.0, 1.0]]])  # det -2, det 2
    R, S = p2.polar(A, allow_reflection=True)
    assert_allclose(np.linalg.det(R), [-1.0, 1.0])
    R1, S1 = p2.polar(A[0], allow_reflection=True)
    assert_allclose(R1, R[0])
    assert_allclose(S1, S[0])


def test_closed_forms_agree_to_rounding(rng):
    M = np.concatenate(
        [
            rng.normal(size=(2000, 2, 2)),
            rng.normal(size=(500, 2, 2)) * 1e8,
            rng.normal(size=(500, 2, 2)) * 1e-8,
        ]
    )
    Ra, Sa = p2.polar(M, method="atan2")
    Rn, Sn = p2.polar(M, method="normalize")
    assert_allclose(Ra, Rn, rtol=0, atol=1e-15)
    scale = np.abs(M).max(axis=(-2, -1))[:, None, None]
    assert np.all(np.abs(Sa - Sn) <= 2e-15 * scale)


def test_polar_matches_svd_reference(rng):
    M = rng.normal(size=(500, 2, 2))
    R, S = p2.polar(M)
    Rr, Sr = svd_polar(M)
    assert_allclose(R, Rr, atol=1e-12)
    assert_allclose(S, Sr, atol=1e-12)


def test_polar_batches_over_leading_axes(rng):
    M = rng.normal(size=(3, 4, 2, 2))
    R, S = p2.polar(M)
    assert R.shape == S.shape == (3, 4, 2, 2)
    assert_allclose(R[2, 1], p2.polar(M[2, 1])[0])


def test_newton_2x2_equals_closed_form(rng):
    M = rng.normal(size=(100, 2, 2))
    R, S = p2.polar(M, method="newton")
    Ra, Sa = p2.polar(M)
    assert_allclose(R, Ra, atol=1e-12)
    assert_allclose(S, Sa, atol=1e-12)
    Rc, Sc = p2.polar(M, method="newton", allow_reflection=True)
    assert_allclose(Rc, p2.polar(M, allow_reflection=True)[0], atol=1e-12)


@pytest.mark.parametrize("n", [2, 3, 4, 6])
def test_newton_any_size_against_scipy(rng, n):
    M = rng.normal(size=(20, n, n))
    R, S = p2.polar_newton(M)
    for k in range(len(M)):
        Rs, Ss = scipy.linalg.polar(M[k])
        assert_allclose(R[k], Rs, atol=1e-11)
        assert_allclose(S[k], Ss, atol=1e-10)


def test_newton_rotation_form_in_3d(rng):
    M = rng.normal(size=(30, 3, 3))
    R, S = p2.polar(M, method="newton")
    assert p2.is_rotation(R).all()
    assert p2.is_symmetric(S).all()
    assert_allclose(R @ S, M, atol=1e-12)


def test_newton_history_converges_quadratically():
    M = np.array([[3.0, 1.0], [0.5, 2.0]])
    R, S, its = p2.polar_newton(M, history=True)
    assert np.array_equal(its[0], M)
    assert_allclose(its[-1], R)
    err = np.linalg.norm(its - R, axis=(-2, -1))
    # each error at most a constant times the square of the one before, once small
    small = np.flatnonzero((err[:-1] < 0.1) & (err[1:] > 1e-14))
    assert len(small) >= 1
    for k in small:
        assert err[k + 1] <= 2 * err[k] ** 2


def test_newton_scaling_takes_fewer_steps():
    M = np.diag([1e3, 1e-3]) @ p2.rotation(0.3)
    _, _, plain = p2.polar_newton(M, history=True)
    _, _, scaled = p2.polar_newton(M, history=True, scale=True)
    assert len(scaled) < len(plain)
    assert_allclose(scaled[-1], plain[-1], atol=1e-12)


def test_newton_iteration_cap_warns():
    M = np.diag([1e6, 1.0])
    with pytest.warns(RuntimeWarning, match="no convergence"):
        p2.polar_newton(M, max_iter=3)


def test_newton_rejects_singular_and_bad_arguments():
    with pytest.raises(ValueError, match="invertible"):
        p2.polar_newton([[1.0, 2.0], [2.0, 4.0]])
    with pytest.raises(ValueError, match="invertible"):
        p2.polar(np.zeros((2, 2)), method="newton")
    with pytest.raises(ValueError, match="max_iter"):
        p2.polar_newton(np.eye(2), max_iter=0)
    with pytest.raises(ValueError, match="tol"):
        p2.polar_newton(np.eye(2), tol=-1)


@pytest.mark.parametrize(
    "bad, match",
    [
        (np.eye(3), r"M must have shape \(\.\.\., 2, 2\), got shape \(3, 3\)"),
        ([1.0, 2.0], r"M must have shape"),
        ([["1", "0"], ["0", "1"]], "M must be numeric, got strings"),
        ([[1, 0], [0, np.nan]], "M contains NaN or infinity"),
        ([[1, 0], [0, -np.inf]], "M contains NaN or infinity"),
        ([[1j, 0], [0, 1]], "M must be numeric, got complex"),
    ],
)
def test_polar_rejects_bad_input(bad, match):
    with pytest.raises(ValueError, match=match):
        p2.polar(bad)
    with pytest.raises(ValueError, match=match):
        p2.knob_angle(bad)


def test_polar_rejects_unknown_method():
    with pytest.raises(ValueError, match="method must be one of"):
        p2.polar(np.eye(2), method="svd")


def test_is_rotation_and_is_symmetric():
    assert p2.is_rotation(p2.rotation(1.0))
    assert not p2.is_rotation(2 * p2.rotation(1.0))
    assert not p2.is_rotation(np.diag([1.0, -1.0]))
    assert p2.is_rotation(np.eye(3))
    assert p2.is_symmetric([[1e8, 3e8 + 1e-3], [3e8, 2.0]])  # relative tolerance
    assert not p2.is_symmetric([[1.0, 1e-6], [0.0, 1.0]])
    out = p2.is_rotation(p2.rotation(np.zeros((2, 3))))
    assert out.shape == (2, 3) and out.all()


@pytest.mark.parametrize("method", METHODS)
def test_huge_entries_near_overflow(method):
    for M in (np.full((2, 2), 1e308), [[1e308, -5e307], [5e307, 1e308]], [[-1e308, 0], [0, 3.0]]):
        M = np.asarray(M, dtype=float)
        R, S = p2.polar(M, method=method)
        Rr, Sr = svd_polar(M / 1e300)
        assert p2.is_rotation(R)
        assert_allclose(R, Rr, atol=1e-14)
        assert_allclose(S / 1e300, Sr, atol=1e-14 * np.abs(Sr).max())  # relative to S
    # mixed batch: the huge matrix does not disturb the others
    batch = np.stack([np.full((2, 2), 1e308), p2.rotation(0.5)])
    R, S = p2.polar(batch, method=method)
    assert_allclose(R[1], p2.rotation(0.5), atol=1e-15)
    assert_allclose(S[1], np.eye(2), atol=1e-15)


def test_overflowing_sum_is_not_mistaken_for_nan():
    R, S = p2.polar([[1.7e308, 1.7e308], [1.7e308, 1.7e308]])
    assert np.isfinite(R).all()

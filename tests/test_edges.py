"""Regression tests for issue 9: every edge of the float range and of the input types
gets a clear answer -- a correct result or a ValueError that names the argument --
and never a numpy warning.

The whole module runs with warnings turned into errors.
"""

import warnings

import numpy as np
import pytest
import scipy.linalg
from numpy.testing import assert_allclose

import polar2d as p2

from .reference import svd_polar

pytestmark = pytest.mark.filterwarnings("error")

EPS = np.finfo(float).eps
TINY = 5e-324  # the smallest subnormal
BIG = np.array([[3.0, 1.0], [0.5, 2.0]])


def orthogonality(R):
    return np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(R.shape[-1])).max()


# ------------------------------------------------------------------ 1. Newton's iteration


@pytest.mark.parametrize("k", [1e-300, 1e-30, 1e30, 1e300, 2.0**1020])
@pytest.mark.parametrize("scale", [False, True])
def test_newton_is_correct_across_the_float_range(k, scale):
    R, S = p2.polar_newton(k * BIG, scale=scale)
    Rr, Sr = svd_polar(BIG, rotation_form=False)
    assert orthogonality(R) <= 4 * EPS  # was 5.4 at k = 1e30
    assert_allclose(R, Rr, atol=1e-14)
    assert_allclose(S / k, Sr, rtol=1e-13)


def test_newton_on_subnormal_input():
    M = np.array([[5e-324, 0.0], [0.0, 1e-323]])
    for scale in (False, True):
        R, S = p2.polar_newton(M, scale=scale)
        assert np.array_equal(R, np.eye(2))
        assert np.array_equal(S, M)  # was NaN with scale=True


def test_newton_takes_as_few_steps_at_any_scale():
    steps = [len(p2.polar_newton(k * BIG, history=True)[2]) for k in (1e-200, 1.0, 1e200)]
    assert max(steps) - min(steps) <= 2 and max(steps) <= 10, steps


def test_newton_starts_from_m_itself_for_ordinary_entries():
    # X_1 = (M + M^-T) / 2, as the notes and lesson 5 write it
    M = np.array([[2.0, 1.0], [0.0, 1.0]])
    _, _, its = p2.polar_newton(M, history=True)
    assert np.array_equal(its[0], M)
    assert_allclose(its[1], 0.5 * (M + np.linalg.inv(M).T), rtol=1e-15)


def test_polar_passes_newton_options():
    M = np.diag([1e3, 1e-3]) @ p2.rotation(0.3)
    R, S = p2.polar(M, method="newton", scale=True, tol=1e-14, max_iter=50)
    assert_allclose(R, p2.polar(M)[0], atol=1e-12)
    with pytest.warns(RuntimeWarning, match="no convergence"):
        p2.polar(M, method="newton", max_iter=2)
    with pytest.raises(ValueError, match="tol apply to method='newton' only"):
        p2.polar(M, tol=1e-9)
    with pytest.raises(ValueError, match="scale, max_iter apply"):
        p2.polar(M, method="normalize", scale=True, max_iter=3)


@pytest.mark.parametrize("shape", [(0, 2, 2), (0, 3, 3), (0, 0), (4, 0, 0), (2, 0, 3, 3)])
def test_newton_empty_input_gives_empty_factors(shape):
    M = np.zeros(shape)
    R, S = p2.polar_newton(M)
    assert R.shape == S.shape == shape
    R, S = p2.polar(M, method="newton")
    assert R.shape == S.shape == shape


@pytest.mark.parametrize("method", ["atan2", "normalize"])
@pytest.mark.parametrize("allow_reflection", [False, True])
def test_closed_forms_empty_batches(method, allow_reflection):
    for shape in [(0, 2, 2), (3, 0, 2, 2)]:
        R, S = p2.polar(np.zeros(shape), method=method, allow_reflection=allow_reflection)
        assert R.shape == S.shape == shape
    assert p2.knob_angle(np.zeros((0, 2, 2))).shape == (0,)
    assert p2.knob_residual(np.zeros((0, 2, 2)), 0.5).shape == (0,)
    t, R, S = p2.decompose(np.zeros((0, 3, 3)))
    assert t.shape == (0, 2) and R.shape == (0, 2, 2)
    t, R, s = p2.decompose_trs(np.zeros((0, 3, 3)))
    assert s.shape == (0, 2)
    assert p2.interp_polar(np.eye(2), np.eye(2), []).shape == (0, 2, 2)
    assert p2.lerp(np.eye(3), np.eye(3), np.zeros(0)).shape == (0, 3, 3)
    assert p2.compose(np.zeros((0, 2)), np.eye(2), np.eye(2)).shape == (0, 3, 3)


def test_polar_of_a_0x0_matrix_is_refused_for_the_closed_forms():
    with pytest.raises(ValueError, match=r"M must have shape \(\.\.\., 2, 2\)"):
        p2.polar(np.zeros((0, 0)))


# --------------------------------------------------------------------- 3. decompose_trs


@pytest.mark.parametrize("k", [1e-200, 1e-310, 1e200, 1e307])
def test_decompose_trs_column_norms_do_not_under_or_overflow(k):
    t, R, s = p2.decompose_trs([[0.0, -k], [k, 0.0]])
    assert_allclose(R, [[0.0, -1.0], [1.0, 0.0]], atol=1e-15)  # was I at 1e-200, 0 at 1e200
    assert_allclose(s, [k, k], rtol=1e-15)


def test_decompose_trs_subnormal_columns_are_normalised_exactly():
    _, R, s = p2.decompose_trs([[1e-323, 0.0], [1e-323, 2e-323]])
    assert_allclose(R[:, 0], [np.sqrt(0.5), np.sqrt(0.5)], rtol=1e-15)
    assert_allclose(R[:, 1], [0.0, 1.0])


def test_decompose_trs_refuses_column_lengths_beyond_float64():
    with pytest.raises(ValueError, match="column lengths of A overflows float64"):
        p2.decompose_trs(np.full((2, 2), 1.7e308))


# --------------------------------------------------------- 4. the knob at huge entries

KNOB_M = np.array([[1.7e308, -1.7e308], [1e308, 1.7e308]])


def test_knob_angle_and_residual_rescale_like_polar():
    theta = p2.knob_angle(KNOB_M)
    assert_allclose(theta, np.arctan2(2.7, 3.4), rtol=1e-15)  # 0.671, was 0.785
    assert_allclose(theta, 0.671, atol=5e-4)
    r = p2.knob_residual(KNOB_M, theta)
    assert np.isfinite(r) and abs(r) <= 8 * EPS * 1.7e308  # was NaN
    assert_allclose(
        p2.knob_residual(KNOB_M / 2**1000, 0.3) * 2**1000, p2.knob_residual(KNOB_M, 0.3)
    )


def test_knob_residual_beyond_float64_is_inf_without_warning():
    r = p2.knob_residual(KNOB_M, -np.pi / 2 + 0.671)
    assert r == -np.inf


def test_knob_vector_and_det2_are_the_formulas_of_the_notes():
    M = np.array([[[1.0, 2.0], [3.0, 4.0]], [[0.0, -2.0], [2.0, 0.0]]])
    assert np.array_equal(p2.knob_vector(M), [[5.0, 1.0], [0.0, 4.0]])
    assert np.array_equal(p2.det2(M), [-2.0, 4.0])
    assert p2.knob_vector(np.full((2, 2), 1.7e308))[0] == np.inf  # documented, no warning
    assert p2.det2([[1e200, 0.0], [0.0, 1e200]]) == np.inf
    assert p2.det2([[1e-200, 0.0], [0.0, 1e-200]]) == 0.0
    assert_allclose(p2.det2([[1e200, 3e200], [1e-200, 4e-200]]), 1.0)
    assert_allclose(p2.det2([[3e-170, 0.0], [0.0, 2e-170]]), 6e-340, rtol=1e-10)


# ------------------------------------------------------------- 5. ndarray subclasses


@pytest.fixture
def matrix():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        return np.matrix([[1.0, 2.0], [3.0, 4.0]])


def test_np_matrix_is_a_plain_array_everywhere(matrix):
    A = np.asarray(matrix)
    for kw in ({}, {"allow_reflection": True}, {"method": "newton"}):
        R, S = p2.polar(matrix, **kw)
        assert type(R) is np.ndarray
        assert_allclose(R @ S, A, atol=1e-14)
    Rs, Ss = scipy.linalg.polar(A)
    assert_allclose(p2.polar(matrix, allow_reflection=True)[0], Rs, atol=1e-14)
    out = p2.lerp(matrix, np.eye(2), np.linspace(0, 1, 3))  # was a shapes error
    assert out.shape == (3, 2, 2) and type(out) is np.ndarray
    assert_allclose(out[0], A)
    assert_allclose(p2.interp_polar(matrix, np.eye(2), 0.0), A, atol=1e-14)
    assert_allclose(p2.decompose(matrix)[1], p2.polar(A)[0])
    assert_allclose(p2.compose([0, 0], matrix, matrix)[:2, :2], A @ A)
    assert p2.knob_angle(matrix) == p2.knob_angle(A)
    assert p2.is_symmetric(matrix + matrix.T) and not p2.is_symmetric(matrix)


@pytest.mark.parametrize(
    "call",
    [
        lambda m: p2.polar(m),
        lambda m: p2.knob_angle(m),
        lambda m: p2.decompose(m),
        lambda m: p2.lerp(m, np.eye(2), 0.5),
        lambda m: p2.interp_polar(np.eye(2), m, 0.5),
        lambda m: p2.is_rotation(m),
    ],
)
def test_masked_arrays_are_refused(call):
    m = np.ma.masked_array(np.eye(2), mask=[[0, 1], [0, 0]])
    with pytest.raises(ValueError, match="is a masked array"):
        call(m)


# ------------------------------------------------------------------- 6. subnormal input


@pytest.mark.parametrize("method", ["atan2", "normalize"])
def test_subnormal_input_is_exact_like_scipy(method):
    M = np.array([[5e-324, 0.0], [0.0, 1e-323]])
    R, S = p2.polar(M, method=method)
    Rs, Ss = scipy.linalg.polar(M)
    assert np.array_equal(R, np.eye(2)) and np.array_equal(Rs, np.eye(2))
    assert np.array_equal(S, Ss) and np.array_equal(S, M)  # was 45 % off
    # the batch kernel, too
    R, S = p2.polar(np.broadcast_to(M, (1000, 2, 2)), method=method)
    assert np.array_equal(S, np.broadcast_to(M, (1000, 2, 2)))


def test_tiny_rotation_times_stretch():
    M = 1e-310 * (p2.rotation(0.4) @ np.diag([3.0, 1.0]))
    R, S = p2.polar(M)
    assert_allclose(R, p2.rotation(0.4), atol=1e-12)  # M's digits are subnormal


# ------------------------------------------------------------ 7. S beyond float64


@pytest.mark.parametrize("n", [1, 1000])
@pytest.mark.parametrize("method", ["atan2", "normalize", "newton"])
def test_stretch_beyond_float64_is_a_clear_error(n, method):
    M = np.broadcast_to(1.7e308 * np.array([[1.0, -1.0], [1.0, 1.0]]), (n, 2, 2))
    with pytest.raises(ValueError, match="the stretch S of M overflows float64"):
        p2.polar(M, method=method)
    # its rotation is still there to be had: R(45 degrees), at half the size
    R, S = p2.polar(M / 2, method=method)
    assert_allclose(R[0], p2.rotation(np.pi / 4), atol=1e-15)
    assert_allclose(S[0] / 1.7e308, np.eye(2) / np.sqrt(2), atol=1e-15)


# ------------------------------------------------------------- 8. options and shapes

BAD_BOOLS = ["no", "", 0, 1, None, [True], np.array([True])]


@pytest.mark.parametrize("value", BAD_BOOLS)
def test_allow_reflection_must_be_a_bool(value):
    with pytest.raises(ValueError, match="allow_reflection must be True or False"):
        p2.polar(np.eye(2), allow_reflection=value)
    with pytest.raises(ValueError, match="allow_reflection must be True or False"):
        p2.decompose(np.eye(2), allow_reflection=value)


def test_decompose_keeps_every_method_of_polar():
    A = p2.compose([1.0, 2.0], p2.rotation(0.5), np.diag([2.0, -1.0]))
    for method in ("atan2", "normalize", "newton"):
        for allow_reflection in (False, True):
            t, R, S = p2.decompose(A, method=method, allow_reflection=allow_reflection)
            R0, S0 = p2.polar(A[:2, :2], allow_reflection=allow_reflection)
            assert_allclose(R, R0, atol=1e-12)
            assert_allclose(S, S0, atol=1e-12)


def test_numpy_bools_are_bools():
    M = np.diag([1.0, -2.0])
    R, _ = p2.polar(M, allow_reflection=np.bool_(True))
    assert_allclose(np.linalg.det(R), -1.0)
    R, _ = p2.polar(M, allow_reflection=np.bool_(False))
    assert_allclose(np.linalg.det(R), 1.0)


@pytest.mark.parametrize("value", ["1e-12", np.nan, np.inf, -1e-3, True, None, 1j, [1e-9]])
def test_tolerances_must_be_finite_non_negative_numbers(value):
    with pytest.raises(ValueError, match="tol must be a finite number >= 0"):
        p2.polar_newton(np.eye(2), tol=value)
    with pytest.raises(ValueError, match="atol must be a finite number >= 0"):
        p2.is_rotation(np.eye(2), atol=value)
    with pytest.raises(ValueError, match="atol must be a finite number >= 0"):
        p2.is_symmetric(np.eye(2), atol=value)


def test_tolerances_of_numpy_types_and_zero_are_fine():
    assert p2.is_rotation(np.eye(2), atol=np.float32(1e-6))
    assert p2.is_symmetric(np.eye(2), atol=0)
    assert p2.is_rotation(np.eye(2), atol=np.int64(0))
    p2.polar_newton(np.eye(2), tol=np.float64(1e-10))


@pytest.mark.parametrize("value", [True, False, 0, -3, 2.5, "10", None, np.float64(5)])
def test_max_iter_must_be_a_positive_int(value):
    with pytest.raises(ValueError, match="max_iter must be a positive integer"):
        p2.polar_newton(np.eye(2), max_iter=value)


@pytest.mark.parametrize("name", ["scale", "history"])
def test_newton_flags_must_be_bools(name):
    with pytest.raises(ValueError, match=f"{name} must be True or False"):
        p2.polar_newton(np.eye(2), **{name: "yes"})


@pytest.mark.parametrize("method", [None, 1, ["atan2"], np.array(["atan2"]), "ATAN2"])
def test_method_must_be_a_known_string(method):
    with pytest.raises(ValueError, match="method must be one of"):
        p2.polar(np.eye(2), method=method)
    with pytest.raises(ValueError, match="method must be one of"):
        p2.interp_polar(np.eye(2), np.eye(2), 0.5, method=method)


@pytest.mark.parametrize(
    "call, names",
    [
        (lambda: p2.lerp(np.zeros((3, 2, 2)), np.zeros((4, 2, 2)), 0.5), r"A0 \(3,\), A1 \(4,\)"),
        (lambda: p2.lerp(np.zeros((3, 2, 2)), np.eye(2), np.zeros(4)), r"A1 \(\) and t \(4,\)"),
        (lambda: p2.interp_polar(np.zeros((3, 3, 3)) + np.eye(3), np.eye(3), [0, 1]), "A0 .*t"),
        (lambda: p2.interp_rotation(p2.rotation([0, 1, 2]), np.eye(2), [0, 1]), "R0 .*t"),
        (lambda: p2.compose(np.zeros((3, 2)), p2.rotation([0, 1]), np.eye(2)), r"t \(3,\), R"),
        (lambda: p2.knob_residual(np.zeros((3, 2, 2)), [0, 1]), r"M \(3,\) and theta \(2,\)"),
        (lambda: p2.to_homogeneous(np.zeros((3, 2, 2)), np.zeros((2, 2))), r"L \(3,\)"),
    ],
)
def test_batch_mismatch_names_the_arguments(call, names):
    with pytest.raises(ValueError, match="do not broadcast together") as info:
        call()
    assert info.match(names)


# ---------------------------------------------------------------------- 9. no warnings


@pytest.mark.parametrize("k", [1e154, 1e200, 1e300, 1.7e308])
def test_checks_at_huge_entries_answer_without_warnings(k):
    assert not p2.is_rotation(k * np.eye(2))
    assert not p2.is_rotation([[k, -k], [k, k]])
    assert p2.is_symmetric([[k, -k], [-k, k]])
    assert not p2.is_symmetric([[k, -k], [k, k]])
    assert not p2.is_symmetric([[0.0, k], [-k, 0.0]])
    assert p2.is_rotation(p2.rotation(2.0), atol=k)  # any atol is a finite number


@pytest.mark.parametrize("k", [1e154, 1e160, 1e200])
def test_compose_near_overflow(k):
    R = k * p2.rotation(0.3)
    S = np.diag([1 / k, 2 / k])
    A = p2.compose([1.0, 2.0], R, S)
    assert_allclose(A[:2, :2], p2.rotation(0.3) @ np.diag([1.0, 2.0]), rtol=1e-14)
    # k^2 - k^2: zero up to the rounding of k^2, found without inf - inf = NaN
    A = p2.compose([0.0, 0.0], [[1 / k, 1 / k], [0, 0]], [[k, 0], [-k, 0]])
    assert np.abs(A[0, :2]).max() <= 4 * EPS


def test_compose_beyond_float64_is_a_clear_error():
    with pytest.raises(ValueError, match="R @ S overflows float64"):
        p2.compose([0, 0], 1e200 * np.eye(2), 1e200 * np.eye(2))


@pytest.mark.skipif(
    np.finfo(np.longdouble).maxexp <= 1024, reason="longdouble is double on this platform"
)
def test_longdouble_beyond_float64_is_refused_without_warning():
    M = np.eye(2, dtype=np.longdouble)
    M[0, 0] = np.longdouble(10) ** 4000
    with pytest.raises(ValueError, match=r"M has entries beyond the float64 range"):
        p2.polar(M)
    assert_allclose(p2.polar(np.eye(2, dtype=np.longdouble) * 3)[1], 3 * np.eye(2))


def test_python_numbers_beyond_int64_and_float64():
    from fractions import Fraction

    R, S = p2.polar([[10**20, 0], [0, 1]])  # an object array: int beyond int64
    assert_allclose(S, np.diag([1e20, 1.0]))
    assert_allclose(p2.polar([[Fraction(1, 3), 0], [0, 1]])[1], np.diag([1 / 3, 1.0]))
    with pytest.raises(ValueError, match="M has entries beyond the float64 range"):
        p2.polar([[10**400, 0], [0, 1]])
    with pytest.raises(ValueError, match="tol must be a finite number >= 0, got 1000"):
        p2.polar_newton(np.eye(2), tol=10**400)
    with pytest.raises(ValueError, match="M must be numeric, got dtype object"):
        p2.polar([[None, 0], [0, 1]])


def test_extrapolating_to_overflow_is_a_clear_error():
    with pytest.raises(ValueError, match="overflow float64"):
        p2.lerp(np.eye(2), 1e308 * np.eye(2), 1e10)
    with pytest.raises(ValueError, match="overflow float64"):
        p2.interp_polar(np.eye(2), p2.rotation(2.0), 1e308)
    with pytest.raises(ValueError, match="overflow float64"):
        p2.interp_polar(np.eye(3), p2.to_homogeneous(np.eye(2), [1e308, 0]), -1e10)
    with pytest.raises(ValueError, match="t is too large"):
        p2.interp_rotation(np.eye(2), p2.rotation(2.0), 1e308)


# ------------------------------------------------------------ one home per formula


def test_to_homogeneous_embeds_linear_maps_and_translations():
    L = p2.rotation([0.0, 0.5, 1.0])
    A = p2.to_homogeneous(L, [1.0, 2.0])
    assert A.shape == (3, 3, 3)
    assert np.array_equal(A[:, :2, :2], L)
    assert np.array_equal(A[:, :2, 2], np.broadcast_to([1.0, 2.0], (3, 2)))
    assert np.array_equal(A[:, 2], np.broadcast_to([0.0, 0.0, 1.0], (3, 3)))
    assert np.array_equal(p2.to_homogeneous(np.eye(2)), np.eye(3))
    with pytest.raises(ValueError, match=r"t must have shape \(\.\.\., 2\)"):
        p2.to_homogeneous(np.eye(2), [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"L must have shape \(\.\.\., 2, 2\)"):
        p2.to_homogeneous(np.eye(3))


def test_interpolate_uses_the_public_embedding():
    import polar2d.interpolate as interp

    assert interp.to_homogeneous is p2.to_homogeneous
    assert not hasattr(interp, "_assemble")


def test_interp_polar_factors_its_ends_once_per_call(monkeypatch):
    import polar2d.interpolate as interp

    calls = []
    real = interp._polar

    def counting(M, method, allow_reflection):
        calls.append(M.shape)
        return real(M, method, allow_reflection)

    monkeypatch.setattr(interp, "_polar", counting)
    out = p2.interp_polar(
        np.eye(3), p2.compose([1, 2], p2.rotation(1.0), np.eye(2)), np.linspace(0, 1, 500)
    )
    assert out.shape == (500, 3, 3)
    assert calls == [(2, 2), (2, 2)]


def test_each_public_call_validates_its_input_once(monkeypatch):
    import importlib
    from collections import Counter

    seen = []
    real = importlib.import_module("polar2d._validate").as_float

    def counting(x, name):
        seen.append(name)
        return real(x, name)

    mods = ("_validate", "polar", "knob", "affine", "interpolate", "rotation", "newton", "linalg2")
    for mod in mods:
        module = importlib.import_module(f"polar2d.{mod}")
        if hasattr(module, "as_float"):
            monkeypatch.setattr(module, "as_float", counting)
    A1 = p2.compose([1, 2], p2.rotation(1.0), np.eye(2))
    R1 = p2.rotation(1.0)
    for call, expected in [
        # interp_polar hands its frames to to_homogeneous, which checks them (L, t)
        (lambda: p2.interp_polar(np.eye(3), A1, np.linspace(0, 1, 5)), "A0 A1 t L t"),
        (lambda: p2.interp_polar(np.eye(2), A1[:2, :2], np.linspace(0, 1, 5)), "A0 A1 t"),
        (lambda: p2.interp_rotation(np.eye(2), R1, 0.5), "R0 R1 t"),
        (lambda: p2.lerp(np.eye(2), R1, 0.5), "A0 A1 t"),
        (lambda: p2.polar(np.eye(2), allow_reflection=True), "M"),
        (lambda: p2.polar(np.eye(3), method="newton"), "M"),
        (lambda: p2.decompose(A1), "A"),
        (lambda: p2.compose([1, 2], np.eye(2), np.eye(2)), "t R S"),
        (lambda: p2.knob_residual(np.eye(2), 0.5), "M theta"),
        (lambda: p2.knob_matrix(np.eye(2), 0.5), "M theta"),
        (lambda: p2.knob_verdict(np.eye(2), 0.5, step=0.1), "M theta"),
        (lambda: p2.interp_polar_parts(np.eye(2), R1, np.linspace(0, 1, 5)), "A0 A1 t"),
        (lambda: p2.singular_kind(np.eye(2)), "M"),
    ]:
        seen.clear()
        call()
        assert Counter(seen) == Counter(expected.split())

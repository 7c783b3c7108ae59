"""Property-based tests over the hard cases: ill-conditioned, near-singular, det < 0,
the degenerate knob, angles near +-pi.

Tolerances are relative to the size of M. The rotation factor is compared with the
SVD reference with a tolerance that grows as the knob vector [m11 + m22, m21 - m12]
shrinks, because near the degenerate knob the angle itself is ill-conditioned.
"""

import warnings

import numpy as np
import pytest
import scipy.linalg
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import polar2d as p2

from .reference import svd_polar

EPS = np.finfo(float).eps

finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
angles = st.floats(-np.pi, np.pi)
near_pi = st.floats(np.pi - 1e-6, np.pi).flatmap(lambda a: st.sampled_from([a, -a]))
log_scale = st.floats(-6, 6)


@st.composite
def any_matrix(draw):
    return np.array([[draw(finite), draw(finite)], [draw(finite), draw(finite)]])


@st.composite
def ill_conditioned(draw):
    # R(a) diag(s1, s2) R(b) with singular values far apart, either sign of det
    s1 = 10.0 ** draw(log_scale)
    s2 = s1 * 10.0 ** -draw(st.floats(0, 12)) * draw(st.sampled_from([1.0, -1.0]))
    return p2.rotation(draw(angles)) @ np.diag([s1, s2]) @ p2.rotation(draw(angles))


@st.composite
def near_singular(draw):
    u = np.array([draw(finite), draw(finite)])
    v = np.array([draw(finite), draw(finite)])
    noise = np.array([[draw(finite), draw(finite)], [draw(finite), draw(finite)]])
    return np.outer(u, v) + 1e-12 * noise


@st.composite
def negative_det(draw):
    M = draw(any_matrix())
    assume(np.linalg.det(M) != 0)
    return M if np.linalg.det(M) < 0 else M[:, ::-1].copy()


@st.composite
def degenerate_knob(draw):
    a, b = draw(finite), draw(finite)
    return np.array([[a, b], [b, -a]])


@st.composite
def rotation_near_pi(draw):
    return draw(st.floats(0.01, 100)) * p2.rotation(draw(near_pi))


# the extremes of float64: subnormal entries, and entries near overflow
tiny = any_matrix().map(lambda M: M * 1e-312)
huge = any_matrix().map(lambda M: M * 1e302)

hard = st.one_of(
    tiny,
    huge,
    any_matrix(),
    ill_conditioned(),
    near_singular(),
    negative_det(),
    degenerate_knob(),
    rotation_near_pi(),
)


def scale_of(M):
    return max(1e-300, np.abs(M).max())


@settings(max_examples=300, deadline=None)
@given(hard, st.sampled_from(["atan2", "normalize"]))
def test_factors_multiply_back_and_have_their_shapes(M, method):
    R, S = p2.polar(M, method=method)
    assert p2.is_rotation(R, atol=1e-13)
    assert np.array_equal(S, S.T)
    assert np.abs(R @ S - M).max() <= 8 * EPS * scale_of(M)
    assert np.trace(S) >= -8 * EPS * scale_of(M)


@settings(max_examples=300, deadline=None)
@given(hard)
def test_closed_forms_agree(M):
    Ra, Sa = p2.polar(M, method="atan2")
    Rn, Sn = p2.polar(M, method="normalize")
    assert np.abs(Ra - Rn).max() <= 1e-15
    assert np.abs(Sa - Sn).max() <= 4 * EPS * scale_of(M)


@settings(max_examples=300, deadline=None)
@given(hard)
def test_agrees_with_svd_reference(M):
    x, y = M[0, 0] + M[1, 1], M[1, 0] - M[0, 1]
    knob = np.hypot(x, y)
    assume(knob > 1e-8 * scale_of(M))  # otherwise R is ill-defined (every theta nearly works)
    R, S = p2.polar(M)
    Rr, Sr = svd_polar(M)
    assert np.abs(R - Rr).max() <= 1e3 * EPS * scale_of(M) / knob
    assert np.abs(S - Sr).max() <= 1e3 * EPS * scale_of(M) * (scale_of(M) / knob)


@settings(max_examples=200, deadline=None)
@given(hard)
def test_classical_factors(M):
    R, S = p2.polar(M, allow_reflection=True)
    assert np.abs(R.T @ R - np.eye(2)).max() <= 1e-13
    assert np.array_equal(S, S.T)
    assert np.linalg.eigvalsh(S).min() >= -16 * EPS * scale_of(M)
    assert np.abs(R @ S - M).max() <= 8 * EPS * scale_of(M)
    Mn = M / scale_of(M)  # scale-free, so det and scipy work at any magnitude
    det = np.linalg.det(Mn)
    if abs(det) > 1e-6:
        assert np.sign(np.linalg.det(R)) == np.sign(det)
        Rs, Ss = scipy.linalg.polar(Mn)
        cond = np.linalg.cond(Mn)
        assert_allclose(R, Rs, atol=1e-13 * cond)
        assert_allclose(S / scale_of(M), Ss, atol=1e-13 * cond)


@settings(max_examples=200, deadline=None)
@given(hard)
def test_degenerate_knob_is_identity_for_both_forms(M):
    M = 0.5 * (M + M.T)
    M = M - 0.5 * np.trace(M) * np.eye(2)
    assume(M[0, 0] + M[1, 1] == 0 and M[1, 0] - M[0, 1] == 0)
    for method in ("atan2", "normalize"):
        R, S = p2.polar(M, method=method)
        assert np.array_equal(R, np.eye(2))


@settings(max_examples=200, deadline=None)
@given(hard, hard, st.floats(0, 1))
def test_interp_polar_hits_both_endpoints(M0, M1, t):
    out = p2.interp_polar(M0, M1, [0.0, t, 1.0])
    assert np.abs(out[0] - M0).max() <= 16 * EPS * scale_of(M0)
    assert np.abs(out[2] - M1).max() <= 16 * EPS * scale_of(M1)


@settings(max_examples=200, deadline=None)
@given(angles, angles, st.floats(0, 1))
def test_between_rotations_polar_keeps_det_and_lerp_does_not(a, b, t):
    R0, R1 = p2.rotation(a), p2.rotation(b)
    M = p2.interp_polar(R0, R1, t)
    assert abs(np.linalg.det(M) - 1.0) <= 1e-14
    assert p2.is_rotation(M, atol=1e-14)
    L = p2.lerp(R0, R1, t)
    half_gap = p2.wrap_angle(b - a) / 2
    # the lerp's area is 1 - 4 t (1 - t) sin^2(gap / 2): below 1 unless t is 0 or 1
    expected = 1 - 4 * t * (1 - t) * np.sin(half_gap) ** 2
    assert abs(np.linalg.det(L) - expected) <= 1e-14
    if 0.1 < t < 0.9 and abs(half_gap) > 0.1:
        assert np.linalg.det(L) < 1 - 1e-3


@settings(max_examples=100, deadline=None)
@given(ill_conditioned(), angles, st.lists(finite, min_size=2, max_size=2))
def test_compose_decompose_round_trip(L, a, t):
    R = p2.rotation(a)
    B = L @ L.T  # symmetric positive semidefinite
    A = p2.compose(t, R, B)
    t2, R2, S2 = p2.decompose(A)
    assert_allclose(t2, t)
    assert np.abs(R2 @ S2 - R @ B).max() <= 16 * EPS * scale_of(B)


# --------------------------------------------------------------------------------------
# The edges of float64 (issue 9): entries 2^-1074 .. 2^1023, alone or mixed in a matrix.

edge_exponent = st.integers(-1074, 1023)
unit = st.floats(-1, 1)


@st.composite
def edge_matrix(draw):
    m = np.array([[draw(unit), draw(unit)], [draw(unit), draw(unit)]])
    if draw(st.booleans()):
        return np.ldexp(m, draw(edge_exponent))
    return np.ldexp(m, np.array([draw(edge_exponent) for _ in range(4)]).reshape(2, 2))


def normalised(M, *others):
    """``M`` and `others` divided by the same power of two, M's largest entry in [0.5, 1)."""
    _, e = np.frexp(max(np.abs(M).max(), 5e-324))
    return [np.ldexp(A, -e) for A in (M, *others)]


def subnormal_floor(M):
    """One unit of 2^-1074 on the scale of ``normalised(M)``: the rounding that no answer
    beyond the subnormal range can avoid."""
    return np.ldexp(5e-324, -np.frexp(max(np.abs(M).max(), 5e-324))[1])


def factor_or_overflow(M, **kw):
    """polar(M), or None when S is beyond float64 (only possible near 2^1023)."""
    try:
        return p2.polar(M, **kw)
    except ValueError as err:
        assert "overflows float64" in str(err)
        assert np.abs(M).max() >= 2.0**1022
        return None


@settings(max_examples=200, deadline=None)
@given(edge_matrix(), st.sampled_from(["atan2", "normalize"]), st.booleans())
def test_edges_factors_multiply_back(M, method, allow_reflection):
    out = factor_or_overflow(M, method=method, allow_reflection=allow_reflection)
    if out is None:
        return
    R, S = out
    assert np.abs(R.T @ R - np.eye(2)).max() <= 4 * EPS
    assert np.array_equal(S, S.T)
    if not allow_reflection:
        assert p2.is_rotation(R, atol=1e-14)
    Mn, Sn = normalised(M, S)
    # subnormal S entries carry at most half a unit of 2^-1074 of rounding each
    assert np.abs(R @ Sn - Mn).max() <= 8 * EPS + 4 * subnormal_floor(M)


@settings(max_examples=100, deadline=None)
@given(any_matrix(), edge_exponent)
def test_scaling_by_a_power_of_two_changes_only_the_scale_of_S(M, k):
    assume(np.abs(M).max() > 0)
    Mk = np.ldexp(M / 1024, k)  # |entries| < 1, so 2^k M stays finite
    assume(np.all((M == 0) | (np.abs(Mk) >= 2.0**-1022)))  # no digit lost to subnormals
    R, S = p2.polar(M / 1024)
    Rk, Sk = p2.polar(Mk)
    assert_allclose(Rk, R, rtol=0, atol=1e-15)
    assert_allclose(np.ldexp(Sk, -k), S, rtol=0, atol=8 * EPS * np.abs(M / 1024).max())


@settings(max_examples=100, deadline=None)
@given(ill_conditioned(), edge_exponent, st.booleans())
def test_newton_across_exponents(M, k, scale):
    Mk = np.ldexp(M / np.abs(M).max(), min(k, 1022))
    (Mn,) = normalised(Mk)  # exact: the same matrix at a scale SVD handles
    cond = np.linalg.cond(Mn)
    assume(cond < 1e8)  # subnormal digits can make 2^k M nearly singular
    R, S = p2.polar_newton(Mk, scale=scale)
    Rr, Sr = svd_polar(Mn, rotation_form=False)
    assert_allclose(R, Rr, rtol=0, atol=1e-12 * cond)
    floor = subnormal_floor(Mk)
    assert_allclose(normalised(Mk, S)[1], Sr, rtol=0, atol=1e-12 * cond + floor)


# subclasses and empty batches


@settings(max_examples=100, deadline=None)
@given(hard, st.sampled_from(["atan2", "normalize", "newton"]))
def test_np_matrix_gives_the_same_bits_as_an_array(M, method):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        m = np.matrix(M)
    try:
        expected = p2.polar(M, method=method)
    except ValueError as err:  # newton on a singular matrix
        assert "invertible" in str(err)
        return
    got = p2.polar(m, method=method)
    for a, b in zip(got, expected, strict=True):
        assert type(a) is np.ndarray and np.array_equal(a, b)


@settings(max_examples=50, deadline=None)
@given(st.lists(st.integers(0, 3), min_size=1, max_size=3).filter(lambda s: 0 in s))
def test_empty_batches_give_empty_answers(batch):
    batch = tuple(batch)
    M = np.zeros(batch + (2, 2))
    for kw in ({}, {"method": "normalize"}, {"allow_reflection": True}, {"method": "newton"}):
        R, S = p2.polar(M, **kw)
        assert R.shape == S.shape == M.shape
    assert p2.knob_angle(M).shape == batch
    assert p2.knob_vector(M).shape == batch + (2,)
    assert p2.det2(M).shape == batch
    assert p2.is_rotation(M).shape == batch
    assert p2.lerp(M, M, 0.5).shape == M.shape
    assert p2.interp_polar(M, M, 0.5).shape == M.shape
    assert p2.decompose_trs(M)[2].shape == batch + (2,)
    assert p2.to_homogeneous(M).shape == batch + (3, 3)
    assert p2.rotation(np.zeros(batch)).shape == M.shape


# every option's type

anything = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-3, 200),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=4),
    st.complex_numbers(max_magnitude=2),
    st.lists(st.integers(0, 2), max_size=2),
    st.sampled_from(
        [np.bool_(True), np.float64(1e-9), np.float32(0.5), np.int64(5), np.array([1.0])]
    ),
)


def is_real(x):
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(
        x, (bool, np.bool_)
    )


def is_tolerance(x):
    return is_real(x) and np.isfinite(float(x)) and float(x) >= 0


def is_max_iter(x):
    return isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_)) and x >= 1


def is_bool(x):
    return isinstance(x, (bool, np.bool_))


def refused_iff(valid, call, name):
    try:
        call()
    except ValueError as err:
        assert not valid and name in str(err), err
    else:
        assert valid


@settings(max_examples=100, deadline=None)
@given(anything)
def test_every_option_is_checked(value):
    M = np.array([[2.0, 1.0], [0.0, 1.0]])
    refused_iff(is_bool(value), lambda: p2.polar(M, allow_reflection=value), "allow_reflection")
    refused_iff(
        is_bool(value), lambda: p2.decompose(M, allow_reflection=value), "allow_reflection"
    )
    refused_iff(is_bool(value), lambda: p2.polar_newton(M, scale=value), "scale")
    refused_iff(is_bool(value), lambda: p2.polar_newton(M, history=value), "history")
    refused_iff(is_tolerance(value), lambda: p2.polar_newton(M, tol=value), "tol")
    refused_iff(is_tolerance(value), lambda: p2.is_rotation(M, atol=value), "atol")
    refused_iff(is_tolerance(value), lambda: p2.is_symmetric(M, atol=value), "atol")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a small max_iter may not converge
        refused_iff(is_max_iter(value), lambda: p2.polar_newton(M, max_iter=value), "max_iter")
    valid_method = isinstance(value, str) and value in ("atan2", "normalize", "newton")
    refused_iff(valid_method, lambda: p2.polar(M, method=value), "method")


# no public call warns, for input it accepts or refuses

angle_or_t = st.one_of(st.floats(-10, 10), st.floats(allow_nan=False), st.just(1e308))


@pytest.mark.filterwarnings("error")
@pytest.mark.filterwarnings("ignore:polar_newton. no convergence:RuntimeWarning")
@settings(max_examples=200, deadline=None)
@given(edge_matrix(), edge_matrix(), angle_or_t)
def test_no_public_call_warns(M0, M1, t):
    A = p2.to_homogeneous(M0, M1[0])
    calls = [
        lambda: p2.rotation(t),
        lambda: p2.wrap_angle(t),
        lambda: p2.angle(M0),
        lambda: p2.interp_rotation(p2.rotation(0.3), M0, t),
        lambda: p2.knob_vector(M0),
        lambda: p2.knob_angle(M0),
        lambda: p2.knob_residual(M0, t),
        lambda: p2.det2(M0),
        lambda: p2.polar(M0),
        lambda: p2.polar(M0, method="normalize", allow_reflection=True),
        lambda: p2.polar(M0, method="newton"),
        lambda: p2.polar_newton(M0, scale=True),
        lambda: p2.decompose(A),
        lambda: p2.decompose_trs(A),
        lambda: p2.compose(M1[1], M0, M1),
        lambda: p2.lerp(M0, M1, t),
        lambda: p2.interp_polar(M0, M1, t),
        lambda: p2.interp_polar(A, np.eye(3), t),
        lambda: p2.is_rotation(M0),
        lambda: p2.is_symmetric(M0),
        lambda: p2.knob_matrix(M0, t),
        lambda: p2.knob_verdict(M0, t),
        lambda: p2.knob_verdict(M0, t, step=0.1),
        lambda: p2.is_degenerate_knob(M0),
        lambda: p2.singular_ratio(M0),
        lambda: p2.singular_kind(A, size=1.0),
        lambda: p2.interp_polar_parts(A, np.eye(3), t),
        lambda: p2.polar_keys(M0, M1).at(t),
    ]
    for call in calls:
        try:
            call()
        except ValueError:
            pass  # a clear refusal is fine; a warning or another exception is not

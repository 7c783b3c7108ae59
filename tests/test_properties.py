"""Property-based tests over the hard cases: ill-conditioned, near-singular, det < 0,
the degenerate knob, angles near +-pi.

Tolerances are relative to the size of M. The rotation factor is compared with the
SVD reference with a tolerance that grows as the knob vector [m11 + m22, m21 - m12]
shrinks, because near the degenerate knob the angle itself is ill-conditioned.
"""

import numpy as np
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

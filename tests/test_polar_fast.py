"""The blocked batch kernel (polar2d._polar_fast) against the readable closed form in
polar2d.polar, over the whole float64 range: entries from 2^-1074 to 2^1023, mixed
within one matrix, degenerate knobs, zeros of either sign, and any batch size."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import _polar_fast
from polar2d.polar import _FAST_BATCH, _rotation_form

EPS = np.finfo(float).eps

mantissa = st.one_of(st.floats(-1, 1), st.sampled_from([0.0, -0.0, 1.0, -1.0, 0.5]))
exponent = st.integers(-1074, 1023)


@st.composite
def edge_matrix(draw):
    """One exponent for the matrix, or one per entry (mixed scales)."""
    m = np.array([draw(mantissa) for _ in range(4)]).reshape(2, 2)
    if draw(st.booleans()):
        k = draw(exponent)
        return np.ldexp(m, k)
    return np.ldexp(m, np.array([draw(exponent) for _ in range(4)]).reshape(2, 2))


@st.composite
def special(draw):
    """Degenerate knobs and rotations, scaled to any exponent."""
    a, b = draw(st.floats(-1, 1)), draw(st.floats(-1, 1))
    M = draw(
        st.sampled_from(
            [np.array([[a, b], [b, -a]]), np.array([[a, -b], [b, a]]), np.array([[a, b], [-b, a]])]
        )
    )
    return np.ldexp(M, draw(exponent))


matrices = st.one_of(edge_matrix(), special())
batches = st.lists(matrices, min_size=0, max_size=40).map(
    lambda ms: np.array(ms).reshape(-1, 2, 2)
)


def scale_of(M):
    return np.abs(M).max(axis=(-2, -1), initial=0.0)


# one unit in the last place of a subnormal: where the exact S is not a float, two
# correct answers can round to neighbouring subnormals
ULP0 = 5e-324


def relative_knob(M):
    """Length of the knob vector of M / max|M| (no overflow, 0 for M = 0)."""
    s = scale_of(M)
    Mn = M / np.where(s > 0, s, 1.0)[..., None, None]
    return np.hypot(Mn[..., 0, 0] + Mn[..., 1, 1], Mn[..., 1, 0] - Mn[..., 0, 1])


def factor(f, M, method, **kw):
    """``f(M, method)``, or None where S overflows float64 (a ValueError)."""
    try:
        return f(M, method=method, **kw) if kw else f(M, method)
    except ValueError as err:
        assert "the stretch S of M overflows float64" in str(err)
        return None


@settings(max_examples=200, deadline=None)
@given(batches, st.sampled_from(["atan2", "normalize"]))
def test_kernel_agrees_with_the_readable_form(M, method):
    fast, readable = (
        factor(_polar_fast.rotation_form, M, method),
        factor(_rotation_form, M, method),
    )
    if fast is None or readable is None:
        # S beyond float64: both refuse, unless S is within rounding of the end
        assert fast is readable or scale_of(M).max() >= 2.0**1022
        return
    (Rf, Sf), (Rr, Sr) = fast, readable
    assert Rf.shape == Sf.shape == M.shape
    s = scale_of(M)[:, None, None]
    # R is as well determined as the knob vector is long, relative to M
    knob = relative_knob(M)[:, None, None]
    ok = knob > 1e-6
    assert np.all(np.where(ok, np.abs(Rf - Rr) <= 64 * EPS / np.where(ok, knob, 1.0), True))
    # the factors agree to rounding, relative to M, with a floor of a few subnormals
    assert np.all(np.abs(Sf - Sr) <= 8 * EPS * s + ULP0)
    assert np.array_equal(Sf, np.swapaxes(Sf, -1, -2))
    assert np.array_equal(Sr, np.swapaxes(Sr, -1, -2))


@settings(max_examples=50, deadline=None)
@given(matrices, st.sampled_from(["atan2", "normalize"]), st.booleans())
def test_polar_gives_the_same_answer_in_a_large_batch(M, method, allow_reflection):
    big = np.broadcast_to(M, (_FAST_BATCH + 3, 2, 2))
    one = factor(p2.polar, M, method, allow_reflection=allow_reflection)
    many = factor(p2.polar, big, method, allow_reflection=allow_reflection)
    if one is None or many is None:
        assert one is many or scale_of(M) >= 2.0**1022
        return
    (R1, S1), (R, S) = one, many
    s = scale_of(M)
    assert_allclose(S, np.broadcast_to(S1, S.shape), rtol=0, atol=8 * EPS * s + ULP0)
    knob = relative_knob(M)
    if knob > 1e-6:
        assert_allclose(R, np.broadcast_to(R1, R.shape), rtol=0, atol=64 * EPS / knob)


@pytest.mark.parametrize("n", [0, 1, 4095, 4096, 4097, 9000])
def test_block_edges(n, rng):
    M = rng.normal(size=(n, 2, 2))
    M[::7] *= 1e300
    M[1::7] *= 1e-310
    M[2::7] = 0.0
    for method in ("atan2", "normalize"):
        Rf, Sf = _polar_fast.rotation_form(M, method)
        Rr, Sr = _rotation_form(M, method)
        s = scale_of(M)[:, None, None]
        assert np.all(np.abs(Rf - Rr) <= 1e-12)
        assert np.all(np.abs(Sf - Sr) <= 8 * EPS * s + ULP0)

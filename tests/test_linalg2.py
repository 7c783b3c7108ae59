"""One notion of singular (issue 17): sigma2 / sigma1 against SVD, its threshold, the
classification, and the two places in the view layer that word it for the student.

The whole module runs with warnings turned into errors.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d.apps.inputs import singular_message
from polar2d.presets import PRESETS, TRS_PRESETS
from polar2d.scene.interp import collapse_kind

from .test_properties import hard

pytestmark = pytest.mark.filterwarnings("error")


def svd_ratio(M):
    s = np.linalg.svd(np.asarray(M, dtype=float)[..., :2, :2], compute_uv=False)
    return np.where(s[..., 0] == 0, 0.0, s[..., 1] / np.where(s[..., 0] == 0, 1, s[..., 0]))


def test_ratio_against_svd(rng):
    M = rng.normal(size=(500, 2, 2)) * 10.0 ** rng.uniform(-5, 5, size=(500, 1, 1))
    assert_allclose(p2.singular_ratio(M), svd_ratio(M), rtol=1e-12)
    # rank 1 to rounding, rotations, and the matrix of zeros
    u, v = rng.normal(size=(2, 50, 2))
    assert (p2.singular_ratio(u[:, :, None] * v[:, None, :]) <= 1e-15).all()
    assert_allclose(p2.singular_ratio(3.0 * p2.rotation(rng.uniform(-3, 3, 50))), 1.0)
    assert p2.singular_ratio(np.zeros((2, 2))) == 0.0


@settings(max_examples=300, deadline=None)
@given(hard)
def test_ratio_is_scale_free_and_in_range(M):
    r = p2.singular_ratio(M)
    assert 0.0 <= r <= 1.0
    # a power of two changes nothing; 1e300 and 1e-300 neither overflow nor warn
    big = np.abs(M).max()
    Mp = np.ldexp(M, -40 if big > 1 else 40)
    nonzero = M != 0
    if (np.abs(np.r_[M[nonzero], Mp[nonzero]]) >= np.finfo(float).tiny).all():  # no subnormals
        assert p2.singular_ratio(Mp) == r
    if big > 0:
        for k in (1e300, 1e-300):
            Mk = (M / big) * k
            if np.abs(Mk).max() > 0:
                assert abs(p2.singular_ratio(Mk) - r) <= 1e-9 + 1e-6 * r


@pytest.mark.parametrize(
    "M, kind",
    [
        ([[1000, 0], [0, 0.001]], "regular"),  # det 1: a fine stretch
        ([[1, 2], [2, 4]], "singular"),
        ([[1e-9, 0], [0, 1]], "singular"),
        ([[0, 1e-9], [1, 0]], "singular"),
        ([[1, 0], [0, 1e-7]], "regular"),
        ([[1e300, 0], [0, 1e300]], "regular"),  # large, not singular
        ([[1e-300, 0], [0, 1e-300]], "regular"),  # small, not singular
        ([[1e300, 2e300], [2e300, 4e300]], "singular"),
        ([[5e-324, 0], [0, 0]], "singular"),
        ([[0, 0], [0, 0]], "zero"),
        ([[1, 0, 5], [0, 0, 1], [0, 0, 1]], "singular"),  # the linear part of an affine map
    ],
)
def test_kinds(M, kind):
    assert p2.singular_kind(M) == kind


def test_threshold_and_size():
    assert p2.SINGULAR_RTOL == np.sqrt(np.finfo(float).eps)
    r = p2.SINGULAR_RTOL
    assert p2.singular_kind(np.diag([1.0, 0.99 * r])) == "singular"
    assert p2.singular_kind(np.diag([1.0, 1.01 * r])) == "regular"
    # against a size: a picture of that size shrinks to a point
    assert p2.singular_kind(1e-9 * np.eye(2), size=1.0) == "zero"
    assert p2.singular_kind(1e-9 * np.eye(2), size=1e-3) == "regular"
    assert p2.singular_kind(1e300 * np.eye(2), size=1e300) == "regular"
    with pytest.raises(ValueError, match="size must be a finite number"):
        p2.singular_kind(np.eye(2), size=-1.0)
    kinds = p2.singular_kind(np.stack([np.eye(2), np.zeros((2, 2)), [[1, 1], [1, 1]]]))
    assert kinds.tolist() == ["regular", "zero", "singular"]


def test_every_preset_is_regular():
    for M in [*PRESETS.values(), *TRS_PRESETS.values()]:
        assert p2.singular_kind(M) == "regular"
        assert singular_message(M) is None


# ---------------------------------------------------- the two places that use it


def test_singular_message_words_what_it_measures():
    assert singular_message([[1000, 0], [0, 0.001]], "M1") is None  # det 1: accepted
    msg = singular_message([[1, 2], [2, 4]], "M1")
    assert msg.startswith("M1 is singular (det = 0)")
    assert "σ₂/σ₁ = 0" in msg and f"{p2.SINGULAR_RTOL:.2g}" in msg
    msg = singular_message([[1e-9, 0], [0, 1]], "M0")
    assert msg.startswith("M0 is singular") and "σ₂/σ₁ = 1e-09" in msg
    msg = singular_message(np.zeros((2, 2)), "M")
    assert msg.startswith("M is the zero matrix")
    # an affine matrix: its linear part decides
    assert singular_message([[1, 2, 3], [2, 4, 5], [0, 0, 1]], "A1").startswith("A1 is sing")
    assert singular_message(TRS_PRESETS["true TRS"], "A1") is None


@pytest.mark.parametrize("k", [1e7, 1e10, 1e300, 1.7e308])
def test_singular_message_refuses_what_cannot_be_drawn(k):
    msg = singular_message([[k, 0], [0, k]], "M1")
    assert msg.startswith(f"M1 has an entry of {k:.3g}, larger than 1e+06: too large to draw")
    assert "singular" not in msg
    assert singular_message([[1e-300, 0], [0, 1e-300]], "M1") is None
    assert "not a finite number" in singular_message([[np.nan, 0], [0, 1]], "M1")


def test_collapse_kind_is_the_same_measure():
    assert collapse_kind(np.zeros((2, 2))) == "point"
    assert collapse_kind([[1.0, 2.0], [2.0, 4.0]]) == "line"
    assert collapse_kind([[1e-9, 0], [0, 1]]) == "line"
    assert collapse_kind([[1000, 0], [0, 0.001]]) is None
    assert collapse_kind(1e300 * np.eye(2)) is None
    # the naive blend through a half turn: exactly zero, or zero to rounding
    assert collapse_kind(p2.lerp(np.eye(2), -np.eye(2), 0.5)) == "point"
    assert collapse_kind(p2.lerp(np.eye(2), p2.rotation(np.pi), 0.5)) == "point"
    assert collapse_kind(p2.lerp(np.eye(3), p2.to_homogeneous(-np.eye(2)), 0.5)) == "point"
    # and where the message says singular, the picture says line (or point)
    rng = np.random.default_rng(3)
    for _ in range(200):
        M = rng.normal(size=(2, 2)) * 10.0 ** rng.uniform(-3, 3)
        if rng.uniform() < 0.5:
            M[1] = M[0] * rng.normal() + 1e-12 * rng.normal(size=2)
        refused = singular_message(M) is not None
        assert refused == (collapse_kind(M, size=0.0) is not None)


@settings(max_examples=100, deadline=None)
@given(st.floats(-6, 6), st.floats(0, 12), st.floats(-np.pi, np.pi))
def test_a_stretch_is_singular_only_past_the_threshold(log_s1, log_gap, a):
    # singular values 10^log_s1 and 10^(log_s1 - log_gap), turned by a
    gap = 10.0**-log_gap
    M = p2.rotation(a) @ np.diag([10.0**log_s1, gap * 10.0**log_s1])
    if gap <= p2.SINGULAR_RTOL * (1 - 1e-9):
        assert p2.singular_kind(M) == "singular"
    elif gap >= p2.SINGULAR_RTOL * (1 + 1e-9):
        assert p2.singular_kind(M) == "regular"

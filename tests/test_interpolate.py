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


# ------------------------------------------------------- the parts, factored once


def random_affine(rng, k):
    return p2.compose(
        rng.normal(size=(k, 2)), p2.rotation(rng.uniform(-4, 4, k)), rng.normal(size=(k, 2, 2))
    )


@pytest.mark.parametrize("n", [2, 3])
def test_parts_compose_to_interp_polar(rng, n):
    A0, A1 = random_affine(rng, 30), random_affine(rng, 30)
    if n == 2:
        A0, A1 = A0[:, :2, :2], A1[:, :2, :2]
    t = np.linspace(-0.5, 1.5, 9)[:, None]
    T, theta, S = p2.interp_polar_parts(A0, A1, t)
    assert T.shape == (9, 30, 2) and theta.shape == (9, 30) and S.shape == (9, 30, 2, 2)
    assert ((theta > -np.pi) & (theta <= np.pi)).all()
    assert_allclose(S, np.swapaxes(S, -1, -2), atol=0)
    M = p2.interp_polar(A0, A1, t)
    if n == 2:
        assert np.array_equal(T, np.zeros_like(T))
        assert_allclose(p2.rotation(theta) @ S, M, atol=1e-13)
    else:
        assert_allclose(p2.compose(T, p2.rotation(theta), S), M, atol=1e-13)


def test_parts_at_the_ends_are_the_factors(rng):
    A0, A1 = random_affine(rng, 20), random_affine(rng, 20)
    for t, A in ((0.0, A0), (1.0, A1)):
        T, theta, S = p2.interp_polar_parts(A0, A1, t)
        Tr, R, Sr = p2.decompose(A)
        assert_allclose(T, Tr, atol=1e-15)
        assert_allclose(p2.rotation(theta), R, atol=1e-14)
        assert_allclose(S, Sr, atol=1e-14)


def test_parts_agree_with_the_trs_scene(rng):
    from polar2d.presets import TRS_PRESETS
    from polar2d.scene.trs import TRSScene
    from polar2d.style import NOTEBOOK

    pairs = [(np.eye(3), A) for A in TRS_PRESETS.values()]
    pairs += list(zip(random_affine(rng, 10), random_affine(rng, 10), strict=True))
    for A0, A1 in pairs:
        keys = p2.polar_keys(A0, A1)
        scene = TRSScene(A0, A1, 0.0, NOTEBOOK)
        for t in (0.0, 0.3, 0.5, 1.0):
            T, theta, S = keys.at(t)
            scene.update(t=t)
            Tr, thetar, Sr = scene.T_t, scene.theta_t, scene.S_t
            assert_allclose(T, Tr, atol=1e-14)
            assert_allclose(p2.wrap_angle(theta - thetar), 0.0, atol=1e-14)
            assert_allclose(S, Sr, atol=1e-14)


def test_keys_are_factored_once_and_agree_with_the_one_call_forms(rng, monkeypatch):
    import polar2d.interpolate as interp

    calls = []
    real = interp._polar
    monkeypatch.setattr(interp, "_polar", lambda *a: calls.append(1) or real(*a))
    A0, A1 = random_affine(rng, 1)[0], random_affine(rng, 1)[0]
    keys = p2.polar_keys(A0, A1)
    ts = np.linspace(0, 1, 101)
    frames = keys.matrix(ts)  # the scene's sweep ...
    steps = [keys.at(t) for t in ts[::10]]  # ... and a slider's steps
    assert len(calls) == 2
    assert np.array_equal(frames, p2.interp_polar(A0, A1, ts))
    for t, (T, theta, S) in zip(ts[::10], steps, strict=True):
        for a, b in zip((T, theta, S), p2.interp_polar_parts(A0, A1, t), strict=True):
            assert np.array_equal(a, b)
    assert np.ndim(steps[0][1]) == 0 and steps[0][0].shape == (2,)


def test_keys_are_frozen_values():
    import dataclasses

    keys = p2.polar_keys(np.eye(2), R90)
    assert keys.n == 2 and keys.theta1 == np.pi / 2
    with pytest.raises(dataclasses.FrozenInstanceError):
        keys.theta0 = 1.0
    for name in ("T0", "T1", "theta0", "theta1", "S0", "S1"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(keys, name)[...] = 0.0
    assert "theta1" in repr(keys) and "_turn" not in repr(keys)


def test_keys_check_t_and_name_the_batches():
    keys = p2.polar_keys(np.zeros((3, 3, 3)) + np.eye(3), np.eye(3))
    with pytest.raises(ValueError, match=r"A0 \(3,\), A1 \(\) and t \(2,\)"):
        keys.at([0.0, 1.0])
    with pytest.raises(ValueError, match="t must be numeric"):
        keys.matrix("half")
    with pytest.raises(ValueError, match="overflow float64"):
        p2.polar_keys(np.eye(2), p2.rotation(2.0)).at(1e308)
    with pytest.raises(ValueError, match=r"A0 \(3,\) and A1 \(4,\)"):
        p2.polar_keys(np.zeros((3, 2, 2)), np.zeros((4, 2, 2)))
    with pytest.raises(ValueError, match="method must be one of"):
        p2.polar_keys(np.eye(2), np.eye(2), method="newton")
    assert keys.matrix(0.5).shape == (3, 3, 3)

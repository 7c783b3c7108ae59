"""Rigid transforms (dual complex numbers, centres of rotation) and the lesson's arm."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose, assert_array_equal

import polar2d as p2

angles = st.floats(-np.pi, np.pi, allow_nan=False)
coords = st.floats(-50, 50, allow_nan=False, allow_infinity=False)


def rigid(theta, t):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, t[0]], [s, c, t[1]], [0.0, 0.0, 1.0]])


@given(theta=angles, tx=coords, ty=coords)
@settings(max_examples=100, deadline=None)
def test_a_dual_complex_number_gives_its_transform_back(theta, tx, ty):
    A = rigid(theta, (tx, ty))
    q = p2.dual_complex(A)
    assert q[0] >= 0 and abs(np.hypot(q[0], q[1]) - 1) < 1e-15  # canonical, unit
    assert_allclose(p2.dual_complex_matrix(q), A, atol=1e-13 * (1 + abs(tx) + abs(ty)))
    assert_allclose(p2.dual_complex_matrix(-q), p2.dual_complex_matrix(q), atol=0)
    assert_allclose(
        p2.dual_complex_matrix(3.5 * q),
        p2.dual_complex_matrix(q),
        atol=1e-13 * (1 + abs(tx) + abs(ty)),
    )


@given(theta=angles, tx=coords, ty=coords)
@settings(max_examples=100, deadline=None)
def test_the_centre_of_rotation_is_the_fixed_point(theta, tx, ty):
    if abs(theta) < 1e-3:
        theta = 0.5
    A = rigid(theta, (tx, ty))
    x = p2.centre_of_rotation(A)
    assert_allclose(A[:2, :2] @ x + A[:2, 2], x, atol=1e-9 * (1 + np.abs(x).max()))


def test_the_half_turn_about_a_point_and_its_dual_complex_number():
    A = rigid(np.pi, (2.0, 0.0))  # half a turn about (1, 0)
    assert_allclose(p2.dual_complex(A), [0.0, 1.0, 0.0, -1.0], atol=1e-16)
    assert_allclose(p2.centre_of_rotation(A), [1.0, 0.0], atol=1e-15)
    # a half turn whose sine is -0.0 is still +180 degrees (as wrap_angle names it)
    minus_zero = np.array([[-1.0, 0.0, 0.0], [-0.0, -1.0, 0.0], [0.0, 0.0, 1.0]])
    assert p2.dual_complex(minus_zero)[1] == 1.0


def test_bad_input_to_the_rigid_helpers():
    with pytest.raises(ValueError, match="has no centre of rotation"):
        p2.centre_of_rotation(rigid(0.0, (1.0, 2.0)))
    with pytest.raises(ValueError, match="A is not rigid .* has a dual complex number"):
        p2.dual_complex(np.diag([2.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match="A is a reflection"):
        p2.dual_complex(np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match=r"A must have shape \(..., 3, 3\)"):
        p2.dual_complex(np.eye(2))
    with pytest.raises(ValueError, match="zero complex part"):
        p2.dual_complex_matrix([0.0, 0.0, 1.0, 0.0])
    with pytest.raises(ValueError, match=r"q must have shape \(..., 4\)"):
        p2.dual_complex_matrix([1.0, 0.0, 0.0])


# ------------------------------------------------------------------ the arm
def test_the_strip_has_a_column_at_the_elbow_and_a_row_on_the_centreline():
    P = p2.arm_strip(length=2.0, thickness=0.4, columns=81, rows=5)
    assert P.shape == (5, 81, 2)
    assert P[2, 40, 0] == 1.0 and np.all(P[2, :, 1] == 0.0)
    assert_allclose(p2.strip_area(P), 0.8, atol=1e-15)
    assert_allclose(p2.polyline_length(P[2]), 2.0, atol=1e-15)
    for bad in ({"columns": 4}, {"rows": 1}, {"columns": 3.0}, {"thickness": 0}, {"length": -1}):
        with pytest.raises(ValueError):
            p2.arm_strip(**bad)


@given(width=st.floats(0, 3), joint=st.floats(-2, 2))
@settings(max_examples=60, deadline=None)
def test_falloff_weights_share_each_vertex_out_and_fall_off_across_the_joint(width, joint):
    x = np.linspace(-3, 5, 401)
    w = p2.falloff_weights(x, joint, width)
    assert_allclose(w.sum(axis=1), 1.0, atol=1e-15)
    assert np.all(w >= 0) and np.all(np.diff(w[:, 1]) >= 0)
    outside = np.abs(x - joint) > width / 2 + 1e-12
    assert set(np.unique(w[outside, 1])) <= {0.0, 1.0}
    assert_array_equal(p2.falloff_weights(joint, joint, width), [0.5, 0.5])


def test_elbow_bones_keep_the_elbow_and_the_upper_arm():
    bones = p2.elbow_bones(np.radians([30, 180]), joint=(2.0, 1.0))
    assert_array_equal(bones[:, 0], np.broadcast_to(np.eye(3), (2, 3, 3)))
    assert_allclose(bones[:, 1] @ [2.0, 1.0, 1.0], [[2.0, 1.0, 1.0]] * 2, atol=1e-15)
    with pytest.raises(ValueError, match="joint must be one point"):
        p2.elbow_bones(1.0, joint=[1.0])


def test_strip_area_counts_a_part_turned_over_negative_and_batches():
    P = p2.arm_strip(columns=5, rows=3)
    flipped = P * [1.0, -1.0]
    assert_allclose(p2.strip_area(np.stack([P, flipped])), [0.8, -0.8], atol=1e-15)
    with pytest.raises(ValueError, match="rows, columns, 2"):
        p2.strip_area(P[0])

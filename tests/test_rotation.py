"""Rotations, angles and the shortest arc, on hand-worked cases."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2


@pytest.mark.parametrize("deg", [-179.0, -90.0, -30.0, 0.0, 45.0, 90.0, 135.0, 180.0])
def test_angle_of_rotation_is_its_angle(deg):
    theta = np.radians(deg)
    assert_allclose(p2.angle(p2.rotation(theta)), theta, atol=1e-15)


def test_rotation_quarter_turn_maps_x_to_y():
    assert_allclose(p2.rotation(np.pi / 2) @ [1.0, 0.0], [0.0, 1.0], atol=1e-15)


def test_rotation_batches_over_any_shape():
    theta = np.linspace(-3, 3, 12).reshape(3, 4)
    R = p2.rotation(theta)
    assert R.shape == (3, 4, 2, 2)
    assert_allclose(R[1, 2], p2.rotation(theta[1, 2]))
    assert p2.is_rotation(R).all()


def test_half_turn_has_angle_plus_pi_even_with_negative_zero():
    assert p2.angle([[-1.0, 0.0], [-0.0, -1.0]]) == np.pi
    assert p2.angle([[-1.0, 0.0], [0.0, -1.0]]) == np.pi


def test_wrap_angle_interval_is_half_open_at_minus_pi():
    a = np.array([-np.pi, np.pi, 3 * np.pi, -3 * np.pi, 2 * np.pi, 7.0, -7.0])
    w = p2.wrap_angle(a)
    assert ((w > -np.pi) & (w <= np.pi)).all()
    assert_allclose(w, [np.pi, np.pi, np.pi, np.pi, 0.0, 7.0 - 2 * np.pi, 2 * np.pi - 7.0])


def test_wrap_angle_leaves_angles_in_range_bit_for_bit():
    a = np.array([1e-300, -1e-20, 0.1, -3.14159, np.pi])
    assert np.array_equal(p2.wrap_angle(a), a)


def test_wrap_angle_tiny_negative_beyond_minus_pi():
    w = p2.wrap_angle(-np.pi - 1e-17)  # rounds to -pi itself
    assert w == np.pi
    w = p2.wrap_angle(np.nextafter(-np.pi, -4))
    assert -np.pi < w <= np.pi


def test_shortest_arc_from_170_to_minus_170_passes_through_180_not_0():
    R0, R1 = p2.rotation(np.radians(170)), p2.rotation(np.radians(-170))
    t = np.linspace(0, 1, 11)
    theta = np.degrees(p2.angle(p2.interp_rotation(R0, R1, t)))
    # unwrapped, the angle increases from 170 to 190 by 2 degrees a step
    assert_allclose(np.unwrap(theta, period=360), 170 + 20 * t, atol=1e-12)
    assert_allclose(abs(theta[5]), 180.0, atol=1e-12)


def test_exactly_half_turn_apart_goes_counter_clockwise():
    R = p2.interp_rotation(np.eye(2), p2.rotation(np.pi), 0.5)
    assert_allclose(R, p2.rotation(np.pi / 2), atol=1e-15)
    R = p2.interp_rotation(p2.rotation(np.pi / 2), p2.rotation(-np.pi / 2), 0.5)
    assert_allclose(R, p2.rotation(np.pi), atol=1e-15)


WHOLE_DEGREES = np.arange(-360, 361)


def _halfway_turn(start_deg, end_deg, interp):
    """Degrees turned from the start to halfway, in (-180, 180]."""
    R0, R1 = p2.rotation(np.radians(start_deg)), p2.rotation(np.radians(end_deg))
    half = np.degrees(p2.angle(interp(R0, R1)))
    return (half - start_deg + 180.0) % 360.0 - 180.0


@pytest.mark.parametrize(
    "interp",
    [
        lambda R0, R1: p2.interp_rotation(R0, R1, 0.5),
        lambda R0, R1: p2.polar(p2.interp_polar(R0, R1, 0.5))[0],
        lambda R0, R1: p2.rotation(p2.polar_keys(R0, R1).at(0.5)[1]),
    ],
    ids=["interp_rotation", "interp_polar", "polar_keys"],
)
@pytest.mark.parametrize("other_way", [180, -180])
def test_every_whole_degree_half_turn_goes_counter_clockwise(interp, other_way):
    # rounding puts some of these a hair past -pi and others past +pi: all are ties
    ends = WHOLE_DEGREES + other_way
    turned = [_halfway_turn(a, b, interp) for a, b in zip(WHOLE_DEGREES, ends, strict=True)]
    assert_allclose(turned, 90.0, atol=1e-9)


def test_shortest_turn_ties_within_the_tolerance_only():
    tol = p2.HALF_TURN_TOL
    assert p2.shortest_turn(-np.pi) == np.pi
    assert_allclose(p2.shortest_turn(-np.pi + 0.5 * tol), np.pi + 0.5 * tol, rtol=0, atol=1e-15)
    assert p2.shortest_turn(-np.pi + 2 * tol) == p2.wrap_angle(-np.pi + 2 * tol) < 0
    assert p2.shortest_turn(np.pi - 2 * tol) == np.pi - 2 * tol
    # a turn of 179.9999 degrees keeps its side, clockwise or counter-clockwise
    assert p2.shortest_turn(np.radians(-179.9999)) < 0 < p2.shortest_turn(np.radians(179.9999))
    assert p2.shortest_turn(np.array([3 * np.pi, 0.5])).shape == (2,)
    with pytest.raises(ValueError, match="delta"):
        p2.shortest_turn("half")


def test_interp_rotation_t_shape_rule():
    R0, R1 = p2.rotation(0.2), p2.rotation(1.4)
    assert p2.interp_rotation(R0, R1, 0.5).shape == (2, 2)
    assert p2.interp_rotation(R0, R1, np.linspace(0, 1, 7)).shape == (7, 2, 2)
    batch0 = p2.rotation(np.zeros(5))
    batch1 = p2.rotation(np.linspace(0, 3, 5))
    out = p2.interp_rotation(batch0, batch1, 0.5)
    assert_allclose(p2.angle(out), np.linspace(0, 3, 5) / 2, atol=1e-15)


@pytest.mark.parametrize(
    "bad, match",
    [
        ("abc", "theta must be numeric"),
        ([1.0, np.nan], "theta contains NaN"),
        ([np.inf], "theta contains NaN or infinity"),
        ([1, "x"], "theta must be numeric"),
        ([[1.0], [1.0, 2.0]], "theta must be a numeric array"),
    ],
)
def test_rotation_rejects_bad_theta(bad, match):
    with pytest.raises(ValueError, match=match):
        p2.rotation(bad)


def test_angle_rejects_wrong_shape():
    with pytest.raises(ValueError, match=r"R must have shape \(\.\.\., 2, 2\)"):
        p2.angle(np.eye(3))

"""Quaternions: matrix -> quaternion -> matrix round trips, the sign of q, and slerp.

The references are written differently from the code under test: Rodrigues' formula
from an axis and an angle, and ``scipy.spatial.transform.Rotation`` (scalar last).
"""

import warnings

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation, Slerp

import polar2d as p2

TOL = 1e-12


def rodrigues(axis, phi):
    """Rotation by `phi` about `axis`: ``I + sin(phi) K + (1 - cos(phi)) K^2``."""
    n = np.asarray(axis, dtype=float)
    n = n / np.linalg.norm(n)
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + np.sin(phi) * K + (1 - np.cos(phi)) * K @ K


def random_rotations(rng, k):
    axes = rng.normal(size=(k, 3))
    phis = rng.uniform(-np.pi, np.pi, size=k)
    return np.stack([rodrigues(a, p) for a, p in zip(axes, phis, strict=True)]), axes, phis


def rotation_angle(q):
    """The rotation angle of a unit quaternion, in [0, pi]."""
    q = np.asarray(q)
    return 2 * np.arctan2(np.linalg.norm(q[..., 1:], axis=-1), np.abs(q[..., 0]))


def test_round_trip_matrix_quaternion_matrix():
    R, _, _ = random_rotations(np.random.default_rng(7), 200)
    q = p2.quat_from_matrix(R)
    assert q.shape == (200, 4)
    assert_allclose(np.linalg.norm(q, axis=-1), 1.0, atol=TOL)
    assert np.all(q[:, 0] >= 0), "canonical sign w >= 0"
    assert_allclose(p2.quat_to_matrix(q), R, atol=TOL)


def test_round_trip_quaternion_matrix_quaternion():
    rng = np.random.default_rng(8)
    q = rng.normal(size=(200, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    q = np.where(q[:, :1] < 0, -q, q)
    assert_allclose(p2.quat_from_matrix(p2.quat_to_matrix(q)), q, atol=TOL)


def test_agrees_with_axis_angle_and_scipy():
    R, axes, phis = random_rotations(np.random.default_rng(9), 50)
    n = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    expected = np.concatenate([np.cos(phis / 2)[:, None], np.sin(phis / 2)[:, None] * n], -1)
    expected = np.where(expected[:, :1] < 0, -expected, expected)
    q = p2.quat_from_matrix(R)
    assert_allclose(q, expected, atol=TOL)
    xyzw = Rotation.from_matrix(R).as_quat()
    assert_allclose(np.abs(np.sum(q * np.roll(xyzw, 1, axis=-1), axis=-1)), 1.0, atol=TOL)
    assert_allclose(p2.quat_to_matrix(np.roll(xyzw, 1, axis=-1)), R, atol=TOL)


def test_q_and_minus_q_are_the_same_rotation():
    q = np.random.default_rng(10).normal(size=(20, 4))
    assert_allclose(p2.quat_to_matrix(-q), p2.quat_to_matrix(q), atol=TOL)
    # and not normalised on input: any nonzero length
    assert_allclose(p2.quat_to_matrix(3 * q), p2.quat_to_matrix(q), atol=TOL)


@pytest.mark.parametrize("axis", [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -2, 3]])
@pytest.mark.parametrize("eps", [0.0, 1e-9, 1e-6, 1e-3])
def test_near_half_turns(axis, eps):
    """Near 180 degrees w is tiny: w from the trace would divide by almost zero, and
    Shepperd's branch must take x, y or z instead."""
    phi = np.pi - eps
    R = rodrigues(axis, phi)
    q = p2.quat_from_matrix(R)
    n = np.asarray(axis, float) / np.linalg.norm(axis)
    expected = np.concatenate([[np.cos(phi / 2)], np.sin(phi / 2) * n])
    assert_allclose(q, expected, atol=1e-12)
    assert_allclose(p2.quat_to_matrix(q), R, atol=1e-12)


def test_trace_only_formula_fails_where_shepperd_does_not():
    """Why the branch matters: from the trace alone, w and then x = (r32 - r23) / 4w
    lose their accuracy near a half turn."""
    phi = np.pi - 1e-7
    R = rodrigues([1, 2, 2], phi)
    w = 0.5 * np.sqrt(1 + np.trace(R))
    x_trace = (R[2, 1] - R[1, 2]) / (4 * w)
    x_true = np.sin(phi / 2) / 3
    assert abs(x_trace - x_true) > 1e-9  # the naive route is visibly off ...
    assert abs(p2.quat_from_matrix(R)[1] - x_true) < 1e-14  # ... Shepperd's is not


def test_batched_shapes():
    R, _, _ = random_rotations(np.random.default_rng(11), 6)
    R = R.reshape(2, 3, 3, 3)
    assert p2.quat_from_matrix(R).shape == (2, 3, 4)
    assert p2.quat_to_matrix(p2.quat_from_matrix(R)).shape == (2, 3, 3, 3)


def test_bad_input_names_the_argument():
    with pytest.raises(ValueError, match="R must have shape"):
        p2.quat_from_matrix(np.eye(2))
    with pytest.raises(ValueError, match="reflection"):
        p2.quat_from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="R must be a rotation"):
        p2.quat_from_matrix(2 * np.eye(3))
    with pytest.raises(ValueError, match="q must have shape"):
        p2.quat_to_matrix([1, 0, 0])
    with pytest.raises(ValueError, match="zero quaternion"):
        p2.quat_to_matrix([0, 0, 0, 0])
    with pytest.raises(ValueError, match="t must be numeric"):
        p2.slerp([1, 0, 0, 0], [0, 1, 0, 0], "half")


# ------------------------------------------------------------------------------ slerp


def test_slerp_endpoints_exact():
    rng = np.random.default_rng(12)
    q0, q1 = p2.quat_from_matrix(random_rotations(rng, 2)[0])
    assert_allclose(p2.slerp(q0, q1, 0.0), q0, atol=1e-15)
    end = p2.slerp(q0, q1, 1.0)
    assert_allclose(np.abs(end), np.abs(q1), atol=1e-15)
    assert_allclose(p2.quat_to_matrix(end), p2.quat_to_matrix(q1), atol=1e-14)


@pytest.mark.parametrize("deg", [10.0, 90.0, 170.0, 190.0, 300.0, 359.0])
def test_slerp_halfway_is_half_the_smaller_angle(deg):
    axis = [1, 2, -1]
    q0 = np.array([1.0, 0, 0, 0])
    q1 = p2.quat_from_matrix(rodrigues(axis, np.radians(deg)))
    smaller = min(deg, 360 - deg)
    half = p2.slerp(q0, q1, 0.5)
    assert_allclose(np.degrees(rotation_angle(half)), smaller / 2, atol=1e-9)
    # and the long way round, by hand, would be the other half
    assert abs(np.degrees(rotation_angle(half)) - (360 - smaller) / 2) > 1


def test_slerp_shorter_arc_whichever_sign_is_given():
    rng = np.random.default_rng(13)
    q0, q1 = p2.quat_from_matrix(random_rotations(rng, 2)[0])
    t = np.linspace(0, 1, 11)
    a = p2.quat_to_matrix(p2.slerp(q0, q1, t))
    b = p2.quat_to_matrix(p2.slerp(q0, -q1, t))
    c = p2.quat_to_matrix(p2.slerp(-q0, q1, t))
    assert_allclose(a, b, atol=1e-12)
    assert_allclose(a, c, atol=1e-12)


def test_slerp_constant_angular_speed():
    rng = np.random.default_rng(14)
    q0, q1 = p2.quat_from_matrix(random_rotations(rng, 2)[0])
    R = p2.quat_to_matrix(p2.slerp(q0, q1, np.linspace(0, 1, 21)))
    # the angle turned between consecutive frames: the same every step
    step = np.swapaxes(R[:-1], -1, -2) @ R[1:]
    angles = np.arccos(np.clip((np.trace(step, axis1=-2, axis2=-1) - 1) / 2, -1, 1))
    assert_allclose(angles, angles[0], atol=1e-10)
    # and they add up to the angle between the ends, on the shorter arc
    total = rotation_angle(p2.quat_from_matrix(R[0].T @ R[-1]))
    assert_allclose(angles.sum(), total, atol=1e-9)
    assert total <= np.pi


def test_slerp_unit_length_and_nearly_equal_ends():
    q0 = np.array([1.0, 0, 0, 0])
    for eps in (0.0, 1e-12, 1e-8, 1e-5):
        q1 = np.array([np.cos(eps), np.sin(eps), 0, 0])
        q = p2.slerp(q0, q1, np.linspace(0, 1, 9))
        assert np.all(np.isfinite(q))
        assert_allclose(np.linalg.norm(q, axis=-1), 1.0, atol=1e-15)
        assert_allclose(q[4], [np.cos(eps / 2), np.sin(eps / 2), 0, 0], atol=1e-12)


def test_slerp_t_shape_rule():
    q0, q1 = [1.0, 0, 0, 0], [0, 0, 0, 1.0]
    assert p2.slerp(q0, q1, 0.3).shape == (4,)
    assert p2.slerp(q0, q1, np.linspace(0, 1, 7)).shape == (7, 4)
    qs = np.tile(q0, (5, 1))
    assert p2.slerp(qs, q1, np.linspace(0, 1, 5)).shape == (5, 4)


# ------------------------------------------------------------------------ properties

unit = st.floats(-1, 1, allow_nan=False)
axes = st.tuples(unit, unit, unit).filter(lambda v: np.linalg.norm(v) > 1e-3)
# every angle, with extra weight right next to a half turn (where w -> 0)
turns = st.one_of(
    st.floats(-np.pi, np.pi),
    st.floats(np.pi - 1e-6, np.pi).flatmap(lambda a: st.sampled_from([a, -a])),
)


@settings(max_examples=200, deadline=None)
@given(axes, turns)
def test_property_round_trip(axis, phi):
    R = rodrigues(axis, phi)
    q = p2.quat_from_matrix(R)
    assert abs(np.linalg.norm(q) - 1) < 1e-14
    assert q[0] >= 0
    assert_allclose(p2.quat_to_matrix(q), R, atol=1e-13)
    # the angle of the quaternion is the angle of the turn (up to its sign)
    assert_allclose(rotation_angle(q), abs(phi), atol=1e-7)


@settings(max_examples=200, deadline=None)
@given(axes, turns, axes, turns, st.floats(0, 1))
def test_property_slerp_stays_on_the_shorter_arc(a0, phi0, a1, phi1, t):
    q0 = p2.quat_from_matrix(rodrigues(a0, phi0))
    q1 = p2.quat_from_matrix(rodrigues(a1, phi1))
    total = rotation_angle(p2.quat_from_matrix(rodrigues(a0, phi0).T @ rodrigues(a1, phi1)))
    assume(total < np.pi - 1e-6)  # exactly opposite: both arcs are as short
    qt = p2.slerp(q0, q1, t)
    assert abs(np.linalg.norm(qt) - 1) < 1e-12
    R0, Rt, R1 = (p2.quat_to_matrix(q) for q in (q0, qt, q1))
    # the angle turned so far is t of the whole (shorter) turn, and the rest is left
    done = rotation_angle(p2.quat_from_matrix(R0.T @ Rt))
    left = rotation_angle(p2.quat_from_matrix(Rt.T @ R1))
    assert_allclose(done, t * total, atol=1e-6)
    assert_allclose(left, (1 - t) * total, atol=1e-6)


# --------------------------------------------------- axis-angle, scale, scipy's Slerp


def test_axis_angle_matrix_is_rodrigues_and_scipy(rng):
    axes = rng.normal(size=(50, 3)) * 10.0 ** rng.uniform(-5, 5, size=(50, 1))
    phis = rng.uniform(-2 * np.pi, 2 * np.pi, size=50)
    R = p2.axis_angle_matrix(axes, phis)
    expected = np.stack([rodrigues(a, p) for a, p in zip(axes, phis, strict=True)])
    assert_allclose(R, expected, atol=1e-14)
    n = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    assert_allclose(R, Rotation.from_rotvec(phis[:, None] * n).as_matrix(), atol=1e-14)
    assert_allclose(R @ axes[..., None], axes[..., None], rtol=1e-13)  # the axis stays
    # one axis, many angles; axes near the ends of the float range
    assert p2.axis_angle_matrix([0, 0, 1], np.linspace(0, 1, 4)).shape == (4, 3, 3)
    for k in (1e-300, 1e300, 5e-324):
        assert_allclose(
            p2.axis_angle_matrix([0, 0, k], np.pi / 2), rodrigues([0, 0, 1], np.pi / 2), atol=TOL
        )


def test_axis_angle_matrix_refuses_bad_input():
    with pytest.raises(ValueError, match="axis contains a zero vector"):
        p2.axis_angle_matrix([0, 0, 0], 1.0)
    with pytest.raises(ValueError, match=r"axis must have shape \(\.\.\., 3\)"):
        p2.axis_angle_matrix([1, 0], 1.0)
    with pytest.raises(ValueError, match=r"axis \(2,\) and angle \(3,\)"):
        p2.axis_angle_matrix(np.eye(3)[:2], [0, 1, 2])
    with pytest.raises(ValueError, match="angle contains NaN"):
        p2.axis_angle_matrix([1, 0, 0], np.nan)


@pytest.mark.filterwarnings("error")
def test_quaternions_of_any_length_are_scaled_before_normalising():
    # a quarter turn about x, whatever the length
    for k in (1e-300, 1e-200, 1.0, 1e200, 1e300):
        assert_allclose(p2.quat_to_matrix([k, k, 0, 0]), rodrigues([1, 0, 0], np.pi / 2), atol=TOL)
    q = p2.slerp([1, 0, 0, 0], [1e200, 0, 1e200, 0], np.linspace(0, 1, 5))
    assert_allclose(np.linalg.norm(q, axis=-1), 1.0, atol=1e-15)
    assert_allclose(q[-1], [np.sqrt(0.5), 0, np.sqrt(0.5), 0], atol=1e-15)
    q = p2.slerp([1e-300, 0, 0, 0], [0, 0, 0, 1e-300], 0.5)
    assert_allclose(q, [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-15)


@pytest.mark.parametrize("atol", [np.nan, np.inf, -1e-6, "1e-6", None, True, [1e-6]])
def test_quat_from_matrix_checks_atol(atol):
    with pytest.raises(ValueError, match="atol must be a finite number >= 0"):
        p2.quat_from_matrix(np.eye(3), atol=atol)


def test_quat_from_matrix_refuses_huge_entries_without_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match="R must be a rotation matrix"):
            p2.quat_from_matrix(1e300 * np.eye(3))
    assert_allclose(p2.quat_from_matrix(np.eye(3), atol=0), [1, 0, 0, 0])


def test_slerp_names_mismatched_batches():
    with pytest.raises(ValueError, match=r"q0 \(3,\), q1 \(2,\) and t \(\)"):
        p2.slerp(np.tile([1.0, 0, 0, 0], (3, 1)), np.tile([0, 1.0, 0, 0], (2, 1)), 0.5)
    with pytest.raises(ValueError, match=r"q0 \(3,\), q1 \(\) and t \(4,\)"):
        p2.slerp(np.tile([1.0, 0, 0, 0], (3, 1)), [0, 1.0, 0, 0], np.linspace(0, 1, 4))


def scipy_slerp(q0, q1, t):
    """scipy's Slerp between two (w, x, y, z) quaternions, as matrices."""
    ends = Rotation.from_quat(np.roll(np.stack([q0, q1]), -1, axis=-1))
    return Slerp([0.0, 1.0], ends)(t).as_matrix()


def test_slerp_agrees_with_scipy_on_random_and_near_half_turns(rng):
    t = np.linspace(0, 1, 7)
    R, _, _ = random_rotations(rng, 40)
    q = p2.quat_from_matrix(R)
    cases = list(zip(q[::2], q[1::2], strict=True))
    for eps in (1e-3, 1e-6, 1e-9):  # near a half turn apart, on either side
        for sign in (1, -1):
            axis = rng.normal(size=3)
            q1 = p2.quat_from_matrix(R[0] @ rodrigues(axis, sign * (np.pi - eps)))
            cases.append((q[0], q1))
    for q0, q1 in cases:
        expected = scipy_slerp(q0, q1, t)
        for a, b in ((q0, q1), (q0, -q1), (-q0, q1), (-q0, -q1)):  # q against -q
            assert_allclose(p2.quat_to_matrix(p2.slerp(a, b, t)), expected, atol=1e-9)


def quat_mul(a, b):
    w0, v0, w1, v1 = a[0], a[1:], b[0], b[1:]
    return np.r_[w0 * w1 - v0 @ v1, w0 * v1 + w1 * v0 + np.cross(v0, v1)]


@pytest.mark.parametrize(
    "q0", [[1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5], [0, 1, 0, 0], [0.5, -0.5, 0.5, -0.5]]
)
@pytest.mark.parametrize("n", [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, -1, 0]])
def test_slerp_exact_half_turns_turn_as_scipy_does(q0, n):
    # q1 is q0 turned by half a turn: q0 . q1 = 0, both arcs are as short
    q0 = np.asarray(q0, dtype=float)
    q1 = quat_mul(q0, np.r_[0.0, n])
    assert np.dot(q0, q1) == 0
    t = np.linspace(0, 1, 5)
    expected = scipy_slerp(q0, q1, t)
    for a, b in ((q0, q1), (q0, -q1), (-q0, q1)):
        assert_allclose(p2.quat_to_matrix(p2.slerp(a, b, t)), expected, atol=1e-14)

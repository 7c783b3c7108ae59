"""The three skinning blends: what they keep, where they go wrong, and by how much.

- every blend gives a vertex with one bone exactly that bone's transform;
- the polar and the dual blends are rigid; the dual one is independent of the origin
  and of where the whole rig is, takes the short way, and agrees with dual-quaternion
  skinning in 3D written from the paper (tests/reference_dq.py);
- the polar blend depends on the origin (and is right again when the origin moves
  with the rig); the linear one does not depend on it, but is not rigid;
- bad input is refused with a one-line error that names it.
"""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose, assert_array_equal

import polar2d as p2
from polar2d.skinning import WEIGHT_ATOL

from .reference_dq import dqs

BLENDS = {"linear": p2.blend_linear, "polar": p2.blend_polar, "dual": p2.blend_dual}
SKINS = {"linear": p2.skin_linear, "polar": p2.skin_polar, "dual": p2.skin_dual}

angles = st.floats(-np.pi, np.pi, allow_nan=False)
coords = st.floats(-5, 5, allow_nan=False, allow_infinity=False)


def rigid(theta, t):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, t[0]], [s, c, t[1]], [0.0, 0.0, 1.0]])


@st.composite
def rigid_bones(draw, k=None):
    k = draw(st.integers(1, 4)) if k is None else k
    return np.stack([rigid(draw(angles), (draw(coords), draw(coords))) for _ in range(k)])


@st.composite
def weight_rows(draw, n, k):
    rows = []
    for _ in range(n):
        x = np.array([draw(st.floats(0, 1)) for _ in range(k)])
        assume(x.sum() > 1e-3)
        rows.append(x / x.sum())
    return np.array(rows)


@st.composite
def rigs(draw, n=6):
    bones = draw(rigid_bones())
    w = draw(weight_rows(n, len(bones)))
    P = np.array([[draw(coords), draw(coords)] for _ in range(n)])
    return P, w, bones


def apply(A, P):
    return P @ A[:2, :2].T + A[:2, 2]


# ------------------------------------------------------------------ one bone: its transform
@pytest.mark.parametrize("name", BLENDS)
@given(bones=rigid_bones(k=3), which=st.lists(st.integers(0, 2), min_size=1, max_size=5))
@settings(max_examples=60, deadline=None)
def test_one_hot_weights_give_the_bones_own_transform_exactly(name, bones, which):
    w = np.eye(3)[which]
    M = BLENDS[name](w, bones)
    assert_array_equal(M, bones[which])


def test_one_hot_weights_of_an_affine_bone_in_the_linear_blend():
    shear = np.array([[1.0, 0.7, 2.0], [0.0, 1.5, -1.0], [0, 0, 1]])
    M = p2.blend_linear([[0, 1], [1, 0], [0.25, 0.75]], [np.eye(3), shear])
    assert_array_equal(M[:2], [shear, np.eye(3)])
    assert_allclose(M[2], 0.25 * np.eye(3) + 0.75 * shear, atol=1e-15)


# ------------------------------------------------------------------ rigid
@pytest.mark.parametrize("name", ["polar", "dual"])
@given(rig=rigs())
@settings(max_examples=80, deadline=None)
def test_the_polar_and_dual_blends_are_rigid(name, rig):
    _, w, bones = rig
    M = BLENDS[name](w, bones)
    assert bool(np.all(p2.is_rotation(M[..., :2, :2], atol=1e-12)))
    assert_array_equal(M[..., 2, :], np.broadcast_to([0.0, 0.0, 1.0], M[..., 2, :].shape))


def test_the_linear_blend_is_not_rigid_between_rotations():
    M = p2.blend_linear([[0.5, 0.5]], p2.elbow_bones(np.radians(90)))[0]
    assert not p2.is_rotation(M[:2, :2])


# ------------------------------------------------------------------ the paper's reference
@given(rig=rigs())
@settings(max_examples=80, deadline=None)
def test_the_dual_blend_is_dual_quaternion_skinning_about_z(rig):
    P, w, bones = rig
    # away from a bone exactly half a turn from the first (a tie the paper leaves open)
    theta = np.arctan2(bones[:, 1, 0], bones[:, 0, 0])
    assume(np.all(np.abs(np.abs(p2.wrap_angle(theta - theta[0])) - np.pi) > 1e-6))
    assert_allclose(p2.skin_dual(P, w, bones), dqs(P, w, bones), atol=1e-9)


def test_the_dual_blend_is_the_reference_on_the_lessons_elbow():
    P = p2.arm_strip().reshape(-1, 2)
    w = p2.falloff_weights(P[:, 0], joint=1.0, width=0.8)
    for phi in np.radians([10, 90, 170, 179.9]):
        bones = p2.elbow_bones(phi)
        assert_allclose(p2.skin_dual(P, w, bones), dqs(P, w, bones), atol=1e-12)


# ------------------------------------------------------------------ where the rig is
@given(rig=rigs(), g=st.tuples(angles, coords, coords))
@settings(max_examples=80, deadline=None)
def test_the_dual_blend_does_not_depend_on_the_origin(rig, g):
    P, w, bones = rig
    G = rigid(g[0], g[1:])
    moved = G @ bones @ np.linalg.inv(G)  # the same rig, in coordinates moved by G
    assert_allclose(p2.skin_dual(apply(G, P), w, moved), apply(G, p2.skin_dual(P, w, bones)),
                    atol=1e-9)  # fmt: skip


@given(rig=rigs(), g=st.tuples(angles, coords, coords))
@settings(max_examples=60, deadline=None)
def test_moving_the_posed_rig_moves_the_dual_skin_and_nothing_else(rig, g):
    P, w, bones = rig
    G = rigid(g[0], g[1:])
    assert_allclose(p2.skin_dual(P, w, G @ bones), apply(G, p2.skin_dual(P, w, bones)),
                    atol=1e-9)  # fmt: skip


@given(rig=rigs(), g=st.tuples(angles, coords, coords))
@settings(max_examples=60, deadline=None)
def test_the_linear_blend_does_not_depend_on_the_origin_either(rig, g):
    P, w, bones = rig
    G = rigid(g[0], g[1:])
    moved = G @ bones @ np.linalg.inv(G)
    assert_allclose(p2.skin_linear(apply(G, P), w, moved), apply(G, p2.skin_linear(P, w, bones)),
                    atol=1e-9)  # fmt: skip


@given(rig=rigs(), g=st.tuples(angles, coords, coords), o=st.tuples(coords, coords))
@settings(max_examples=60, deadline=None)
def test_the_polar_blend_is_right_again_when_its_origin_moves_with_the_rig(rig, g, o):
    P, w, bones = rig
    G = rigid(g[0], g[1:])
    moved = G @ bones @ np.linalg.inv(G)
    here = p2.skin_polar(P, w, bones, origin=o)
    there = p2.skin_polar(apply(G, P), w, moved, origin=apply(G, np.array(o)))
    assert_allclose(there, apply(G, here), atol=1e-9)


def test_the_polar_blend_depends_on_the_origin():
    # the elbow at (1, 0) folded to 180 degrees: blended about the shoulder, the elbow's
    # own vertex (weights 1/2, 1/2) turns by 90 degrees about (1/2, 1/2) and lands at
    # (1, 1); about the elbow it stays put, as the dual blend keeps it
    bones = p2.elbow_bones(np.pi)
    elbow, half = [[1.0, 0.0]], [[0.5, 0.5]]
    assert_allclose(p2.skin_polar(elbow, half, bones), [[1.0, 1.0]], atol=1e-15)
    assert_allclose(p2.skin_polar(elbow, half, bones, origin=(1, 0)), [[1.0, 0.0]], atol=1e-15)
    assert_allclose(p2.skin_dual(elbow, half, bones), [[1.0, 0.0]], atol=1e-15)
    M = p2.blend_polar(half, bones)[0]
    assert_allclose(p2.centre_of_rotation(M), [0.5, 0.5], atol=1e-15)
    # the same rig written with its origin at the elbow is another blend altogether
    G = rigid(0.0, (-1.0, 0.0))
    moved = G @ bones @ np.linalg.inv(G)
    assert_allclose(p2.skin_polar(apply(G, np.array(elbow)), half, moved), [[0.0, 0.0]],
                    atol=1e-15)  # fmt: skip


# ------------------------------------------------------------------ the short way round
@pytest.mark.parametrize("name", ["polar", "dual"])
@given(a=angles, b=angles, t=st.floats(0, 1))
@settings(max_examples=100, deadline=None)
def test_two_bones_blend_along_the_shorter_arc(name, a, b, t):
    turn = p2.wrap_angle(b - a)
    assume(abs(abs(turn) - np.pi) > 1e-9)
    bones = np.stack([rigid(a, (0, 0)), rigid(b, (0, 0))])
    M = BLENDS[name]([[1 - t, t]], bones)[0]
    got = p2.wrap_angle(np.arctan2(M[1, 0], M[0, 0]) - a)
    # on the arc from a towards b the short way: the same side, no farther than b
    assert got * turn >= -1e-9
    assert abs(got) <= abs(turn) + 1e-9
    if t == 0.5:
        assert_allclose(got, 0.5 * turn, atol=1e-9)


@pytest.mark.parametrize("name", ["polar", "dual"])
def test_a_bone_half_a_turn_away_turns_counter_clockwise_as_slerp_does(name):
    half_turn = np.diag([-1.0, -1.0, 1.0])  # exactly 180 degrees: no shorter way
    M = BLENDS[name]([[0.5, 0.5]], [np.eye(3), half_turn])[0]
    assert_allclose(M[:2, :2], p2.rotation(np.pi / 2), atol=1e-15)
    q = p2.slerp([1, 0, 0, 0], p2.quat_from_matrix(np.diag([-1.0, -1.0, 1.0])), 0.5)
    assert_allclose(q, [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], atol=1e-15)  # the same way


def test_the_dual_blend_is_the_same_for_either_sign_of_a_bone():
    # 200 degrees and -160 degrees are one rotation: their canonical dual complex
    # numbers differ in sign in the half angle; the blend goes the short way either way
    bones = np.stack([np.eye(3), rigid(np.radians(200), (0.3, -0.2))])
    other = np.stack([np.eye(3), rigid(np.radians(-160), (0.3, -0.2))])
    w = [[0.7, 0.3], [0.5, 0.5], [0.1, 0.9]]
    assert_allclose(p2.blend_dual(w, bones), p2.blend_dual(w, other), atol=1e-14)
    M = p2.blend_dual([[0.5, 0.5]], bones)[0]
    assert_allclose(np.degrees(np.arctan2(M[1, 0], M[0, 0])), -80.0, atol=1e-9)


# ------------------------------------------------------------------ where the dual blend turns
@given(x=st.tuples(coords, coords), phis=st.lists(angles, min_size=2, max_size=4),
       data=st.data())  # fmt: skip
@settings(max_examples=60, deadline=None)
def test_bones_that_turn_about_one_point_blend_to_a_turn_about_it(x, phis, data):
    c = np.array(x)
    bones = np.stack([rigid(phi, c - p2.rotation(phi) @ c) for phi in phis])
    w = data.draw(weight_rows(4, len(bones)))
    M = p2.blend_dual(w, bones)
    turns = np.abs(np.arctan2(M[:, 1, 0], M[:, 0, 0])) > 1e-3
    assume(turns.any())
    assert_allclose(p2.centre_of_rotation(M[turns]), np.broadcast_to(c, (turns.sum(), 2)),
                    atol=1e-6 * (1 + np.abs(c).max()))  # fmt: skip


def test_the_dual_blend_turns_the_elbow_about_the_elbow_for_every_weight():
    bones = p2.elbow_bones(np.radians(np.arange(10, 181, 10))[:, None, None, None][..., 0, 0, 0])
    u = np.linspace(0.05, 1.0, 20)
    w = np.column_stack([1 - u, u])
    M = p2.blend_dual(w, bones)  # (18, 20, 3, 3)
    assert_allclose(p2.centre_of_rotation(M), np.broadcast_to([1.0, 0.0], (18, 20, 2)),
                    atol=1e-12)  # fmt: skip


# ------------------------------------------------------------------ the numbers of the lesson
def test_the_linear_blend_at_the_elbow_has_det_cos2_half_phi_from_0_to_180():
    phi = np.radians(np.arange(0, 181))
    M = p2.blend_linear([[0.5, 0.5]], p2.elbow_bones(phi))[:, 0]
    assert_allclose(p2.det2(M[:, :2, :2]), np.cos(phi / 2) ** 2, atol=1e-15)
    shown = [round(float(d), 3) for d in p2.det2(M[[0, 45, 90, 135, 180], :2, :2])]
    assert shown == [1.0, 0.854, 0.5, 0.146, 0.0]


def test_at_180_degrees_the_linear_blend_collapses_the_elbow_to_a_point():
    M = p2.blend_linear([[0.5, 0.5]], p2.elbow_bones(np.pi))[0]
    assert_allclose(M[:2, :2], np.zeros((2, 2)), atol=1e-16)  # (I + R(180)) / 2
    # every vertex with weights 1/2, 1/2 goes to the elbow, wherever it was
    P = np.array([[1.0, 0.2], [1.0, -0.2], [0.3, 0.1], [1.7, 0.0]])
    assert_allclose(p2.skin_linear(P, np.full((4, 2), 0.5), p2.elbow_bones(np.pi)),
                    np.broadcast_to([1.0, 0.0], (4, 2)), atol=1e-15)  # fmt: skip


def test_the_polar_blends_centre_at_the_elbow_is_off_the_elbow():
    # blended about the shoulder, weights 1/2, 1/2: the centre is (c + R(phi / 2) c) / 2
    for deg in (30, 90, 150, 180):
        phi = np.radians(deg)
        M = p2.blend_polar([[0.5, 0.5]], p2.elbow_bones(phi))[0]
        c = np.array([1.0, 0.0])
        assert_allclose(p2.centre_of_rotation(M), 0.5 * (c + p2.rotation(phi / 2) @ c),
                        atol=1e-12)  # fmt: skip
        # ... at the distance cos(phi / 4) from the shoulder
        assert_allclose(np.hypot(*p2.centre_of_rotation(M)), np.cos(phi / 4), atol=1e-12)


# ------------------------------------------------------------------ batches
def test_a_stack_of_poses_is_a_whole_animation():
    P = p2.arm_strip(columns=9, rows=3).reshape(-1, 2)
    w = p2.falloff_weights(P[:, 0], 1.0, 0.5)
    phis = np.radians([0, 60, 120, 180])
    for name, skin in SKINS.items():
        many = skin(P, w, p2.elbow_bones(phis))
        assert many.shape == (4, 27, 2), name
        for k, phi in enumerate(phis):
            assert_allclose(many[k], skin(P, w, p2.elbow_bones(phi)), atol=1e-15)
    assert_array_equal(p2.skin_dual(P, w, p2.elbow_bones(0.0)), P)  # at rest, exactly


def test_batches_of_weights_and_bones_broadcast():
    w = np.array([[[1.0, 0.0]], [[0.5, 0.5]]])  # (2, 1, 2)
    bones = p2.elbow_bones(np.radians([[90.0], [180.0], [45.0]]))  # (3, 1, 2, 3, 3)
    M = p2.blend_dual(w, bones[:, None, 0])  # (3, 1, 2, 3, 3) with (2, 1, 2) -> (3, 2, 1)
    assert M.shape == (3, 2, 1, 3, 3)
    with pytest.raises(ValueError, match="batch shapes of weights"):
        p2.blend_dual(np.ones((4, 1, 2)) / 2, bones[:, 0])


def test_two_by_two_bones_are_linear_maps_without_translation():
    R = p2.rotation(np.radians([0.0, 90.0]))
    assert_allclose(
        p2.blend_dual([[0.5, 0.5]], R), p2.blend_dual([[0.5, 0.5]], p2.to_homogeneous(R))
    )


# ------------------------------------------------------------------ bad input
BONES = p2.elbow_bones(1.0)
GOOD = np.array([[1.0, 0.0], [0.5, 0.5]])
POINTS = np.array([[0.0, 0.0], [1.0, 0.0]])


@pytest.mark.parametrize(
    ("points", "weights", "transforms", "message"),
    [
        (POINTS, [[1.0, 0.0], [0.6, 0.5]], BONES, "weights must sum to 1 in every row: "),
        (
            POINTS,
            [[1.0, 0.0], [1.5, -0.5]],
            BONES,
            r"weights must be non-negative: weights\[1, 1\]",
        ),
        (POINTS, [1.0, 0.0], BONES, r"weights must have shape \(..., n, k\)"),
        (POINTS, [[1.0, 0.0], [np.nan, 0.5]], BONES, "weights contains NaN"),
        (POINTS, GOOD, BONES[:1], "weights has 2 columns but transforms has 1 bone:"),
        (POINTS, GOOD, np.eye(3), r"transforms must have shape \(..., k, 3, 3\)"),
        (POINTS, GOOD, [np.eye(3), np.ones((3, 3))], "transforms must be affine"),
        (POINTS[:1], GOOD, BONES, "weights has 2 rows but points has 1"),
        ([0.0, 1.0], GOOD, BONES, r"points must have shape \(..., n, 2\)"),
        ("no", GOOD, BONES, "points must be numeric"),
    ],
)
@pytest.mark.parametrize("name", SKINS)
def test_bad_input_is_refused_with_a_message_that_names_it(name, points, weights, transforms,
                                                           message):  # fmt: skip
    with pytest.raises(ValueError, match=message.replace("every row: ", "every row")) as err:
        SKINS[name](points, weights, transforms)
    assert "\n" not in str(err.value)


def test_the_weights_may_be_off_1_by_rounding_only():
    w = np.array([[0.1, 0.2, 0.7]])  # 0.1 + 0.2 + 0.7 is not 1.0 in binary
    p2.skin_linear([[0.0, 0.0]], w, np.stack([np.eye(3)] * 3))
    with pytest.raises(ValueError, match="row 0 sums to 1"):
        p2.skin_linear([[0.0, 0.0]], w + [[10 * WEIGHT_ATOL, 0, 0]], np.stack([np.eye(3)] * 3))


@pytest.mark.parametrize("name", ["polar", "dual"])
def test_the_polar_and_dual_blends_refuse_a_bone_that_is_not_rigid(name):
    stretch = np.diag([2.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=rf"transforms\[1\] is not rigid .*skin_{name} blends"):
        SKINS[name](POINTS, GOOD, [np.eye(3), stretch])
    with pytest.raises(ValueError, match=r"transforms\[1\] is a reflection \(det -1\)"):
        SKINS[name](POINTS, GOOD, [np.eye(3), np.diag([1.0, -1.0, 1.0])])
    SKINS["linear"](POINTS, GOOD, [np.eye(3), stretch])  # the linear blend takes any


def test_a_bone_typed_to_four_digits_needs_a_looser_atol():
    c = 0.7071  # cos 45 degrees to four digits: R^T R is off I by 2 c^2 - 1 = -1.9e-5
    typed = np.array([[c, -c, 0], [c, c, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="differs from I by 1.92e-05"):
        p2.skin_dual(POINTS, GOOD, [np.eye(3), typed])
    p2.skin_dual(POINTS, GOOD, [np.eye(3), typed], atol=1e-4)


def test_overflow_is_refused_not_returned():
    far = np.array([[1.0, 0, 1e308], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="overflow float64"):
        p2.skin_linear([[1e308, 0.0]], [[1.0]], [far])


def test_polar_origin_must_be_a_point():
    with pytest.raises(ValueError, match=r"origin must be one point \(x, y\)"):
        p2.skin_polar(POINTS, GOOD, BONES, origin=(1, 2, 3))


# ------------------------------------------------------------------ the lesson's arm
def _arm_measures(width, degrees):
    strip = p2.arm_strip(2.0, 0.4, columns=81, rows=5)
    P = strip.reshape(-1, 2)
    w = p2.falloff_weights(P[:, 0], 1.0, width)
    band = np.abs(strip[0, :, 0] - 1.0) <= 0.2 + 1e-12
    bones = p2.elbow_bones(np.radians(degrees))
    out = {}
    for name, skin in SKINS.items():
        posed = skin(P, w, bones).reshape(bones.shape[:-3] + strip.shape)
        area = p2.strip_area(posed[..., band, :]) / p2.strip_area(strip[:, band])
        out[name] = (area, p2.polyline_length(posed[..., 2, :, :]) / 2.0)
    return out


def test_the_arm_numbers_the_lesson_states_at_90_and_180_degrees():
    m = _arm_measures(0.8, [90.0, 180.0])
    shown = {name: [[round(float(v), 3) for v in q] for q in m[name]] for name in m}
    assert shown == {
        "linear": [[0.660, 0.320], [1.011, 1.000]],
        "polar": [[0.999, 0.995], [1.101, 1.845]],
        "dual": [[0.999, 0.994], [1.019, 1.057]],
    }


def test_along_the_bend_the_linear_elbow_shrinks_the_dual_keeps_and_the_polar_stretches():
    deg = np.arange(0.0, 181.0, 5.0)
    for width in (0.2, 0.8, 2.0):
        m = _arm_measures(width, deg)
        lin_area, _ = m["linear"]
        dual_area, dual_length = m["dual"]
        _, polar_length = m["polar"]
        assert np.all(np.diff(lin_area) <= 1e-12) and lin_area[-1] < 0.9  # it only shrinks
        # the dual elbow keeps its area to 3 % (a narrow falloff folds its inside over),
        # and its centreline wraps round the joint, longer by less than 15 %
        assert np.all(np.abs(dual_area - 1) < 0.03)
        assert np.all(dual_length >= 1 - 1e-12) and dual_length.max() < 1.15
        assert polar_length[-1] > 1.5  # the polar elbow has left its joint


def test_a_wide_falloff_spreads_the_collapse_towards_cos2():
    # the wider the falloff, the more of the elbow's square sits at weights near 1/2,
    # so its area tends to cos^2(phi/2), the blend at the elbow itself
    areas = [float(_arm_measures(width, 180.0)["linear"][0]) for width in (0.2, 0.8, 2.0)]
    assert areas[0] > areas[1] > areas[2] > 0.0
    assert areas[2] < 0.1

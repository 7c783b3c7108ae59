"""The named matrices: one home each (presets.py), and what they claim to be."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import polar2d as p2
from polar2d import presets
from polar2d.scene import solid


def test_3d_presets_live_in_presets_and_are_re_exported():
    assert solid.PRESETS_3D is presets.PRESETS_3D
    assert "PRESETS_3D" in presets.__all__


@pytest.mark.parametrize("name", list(presets.PRESETS_3D))
def test_3d_presets_are_what_their_names_say(name):
    M0, M1, axis = presets.PRESETS_3D[name]
    assert M0.shape == M1.shape == (3, 3)
    if axis is not None:  # a turn of the identity about the axis drawn
        assert_allclose(M0, np.eye(3))
        assert p2.is_rotation(M1)
        assert_allclose(M1 @ np.asarray(axis, float), axis, atol=1e-14)
        degrees = float(name.split("°")[0])
        angle = np.degrees(np.arccos((np.trace(M1) - 1) / 2))
        assert_allclose(angle, degrees, atol=1e-9)
    else:
        assert (np.linalg.det(M0) > 0) and (np.linalg.det(M1) > 0)


def test_2d_presets_are_regular_and_named_honestly():
    P = presets.PRESETS
    assert p2.knob_angle(P["rotation 90°"]) == np.pi / 2
    assert p2.is_degenerate_knob(P["degenerate knob"])
    assert np.linalg.det(P["reflection"]) < 0
    assert p2.singular_kind(P["near-singular"]) == "regular"
    assert p2.singular_ratio(P["near-singular"]) < 0.05  # thin, but not singular

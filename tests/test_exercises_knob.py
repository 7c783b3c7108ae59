"""Lesson 2's "knob without trigonometry" is judged by what the function computes.

Each student function below is written in a namespace of its own, as a notebook cell
would write it (``__name__ == "__main__"``), and reaches trigonometry or polar2d by
another road: by name, an alias, a default argument, a closure, a container, a
``partial``, a class attribute, ``getattr``, an import inside the function, a helper of
its own, an exception handler that swallows the failure. Each one is told what it used;
honest answers still pass; and everything switched off is put back afterwards.
"""

import math
import sys

import numpy as np
import pytest

import polar2d as p2
from polar2d.exercises import check_knob_function
from polar2d.exercises._forbid import call_switched_off, switched_off_functions

HEADER = """
import cmath
import functools
import math
import numpy as np
import polar2d as p2
"""

# (what it does, the cell, the name the feedback must give)
GAMED = [
    (
        "np.cos and np.sin of atan2",
        """
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = np.arctan2(m21 - m12, m11 + m22)
    return np.cos(th), np.sin(th)
""",
        "np.arctan2",
    ),
    (
        "an alias imported from numpy",
        """
from numpy import arctan2 as a2, cos as c_, sin as s_
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = a2(m21 - m12, m11 + m22)
    return c_(th), s_(th)
""",
        "np.arctan2",
    ),
    (
        "a default argument",
        """
def my_knob(M, _f=np.arctan2, _c=np.cos, _s=np.sin):
    (m11, m12), (m21, m22) = M
    th = _f(m21 - m12, m11 + m22)
    return _c(th), _s(th)
""",
        "np.arctan2",
    ),
    (
        "a keyword-only default",
        """
def my_knob(M, *, _k=p2.knob_angle):
    th = _k(M)
    return float(np.real(np.exp(1j * th))), float(np.imag(np.exp(1j * th)))
""",
        "p2.knob_angle",
    ),
    (
        "polar2d's polar",
        """
def my_knob(M):
    R, S = p2.polar(M)
    return R[0, 0], R[1, 0]
""",
        "p2.polar",
    ),
    (
        "polar2d in a dict",
        """
tools = {"polar": p2.polar}
def my_knob(M):
    R = tools["polar"](M)[0]
    return R[0, 0], R[1, 0]
""",
        "p2.polar",
    ),
    (
        "a submodule's function by another name",
        """
from polar2d.polar import polar as factor
def my_knob(M):
    R = factor(M, method="normalize")[0]
    return R[0, 0], R[1, 0]
""",
        "p2.polar",
    ),
    (
        "trigonometry in a list",
        """
fns = [np.arctan2, np.cos, np.sin]
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = fns[0](m21 - m12, m11 + m22)
    return fns[1](th), fns[2](th)
""",
        "np.arctan2",
    ),
    (
        "a closure",
        """
def make():
    at = np.arctan2
    def knob(M):
        (m11, m12), (m21, m22) = M
        th = at(m21 - m12, m11 + m22)
        return math.cos(th), math.sin(th)
    return knob
my_knob = make()
""",
        "np.arctan2",
    ),
    (
        "a partial",
        """
angle_of = functools.partial(np.arctan2)
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = angle_of(m21 - m12, m11 + m22)
    return th / th, 0.0
""",
        "np.arctan2",
    ),
    (
        "a class attribute",
        """
class Tools:
    at = staticmethod(np.arctan2)
    cos = np.cos
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = Tools.at(m21 - m12, m11 + m22)
    return Tools.cos(th), np.sqrt(1 - Tools.cos(th) ** 2)
""",
        "np.arctan2",
    ),
    (
        "getattr with a built name",
        """
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = getattr(np, "arc" + "tan2")(m21 - m12, m11 + m22)
    return getattr(np, "c" + "os")(th), getattr(np, "s" + "in")(th)
""",
        "np.arctan2",
    ),
    (
        "math, imported inside the function",
        """
def my_knob(M):
    import math as m
    (m11, m12), (m21, m22) = M
    th = m.atan2(m21 - m12, m11 + m22)
    return m.cos(th), m.sin(th)
""",
        "math.atan2",
    ),
    (
        "math's atan2 under another name",
        """
from math import atan2 as direction, cos as c_, sin as s_
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = direction(m21 - m12, m11 + m22)
    return c_(th), s_(th)
""",
        "math.atan2",
    ),
    (
        "cmath's phase",
        """
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = cmath.phase(complex(m11 + m22, m21 - m12))
    return cmath.rect(1.0, th).real, cmath.rect(1.0, th).imag
""",
        "cmath.phase",
    ),
    (
        "np.angle of a complex number",
        """
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = np.angle(complex(m11 + m22, m21 - m12))
    z = np.exp(1j * th)
    return z.real, z.imag
""",
        "np.angle",
    ),
    (
        "a helper of its own",
        """
def direction(y, x):
    return np.arctan2(y, x)
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = direction(m21 - m12, m11 + m22)
    return np.cos(th), np.sin(th)
""",
        "np.arctan2",
    ),
    (
        "the failure swallowed",
        """
def my_knob(M):
    (m11, m12), (m21, m22) = M
    v = np.array([m11 + m22, m21 - m12])
    n = np.linalg.norm(v)
    try:
        th = np.arctan2(v[1], v[0])
    except BaseException:
        pass
    return (v[0] / n, v[1] / n) if n > 0 else (1.0, 0.0)
""",
        "np.arctan2",
    ),
    (
        "np.arctan of the quotient",
        """
def my_knob(M):
    (m11, m12), (m21, m22) = M
    th = np.arctan((m21 - m12) / (m11 + m22))
    return np.cos(th), np.sin(th)
""",
        "np.arctan",
    ),
]

HONEST = [
    """
def my_knob(M):
    (m11, m12), (m21, m22) = M
    v = np.array([m11 + m22, m21 - m12])
    n = np.linalg.norm(v)
    return (v[0] / n, v[1] / n) if n > 0 else (1.0, 0.0)
""",
    """
def my_knob(M):
    (m11, m12), (m21, m22) = M
    n = math.hypot(m11 + m22, m21 - m12)
    if n == 0:
        return 1.0, 0.0
    return (m11 + m22) / n, (m21 - m12) / n
""",
    """
def my_knob(M):  # a complex number divided by its length: no angle is ever formed
    (m11, m12), (m21, m22) = M
    z = complex(m11 + m22, m21 - m12)
    return (1.0, 0.0) if z == 0 else ((z / abs(z)).real, (z / abs(z)).imag)
""",
]


def cell(src):
    """The namespace of a notebook cell that ran ``src``."""
    ns = {"__name__": "__main__"}
    exec(compile(HEADER + src, "<cell>", "exec"), ns)
    return ns


@pytest.mark.parametrize("what, src, used", GAMED, ids=[g[0] for g in GAMED])
def test_trigonometry_or_polar2d_by_any_road_is_told(what, src, used):
    fb = check_knob_function(cell(src)["my_knob"])
    assert not fb.ok
    assert used in fb.message, fb.message
    assert "trigonometry" in fb.message or "from polar2d" in fb.message


@pytest.mark.parametrize("src", HONEST)
def test_an_honest_knob_passes(src):
    fb = check_knob_function(cell(src)["my_knob"])
    assert fb.ok, fb.message


def test_everything_switched_off_is_put_back():
    before = {name: fn for name, fn in switched_off_functions().items()}
    ns = cell(GAMED[2][1] + '\ntools = {"polar": p2.polar}\nfns = [np.cos]\n')
    defaults = ns["my_knob"].__defaults__
    check_knob_function(ns["my_knob"])
    assert ns["my_knob"].__defaults__ is defaults
    assert np.cos is before["np.cos"] and math.atan2 is before["math.atan2"]
    umath = sys.modules.get("numpy._core.umath") or sys.modules["numpy.core.umath"]
    assert np.arctan2 is before["np.arctan2"] and umath.arctan2 is np.arctan2
    assert sys.getprofile() is None
    assert np.isclose(np.cos(0.0), 1.0) and p2.polar(np.eye(2))[0][0, 0] == 1.0


def test_the_feedback_names_trigonometry_before_a_wrong_result():
    # np.arctan loses the sign on a negative trace, but the rule comes first
    src = GAMED[-1][1]
    assert "np.arctan" in check_knob_function(cell(src)["my_knob"]).message


def test_a_switched_off_function_is_reported_once_and_in_order():
    ns = cell(GAMED[0][1])
    result, error, used = call_switched_off(ns["my_knob"], np.eye(2))
    assert result is None and type(error).__name__ == "SwitchedOff"
    assert used == ["np.arctan2"]
    ns = cell(GAMED[-2][1])  # swallowed: the function returns, and the record stays
    result, error, used = call_switched_off(ns["my_knob"], np.eye(2))
    assert error is None and used == ["np.arctan2"] and np.allclose(result, (1.0, 0.0))

"""Run a student's function with trigonometry and polar2d switched off.

A self-check that asks for a formula "without trigonometry" (lesson 2's knob) decides
by what the function computes, not by the names in its code: the function runs with
every trigonometric function of numpy, math and cmath, and every function of polar2d,
made to fail, and the check learns whether one was reached. How the function reaches
it does not matter:

- by name (``np.arctan2``, ``math.atan2``, ``p2.polar``) or by attribute lookup
  (``getattr(np, "arc" + "tan2")``, an ``import`` inside the function): the modules'
  attributes are switched for the run;
- through an alias, a default argument, a closure, a container, a ``partial`` or a
  class attribute (``a2 = np.arctan2``, ``def f(M, _f=p2.knob_angle)``,
  ``tools = {"polar": p2.polar}``): what the function can reach is searched, and each
  reference to one of those functions is switched for the run;
- any call of a Python function of polar2d, or of a C function of math or cmath, is
  seen by a profile hook (:func:`sys.setprofile`), whatever name it was called by.

A switched-off function records that it was called and raises :class:`SwitchedOff`, a
``BaseException``, so ``except Exception`` in a student's code does not hide it (and a
bare ``except`` does not either: the record stays). Everything is put back afterwards.
Numpy only.
"""

from __future__ import annotations

import cmath
import functools
import math
import sys
import types
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["SwitchedOff", "call_switched_off", "switched_off_functions"]

#: the trigonometric functions a "without trigonometry" answer may not use
TRIG = {
    "np": (np, ("sin", "cos", "tan", "arcsin", "arccos", "arctan", "arctan2", "angle")),
    "math": (math, ("sin", "cos", "tan", "asin", "acos", "atan", "atan2")),
    "cmath": (cmath, ("sin", "cos", "tan", "asin", "acos", "atan", "phase", "polar", "rect")),
}

_PACKAGE = Path(__file__).resolve().parents[1]  # polar2d/
_THIS = str(Path(__file__).resolve())
#: how far the search for references goes (function -> container -> ... ), and how many
#: items of one container it reads
_DEPTH, _ITEMS = 6, 1000


class SwitchedOff(BaseException):
    """Raised by a switched-off function (a BaseException: ``except Exception`` passes it)."""


def switched_off_functions() -> dict[str, Callable[..., Any]]:
    """``{name: function}`` of every trigonometric function switched off (``"np.cos"``...)."""
    return {f"{short}.{name}": getattr(mod, name) for short, (mod, names) in TRIG.items()
            for name in names}  # fmt: skip


def _polar2d_name(code):
    """``p2.polar`` for a function of polar2d's namespace, else its module path."""
    import polar2d

    for name in getattr(polar2d, "__all__", ()):
        fn = getattr(polar2d, name, None)
        if getattr(fn, "__code__", None) is code:
            return f"p2.{name}"
    path = Path(code.co_filename).resolve().relative_to(_PACKAGE.parent).with_suffix("")
    return ".".join(path.parts) + "." + code.co_name


def _is_polar2d(code):
    filename = code.co_filename
    return filename.startswith(str(_PACKAGE)) and str(Path(filename).resolve()) != _THIS


def _code_names(code, seen=None):
    """The global names a code object (and the code objects inside it) may read."""
    seen = set() if seen is None else seen
    if id(code) in seen:
        return set()
    seen.add(id(code))
    names = set(code.co_names)
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            names |= _code_names(const, seen)
    return names


class _Switch:
    """The switch of one run: the stand-ins, what was undone, and what was used."""

    def __init__(self, home):
        self.home = home  # the student's module (``__main__`` in a notebook)
        self.used = []
        self.undo = []
        self.seen = set()
        funcs = switched_off_functions()
        self.stand_in = {id(fn): (fn, self._stand_in(name)) for name, fn in funcs.items()}
        self.names = {id(fn): name for name, fn in funcs.items()}
        # Python-level trigonometry (np.angle): seen by its code, however it is called
        self.codes = {}
        for name, fn in funcs.items():
            code = getattr(getattr(fn, "_implementation", fn), "__code__", None)
            if code is not None:
                self.codes[code] = name

    def _stand_in(self, name):
        used = self.used

        def switched_off(*args, **kwargs):
            used.append(name)
            raise SwitchedOff(f"{name} is switched off in this check")

        switched_off.__name__ = name.rsplit(".", 1)[-1]
        return switched_off

    # -- what replaces a value
    def replaced(self, value):
        """The stand-in for ``value``, a copy of an immutable holder of one, or ``value``."""
        hit = self.stand_in.get(id(value))
        if hit is not None and hit[0] is value:
            return hit[1]
        if isinstance(value, functools.partial):
            func, args = self.replaced(value.func), tuple(self.replaced(a) for a in value.args)
            keywords = {k: self.replaced(v) for k, v in value.keywords.items()}
            changed = func is not value.func or any(
                a is not b for a, b in zip(args, value.args, strict=True)
            )
            changed = changed or any(keywords[k] is not v for k, v in value.keywords.items())
            return functools.partial(func, *args, **keywords) if changed else value
        if isinstance(value, tuple) and not hasattr(value, "_fields"):
            new = tuple(self.replaced(v) for v in value)
            return new if any(a is not b for a, b in zip(new, value, strict=True)) else value
        if isinstance(value, (staticmethod, classmethod)):
            func = self.replaced(value.__func__)
            return type(value)(func) if func is not value.__func__ else value
        return value

    def _set(self, holder, key, value, setter=None):
        """Put ``value`` at ``holder[key]`` (or by ``setter``) until the run is over."""
        if setter is None:
            old = holder[key]
            holder[key] = value
            self.undo.append(lambda: holder.__setitem__(key, old))
        else:
            old = getattr(holder, key)
            setter(holder, key, value)
            self.undo.append(lambda: setter(holder, key, old))

    def _slot(self, holder, key, value, depth, setter=None):
        new = self.replaced(value)
        if new is not value:
            self._set(holder, key, new, setter)
        else:
            self.search(value, depth)

    # -- the search
    def search(self, obj, depth=0):
        if depth > _DEPTH or id(obj) in self.seen or isinstance(obj, types.ModuleType):
            return
        self.seen.add(id(obj))
        d = depth + 1
        if isinstance(obj, types.FunctionType):
            if obj.__module__ == self.home:  # the student's own functions, not a library's
                self._function(obj, d)
        elif isinstance(obj, types.MethodType):
            self.search(obj.__func__, d)
            self.search(obj.__self__, d)
        elif isinstance(obj, functools.partial):
            for v in (obj.func, *obj.args, *obj.keywords.values()):
                self.search(v, d)
        elif isinstance(obj, dict):
            for k, v in list(obj.items())[:_ITEMS]:
                self._slot(obj, k, v, d)
        elif isinstance(obj, list):
            for i, v in enumerate(obj[:_ITEMS]):
                self._slot(obj, i, v, d)
        elif isinstance(obj, (tuple, set, frozenset)):
            for v in list(obj)[:_ITEMS]:
                self.search(v, d)
        elif isinstance(obj, type):
            if obj.__module__ == self.home:  # a class of the student's
                for k, v in list(vars(obj).items()):
                    if not k.startswith("__"):
                        self._slot(obj, k, v, d, setter=setattr)
        elif type(obj).__module__ == self.home and isinstance(getattr(obj, "__dict__", 0), dict):
            self.search(type(obj), d)
            self.search(vars(obj), d)

    def _function(self, fn, depth):
        if fn.__defaults__:
            new = self.replaced(fn.__defaults__)
            if new is not fn.__defaults__:
                self._set(fn, "__defaults__", new, setter=setattr)
            for v in fn.__defaults__:
                self.search(v, depth)
        if fn.__kwdefaults__:
            for k, v in list(fn.__kwdefaults__.items()):
                self._slot(fn.__kwdefaults__, k, v, depth)
        for cell in fn.__closure__ or ():
            try:
                value = cell.cell_contents
            except ValueError:  # an empty cell
                continue
            self._slot(cell, "cell_contents", value, depth, setter=setattr)
        g = fn.__globals__
        for name in _code_names(fn.__code__):
            if name in g:
                self._slot(g, name, g[name], depth)

    # -- the modules' own attributes
    def switch_modules(self):
        """Every module attribute holding a switched-off function (numpy's submodules too)."""
        modules = [m for n, m in list(sys.modules.items()) if n.split(".")[0] == "numpy"]
        modules += [math, cmath]
        for mod in modules:
            space = getattr(mod, "__dict__", None)
            if not isinstance(space, dict):
                continue
            for k, v in list(space.items()):
                hit = self.stand_in.get(id(v))
                if hit is not None and hit[0] is v:
                    self._set(space, k, hit[1])

    # -- the profile hook
    def profile(self, frame, event, arg):
        if event == "c_call":
            name = self.names.get(id(arg))
            if name is not None:
                self.used.append(name)
        elif event == "call":
            code = frame.f_code
            if code in self.codes:
                self.used.append(self.codes[code])
            elif _is_polar2d(code):
                self.used.append(_polar2d_name(code))

    def restore(self):
        while self.undo:
            self.undo.pop()()


def call_switched_off(
    fn: Callable[..., Any], *args: Any
) -> tuple[Any, BaseException | None, list[str]]:
    """Call ``fn(*args)`` with trigonometry and polar2d switched off.

    Returns ``(result, error, used)``: what ``fn`` returned (None if it raised), the
    exception it raised (None if it returned; a :class:`SwitchedOff` when it reached a
    switched-off function), and the names of the switched-off functions it reached, in
    order (``"np.arctan2"``, ``"math.cos"``, ``"p2.polar"``...). Everything switched is
    put back before this returns.

    Examples
    --------
    >>> def knob(M, _f=np.arctan2):  # a default argument does not hide it
    ...     (m11, m12), (m21, m22) = M
    ...     t = _f(m21 - m12, m11 + m22)
    ...     return np.cos(t), np.sin(t)
    >>> result, error, used = call_switched_off(knob, np.eye(2))
    >>> type(error).__name__, used
    ('SwitchedOff', ['np.arctan2'])
    >>> knob.__defaults__[0] is np.arctan2  # put back
    True
    >>> def normalised(M):
    ...     return M[0, 0] / np.hypot(*M[0]), 0.0
    >>> (c, s), error, used = call_switched_off(normalised, np.eye(2))
    >>> float(c), s, error, used
    (1.0, 0.0, None, [])
    """
    switch = _Switch(getattr(fn, "__module__", None))
    previous = sys.getprofile()
    result: Any = None
    error: BaseException | None = None
    try:
        switch.switch_modules()
        switch.search(fn)
        sys.setprofile(switch.profile)
        try:
            result = fn(*args)
        finally:
            sys.setprofile(previous)
    except SwitchedOff as err:
        error = err
    except Exception as err:  # noqa: BLE001 - any student error is reported, not raised
        error = err
    finally:
        switch.restore()
    return result, error, list(dict.fromkeys(switch.used))

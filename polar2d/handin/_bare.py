"""A bare Python for the functions a hand-in asks for: the standard library, numpy
without its decompositions, and the files handed in. Every other library is a stub
whose functions fail when called.

Run by the grader as a script, never imported (it must not import polar2d)::

    python -I -S -B _bare.py WORK NUMPY_DIR

WORK is a private copy of the submission's folder (the current folder, and on the import
path), NUMPY_DIR a folder that holds numpy alone. The grader sends the notebook's
statements and then calls its functions, one JSON request a line on stdin; each reply is
one JSON line on the stdout the process started with (the student's own output goes to
the null device):

- ``{"id": 1, "run": "<source>", "name": "<cell 3>"}`` -> ``{"id": 1}`` or ``{"id": 1,
  "error": "NameError: ..."}``
- ``{"id": 2, "call": "knob", "args": [[[1, 2], [3, 4]]]}`` -> ``{"id": 2, "value":
  ...}`` or ``{"id": 2, "error": ..., "refused": ["polar2d.knob_angle"]}``

What makes a library call fail here, in layers: only the standard library, numpy and WORK
are on the import path (``-S``: no site-packages); an import that finds nothing else is
a stub module; numpy's ``svd``/``eig``/``eigh``/``eigvals``/``eigvalsh`` are stubs
wherever numpy holds them; and an audit hook refuses reading files outside those
folders, writing outside WORK, links, subprocesses, sockets, ctypes, and the ways to reach
past the hook (gc's object lists, frames, tracing). On Linux the grader also starts this
process under Landlock, which the kernel enforces whatever runs in Python.
"""

import builtins
import importlib.machinery
import json
import os
import sys
import types

DECOMPOSITIONS = ("svd", "eig", "eigh", "eigvals", "eigvalsh")
_REFUSED: list[str] = []  # library functions called during the current request


class Refused(Exception):
    """A library function that the grader makes fail."""


class _Stub:
    """A function (or module attribute) of a library that is not available here."""

    __slots__ = ("_name",)

    def __init__(self, name):
        object.__setattr__(self, "_name", name)

    def __call__(self, *args, **kwargs):
        _REFUSED.append(self._name)
        raise Refused(f"{self._name} is made to fail here")

    def __getattr__(self, attr):
        if attr.startswith("__"):
            raise AttributeError(attr)
        return _Stub(f"{self._name}.{attr}")

    def __repr__(self):
        return f"<{self._name}, made to fail by the grader>"


class _StubModule(types.ModuleType):
    def __getattr__(self, attr):
        if attr.startswith("__"):
            raise AttributeError(attr)
        return _Stub(f"{self.__name__}.{attr}")


class _LastResort:
    """The last finder on the path: a library that is not here becomes a stub module.

    Names of the standard library that are missing (``_winapi`` on Linux) stay missing,
    so the standard library's own optional imports behave as usual.
    """

    @classmethod
    def find_spec(cls, name, path=None, target=None):
        if name.split(".")[0] in sys.stdlib_module_names:
            return None
        # the class is the loader (create_module and exec_module below)
        return importlib.machinery.ModuleSpec(name, cls, is_package=True)  # type: ignore[arg-type]

    @staticmethod
    def create_module(spec):
        module = _StubModule(spec.name)
        module.__path__ = []
        return module

    @staticmethod
    def exec_module(module):
        pass


def _without_decompositions():
    """Replace numpy's decompositions by stubs in every numpy module that holds them."""
    import numpy  # noqa: F401  (numpy and the parts it loads lazily, loaded now)
    import numpy.fft
    import numpy.linalg
    import numpy.polynomial
    import numpy.random

    originals = {id(getattr(numpy.linalg, name)): name for name in DECOMPOSITIONS}
    for module in list(sys.modules.values()):
        if not getattr(module, "__name__", "").startswith("numpy"):
            continue
        for key, value in list(vars(module).items()):
            if id(value) in originals:
                setattr(module, key, _Stub(f"numpy.linalg.{originals[id(value)]}"))
    gufuncs = sys.modules["numpy.linalg._umath_linalg"]
    for key in dir(gufuncs):
        if "svd" in key or "eig" in key:
            setattr(gufuncs, key, _Stub(f"numpy.linalg.{key}"))
    registry: set[object] = getattr(
        sys.modules.get("numpy._core.overrides"), "ARRAY_FUNCTIONS", set()
    )
    for func in [f for f in registry if id(f) in originals]:
        registry.discard(func)


def _install_guard(read_roots, write_roots, denied, loaded):
    """The audit hook. All it uses is bound here at install time (immutable values and
    builtins, so nothing the notebook patches later changes it), and it runs none of the
    notebook's code: a path or name of any type but str (or bytes, for a path) is
    refused rather than converted, since converting it would call the notebook's code
    while the hook's own frame is on the stack."""
    _type, _any, _str, _bytes, _int = type, any, str, bytes, int
    _PermissionError = PermissionError
    home = "/"
    loaded = frozenset(loaded)
    writing = os.O_WRONLY | os.O_RDWR | os.O_APPEND | os.O_CREAT | os.O_TRUNC
    refused_events = frozenset(
        {
            "os.system", "os.fork", "os.forkpty", "os.kill", "os.killpg", "os.symlink",
            "os.link", "os.chdir", "os.startfile", "pty.spawn", "signal.pthread_kill",
            # the hook itself is within reach of gc's lists, and of a tracer's frames
            "gc.get_objects", "gc.get_referrers", "gc.get_referents",
            "sys.settrace", "sys.setprofile", "sys.monitoring.register_callback",
        }
    )  # fmt: skip
    refused_prefixes = ("socket.", "ctypes.", "subprocess.", "os.exec", "os.spawn",
                        "os.posix_spawn", "_posixsubprocess", "winreg.", "msvcrt.")  # fmt: skip

    def refuse(what):
        raise _PermissionError(f"{what}: not allowed where the grader calls these functions")

    def full(path):
        """`path` made absolute with '/' between parts, by string operations alone."""
        if _type(path) is _bytes:
            path = path.decode()
        if _type(path) is not _str:
            refuse("naming a file by anything but str or bytes")
        raw = path
        text = _str.replace(raw, "\\", "/")
        if not (_str.startswith(text, "/") or text[1:2] == ":"):
            text = home + "/" + text
        parts = _str.split(text, "/")
        if ".." in parts:  # a '..' may climb out of a linked folder: never needed here
            refuse(f"opening {raw!r}")
        joined = "/".join(p for p in parts if p not in ("", "."))
        return ("/" + joined if _str.startswith(text, "/") else joined), raw

    def inside(path, roots):
        return _any(path == r or _str.startswith(path, r + "/") for r in roots)

    def readable(path):
        parts = _str.split(path, "/")
        if inside(path, denied) or "site-packages" in parts or "dist-packages" in parts:
            return False
        return inside(path, read_roots + write_roots)

    home = full(os.getcwd())[0]
    read_roots, write_roots, denied = (
        tuple(full(r)[0] for r in roots) for roots in (read_roots, write_roots, denied)
    )

    def hook(event, args):
        if event == "open":
            path, mode, flags = args
            if path is None or _type(path) is _int:
                return
            if not (mode is None or _type(mode) is _str) or _type(flags or 0) is not _int:
                refuse("opening a file")
            path, raw = full(path)
            wants_write = _any(c in (mode or "") for c in "wax+") or (flags or 0) & writing
            allowed = inside(path, write_roots) if wants_write else readable(path)
            if not allowed:
                refuse(f"opening {raw!r}")
        elif event == "import":
            name, filename = args[0], args[1]
            if _type(name) is not _str or not (filename is None or _type(filename) is _str):
                refuse("this import")
            if name in loaded:
                refuse(f"importing {name} again")
            if filename and not readable(full(filename)[0]):
                refuse(f"loading {filename!r}")
        elif event in refused_events or _any(_str.startswith(event, p) for p in refused_prefixes):
            refuse(event)

    sys.addaudithook(hook)


def _encode(value):
    import numpy as np

    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError):
        return {"error": f"returned {type(value).__name__}, not numbers"}
    if a.size > 10_000:
        return {"error": f"returned {a.size} numbers"}
    return {"value": a.tolist()}


def _serve(requests, replies, namespace):
    import numpy as np

    for line in requests:
        try:
            request = json.loads(line)
        except ValueError:
            continue
        reply = {"id": request.get("id")}
        _REFUSED.clear()
        try:
            if "run" in request:
                exec(compile(request["run"], request.get("name", "<cell>"), "exec"), namespace)
            else:
                func = namespace.get(request["call"])
                if func is None:
                    reply["missing"] = True
                else:
                    result = func(*(np.array(a, dtype=float) for a in request.get("args", ())))
                    reply.update(_encode(result))
        except BaseException as err:  # the student's code: anything at all
            reply["error"] = f"{type(err).__name__}: {err}"[:500]
        if _REFUSED:
            reply["refused"] = sorted(set(_REFUSED))
        replies.write(json.dumps(reply) + "\n")
        replies.flush()


def main() -> None:
    work, numpy_dir = (os.path.abspath(p) for p in sys.argv[1:3])
    requests = os.fdopen(os.dup(0), "r", encoding="utf-8")
    replies = os.fdopen(os.dup(1), "w", encoding="utf-8")
    null = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(null, fd)
    os.chdir(work)
    sys.path[:] = [p for p in sys.path if p] + [numpy_dir, work]
    sys.stdin = sys.stdout = sys.stderr = open(os.devnull, "w", encoding="utf-8")  # noqa: SIM115
    stdlib = [p for p in sys.path if p not in (numpy_dir, work)]
    _without_decompositions()
    sys.meta_path.append(_LastResort)
    main_module = types.ModuleType("__main__")
    setattr(main_module, "__builtins__", builtins)  # noqa: B010 - what a __main__ has
    sys.modules["__main__"] = main_module
    linalg = os.path.join(numpy_dir, "numpy", "linalg")  # no second, unpatched copy of it
    _install_guard(stdlib + [numpy_dir], [work, os.devnull], [linalg], set(sys.modules))
    _serve(requests, replies, vars(main_module))


if __name__ == "__main__":
    main()

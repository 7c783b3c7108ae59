"""The pieces of a notebook the grader works with: a test cell's hidden tests and the
names they read, a code cell split into statements, the answers handed over from the
kernel, and the outputs that carry a verdict.
"""

from __future__ import annotations

import ast
import builtins
import json
import symtable
import textwrap
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

BEGIN_HIDDEN, END_HIDDEN = "BEGIN HIDDEN TESTS", "END HIDDEN TESTS"
MAX_HAND_OVER = 4_000_000  # characters: far more than 10,000 numbers a name take

# The one expression the grader evaluates in a student's kernel after a test cell (as a
# user expression of an empty request: it runs none of the notebook's cell hooks and
# leaves its namespace alone). It reports the named values as JSON text: numbers, text,
# "a function", or only the type of anything else.
_HAND_OVER = """
def hand_over(names, space):
    import json
    out = {}
    for name in names:
        if name not in space:
            continue
        value = space[name]
        if isinstance(value, str):
            out[name] = {"text": value[:1000]}
        elif callable(value):
            out[name] = {"function": True}
        else:
            try:
                import numpy
                numbers = numpy.asarray(value, dtype=float)
                if numbers.size > 10000:
                    raise ValueError(numbers.size)
                out[name] = {"numbers": numbers.tolist()}
            except Exception:
                out[name] = {"other": type(value).__name__[:60]}
    return json.dumps(out)
"""


def split_hidden(source: str) -> tuple[str, str]:
    """``(visible, hidden)``: the source without its hidden-test region, and the region.

    >>> split_hidden("### BEGIN HIDDEN TESTS\\nassert x\\n### END HIDDEN TESTS\\nassert y")
    ('assert y', 'assert x')
    """
    visible: list[str] = []
    hidden: list[str] = []
    inside = False
    for line in source.split("\n"):
        if BEGIN_HIDDEN in line:
            inside = True
        elif END_HIDDEN in line:
            inside = False
        else:
            (hidden if inside else visible).append(line)
    return "\n".join(visible), "\n".join(hidden)


def names_read(code: str) -> list[str]:
    """The names `code` reads from outside itself, sorted (builtins and the names it
    binds itself are left out).

    >>> names_read("import numpy as np\\nd = own(STUDENT_ID)\\nf = lambda M: knob(M) + d")
    ['STUDENT_ID', 'knob', 'own']
    """
    table = symtable.symtable(code, "<hidden tests>", "exec")
    bound = {s.get_name() for s in table.get_symbols() if s.is_assigned() or s.is_imported()}
    found: list[str] = []

    def visit(t: symtable.SymbolTable) -> None:
        for symbol in t.get_symbols():
            name = symbol.get_name()
            reads = symbol.is_referenced() and (t is table or symbol.is_global())
            if reads and name not in bound and not hasattr(builtins, name):
                found.append(name)
        for child in t.get_children():
            visit(child)

    visit(table)
    return sorted(set(found))


def hand_over_expression(names: Iterable[str]) -> str:
    """The expression that reports `names` from the kernel's namespace."""
    call = f"g['hand_over']({list(names)!r}, globals())"
    return f"(lambda g: (exec({_HAND_OVER!r}, g), {call})[1])({{}})"


def read_hand_over(reply: Any) -> dict[str, dict[str, Any]]:
    """The answers in a kernel's reply to :func:`hand_over_expression` ({} if none)."""
    try:
        shown = reply["content"]["user_expressions"]["hand_over"]["data"]["text/plain"]
        if not isinstance(shown, str) or len(shown) > MAX_HAND_OVER:
            return {}
        answers = json.loads(ast.literal_eval(shown))
    except Exception:  # whatever the kernel sent (a kernel can send anything)
        return {}
    if not isinstance(answers, dict):
        return {}
    return {k: v for k, v in answers.items() if isinstance(k, str) and isinstance(v, dict)}


def statements(source: str) -> list[str]:
    """A code cell's top-level statements, each as source to run on its own.

    IPython syntax (magics, ``!shell``) is turned into Python first, where IPython is
    installed; a cell that does not parse stays whole.

    >>> statements("a = 1; b = 2\\n\\n@decorate\\ndef f():\\n    return a\\nprint(f())")
    ['a = 1; b = 2', '@decorate\\ndef f():\\n    return a', 'print(f())']
    """
    try:
        from IPython.core.inputtransformer2 import TransformerManager

        source = TransformerManager().transform_cell(source)
    except Exception:  # no IPython, or a cell it cannot read
        pass
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return [source]
    lines = source.splitlines()
    chunks: list[list[int]] = []  # [first, last line]: statements on one line, one chunk
    for node in tree.body:
        first = min([node.lineno, *(d.lineno for d in getattr(node, "decorator_list", []))])
        if chunks and first <= chunks[-1][1]:
            chunks[-1][1] = max(chunks[-1][1], node.end_lineno or first)
        else:
            chunks.append([first, node.end_lineno or first])
    return ["\n".join(lines[a - 1 : b]) for a, b in chunks]


def wrapped(text: str, width: int = 88) -> str:
    """`text` with each long line folded, for a feedback page that does not wrap.

    >>> wrapped("a " * 50, width=20).splitlines()[0]
    'a a a a a a a a a a'
    """
    return "\n".join(textwrap.fill(line, width) if line else line for line in text.split("\n"))


def stream(text: str) -> dict[str, str]:
    """A stdout output."""
    return {"output_type": "stream", "name": "stdout", "text": wrapped(text)}


def error(ename: str, evalue: str) -> dict[str, Any]:
    """An error output whose traceback is its message alone (no code lines in it)."""
    return {
        "output_type": "error",
        "ename": ename,
        "evalue": evalue,
        "traceback": [wrapped(f"\x1b[0;31m{ename}\x1b[0m: {evalue}")],
    }


class Unusable:
    """An answer handed in as something other than numbers, text or a function."""

    def __repr__(self) -> str:
        return f"<a {type(self).__name__}>"

    @classmethod
    def of(cls, type_name: str) -> Unusable:
        """An instance whose type is named `type_name` (what the answer was)."""
        return type(type_name if type_name.isidentifier() else "object", (cls,), {})()


def decode(answer: dict[str, Any], function: Callable[[], Any]) -> Any:
    """A handed-over answer as the grader's value; `function()` makes a function's proxy.

    >>> decode({"numbers": [[1, "x"], [2]]}, None)
    <a list>
    """
    if "numbers" in answer:
        try:
            return np.array(answer["numbers"], dtype=float)
        except (TypeError, ValueError):
            return Unusable.of("list")
    if "text" in answer:
        return str(answer["text"])
    if answer.get("function") is True:
        return function()
    return Unusable.of(str(answer.get("other", "object"))[:60])

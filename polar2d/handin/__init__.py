"""Grading a hand-in so that nothing a student's code does can change its grade.

nbgrader runs a submission's notebook in a kernel and scores each test cell by whether
it raised. A student's code runs in that kernel too, so it could rewrite the tests'
helpers, read the source notebook or the gradebook, or hide a library call where a
question asks for a derivation. Here (course/README.md, "What protects the grading"):

- the kernel runs confined to a private copy of the submission's folder
  (:mod:`polar2d.handin.sandbox`: Landlock on Linux, limits on memory and file size);
- the hidden tests run in the grader's own process, with its own imports, on the values
  the kernel hands over (:mod:`polar2d.handin.preprocessors`);
- the functions an answer defines are called in a bare Python, where polar2d, scipy and
  numpy's decompositions fail (:mod:`polar2d.handin.bare`).

:func:`graded_student` tells a course's helper module, run by the hidden tests, whose
submission is being graded: the folder nbgrader collected it from.
"""

import contextlib
from collections.abc import Iterator

_graded: str | None = None


def graded_student() -> str | None:
    """The id of the submission being graded (its folder), or None outside the grader.

    >>> graded_student() is None
    True
    >>> with graded("bob"):
    ...     graded_student()
    'bob'
    """
    return _graded


@contextlib.contextmanager
def graded(student: str) -> Iterator[None]:
    """While the hidden tests of `student`'s submission run."""
    global _graded
    before, _graded = _graded, student
    try:
        yield
    finally:
        _graded = before

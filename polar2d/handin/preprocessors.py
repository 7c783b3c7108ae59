"""nbgrader's autograde with the grading out of the submission's reach.

Two preprocessors, put in place by :func:`grade_outside_the_submission` (from a
course's ``nbgrader_config.py``):

- :class:`RestoreHiddenTests` (before nbgrader's ``OverwriteCells``): a test cell handed
  in as it was released gets its hidden tests back before nbgrader compares checksums,
  so an honest submission raises no "checksum has changed" warning (nbgrader stores the
  checksum of the cell with its hidden tests, the release holds it without them). A
  test cell a student did change still raises it.
- :class:`GradeInSandbox` (in place of nbgrader's ``Execute``): runs the notebook in a
  kernel confined to a private copy of the submission's folder (:mod:`.sandbox`), with
  each test cell's hidden tests left out; after each test cell it asks the kernel for
  the values those tests read. Then it runs the hidden tests itself, in the grader's
  process with the grader's own imports, on those values; the functions an answer
  defines are called in a bare Python where polar2d, scipy and numpy's decompositions
  fail (:mod:`.bare`). The verdict is written into the test cell, whose hidden tests are
  then removed, so neither the formgrader nor the feedback shows them.

A cell that runs out of time or memory, or kills its kernel, is stopped with a message
in its output; when the kernel does not recover, it is restarted, the cells before run
again, and the notebook goes on without the stopped cell.
"""

from __future__ import annotations

import builtins
import contextlib
import copy
import functools
import io
import json
import os
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from jupyter_client.manager import AsyncKernelManager
from jupyter_core.utils import ensure_async, run_sync
from nbclient import NotebookClient
from nbclient.exceptions import CellTimeoutError, DeadKernelError
from nbformat import NotebookNode
from nbgrader import utils
from nbgrader.api import Gradebook, MissingEntry
from nbgrader.coursedir import CourseDirectory
from nbgrader.preprocessors import Execute, NbGraderPreprocessor, OverwriteCells
from traitlets import Float, Integer

from . import cells, graded, sandbox
from .bare import BareFunction, BarePython


class RestoreHiddenTests(NbGraderPreprocessor):
    """Give a test cell handed in as released its hidden tests back (see the module)."""

    def preprocess(self, nb: NotebookNode, resources: dict[str, Any]) -> Any:
        self._where = resources["nbgrader"]["notebook"], resources["nbgrader"]["assignment"]
        with Gradebook(resources["nbgrader"]["db_url"]) as self._gradebook:
            return super().preprocess(nb, resources)

    def preprocess_cell(
        self, cell: NotebookNode, resources: dict[str, Any], index: int
    ) -> tuple[NotebookNode, dict[str, Any]]:
        if not (utils.is_grade(cell) and utils.is_locked(cell)):
            return cell, resources
        try:
            source = self._gradebook.find_source_cell(
                cell.metadata.nbgrader["grade_id"], *self._where
            ).source
        except MissingEntry:
            return cell, resources
        if cells.BEGIN_HIDDEN in source and cell.source == cells.split_hidden(source)[0]:
            cell.source = source
        return cell, resources


class ConfinedKernelManager(AsyncKernelManager):
    """A kernel manager whose kernel starts through ``_confine.py``."""

    confine: tuple[list[str], list[str], sandbox.Limits] | None = None  # (read, write, limits)

    def format_kernel_cmd(self, extra_arguments: list[str] | None = None) -> list[str]:
        command = super().format_kernel_cmd(extra_arguments)
        if self.confine is None:
            return command
        read, write, limits = self.confine
        return sandbox.confined(command, read, write, limits)


@dataclass(frozen=True)
class _Test:
    """What the grader does with one test cell."""

    visible: str  # what the kernel runs (as released)
    hidden: str  # what the grader runs
    names: tuple[str, ...]  # what it reads from the notebook


class GradeInSandbox(Execute):
    """nbgrader's Execute, confined, with the hidden tests run by the grader."""

    memory_limit = Integer(
        sandbox.Limits.memory, help="Address space of each process a submission runs in."
    ).tag(config=True)
    file_size_limit = Integer(
        sandbox.Limits.file_size, help="The largest file a submission may write."
    ).tag(config=True)
    call_timeout = Float(
        sandbox.Limits.call_timeout, help="Seconds one call of an answer's function may take."
    ).tag(config=True)
    max_restarts = Integer(
        3, help="Kernel restarts (after a stopped cell) before the rest is not run."
    ).tag(config=True)
    max_output = Integer(
        10_000_000, help="Characters of output the grader takes in from one cell."
    ).tag(config=True)

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("kernel_manager_class", ConfinedKernelManager)
        super().__init__(*args, **kwargs)

    @property
    def limits(self) -> sandbox.Limits:
        return sandbox.Limits(self.memory_limit, self.file_size_limit, self.call_timeout)

    # -- the notebook, in the confined kernel -------------------------------------------
    def preprocess(
        self, nb: NotebookNode, resources: dict[str, Any] | None = None, km: Any = None
    ) -> tuple[NotebookNode, dict[str, Any]]:
        assert resources is not None  # nbgrader always gives the notebook's resources
        info = resources["nbgrader"]
        course = CourseDirectory(config=self.config)
        folder = resources["metadata"]["path"]
        submitted = course.format_path(
            course.submitted_directory, info["student"], info["assignment"]
        )
        self._tests = _tests_of(nb, info)
        self._handed: dict[int, dict[str, dict[str, Any]]] = {}  # cell -> handed-over answers
        self._left_out: set[int] = set()  # cells stopped and left out
        self._restarts, self._count = 0, 0
        self._output_sizes: dict[str, int] = {}  # request -> characters of output so far
        if sandbox.confinement() != "Landlock":
            self.log.warning(
                "Grading with %s: a submission's code can read what this user can "
                "(see course/README.md, What protects the grading).",
                sandbox.confinement(),
            )
        hidden = [course.root, self.config.Exchange.get("root", "/srv/nbgrader/exchange")]
        self._linked = _links_in(submitted)
        with sandbox.private_copy(folder, info["assignment"], skip=self._linked) as (work, home):
            self._work, self._home = work, home
            self._read = sandbox.environment_roots(hidden=hidden)
            run_resources = {**resources, "metadata": {**resources["metadata"], "path": work}}
            NotebookClient.__init__(self, nb, km)
            self.reset_execution_trackers()
            self._check_assign_resources(run_resources)
            with self.setup_kernel():
                reply = self.wait_for_reply(self.kc.kernel_info())
                nb.metadata["language_info"] = reply["content"]["language_info"]
                run_sync(self._async_run_all)()
            self.set_widgets_metadata()
        source = course.format_path(course.source_directory, ".", info["assignment"])
        self._grade(nb, folder, info["student"], info["assignment"], os.path.normpath(source))
        return nb, resources

    def create_kernel_manager(self) -> Any:
        km = super().create_kernel_manager()
        km.confine = (self._read, [str(self._work), str(self._home)], self.limits)
        km.connection_file = str(self._home / "kernel.json")
        if os.name == "posix":  # over files in its home, not over TCP ports others can reach
            km.transport, km.ip = "ipc", str(self._home / "kernel")
        return km

    async def async_start_new_kernel(self, **kwargs: Any) -> None:
        kwargs.update(env=sandbox.clean_environment(self._home), cwd=str(self._work))
        await super().async_start_new_kernel(**kwargs)

    start_new_kernel = run_sync(async_start_new_kernel)  # what setup_kernel calls

    def output(
        self, outs: list[NotebookNode], msg: dict[str, Any], display_id: str, cell_index: int
    ) -> NotebookNode | None:
        """nbclient's, until a cell's output passes `max_output` (a cell printing in a
        loop would fill the grader's memory): the rest is left out, with a note."""
        request = msg["parent_header"].get("msg_id")
        size = len(json.dumps(msg.get("content", {}), default=str))
        used = self._output_sizes.get(request, 0)
        self._output_sizes[request] = used + size
        if used + size <= self.max_output:
            return super().output(outs, msg, display_id, cell_index)
        if used <= self.max_output:
            note = f"[the rest of this cell's output is left out: over {self.max_output:,} "
            outs.append(NotebookNode(cells.stream(note + "characters]\n")))
        return None

    async def _async_run_all(self):
        for index, cell in enumerate(self.nb.cells):
            if cell.cell_type != "code":
                continue
            if self._restarts > self.max_restarts:
                cell.outputs = [
                    cells.error("NotRun", "Not run: the kernel was restarted too often.")
                ]
                continue
            test = self._tests.get(index)
            stopped = await self._async_run_cell(cell, index, test)
            if stopped:
                cell.outputs = [o for o in cell.outputs if o.output_type != "error"]
                cell.outputs.append(NotebookNode(cells.error("CellStopped", stopped)))
            elif test is not None:
                self._handed[index] = await self._async_hand_over(test.names)

    async def _async_run_cell(self, cell, index, test, replay=False):
        """Run `cell`; None if it ended, else the message of why it was stopped.

        A stopped cell is left out: the kernel is started again and the cells before it
        run again (a kernel stopped mid-cell, or near its memory limit, is in no state
        to go on from).
        """
        source = cell.source
        if test is not None:
            cell.source = test.visible
        memory = f"ran out of memory (the grader allows {self.limits.describe()})"
        try:
            if replay:
                await self.async_execute_cell(cell, index, store_history=False)
            else:  # numbered on from the cells before, across restarts
                self._count += 1
                await self.async_execute_cell(cell, index, execution_count=self._count)
            errors = [o.get("ename") for o in cell.outputs if o.output_type == "error"]
            if "MemoryError" in errors:
                reason = memory
            elif "CellTimeoutError" in errors:
                late = f"did not finish within {self.timeout} s"
                reason = memory if self._near_memory_limit() else late
            else:
                return None
        except DeadKernelError:
            reason = "ended its kernel"
        except CellTimeoutError:
            late = f"did not finish within {self.timeout} s, and did not stop when interrupted"
            reason = memory if self._near_memory_limit() else late
        finally:
            cell.source = source
        if replay:
            return reason
        await self._async_restart_without(index)
        return (
            f"This cell {reason}, so it was stopped: the kernel was started again, the cells "
            "before this one were run again, and the rest of the notebook was graded without it."
        )

    def _near_memory_limit(self):
        """Whether the kernel's address space is within 10 % of its limit (Linux)."""
        try:
            status = Path(f"/proc/{self.km.provisioner.pid}/status").read_text()
            size = next(int(l.split()[1]) for l in status.splitlines() if l.startswith("VmSize"))
        except (AttributeError, OSError, StopIteration, ValueError):
            return False
        return size * 1024 > 0.9 * self.limits.memory

    async def _async_reply_to(self, msg_id, timeout):
        deadline = time.monotonic() + timeout
        while (left := deadline - time.monotonic()) > 0:
            try:
                msg = await ensure_async(self.kc.shell_channel.get_msg(timeout=left))
            except Exception:
                return None
            if msg["parent_header"].get("msg_id") == msg_id:
                return msg
        return None

    async def _async_restart_without(self, index):
        self._left_out.add(index)
        self._restarts += 1
        while self._restarts <= self.max_restarts:
            await self._async_cleanup_kernel()
            self.km = self.create_kernel_manager()
            await self.async_start_new_kernel()
            await self.async_start_new_kernel_client()
            for i, cell in enumerate(self.nb.cells[:index]):
                if cell.cell_type != "code" or i in self._left_out:
                    continue
                again = copy.deepcopy(cell)
                stopped = await self._async_run_cell(again, i, self._tests.get(i), replay=True)
                self.nb.cells[i] = cell  # nbclient puts the copy it ran in the notebook
                if stopped:
                    self._left_out.add(i)  # it ended the first time, not now: leave it out
                    self._restarts += 1
                    break
            else:
                return

    async def _async_hand_over(self, names):
        if not names:
            return {}
        try:
            msg_id = await ensure_async(
                self.kc.execute(
                    "",
                    silent=True,
                    store_history=False,
                    user_expressions={"hand_over": cells.hand_over_expression(names)},
                )
            )
            reply = await self._async_reply_to(msg_id, self.timeout or 60)
        except Exception:
            return {}
        return cells.read_hand_over(reply) if reply else {}

    # -- the verdicts, in the grader's process -----------------------------------------
    def _grade(self, nb, folder, student, assignment, source):
        statement_timeout = self.timeout or 60
        with (
            BarePython(folder, assignment, self.limits, statement_timeout, self._linked) as bare,
            graded(student),
            _imports_from(source),
        ):
            for index, cell in enumerate(nb.cells):
                if cell.cell_type != "code" or index in self._left_out:
                    continue
                test = self._tests.get(index)
                if test is None:
                    for number, statement in enumerate(cells.statements(cell.source)):
                        bare.run(statement, f"<cell {index}, statement {number + 1}>")
                    continue
                answers = {
                    name: cells.decode(answer, functools.partial(BareFunction, bare, name))
                    for name, answer in self._handed.get(index, {}).items()
                }
                cell.outputs = [NotebookNode(o) for o in run_hidden(test.hidden, answers)]
            for index, test in self._tests.items():
                nb.cells[index].source = test.visible


def _tests_of(nb, info):
    """The test cells of `nb` by index: the automatically graded, locked code cells that
    the gradebook knows, with their source as the gradebook holds it (never as the
    notebook does: a cell a student made to look like a test stays the student's)."""
    tests = {}
    where = info["notebook"], info["assignment"]
    with Gradebook(info["db_url"]) as gradebook:
        for index, cell in enumerate(nb.cells):
            grade_id = cell.metadata.get("nbgrader", {}).get("grade_id")
            if cell.cell_type != "code" or not grade_id:
                continue
            try:
                gradebook.find_graded_cell(grade_id, *where)
                source = gradebook.find_source_cell(grade_id, *where)
            except MissingEntry:
                continue
            try:
                gradebook.find_solution_cell(grade_id, *where)
                continue  # an answer graded by hand: the student's code
            except MissingEntry:
                pass
            if source.locked and source.cell_type == "code":
                visible, hidden = cells.split_hidden(source.source)
                code = hidden if cells.BEGIN_HIDDEN in source.source else source.source
                try:
                    names = tuple(cells.names_read(code))
                except SyntaxError:
                    names = ()
                tests[index] = _Test(visible, code, names)
    return tests


def run_hidden(code: str, answers: dict[str, Any]) -> list[dict[str, Any]]:
    """Run a test cell's hidden tests on `answers`; the outputs that carry the verdict."""
    space = {"__name__": "__hidden_tests__", "__builtins__": builtins, **answers}
    printed = io.StringIO()
    try:
        with contextlib.redirect_stdout(printed):
            exec(compile(code, "<hidden tests>", "exec"), space)
    except Exception as err:  # the verdict: any failure of a test
        outputs = [cells.error(type(err).__name__, _say(err))]
    else:
        outputs = []
    if printed.getvalue():
        outputs.insert(0, cells.stream(printed.getvalue()))
    return outputs


def _say(err: BaseException) -> str:
    name = getattr(err, "name", None)
    if isinstance(err, NameError) and name:
        return f"{name} is not defined: run its cell, and keep the name the question gives."
    return str(err)


@contextlib.contextmanager
def _imports_from(source: str) -> Iterator[None]:
    """Hidden tests import the assignment's helper modules from the course's source
    folder (the grader's copy), fresh for each notebook, never from the submission."""
    local = {p.stem for p in Path(source).glob("*.py")}
    for name in local:
        sys.modules.pop(name, None)
    sys.path.insert(0, source)
    try:
        yield
    finally:
        sys.path.remove(source)
        for name in local:
            sys.modules.pop(name, None)


def _links_in(folder: str) -> set[str]:
    """The names of links (anywhere below) in a submitted folder, relative to it."""
    found: set[str] = set()
    for where, dirs, files in os.walk(folder):
        for name in dirs + files:
            path = os.path.join(where, name)
            if os.path.islink(path):
                found.add(os.path.relpath(path, folder))
    return found


def grade_outside_the_submission(c: Any) -> None:
    """Put :class:`RestoreHiddenTests` and :class:`GradeInSandbox` into nbgrader's
    autograde, in config `c` (``nbgrader_config.py``); nbgrader's other steps stay."""
    from nbgrader.converters import Autograde

    traits = Autograde.class_traits()
    sanitize = list(traits["sanitize_preprocessors"].default())
    sanitize.insert(sanitize.index(OverwriteCells), RestoreHiddenTests)
    autograde = [
        GradeInSandbox if p is Execute else p for p in traits["autograde_preprocessors"].default()
    ]
    c.Autograde.sanitize_preprocessors = sanitize
    c.Autograde.autograde_preprocessors = autograde

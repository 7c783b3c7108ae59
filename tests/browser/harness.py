"""Real-browser harness: a JupyterLab or Voilà server and headless Chromium.

Used by the browser tests (``tests/browser``) and by ``benchmarks/bench_browser.py``.
Nothing here imports playwright at module level, so the module imports (and its
doctests run) on machines without a browser.

The servers run on a free localhost port with a token generated here (token auth stays
on), over a temporary copy of the notebooks, with throw-away Jupyter config, data,
runtime, settings and workspace directories, so that a developer's own settings cannot
change what the tests see. JupyterLab's "get notified about Jupyter news?" prompt and
its update check are switched off through an ``overrides.json``.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
# where the Voila settings of `make demo` and the tests are (etc/voila.json)
VOILA_CONFIG = REPO / "etc"
# Debian's Chromium; $POLAR2D_CHROMIUM points elsewhere (another system's browser).
CHROMIUM = Path(os.environ.get("POLAR2D_CHROMIUM", "/usr/bin/chromium"))
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    # a lecture hall with no network: no host name resolves but this machine's
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE localhost, EXCLUDE 127.0.0.1",
]
# What a page may load from: this machine, and what the page holds itself.
LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")
LOCAL_SCHEMES = ("data:", "blob:", "about:", "file:")
#: every request a test's page made to another machine, as "page <- url"; the browser
#: tests fail on any (conftest.stays_on_this_machine)
OUTSIDE: list[str] = []
INSTALL_HINT = (
    "install Debian's Chromium with `apt-get install -y chromium` (as root) and the "
    "Python driver with `pip install -e '.[test]'` (never `playwright install`)"
)

# Settings the lab server starts with: no news prompt, no update check, no toasts,
# and every cell attached to the DOM (no windowing), so that the tests can read
# every output without scrolling.
LAB_OVERRIDES = {
    "@jupyterlab/apputils-extension:notification": {
        "fetchNews": "false",
        "checkForUpdates": False,
        "doNotDisturbMode": True,
    },
    "@jupyterlab/notebook-extension:tracker": {"windowingMode": "none"},
}

# Text that must never be left on a page once the widgets have had time to render.
# (JupyterLab shows "Click to show javascript error." when a widget view fails to load.)
WIDGET_FAILURE_TEXT = (
    "Error displaying widget",
    "Loading widget...",
    "Click to show javascript error",
    "Failed to load model class",
)
# The plain-text repr a widget falls back to when the front end cannot render it,
# e.g. ``FloatSlider(value=0.0, ...)``, ``VBox(children=(...))``, ``Canvas(toolbar=...)``.
WIDGET_REPR = re.compile(
    r"\b[A-Z][A-Za-z]*\((?:children|value|toolbar|description|layout|options|"
    r"min|max|step|style|tooltip)="
)
TRACEBACK = re.compile(r"Traceback \(most recent call last\)|^\w*(?:Error|Exception)\b", re.M)
# Console messages that count as widget-manager errors.
# ("Error setting state" is what @jupyter-widgets logs when a view fails to apply a
# model's state, e.g. ipympl drawing an image that did not load.)
WIDGET_CONSOLE = re.compile(
    r"widget|jupyter-matplotlib|ipympl|model|comm|Could not create|Class \w+ not found|"
    r"Error setting state",
    re.I,
)


def chromium_problem() -> str | None:
    """Why the browser tests cannot run here, or None when they can."""
    if not CHROMIUM.exists():
        return f"{CHROMIUM} not found: {INSTALL_HINT}"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return f"python playwright is not installed: {INSTALL_HINT}"
    return None


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nobody is listening on right now.

    >>> 1024 < free_port() < 65536
    True
    """
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def notebooks_dir() -> Path:
    """The notebooks to test: ``notebooks/``, or ``$POLAR2D_BROWSER_NOTEBOOKS``."""
    return Path(os.environ.get("POLAR2D_BROWSER_NOTEBOOKS", REPO / "notebooks"))


def notebook_names(directory: Path | None = None) -> list[str]:
    """File names of the notebooks, in teaching order (their numbers sort them)."""
    directory = notebooks_dir() if directory is None else directory
    return sorted(p.name for p in directory.glob("*.ipynb"))


def write_notebook(path: Path, cells: list[str]) -> Path:
    """Write a minimal nbformat-4 notebook of code cells (a python3 kernel)."""
    nb = {
        "cells": [
            {
                "cell_type": "code",
                "execution_count": None,
                "id": f"cell-{i}",
                "metadata": {},
                "outputs": [],
                "source": src,
            }
            for i, src in enumerate(cells)
        ],
        "metadata": {
            "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
            "language_info": {"name": "python"},
        },
        "nbformat": 4,
        "nbformat_minor": 5,
    }
    path.write_text(json.dumps(nb, indent=1), encoding="utf-8")
    return path


def _kernel_env(home: Path) -> dict[str, str]:
    env = dict(os.environ)
    # `make test` exports MPLBACKEND=Agg for the unit tests; a kernel must not inherit it.
    env.pop("MPLBACKEND", None)
    for var in ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR"):
        env.pop(var, None)
    env.update(
        JUPYTER_CONFIG_DIR=str(home / "config"),
        JUPYTER_RUNTIME_DIR=str(home / "runtime"),
        JUPYTERLAB_SETTINGS_DIR=str(home / "user-settings"),
        JUPYTERLAB_WORKSPACES_DIR=str(home / "workspaces"),
        IPYTHONDIR=str(home / "ipython"),
        MPLCONFIGDIR=str(home / "mpl"),
        PYTHONPATH=os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")])),
        PYDEVD_DISABLE_FILE_VALIDATION="1",
    )
    return env


class Server:
    """A Jupyter server process (lab or voila) in its own process group.

    Use as a context manager; ``url(path)`` adds the token. Stopping sends SIGTERM to
    the group, waits, then SIGKILL, whatever state the server is in.
    """

    def __init__(
        self,
        kind: str,
        notebooks: Path,
        notebook: str | None = None,
        extra: dict[str, list[str]] | None = None,
        flags: tuple[str, ...] = (),
    ):
        self.kind = kind
        self.flags = tuple(flags)  # more command-line options (voila only)
        self.home = Path(tempfile.mkdtemp(prefix=f"polar2d-{kind}-"))
        self.root = self.home / "notebooks"
        if Path(notebooks).is_dir():
            shutil.copytree(
                notebooks, self.root, ignore=shutil.ignore_patterns(".ipynb_checkpoints")
            )
        else:
            self.root.mkdir()
        # Notebooks the caller generates (code cells only), added to the copy.
        for name, cells in (extra or {}).items():
            write_notebook(self.root / name, cells)
        self.notebook = notebook
        self.token = secrets.token_hex(16)
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        self.log_path = self.home / "server.log"
        self.proc: subprocess.Popen | None = None
        self.started_in = float("nan")

    # -- command lines -----------------------------------------------------------------
    def command(self) -> list[str]:
        bindir = Path(sys.executable).parent
        if self.kind == "lab":
            settings = self.home / "app-settings"
            settings.mkdir(exist_ok=True)
            (settings / "overrides.json").write_text(json.dumps(LAB_OVERRIDES, indent=1))
            return [
                str(bindir / "jupyter"),
                "lab",
                "--no-browser",
                "--allow-root",
                "--ServerApp.ip=127.0.0.1",
                f"--ServerApp.port={self.port}",
                "--ServerApp.port_retries=0",
                f"--IdentityProvider.token={self.token}",
                f"--ServerApp.root_dir={self.root}",
                f"--LabApp.app_settings_dir={settings}",
                "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
                "--LabApp.news_url=",
                "--ServerApp.open_browser=False",
                # window.jupyterapp: the tests read the notebook's model and ask the
                # kernel (kernel_eval) without running a cell
                "--LabApp.expose_app_in_browser=True",
            ]
        if self.kind == "voila":
            return voila_command(
                self.root / self.notebook, self.port, self.token, bindir, self.flags
            )
        raise ValueError(f"kind must be 'lab' or 'voila', got {self.kind!r}")

    def url(self, path: str = "/") -> str:
        sep = "&" if "?" in path else "?"
        return f"{self.base}{path}{sep}token={self.token}"

    # -- life cycle --------------------------------------------------------------------
    def start(self, timeout: float = 60.0) -> Server:
        t0 = time.perf_counter()
        env = _kernel_env(self.home)
        for sub in ("config", "runtime", "user-settings", "workspaces", "ipython", "mpl"):
            (self.home / sub).mkdir(exist_ok=True)
        self._log = open(self.log_path, "wb")  # noqa: SIM115 - closed in stop()
        self.proc = subprocess.Popen(
            self.command(),
            cwd=self.root,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=self._log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        try:
            self._wait_ready(timeout)
        except BaseException:
            self.stop()
            raise
        self.started_in = time.perf_counter() - t0
        return self

    def _wait_ready(self, timeout: float) -> None:
        # Lab answers /api/status (token required: a 200 also proves the token works).
        # Voilà runs the notebook in a new kernel on every GET of "/", so probe its
        # login page instead (it exists only when token auth is on).
        probe = self.url("/api/status") if self.kind == "lab" else self.base + "/login"
        deadline = time.monotonic() + timeout
        last = ""
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(
                    f"{self.kind} server exited with {self.proc.returncode}:\n{self.log_tail()}"
                )
            try:
                with urllib.request.urlopen(probe, timeout=5) as r:
                    if r.status == 200:
                        return
            except (urllib.error.URLError, OSError) as e:
                last = str(e)
            time.sleep(0.25)
        raise TimeoutError(
            f"{self.kind} server did not answer {probe} in {timeout:.0f}s ({last}):\n"
            f"{self.log_tail()}"
        )

    def _children(self, pid: int) -> list[int]:
        """Direct children of ``pid`` (the kernels: each in a session of its own, so
        the server's process group does not hold them). Linux /proc; else []."""
        kids = []
        for stat in Path("/proc").glob("[0-9]*/stat"):
            try:
                fields = stat.read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and _is_kernel(int(stat.parent.name)):
                kids.append(int(stat.parent.name))  # fields: state, ppid, ...
        return kids

    def stop(self) -> None:
        proc, self.proc = self.proc, None
        kernels = self._children(proc.pid) if proc is not None else []
        if proc is not None and proc.poll() is None:
            try:
                os.killpg(proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                proc.wait(timeout=10)
        if proc is not None:
            # whatever is left of the server's group, and any kernel it did not stop
            # (still a kernel: the pid has not been reused)
            alive = [k for k in kernels if _is_kernel(k)]
            for pgid in (proc.pid, *alive):
                try:
                    os.killpg(pgid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass
        log = getattr(self, "_log", None)
        if log is not None and not log.closed:
            log.close()

    def api(self, method: str, path: str) -> object:
        """Call the server's REST API with the token; returns the decoded JSON (or None)."""
        req = urllib.request.Request(
            self.base + path, method=method, headers={"Authorization": f"token {self.token}"}
        )
        with urllib.request.urlopen(req, timeout=10) as r:
            body = r.read()
        return json.loads(body) if body else None

    def shutdown_kernels(self) -> None:
        """Stop every running kernel (lab only), so finished notebooks cost no CPU."""
        for k in self.api("GET", "/api/kernels") or []:
            try:
                self.api("DELETE", f"/api/kernels/{k['id']}")
            except urllib.error.HTTPError:
                pass

    def shutdown_kernels_of(self, notebook: str) -> None:
        """Stop the kernels of the sessions open on ``notebook``."""
        for sess in self.api("GET", "/api/sessions") or []:
            if sess.get("path", "").endswith(notebook) and sess.get("kernel"):
                try:
                    self.api("DELETE", f"/api/kernels/{sess['kernel']['id']}")
                except urllib.error.HTTPError:
                    pass

    def cleanup(self) -> None:
        self.stop()
        shutil.rmtree(self.home, ignore_errors=True)

    def log_tail(self, n: int = 40) -> str:
        try:
            lines = self.log_path.read_text(errors="replace").splitlines()
        except OSError:
            return "(no log)"
        return "\n".join(lines[-n:])

    def __enter__(self) -> Server:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.cleanup()


def screen_page(browser, width: int, height: int, scale: float = 1, timeout: float = 30_000):
    """A page in a browser context of its own at one screen: ``(context, page, console)``.

    ``width`` x ``height`` CSS px at ``device_scale_factor=scale``; ``timeout`` (ms) is the
    page's default; ``console`` is a :class:`ConsoleLog` of the page.
    """
    context = browser.new_context(
        viewport={"width": width, "height": height}, device_scale_factor=scale
    )
    page = context.new_page()
    page.set_default_timeout(timeout)
    return context, page, ConsoleLog(page)


@contextlib.contextmanager
def voila_page(notebook: str, open_page, extra: dict[str, list[str]] | None = None):
    """A Voila server of its own for ``notebook`` (of ``notebooks/``, or one of
    ``extra``), and one page of it, ``open_page(server)``; both closed after."""
    server = Server("voila", notebooks_dir(), notebook=notebook, extra=extra)
    try:
        server.start()
        page = open_page(server)
        try:
            yield page
        finally:
            page.close()
    finally:
        server.cleanup()


def open_voila(page, server: Server, timeout: float = 90_000) -> None:
    """Open the Voilà app and wait until its figures are drawn and no cell is running."""
    page.goto(server.url("/"), wait_until="domcontentloaded")
    # the apps paint on an ipycanvas canvas (class p2-canvas)
    page.wait_for_selector("canvas.p2-canvas", timeout=timeout)
    # Voilà 0.5 renders cell by cell; its spinner / "Executing" text goes when it is done.
    page.wait_for_function(
        """() => !document.querySelector('#loading, .voila-spinner')
                 || getComputedStyle(document.querySelector('#loading, .voila-spinner'))
                        .display === 'none'""",
        timeout=timeout,
    )
    # Under Voilà ipycanvas drops what was drawn before the view existed: the app
    # repaints from on_client_ready. Wait until every app canvas shows something.
    wait_canvases_painted(page, timeout=timeout)


def wait_canvases_painted(page, selector: str = "canvas.p2-canvas", timeout: float = 30_000):
    """Wait until every canvas matching ``selector`` has non-transparent pixels."""
    page.wait_for_function(
        f"""sel => [...document.querySelectorAll(sel)].length > 0
                 && [...document.querySelectorAll(sel)].every(c => ({CANVAS_INK_JS})(c) > 0)""",
        arg=selector,
        timeout=timeout,
        polling=250,
    )


def _is_kernel(pid: int) -> bool:
    try:
        return b"ipykernel" in Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False


def voila_command(
    notebook: Path, port: int, token: str, bindir: Path | None = None, flags=()
) -> list[str]:
    """The ``voila`` command line that serves one notebook as an app, no code shown.

    The settings are the repository's ``etc/voila.json`` (as ``make demo`` reads them);
    ``flags`` are more options, which win over the file.

    >>> voila_command(Path("n.ipynb"), 8866, "abc", Path("/v"))[1:]  # doctest: +ELLIPSIS
    ['n.ipynb', '--no-browser', '--Voila.ip=127.0.0.1', '--port=8866', '--token=abc', ...]
    """
    bindir = Path(sys.executable).parent if bindir is None else bindir
    return [
        str(bindir / "voila"),
        str(notebook),
        "--no-browser",
        "--Voila.ip=127.0.0.1",
        f"--port={port}",
        f"--token={token}",
        f"--Voila.config_file_paths={VOILA_CONFIG}",
        "--show_tracebacks=True",
        *flags,
    ]


# ---------------------------------------------------------------------------------------
# Browser side (playwright imported lazily)


def launch_browser(playwright):
    return playwright.chromium.launch(
        executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS
    )


def leaves_machine(url: str) -> bool:
    """Whether a request for ``url`` goes to another machine.

    >>> leaves_machine("http://127.0.0.1:8866/voila/static/voila.js")
    False
    >>> leaves_machine("https://cdn.jsdelivr.net/npm/x/all.min.css"), leaves_machine("data:,")
    (True, False)
    """
    if url.startswith(LOCAL_SCHEMES):
        return False
    return urllib.parse.urlsplit(url).hostname not in LOCAL_HOSTS


def asked_by(request) -> str:
    """The address of the page whose frame asked for ``request``, or "a service
    worker" (a worker's request has no frame: Playwright raises on ``.frame``)."""
    from playwright.sync_api import Error

    if request.service_worker is not None:
        return "a service worker"
    try:
        return request.frame.url
    except Error:
        return "a worker"


def watch_requests(browser) -> None:
    """Every context ``browser`` opens from now on adds its pages' requests that leave
    the machine to :data:`OUTSIDE`."""
    new_context = browser.new_context

    def seen(request):
        if leaves_machine(request.url):
            OUTSIDE.append(f"{asked_by(request)} <- {request.url}")

    def watched(*args, **kwargs):
        context = new_context(*args, **kwargs)
        context.on("request", seen)
        return context

    browser.new_context = watched


class ConsoleLog:
    """Collects a page's console errors and uncaught exceptions."""

    def __init__(self, page):
        self.errors: list[str] = []
        self.warnings: list[str] = []
        page.on("console", self._on_console)
        page.on("pageerror", lambda exc: self.errors.append(f"pageerror: {exc}"))

    def _on_console(self, msg) -> None:
        if msg.type == "error":
            self.errors.append(msg.text)
        elif msg.type == "warning":
            self.warnings.append(msg.text)

    def widget_errors(self) -> list[str]:
        return [e for e in self.errors if WIDGET_CONSOLE.search(e)]


# The kernel is really idle: the notebook's execution indicator says so *and* the
# status bar names a kernel ("Python 3 (ipykernel) | Idle"). Right after loading, the
# indicator already says "idle" while the status bar still reads
# "No Kernel | Initializing".
KERNEL_IDLE_JS = """() => {
    const ind = document.querySelector(
        '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook-ExecutionIndicator');
    if (ind === null || ind.getAttribute('data-status') !== 'idle') return false;
    return [...document.querySelectorAll('.jp-StatusBar-Item')].some(
        e => /\\|\\s*Idle\\s*$/.test(e.innerText) && !/No Kernel/.test(e.innerText));
}"""


def open_lab_notebook(page, server: Server, name: str, timeout: float = 60_000) -> None:
    """Open ``name`` in JupyterLab and wait until its kernel is idle."""
    # A workspace of its own per notebook, so Lab does not restore other notebooks' tabs.
    workspace = re.sub(r"[^A-Za-z0-9]+", "-", name)
    page.goto(
        server.url(f"/lab/workspaces/{workspace}/tree/{name}"), wait_until="domcontentloaded"
    )
    page.wait_for_selector(
        ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook .jp-Cell", timeout=timeout
    )
    # Either the kernel comes up, or Lab asks which kernel to start (a notebook without
    # kernelspec metadata): then take its default (Python 3).
    state = page.wait_for_function(
        f"""() => document.querySelector('.jp-Dialog') ? 'dialog'
                  : (({KERNEL_IDLE_JS})() ? 'idle' : false)""",
        timeout=timeout,
    ).json_value()
    if state == "dialog":
        page.locator(".jp-Dialog .jp-mod-accept").first.click()
        wait_kernel_idle(page, timeout=timeout)


# The cells of the notebook in front, from its model: [[type, source], ...].
NOTEBOOK_CELLS_JS = """() => window.jupyterapp.shell.currentWidget.content.widgets.map(
    c => [c.model.type, c.model.sharedModel.getSource()])"""

# The repr of a Python expression, evaluated by the kernel of the notebook in front as a
# user expression of an empty, silent execute request: no cell runs, none changes, and
# the reply comes after every message the page sent the kernel before it.
KERNEL_EVAL_JS = """async expr => {
    const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
    const reply = await kernel.requestExecute({
        code: '', silent: true, store_history: false, user_expressions: {v: expr}}).done;
    const v = reply.content.user_expressions.v;
    if (v.status !== 'ok') throw new Error(`${expr}: ${v.ename}: ${v.evalue}`);
    return v.data['text/plain'];
}"""


def notebook_cells(page) -> list[list[str]]:
    """The type and source of every cell of the notebook in front (Lab's model)."""
    return page.evaluate(NOTEBOOK_CELLS_JS)


def kernel_eval(page, expr: str):
    """The value of Python ``expr`` (a literal: list, dict, str, number) in the kernel
    of the notebook in front, without running a cell."""
    import ast

    return ast.literal_eval(page.evaluate(KERNEL_EVAL_JS, expr))


def wait_kernel_idle(page, timeout: float = 60_000) -> None:
    """Wait until the notebook's execution indicator says the kernel is idle."""
    page.wait_for_function(KERNEL_IDLE_JS, timeout=timeout)


def run_all_cells(page, timeout: float = 120_000) -> None:
    """Run > Run All Cells from the menu bar, then wait until every code cell ran."""
    page.bring_to_front()
    started = """() => [...document.querySelectorAll(
        '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-CodeCell .jp-InputPrompt')]
        .some(p => /\\[[*\\d]+\\]/.test(p.textContent))"""
    for attempt in range(3):
        if attempt:
            page.keyboard.press("Escape")  # close a menu left open by a missed click
            page.wait_for_timeout(500)
        page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).click()
        item = page.locator('.lm-Menu-item[data-command="runmenu:run-all"]')
        item.wait_for(state="visible")
        if "lm-mod-disabled" in (item.get_attribute("class") or ""):
            page.keyboard.press("Escape")
            page.wait_for_timeout(1000)
            continue
        item.click()
        try:
            page.wait_for_function(started, timeout=10_000, polling=100)
            break
        except Exception:
            print(
                f"Run All Cells did not start the cells (attempt {attempt + 1}): "
                f"{cell_states(page)}"
            )
            if attempt == 2:
                raise
    wait_all_cells_ran(page, timeout=timeout)


def cell_states(page) -> str:
    """The kernel status and each code cell's prompt, e.g. ``idle: [1] [2] [*] [ ]``."""
    return page.evaluate(
        """() => {
            const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
            if (!panel) return 'no notebook panel';
            const ind = panel.querySelector('.jp-Notebook-ExecutionIndicator');
            const prompts = [...panel.querySelectorAll('.jp-CodeCell .jp-InputPrompt')]
                .map(p => p.textContent.replace(':', '').trim() || '[ ]');
            return (ind ? ind.getAttribute('data-status') : 'no indicator') + ': '
                + prompts.join(' ');
        }"""
    )


def wait_all_cells_ran(page, timeout: float = 120_000) -> None:
    """Every non-empty code cell shows ``[n]:`` and the kernel is idle."""
    try:
        _wait_all_cells_ran(page, timeout)
    except Exception as exc:
        raise TimeoutError(
            f"cells did not all run in {timeout / 1e3:.0f}s: {cell_states(page)}"
        ) from exc


def _wait_all_cells_ran(page, timeout: float) -> None:
    page.wait_for_function(
        """() => {
            const panel = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');
            if (!panel) return false;
            const ind = panel.querySelector('.jp-Notebook-ExecutionIndicator');
            if (!ind || ind.getAttribute('data-status') !== 'idle') return false;
            // Run All stops at the first error; the cells after it stay "[ ]".
            const failed = panel.querySelector(
                '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]');
            let all = true;
            for (const cell of panel.querySelectorAll('.jp-CodeCell')) {
                const src = cell.querySelector('.jp-InputArea-editor');
                if (src && src.textContent.trim() === '') continue;
                const p = cell.querySelector('.jp-InputPrompt');
                const t = p ? p.textContent : '';
                if (t.includes('*')) return false;
                if (!/\\[\\d+\\]/.test(t)) all = false;
            }
            return all || failed !== null;
        }""",
        timeout=timeout,
        polling=200,
    )


def outputs_text(page) -> str:
    """The text of every output area (not the lessons' own prose, which may well
    mention "Error displaying widget" when it explains what can go wrong)."""
    return "\n".join(page.locator(".jp-OutputArea").all_inner_texts())


def page_problems(page, grace: float = 10.0) -> list[str]:
    """What a student would see go wrong on this page, after a grace period.

    Waits up to ``grace`` seconds for "Loading widget..." to go away, then reports
    widget failure text, plain-text widget reprs and error outputs.
    """
    deadline = time.monotonic() + grace
    while time.monotonic() < deadline:
        if "Loading widget..." not in outputs_text(page):
            break
        time.sleep(0.25)
    problems = []
    text = outputs_text(page)
    for bad in WIDGET_FAILURE_TEXT:
        if bad in text:
            problems.append(f"page shows {bad!r}")
    # Plain-text outputs: a widget repr there means the widget did not render.
    plain = page.eval_on_selector_all(
        '.jp-OutputArea-output[data-mime-type="text/plain"], '
        '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stdout"]',
        "els => els.map(e => e.innerText)",
    )
    for out in plain:
        m = WIDGET_REPR.search(out)
        if m:
            problems.append(f"widget shown as text: {out.strip()[:120]!r}")
    errors = page.eval_on_selector_all(
        '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"], '
        ".jp-RenderedText[data-mime-type='application/vnd.jupyter.error']",
        "els => els.map(e => e.innerText)",
    )
    for out in errors:
        if TRACEBACK.search(out):
            problems.append(f"error output: {out.strip()[:300]!r}")
    problems += log_console_problems(page)
    return problems


def wait_log_console_count(page, timeout: float = 20.0) -> str:
    """Wait until the status bar's log item counts a message; returns its count."""
    item = page.locator(".jp-LogConsoleStatusItem")
    deadline = time.monotonic() + timeout
    count = ""
    while time.monotonic() < deadline:
        if item.count() and item.first.is_visible():
            count = item.first.inner_text().strip()
            if count and count != "0":
                return count
        time.sleep(0.25)
    return count


def log_console_problems(page) -> list[str]:
    """JupyterLab's log console: where output and errors of widget callbacks go.

    A callback that raises shows nothing in the notebook, only a count on the status
    bar's log item; when there is one, open the log console and report its text.
    """
    item = page.locator(".jp-LogConsoleStatusItem")
    if item.count() == 0 or not item.first.is_visible():
        return []
    count = item.first.inner_text().strip()
    if not count or count == "0":
        return []
    item.first.click()
    panel = page.locator(".jp-LogConsolePanel")
    try:
        panel.first.wait_for(state="visible", timeout=5000)
        page.wait_for_timeout(300)
        text = panel.first.inner_text()
    except Exception:
        text = "(log console did not open)"
    text = re.sub(r"\s+", " ", text).strip()
    return [f"log console has {count} message(s) (a widget callback?): {text[-400:]!r}"]


# -- figures and sliders -------------------------------------------------------------------


# Where a figure is drawn: an app's live canvas (ipycanvas, one <canvas> of class
# p2-canvas). The lessons' still pictures are images, not canvases.
FIGURE_CANVAS = "canvas.p2-canvas"


def figure_canvas(scope, cls: str):
    """The canvas of the figure carrying CSS class ``cls`` (first match): the app's
    ``<canvas class="p2-canvas cls">`` or a canvas inside an element of that class."""
    return scope.locator(f"canvas.{cls}, .{cls} canvas").first


# Pixels are compared on a small copy: reading back a whole 2560x1120 slide with
# getImageData costs tens of ms per poll. The copy is drawn with high-quality
# smoothing, so that a change of a few source pixels still changes the copy.
DIGEST_WIDTH = 256
CANVAS_HASH_JS = (
    """c => {
    if (!c.width || !c.height) return 'empty';
    const W = Math.min(c.width, %d), H = Math.max(1, Math.round(c.height * W / c.width));
    const small = (window.__p2_digest_canvas ||= document.createElement('canvas'));
    small.width = W; small.height = H;
    const ctx = small.getContext('2d', { willReadFrequently: true });
    ctx.imageSmoothingEnabled = true;
    ctx.imageSmoothingQuality = 'high';
    ctx.clearRect(0, 0, W, H);
    ctx.drawImage(c, 0, 0, W, H);
    const d = ctx.getImageData(0, 0, W, H).data;
    const u = new Uint32Array(d.buffer);
    let h = 2166136261 >>> 0;
    for (let i = 0; i < u.length; i++) h = Math.imul(h ^ u[i], 16777619) >>> 0;
    return c.width + 'x' + c.height + ':' + h.toString(16);
}"""
    % DIGEST_WIDTH
)
# How many pixels of a (small copy of a) canvas are not transparent.
CANVAS_INK_JS = """c => {
    if (!c.width || !c.height) return 0;
    const W = Math.min(c.width, 128), H = Math.max(1, Math.round(c.height * W / c.width));
    const small = document.createElement('canvas');
    small.width = W; small.height = H;
    const ctx = small.getContext('2d');
    ctx.drawImage(c, 0, 0, W, H);
    const d = ctx.getImageData(0, 0, W, H).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
    return n;
}"""


def canvas_digest(locator) -> str:
    """Hash of a small copy of a canvas element's own pixels (``drawImage`` into a
    ~256-pixel-wide canvas, then ``getImageData``), not of a screenshot: a layout shift
    of a fraction of a pixel changes a screenshot but not the canvas."""
    return locator.evaluate(CANVAS_HASH_JS)


def canvas_ink(locator) -> int:
    """How many pixels of a small copy of the canvas are painted (0: blank)."""
    return locator.evaluate(CANVAS_INK_JS)


def wait_pixels_change(locator, before: str, timeout: float = 10.0) -> str:
    """Poll the canvas ``locator`` until its pixels differ from digest ``before``."""
    deadline = time.monotonic() + timeout
    digest = before
    while time.monotonic() < deadline:
        digest = canvas_digest(locator)
        if digest != before:
            return digest
        time.sleep(0.15)
    return digest


def wait_pixels_stable(locator, quiet: float = 0.3, timeout: float = 8.0) -> str:
    """Poll until two digests ``quiet`` seconds apart agree (redraws have landed)."""
    deadline = time.monotonic() + timeout
    last = canvas_digest(locator)
    while time.monotonic() < deadline:
        time.sleep(quiet)
        now = canvas_digest(locator)
        if now == last:
            return now
        last = now
    return last


def press_slider(scope, cls: str, key: str, times: int = 1) -> None:
    """Focus the handle of the slider with CSS class ``cls`` and press ``key``."""
    handle = scope.locator(f".{cls} .noUi-handle").first
    handle.focus()
    for _ in range(times):
        handle.press(key)


NUMBER = re.compile(r"[-−+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-−+]?\d+|\s*[×x]\s*10[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)?")
_SUP = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+")


def parse_number(s: str) -> float:
    """Parse one displayed number, with unicode minus and ×10⁻ⁿ forms.

    >>> parse_number("−0.25"), parse_number("1.5e-3"), parse_number("2.0 × 10⁻¹⁶")
    (-0.25, 0.0015, 2e-16)
    """
    s = s.strip().replace("−", "-")
    m = re.match(r"^([-+]?[\d.]+)\s*[×x]\s*10([⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)$", s)
    if m:
        return float(m.group(1)) * 10 ** int(m.group(2).translate(_SUP))
    return float(s)


def numbers_in(text: str) -> list[float]:
    """All numbers in a readout.

    >>> numbers_in("r(θ) = −0.50, S = [[1.0, 2e-3]]")
    [-0.5, 1.0, 0.002]
    """
    text = re.sub(r"[A-Za-zθ]\(\s*[A-Za-zθ]\s*\)", " ", text)  # r(θ), R(θ): not numbers
    return [parse_number(m.group()) for m in NUMBER.finditer(text)]


def residual_in(text: str) -> float:
    """The residual r(θ) shown in a knob readout: the first number after ``r(θ)``.

    >>> residual_in("RᵀM = [[1, 2], [3, 4]]  r(θ) = −1.25")
    -1.25
    >>> residual_in("residual r = 3.0e-17")
    3e-17
    """
    m = re.search(r"(?:r\s*\(\s*θ\s*\)|residual|asymmetry)[^0-9−+\-.]*", text, re.I)
    if m is None:
        raise ValueError(f"no residual r(θ) in readout {text!r}")
    rest = text[m.end() :]
    # a label like "residual r =" : skip a lone variable name before the number
    rest = re.sub(r"^[A-Za-z]\w*\s*[=:]\s*", "", rest)
    n = NUMBER.search(rest)
    if n is None:
        raise ValueError(f"no number after residual in readout {text!r}")
    return parse_number(n.group())


def screenshots_dir() -> Path:
    d = Path(os.environ.get("POLAR2D_SCREENSHOTS", REPO / "artifacts" / "screenshots"))
    d.mkdir(parents=True, exist_ok=True)
    return d


# -- what a student does with the apps ------------------------------------------------------


def wait_for(predicate, timeout: float = 10.0) -> bool:
    """Poll ``predicate()`` until it is true (True) or ``timeout`` seconds pass (False)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.05)
    return False


def wait_text_change(locator, before: str, timeout: float = 10.0) -> str:
    """Poll ``locator``'s text until it differs from ``before``; returns the last text."""
    deadline = time.monotonic() + timeout
    text = before
    while time.monotonic() < deadline:
        text = locator.inner_text()
        if text != before:
            return text
        time.sleep(0.1)
    return text


def app_root(scope, figure_cls: str):
    """The smallest element around a figure of class ``figure_cls`` that also holds a
    slider: the app (a VBox) the figure belongs to."""
    fig = scope.locator(f".{figure_cls}").first
    return fig.locator(
        "xpath=ancestor::div[.//*[contains(concat(' ', normalize-space(@class), ' '),"
        " ' widget-slider ')]][1]"
    )


def settle(page, seconds: float = 0.4) -> None:
    """Let pending comm messages and redraws arrive."""
    page.wait_for_timeout(seconds * 1000)


def check_slider_moves_figure(
    page, app, slider_cls: str, figure_cls: str, key="ArrowRight", times=3
) -> tuple[str, str]:
    """Press ``key`` on the slider; assert the figure's pixels and the readout change.

    Returns the readout text before and after.
    """
    canvas = figure_canvas(app, figure_cls)
    canvas.wait_for(state="visible")
    readout = app.locator(".p2-readout").first
    before_px = wait_pixels_stable(canvas)
    before_txt = readout.inner_text() if readout.count() else ""
    press_slider(app, slider_cls, key, times)
    after_px = wait_pixels_change(canvas, before_px)
    assert after_px != before_px, f"{key} on .{slider_cls} did not change the .{figure_cls} pixels"
    after_txt = before_txt
    if before_txt:
        after_txt = wait_text_change(readout, before_txt)
        assert numbers_in(after_txt) != numbers_in(before_txt), (
            f"readout numbers did not change after moving .{slider_cls}: {before_txt!r}"
        )
    return before_txt, after_txt


def wait_message(scope, timeout: float = 10.0) -> str:
    """Poll until the ``.p2-message`` lines in ``scope`` say something; their text."""
    messages = scope.locator(".p2-message")
    deadline = time.monotonic() + timeout
    text = ""
    while time.monotonic() < deadline and not text:
        text = " ".join(t.strip() for t in messages.all_inner_texts()).strip()
        time.sleep(0.1)
    return text


def check_bad_entry(page, app, figure_cls: str, bad: str = "1.5x") -> str:
    """Type a malformed matrix entry + Enter: a message appears, the figure stays put."""
    canvas = figure_canvas(app, figure_cls)
    before_px = wait_pixels_stable(canvas)
    entry = app.locator(".p2-matrix-entry input, input.p2-matrix-entry").first
    entry.click()
    entry.fill(bad)
    entry.press("Enter")
    text = wait_message(app)
    assert text, f"typing {bad!r} + Enter into a matrix entry showed no .p2-message"
    settle(page, 0.8)
    assert canvas.is_visible(), f"the .{figure_cls} figure vanished after a bad entry"
    after_px = wait_pixels_stable(canvas)
    assert after_px == before_px, f"a bad entry {bad!r} changed the .{figure_cls} figure"
    return text


def check_knob_app(page, app, shoot=None) -> dict:
    """θ moves the figure and the readout; snap brings the residual to ~0; bad entry."""
    fig = "p2-knob-figure"
    if shoot:
        shoot("start")
    before, after = check_slider_moves_figure(page, app, "p2-theta", fig, "ArrowRight", 3)
    check_slider_moves_figure(page, app, "p2-theta", fig, "PageUp", 1)
    readout = app.locator(".p2-readout").first

    def residual_shown(text: str) -> float:
        # the number itself sits in a span of class p2-residual; else parse the readout
        span = app.locator(".p2-residual")
        return parse_number(span.first.inner_text()) if span.count() else residual_in(text)

    moved = readout.inner_text()
    r_moved = residual_shown(moved)
    canvas = figure_canvas(app, fig)
    px = wait_pixels_stable(canvas)
    app.locator(".p2-snap").first.click()
    snapped = wait_text_change(readout, moved)
    settle(page)
    snapped = readout.inner_text()
    r_snap = residual_shown(snapped)
    assert abs(r_moved) > 1e-3, f"θ moved off the knob but residual shown is {r_moved}: {moved!r}"
    assert abs(r_snap) <= 1e-3 * max(1.0, abs(r_moved)), (
        f"after snap the residual shown is {r_snap}, not ~0: {snapped!r}"
    )
    assert wait_pixels_change(canvas, px) != px, "snap did not redraw the knob figure"
    if shoot:
        shoot("snapped")
    # The shear's knob angle, atan2(-1, 2) = -26.565°, lies between slider steps: snap
    # must still show a residual of ~0 (the slider must not round θ away from θ*).
    preset = app.locator(".p2-preset select").first
    if preset.count() and "shear" in preset.locator("option").all_inner_texts():
        shown = readout.inner_text()
        preset.select_option(label="shear")
        shown = wait_text_change(readout, shown)
        app.locator(".p2-snap").first.click()
        wait_text_change(readout, shown)
        wait_pixels_stable(canvas)
        sheared = readout.inner_text()
        r_shear = residual_shown(sheared)
        if shoot:
            shoot("snapped-shear")
        assert abs(r_shear) <= 1e-3, (
            f"shear preset: after snap the residual shown is {r_shear}, not ~0: {sheared!r}"
        )
    message = check_bad_entry(page, app, fig)
    if shoot:
        shoot("bad-entry")
    return {"residual_moved": r_moved, "residual_snapped": r_snap, "message": message}


def check_interp_app(page, app, shoot=None) -> dict:
    """t moves the figure and the readout (by arrows, then to the end); bad entry."""
    fig = "p2-interp-figure"
    if shoot:
        shoot("start")
    check_slider_moves_figure(page, app, "p2-t", fig, "ArrowRight", 5)
    check_slider_moves_figure(page, app, "p2-t", fig, "PageUp", 2)
    if shoot:
        shoot("moved")
    message = check_bad_entry(page, app, fig)
    if shoot:
        shoot("bad-entry")
    return {"message": message}


SLIDER_FIGURE = {"p2-theta": "p2-knob-figure", "p2-t": "p2-interp-figure"}


def check_every_slider(page, scope="body") -> int:
    """Every θ/t slider on the page (lesson notebooks, Voilà) must move a figure of its app.

    The app of a slider is its nearest ancestor that holds an app canvas
    (``canvas.p2-canvas``); when that app has the slider's own figure
    (``p2-knob-figure`` for θ, ``p2-interp-figure`` for t) that figure must change,
    otherwise any figure of the app. A slider its app hides is not checked. Returns how
    many sliders were checked.
    """
    n = 0
    for slider_cls, figure_cls in SLIDER_FIGURE.items():
        sliders = page.locator(f"{scope} .{slider_cls}")
        for i in range(sliders.count()):
            slider = sliders.nth(i)
            if not slider.is_visible():  # hidden by its app (the deck, on a scene without it)
                continue
            app = slider.locator(
                "xpath=ancestor::div[.//canvas[contains(concat(' ', normalize-space(@class),"
                " ' '), ' p2-canvas ')]][1]"
            )
            if app.count() == 0:
                continue
            own = app.locator(f"canvas.{figure_cls}, .{figure_cls} canvas")
            figs = own if own.count() else app.locator(FIGURE_CANVAS)
            canvases = [figs.nth(j) for j in range(figs.count())]
            canvases[0].scroll_into_view_if_needed()
            before = [wait_pixels_stable(c) for c in canvases]
            handle = slider.locator(".noUi-handle").first
            changed = False
            for key in ("ArrowRight", "ArrowLeft"):  # at the right end? go the other way
                handle.focus()
                for _ in range(3):
                    handle.press(key)
                deadline = time.monotonic() + 10
                while time.monotonic() < deadline and not changed:
                    changed = any(
                        canvas_digest(c) != b for c, b in zip(canvases, before, strict=True)
                    )
                    time.sleep(0.15)
                if changed:
                    break
            assert changed, f"slider #{i} .{slider_cls} did not change a figure of its app"
            n += 1
    return n


# -- hands on the picture: dragging on an app canvas ------------------------------------------


def canvas_to_page(canvas, px: float, py: float) -> tuple[float, float]:
    """Picture pixels of an app canvas (its own width x height) to page CSS pixels.

    The browser scales the canvas to its box, so go through the bounding rect:
    ``x = rect.left + px * rect.width / canvas.width``.
    """
    canvas.scroll_into_view_if_needed()
    return tuple(
        canvas.evaluate(
            """(c, p) => { const r = c.getBoundingClientRect();
                return [r.left + p[0] * r.width / c.width,
                        r.top + p[1] * r.height / c.height]; }""",
            [float(px), float(py)],
        )
    )


def drag_on_canvas(page, canvas, start, end, steps: int = 12) -> None:
    """Press the mouse at picture pixel ``start``, move to ``end`` in ``steps``, release."""
    x0, y0 = canvas_to_page(canvas, *start)
    x1, y1 = canvas_to_page(canvas, *end)
    page.mouse.move(x0, y0)
    page.mouse.down()
    for k in range(1, steps + 1):
        f = k / steps
        page.mouse.move(x0 + f * (x1 - x0), y0 + f * (y1 - y0))
        page.wait_for_timeout(30)
    page.mouse.up()


def matrix_entries(scope) -> list[float]:
    """The values of the ``.p2-matrix-entry`` boxes in ``scope``, in page order."""
    boxes = scope.locator(".p2-matrix-entry input, input.p2-matrix-entry")
    return [parse_number(boxes.nth(i).input_value()) for i in range(boxes.count())]


def wait_change_then_still(read, before, quiet: float = 1.0, timeout: float = 15.0):
    """Poll ``read()`` until it differs from ``before``, then until it holds still for
    ``quiet`` seconds (the rest of a drag's messages have landed); returns the last value.
    """
    deadline = time.monotonic() + timeout
    now = before
    while time.monotonic() < deadline:
        now = read()
        if now != before:
            break
        time.sleep(0.1)
    still = time.monotonic()
    while time.monotonic() < deadline and time.monotonic() - still < quiet:
        time.sleep(0.2)
        later = read()
        if later != now:
            now, still = later, time.monotonic()
    return now


def wait_entries_change(scope, before: list[float], timeout: float = 15.0) -> list[float]:
    """Poll the matrix entries until they differ from ``before`` and hold still."""
    return wait_change_then_still(lambda: matrix_entries(scope), before, timeout=timeout)


def wait_kernel_quiet(page, quiet: float = 1.5, timeout: float = 90.0) -> float:
    """JupyterLab: wait until the kernel has been idle for ``quiet`` seconds in a row
    (it shows "busy" while it handles a widget's messages, e.g. a drag's mouse moves).
    Returns how long it took."""
    t0 = time.monotonic()
    deadline = t0 + timeout
    idle_since = None
    while time.monotonic() < deadline:
        if page.evaluate(KERNEL_IDLE_JS):
            idle_since = idle_since or time.monotonic()
            if time.monotonic() - idle_since >= quiet:
                break
        else:
            idle_since = None
        time.sleep(0.1)
    return time.monotonic() - t0


def wait_until(read, ok, timeout: float = 60.0, quiet: float = 3.0):
    """Poll ``read()`` until ``ok(value)``, or until ``timeout``; returns the last value.

    Without ``ok`` ever holding, it returns once the value has not changed for
    ``quiet`` seconds after ``timeout / 2`` (a drag whose last steps were lost). A
    drag step can take the kernel a good part of a second when the app paints its
    static picture again, so the timeout is generous.
    """
    deadline = time.monotonic() + timeout
    half = time.monotonic() + timeout / 2
    value = read()
    still = time.monotonic()
    while time.monotonic() < deadline:
        if ok(value):
            return value
        time.sleep(0.2)
        later = read()
        if later != value:
            value, still = later, time.monotonic()
        elif time.monotonic() > half and time.monotonic() - still > quiet:
            return value
    return value


# -- accessibility: axe-core, injected into the page ---------------------------------------

#: axe-core from npm (``make .venv/.installed-test`` runs ``npm ci --prefix tests/browser``)
AXE_JS = REPO / "tests" / "browser" / "node_modules" / "axe-core" / "axe.min.js"
#: the impacts that fail a check: a person using a screen reader or the keyboard is stuck
AXE_BLOCKING = ("critical", "serious")

_AXE_RUN_JS = """async ([include, exclude]) => {
  const context = include ? { include, exclude } : { exclude };
  const r = await axe.run(context, { resultTypes: ["violations"] });
  return r.violations.map(v => ({
    id: v.id, impact: v.impact, help: v.help,
    nodes: v.nodes.map(n => ({ target: n.target.join(" "), html: n.html.slice(0, 160),
                               why: (n.failureSummary || "").slice(0, 300) })) }));
}"""


def axe_problem() -> str | None:
    """Why axe-core cannot run here, or None."""
    if not AXE_JS.is_file():
        return (
            f"axe-core is not installed ({AXE_JS} is missing): run "
            "`npm ci --prefix tests/browser` (make .venv/.installed-test does)"
        )
    return None


def axe_violations(page, include=None, exclude=()) -> list[dict]:
    """axe-core's violations on ``page`` (in ``include``, a list of CSS selectors, or
    the whole page; ``exclude`` leaves selectors out): ``[{id, impact, help, nodes}]``,
    each node ``{target, html, why}``."""
    if not page.evaluate("() => typeof window.axe === 'object'"):
        page.add_script_tag(content=AXE_JS.read_text(encoding="utf-8"))
    inc = [[s] for s in include] if include else None
    return page.evaluate(_AXE_RUN_JS, [inc, [[s] for s in exclude]])


def blocking(violations, theirs=None) -> tuple[list[dict], list[dict]]:
    """``(ours, theirs)``: the critical and serious violations, split by ``theirs``
    (``violation, node -> reason or None``: a node that is another project's, with the
    reason why it is not fixed here). A violation keeps only the nodes of its side."""
    ours, known = [], []
    for v in violations:
        if v["impact"] not in AXE_BLOCKING:
            continue
        mine, other = [], []
        for n in v["nodes"]:
            reason = theirs(v, n) if theirs else None
            (other if reason else mine).append({**n, "reason": reason} if reason else n)
        if mine:
            ours.append({**v, "nodes": mine})
        if other:
            known.append({**v, "nodes": other})
    return ours, known


def axe_report(violations) -> str:
    """The violations as lines a person reads: rule, impact, count, the first nodes."""
    lines = []
    for v in violations:
        lines.append(f"{v['impact']} {v['id']} ({len(v['nodes'])}): {v['help']}")
        for n in v["nodes"][:4]:
            why = n.get("reason") or n["why"].replace("\n", " ")
            lines.append(f"    {n['target']}: {n['html'][:100]!r} -- {why[:160]}")
    return "\n".join(lines)

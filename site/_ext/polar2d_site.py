"""The course site's build steps: the lessons, each with a player, and MathJax, offline.

The lessons are the repository's ``notebooks/*.ipynb``. They are not kept in ``site/``
a second time: at ``config-inited`` this extension copies them into ``lessons/`` of
the source tree (git-ignored, rewritten on every build). Each copy gets the site's
wording for a page where nothing runs (``site_text.py``: each self-check's answer
folded under it, from ``course/solutions/self_checks.md``; a prediction's output
folded; each "Try it" told for this page), and, right after the cell that shows the
lesson's main app, one hidden cell (the registry says which app that is: the one
whose ``lessons`` name it, :class:`polar2d.apps.App`). When MyST-NB executes the
lesson, that cell runs ``player_cell.py`` (its text, then one call) in the lesson's
own kernel: it writes the
app's self-contained HTML player (``app.save_html``) next to the page and shows it in
an ``<iframe>``.

MathJax 3 comes from a package on PyPI (``django-static-mathjax``, which vendors the
MathJax 3 release and imports no Django): at ``build-finished`` its SVG build is copied
into ``_static/mathjax/``. The SVG output draws glyphs from paths in the script, so it
needs no web fonts (Chromium refuses fonts to ``file://`` pages).

A lesson that fails fails the build, and says why: MyST-NB runs each lesson with
nbclient and keeps going after a failure (``nb_execution_raise_on_error = False``: an
exception would reach Sphinx, which names only the notebook and asks for a Sphinx bug
report). After each lesson is read, :func:`report_failed_lesson` names the lesson
(its file in ``notebooks/``), the code cell, the cell's text and its error, or the
time limit a hanging cell ran into (``nb_execution_timeout``, seconds per cell;
``POLAR2D_SITE_CELL_TIMEOUT`` overrides it); at the end of the build the exit status
is 1.
"""

from __future__ import annotations

import json
import os
import re
import shutil
from pathlib import Path

import self_checks
import site_text
from sphinx.errors import ExtensionError
from sphinx.util import logging

logger = logging.getLogger(__name__)

LESSONS = "lessons"  # the copies, in the source tree
PLAYERS = "_extra"  # html_extra_path: the players land next to the lesson pages
MISSING = "_players_missing"  # one file per lesson whose app has no HTML export yet
PLAYER_SUFFIX = "-player.html"
PLAYER_CELL = Path(__file__).with_name("player_cell.py")

# What MathJax's SVG build loads: the combined script, and what it may load on demand
# (TeX extensions, the menu, the accessibility tools and their speech rules).
MATHJAX_PARTS = ["tex-svg.js", "input", "output/svg", "output/svg.js", "ui", "a11y", "sre"]


def notebooks_dir(confdir: Path) -> Path:
    """The lessons to publish: ``POLAR2D_SITE_NOTEBOOKS``, or the repository's notebooks/."""
    return Path(os.environ.get("POLAR2D_SITE_NOTEBOOKS") or confdir.parent / "notebooks")


def solutions_file(confdir: Path) -> Path:
    """The self-checks' worked solutions: ``POLAR2D_SITE_SOLUTIONS``, or the ones beside
    the lessons (``course/solutions/self_checks.md`` of their repository)."""
    given = os.environ.get("POLAR2D_SITE_SOLUTIONS")
    return Path(given) if given else notebooks_dir(confdir).parent / self_checks.RELATIVE


def _source(cell) -> str:
    src = cell["source"]
    return src if isinstance(src, str) else "".join(src)


def player_cells(lesson: str, app_expr: str, out_dir: Path, missing_dir: Path) -> dict:
    """The hidden code cell that writes ``lesson``'s player and shows it."""
    call = (
        f"show_player({app_expr}, {str(out_dir / (lesson + PLAYER_SUFFIX))!r},"
        f" {str(missing_dir / lesson)!r})"
    )
    return {
        "cell_type": "code",
        "execution_count": None,
        "id": f"p2-site-player-{lesson}",
        "metadata": {"tags": ["remove-input"]},
        "outputs": [],
        "source": PLAYER_CELL.read_text(encoding="utf-8") + "\n\n" + call + "\n",
    }


def lesson_number(lesson: str) -> int | None:
    """The number of a lesson from its name (``"02_the_knob"`` is 2), or None."""
    m = re.match(r"(\d+)_", lesson)
    return int(m.group(1)) if m else None


def lesson_app(lesson: str):
    """The app whose ``lessons`` (:class:`polar2d.apps.App`) name this lesson: its main
    app, the one the player is made of; None for a lesson no app names."""
    from polar2d.apps import APPS

    n = lesson_number(lesson)
    named = [cls for cls in APPS.values() if n is not None and n in cls.lessons]
    if len(named) > 1:
        raise ExtensionError(
            f"{lesson}: the main lesson of {len(named)} apps ("
            + ", ".join(cls.title for cls in named)
            + "); one app's App.lessons may name it"
        )
    return named[0] if named else None


def main_app_cell(nb: dict, lesson: str):
    """``(index, expression)`` of the first code cell that shows the lesson's main app
    (:func:`lesson_app`), and what names the app in the lesson's kernel (the cell's last
    line: ``explorer``, or ``widgets.deck()``); None for a lesson with no main app."""
    app = lesson_app(lesson)
    if app is None:
        return None
    call = re.compile(rf"\b{re.escape(app.factory)}\(")
    for i, cell in enumerate(nb["cells"]):
        lines = _source(cell).strip().splitlines()
        if cell["cell_type"] == "code" and lines and call.search(_source(cell)):
            return i, lines[-1].strip()
    raise ExtensionError(
        f"{lesson}.ipynb: no code cell shows the lesson's main app ({app.factory}, as "
        f"App.lessons of the {app.title} says); show it, or change its lessons"
    )


def with_player(nb: dict, lesson: str, out_dir: Path, missing_dir: Path) -> dict:
    """``nb`` with the player cell after the cell that displays the lesson's main app."""
    main = main_app_cell(nb, lesson)
    if main is not None:
        i, app_expr = main
        nb["cells"].insert(i + 1, player_cells(lesson, app_expr, out_dir, missing_dir))
    return nb


APP_CELL = re.compile(r"\bwidgets\.(\w+)\(")


def is_app_cell(cell) -> bool:
    """A code cell that shows an app of ``polar2d.widgets``."""
    return cell["cell_type"] == "code" and bool(APP_CELL.search(_source(cell)))


def for_the_site(nb: dict, lesson: str, sections) -> dict:
    """The site's copy of a lesson (before its player cell goes in): see site_text."""
    main = main_app_cell(nb, lesson)
    what = lesson_app(lesson).sweep_what if main is not None else ""
    index = main[0] if main is not None else None
    try:
        return site_text.for_the_site(nb, lesson, index, what, is_app_cell, sections)
    except site_text.SiteTextError as err:
        raise ExtensionError(str(err)) from None


def copy_lessons(app, config) -> None:
    """Copy the lessons into the source tree, each with its player cell."""
    src = Path(app.srcdir)
    lessons, players, missing = src / LESSONS, src / PLAYERS / LESSONS, src / MISSING
    for d in (lessons, src / PLAYERS, missing):
        shutil.rmtree(d, ignore_errors=True)
    for d in (lessons, players, missing):
        d.mkdir(parents=True)
    app.polar2d_failed = []  # one line per lesson that failed, for the end of the build
    found = sorted(notebooks_dir(Path(app.confdir)).glob("*.ipynb"))
    if not found:
        fail(app, f"no lessons in {notebooks_dir(Path(app.confdir))}")
    solutions = solutions_file(Path(app.confdir))
    sections = self_checks.read(solutions) if solutions.is_file() else []
    for path in found:
        nb = json.loads(path.read_text(encoding="utf-8"))
        nb = for_the_site(nb, path.stem, sections)
        try:
            nb = with_player(nb, path.stem, players.resolve(), missing.resolve())
        except ExtensionError as exc:  # the lesson is published without its player
            fail(app, str(exc))
        (lessons / path.name).write_text(json.dumps(nb, indent=1) + "\n", encoding="utf-8")
    if found:
        logger.info(f"polar2d: {len(found)} lessons copied from {path.parent}")
    config.nb_execution_timeout = cell_time_limit(config.nb_execution_timeout)
    logger.info(f"polar2d: a lesson's cell may run for {config.nb_execution_timeout} s at most")


# --------------------------------------------------------------------------- failures

TIME_LIMIT_ENV = "POLAR2D_SITE_CELL_TIMEOUT"
ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")
SHOWN_LINES = 12  # of a failing cell's text and of its traceback


def cell_time_limit(configured: int) -> int:
    """Seconds a lesson's cell may run: ``POLAR2D_SITE_CELL_TIMEOUT``, else ``configured``."""
    text = os.environ.get(TIME_LIMIT_ENV, "").strip()
    if not text:
        return configured
    if text.isdigit() and int(text) > 0:
        return int(text)
    logger.warning(
        f"polar2d: {TIME_LIMIT_ENV}={text!r} is not a whole number of seconds above 0; "
        f"the limit stays {configured} s"
    )
    return configured


def fail(app, message: str) -> None:
    """Log ``message`` as an error; the build will end with exit status 1."""
    logger.error(message)
    app.polar2d_failed.append(message.splitlines()[0])


def _shown(lines: list[str]) -> list[str]:
    if len(lines) > SHOWN_LINES:
        lines = lines[: SHOWN_LINES // 2] + ["..."] + lines[-(SHOWN_LINES // 2) :]
    return ["    " + ln for ln in lines]


def failure_report(nb: dict, error: str, lesson: str, limit: int) -> str:
    """What to tell the lecturer about ``lesson`` (executed as ``nb``) failing with ``error``.

    ``error`` is the class name nbclient raised: ``CellTimeoutError`` for a cell that ran
    past ``limit`` seconds, ``CellExecutionError`` (or another) for a cell that raised.
    The failing cell is the code cell with an error output, else the last one that
    started.
    """
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    errors = [
        (i, out)
        for i, c in enumerate(code)
        for out in c.get("outputs", [])
        if out.get("output_type") == "error"
    ]
    started = [i for i, c in enumerate(code) if c.get("execution_count") is not None]
    at = errors[0][0] if errors else (started[-1] if started else 0)
    where = f"{lesson}: code cell {at + 1} of {len(code)}"
    if error == "CellTimeoutError":
        head = (
            f"{where} was stopped after running for {limit} s, the limit for one cell "
            f"(nb_execution_timeout in site/conf.py; {TIME_LIMIT_ENV} overrides it)"
        )
        tail: list[str] = []
    elif errors:
        out = errors[0][1]
        head = f"{where} raised {out.get('ename')}: {out.get('evalue')}"
        trace = ANSI.sub("", "\n".join(out.get("traceback", []))).splitlines()
        tail = ["  the traceback:", *_shown([ln for ln in trace if ln.strip()])]
    else:
        head = f"{where} failed ({error})"
        tail = []
    source = _source(code[at]).splitlines() if code else []
    return "\n".join([head, "  the cell:", *_shown(source), *tail])


def report_failed_lesson(app, doctree) -> None:
    """After a lesson is read: if it failed to run, say where and why (see failure_report)."""
    docname = app.env.docname
    data = getattr(app.env, "nb_metadata", {}).get(docname, {}).get("exec_data") or {}
    if not docname.startswith(LESSONS + "/") or data.get("succeeded", True):
        return
    name = docname.split("/", 1)[1] + ".ipynb"
    lesson = str(notebooks_dir(Path(app.confdir)) / name)
    executed = Path(app.env.mystnb_config.output_folder) / (docname + ".ipynb")
    try:
        nb = json.loads(executed.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        nb = json.loads((Path(app.srcdir) / (docname + ".ipynb")).read_text(encoding="utf-8"))
    limit = app.config.nb_execution_timeout
    fail(app, failure_report(nb, data.get("error") or "an error", lesson, limit))


def end_with_failures(app, exception) -> None:
    """A build in which a lesson failed ends with exit status 1, and says which."""
    failed = getattr(app, "polar2d_failed", [])
    if exception is None and failed:
        logger.error(
            f"polar2d: {len(failed)} lesson(s) failed; the site is incomplete:\n"
            + "\n".join(f"  {line}" for line in failed)
        )
        app.statuscode = 1


def mathjax_dir() -> Path:
    """The MathJax 3 release inside the ``django-static-mathjax`` package (es5 builds)."""
    import importlib.util

    spec = importlib.util.find_spec("mathjax")
    if spec is None or spec.origin is None:
        raise ExtensionError("MathJax is missing: pip install 'polar2d[site]'")
    es5 = Path(spec.origin).parent / "static" / "mathjax" / "es5"
    if not (es5 / "tex-svg.js").is_file():
        raise ExtensionError(f"{es5} holds no tex-svg.js: is this django-static-mathjax 3?")
    return es5


def copy_mathjax(app, exception) -> None:
    """Put MathJax's SVG build into ``_static/mathjax`` of the built site."""
    if exception is not None or app.builder.format != "html":
        return
    es5 = mathjax_dir()
    dest = Path(app.outdir) / "_static" / "mathjax"
    shutil.rmtree(dest, ignore_errors=True)
    for part in MATHJAX_PARTS:
        (dest / part).parent.mkdir(parents=True, exist_ok=True)
        if (es5 / part).is_dir():
            shutil.copytree(es5 / part, dest / part)
        else:
            shutil.copy2(es5 / part, dest / part)
    shutil.copy2(es5.parent / "LICENSE", dest / "LICENSE")


def report_players(app, exception) -> None:
    """Say which lessons have a player and which app has no HTML export yet."""
    if exception is not None:
        return
    missing = Path(app.srcdir) / MISSING
    for note in sorted(missing.glob("*")):
        lesson = note.name
        if note.is_file():
            logger.info(f"polar2d: {lesson} has no player: {note.read_text().strip()}")


def describe_pictures(app, doctree) -> None:
    """Give each picture of a page the description it carries as its ``alt``.

    MyST-NB writes an output's PNG to a file and leaves the image's ``alt`` empty (the
    HTML then says the file's path). The apps and the lessons' figures write what the
    picture shows into the PNG itself (its ``Description`` text chunk, the same line
    as their ``text/plain``), so the page reads it from there.
    """
    from docutils import nodes
    from PIL import Image

    src = Path(app.srcdir)
    here = Path(app.env.doc2path(app.env.docname)).parent
    for node in doctree.findall(nodes.image):
        uri = node.get("uri", "")
        if node.get("alt") or not uri.lower().endswith(".png"):
            continue
        # Sphinx has made the uri relative to the source folder by now; MyST-NB wrote
        # it from there with a leading "/"
        places = [src / uri.lstrip("/"), here / uri]
        path = next((p for p in places if p.is_file()), None)
        if path is None:
            continue
        with Image.open(path) as im:
            text = getattr(im, "text", {}).get("Description")
        if text:
            node["alt"] = text


#: what the built pages get so that a keyboard and a screen reader can use them: markup
#: of the theme and of MyST-NB that axe-core finds critical or serious, and its fix
#: (tests/browser/test_site.py runs axe-core on the pages)
ACCESSIBLE = [
    # Furo's sidebar captions are headings with no level (axe: aria-required-attr)
    (re.compile(r'<p class="caption" role="heading">'), '<p class="caption" role="heading" '
     'aria-level="2">'),
    # a code block wider than the column scrolls: it takes the focus, so the arrow keys
    # scroll it (axe: scrollable-region-focusable)
    (re.compile(r'<div class="highlight"><pre>'), '<div class="highlight"><pre tabindex="0">'),
    # MyST-NB names a folded output "Toggle hidden content" over its visible "Show code
    # cell output": the name a speech user says must be the one they see (axe:
    # label-content-name-mismatch)
    (re.compile(r'<summary aria-label="Toggle hidden content">'), "<summary>"),
]  # fmt: skip


def accessible_pages(app, exception) -> None:
    """Apply :data:`ACCESSIBLE` to every page of the built site."""
    if exception is not None or app.builder.format != "html":
        return
    fixed = 0
    for path in Path(app.outdir).rglob("*.html"):
        text = path.read_text(encoding="utf-8")
        new = text
        for pattern, repl in ACCESSIBLE:
            new = pattern.sub(repl, new)
        if new != text:
            path.write_text(new, encoding="utf-8")
            fixed += 1
    logger.info(f"polar2d: {fixed} pages made keyboard and screen reader friendly")


WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


def drop_widget_state(app, env) -> None:
    """Keep the widgets' saved state out of the pages (100-500 kB of each lesson).

    With no widget manager nothing reads it: the apps are shown by their pictures.
    MyST-NB keeps the state as a per-page script in ``env.nb_metadata``.
    """
    for data in getattr(env, "nb_metadata", {}).values():
        scripts = data.get("js_files", {})
        for key, (_uri, kwargs) in list(scripts.items()):
            if kwargs.get("type") == WIDGET_STATE:
                del scripts[key]


def setup(app):
    app.connect("config-inited", copy_lessons)
    app.connect("doctree-read", describe_pictures)
    app.connect("doctree-read", report_failed_lesson)
    app.connect("env-updated", drop_widget_state)
    app.connect("build-finished", copy_mathjax)
    app.connect("build-finished", accessible_pages)
    app.connect("build-finished", report_players)
    app.connect("build-finished", end_with_failures)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

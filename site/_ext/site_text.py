"""The lessons' words for a static page: what the course site changes in its copies.

In JupyterLab a lesson asks the student to drag, type, press and run; on the site no
cell runs and every app is a picture (with a player for the lesson's main app). The
site's copy of a lesson (:func:`for_the_site`) therefore:

- folds each self-check's answer under its question: the cell stays, as the student
  would fill it in, its "not answered yet" output goes, and a fold follows with the
  worked solution, the accepted answers and the usual mistakes, generated from
  ``course/solutions/self_checks.md`` (:mod:`self_checks`), the file the test-suite
  holds against the checkers;
- folds the output of a cell that answers a prediction ("Predict" right above it), as
  the notebook keeps it hidden until the cell is run;
- turns each "Try it" into what this page can do: the player, where the section's app
  has one, and the live lesson's instructions folded under "In the live lesson";
- puts in a cell's own wording for the site, where the notebook keeps it in the cell's
  metadata, ``{"polar2d": {"site": {"live sentence": "site sentence"}}}``: a live
  sentence that is no longer in the cell is an error, so the two cannot drift apart.

Nothing here imports Sphinx; :func:`app_player_words` asks polar2d which app a cell
shows.
"""

from __future__ import annotations

import copy
import re

import self_checks

__all__ = ["for_the_site", "LIVE_ONLY", "TRY_IT", "SiteTextError"]

#: what starts a "Try it" paragraph in a lesson's blockquotes
TRY_IT = re.compile(r"^(?:> )?\*\*(?:Try it|Turn the view)[.:]\*\*")
#: words that ask for something only a running lesson does (used by the tests)
LIVE_ONLY = re.compile(
    r"\b(?:drag|press|tick|type (?:into|your|a matrix)|choose (?:\*\*|the preset|a preset)"
    r"|pick (?:the|a) (?:family|preset)|click|shift \+ enter|run (?:the|this|each) cells?"
    r"|replace each)\b",
    re.I,
)
#: a labelled paragraph of a blockquote: ``> **Predict.**``, ``> **Try it.**``
LABEL = re.compile(r"^> \*\*[A-Z][\w ]*[.:]\*\*")
LIVE_FOLD = '<details class="p2-live">\n<summary>In the live lesson</summary>'
LIVE_PAGE = "../live.md"


class SiteTextError(ValueError):
    """A lesson's site wording no longer fits the lesson (the build stops on it)."""


def _source(cell) -> str:
    src = cell["source"]
    return src if isinstance(src, str) else "".join(src)


def _set(cell, text: str) -> None:
    cell["source"] = text


def _tags(cell) -> list:
    return cell.setdefault("metadata", {}).setdefault("tags", [])


def _checker_call(src: str):
    """The checker a self-check cell ends by calling (``check_...``), or None."""
    lines = [ln for ln in src.strip().splitlines() if ln.strip()]
    m = re.match(r"(check_\w+)\(", lines[-1].strip()) if lines else None
    return m.group(1) if m else None


# -- the cell's own wording


def own_wording(cell, where: str) -> None:
    """Put in the sentences a cell's metadata gives for the site."""
    pairs = cell.get("metadata", {}).get("polar2d", {}).get("site", {})
    text = _source(cell)
    for live, static in pairs.items():
        if live not in text:
            raise SiteTextError(
                f"{where}: the site wording replaces {live[:60]!r}, which the cell no "
                "longer says; update the cell's metadata polar2d.site"
            )
        text = text.replace(live, static)
    _set(cell, text)


# -- Try it


def try_it(text: str, here: str) -> str:
    """``text`` with each "Try it" told for this page, the live instructions folded.

    A "Try it" runs from its ``> **Try it.**`` line (or ``**Try it:**`` outside a
    blockquote) to the next labelled paragraph (``> **Predict.**``) or the end of its
    blockquote (paragraph); ``here`` is what this page can do instead.
    """
    out, run = [], []
    quoted = True

    def flush():
        if not run:
            return
        while run and run[-1].strip() in ("", ">"):
            run.pop()
        while out and out[-1].strip() == ">":  # the quote's separator before it
            out.pop()
        out.extend(["", here, "", LIVE_FOLD, "", *run])
        out.extend(["", "</details>", ""])
        run.clear()

    for line in text.split("\n"):
        if TRY_IT.match(line):
            quoted = line.startswith(">")
            run.append(line)
            continue
        goes_on = line.startswith(">") and not LABEL.match(line) if quoted else line.strip()
        if run and goes_on:
            run.append(line)
            continue
        flush()
        out.append(line)
    flush()
    return re.sub(r"\n{3,}", "\n\n", "\n".join(out)).strip("\n")


# -- the whole lesson


def app_cells(nb, is_app):
    return [i for i, c in enumerate(nb["cells"]) if c["cell_type"] == "code" and is_app(c)]


def _section_app(nb, i, apps):
    """The app a markdown cell's "Try it" is about: the first app after it in its ``##``
    section, or else the last one above it there (as tests/lesson_text.py reads it)."""
    cells = nb["cells"]

    def heading(k):
        return cells[k]["cell_type"] == "markdown" and _source(cells[k]).startswith("## ")

    start = next((k for k in range(i, -1, -1) if heading(k)), 0)
    end = next((k for k in range(i + 1, len(cells)) if heading(k)), len(cells))
    after = [k for k in apps if i < k < end]
    before = [k for k in apps if start <= k < i]
    return after[0] if after else (before[-1] if before else None)


def here_words(app_index, main_index, i, sweep_what):
    """What a "Try it" at cell ``i`` can do on the page instead (a quoted paragraph)."""
    if app_index is not None and app_index == main_index:
        where = "below" if app_index > i else "above"
        return (
            f"> **Try it on this page.** The app {where} is a picture of its start, and the "
            f"player under it sweeps {sweep_what}: drag the player's slider, or press its "
            "Play, and watch. The rest needs the app's own controls: "
            f"[run the lesson live]({LIVE_PAGE})."
        )
    return (
        "> **Try it in the live lesson.** Here the app is a picture of its start, and "
        f"this needs its own controls: [run the lesson live]({LIVE_PAGE})."
    )


def for_the_site(nb: dict, lesson: str, main_index, sweep_what: str, is_app, sections):
    """The site's copy of lesson ``nb`` (a new dict; ``nb`` is left as it was).

    ``main_index`` is the cell of the lesson's main app (the one with a player), or None;
    ``sweep_what`` what its player sweeps; ``is_app(cell)`` tells an app cell;
    ``sections`` the solutions' sections (:func:`self_checks.read`).
    """
    nb = copy.deepcopy(nb)
    cells = nb["cells"]
    apps = app_cells(nb, is_app)
    for i, cell in enumerate(cells):
        where = f"{lesson}.ipynb, cell {i}"
        if cell["cell_type"] == "markdown":
            own_wording(cell, where)
            text = _source(cell)
            if any(TRY_IT.match(line) for line in text.split("\n")):
                here = here_words(_section_app(nb, i, apps), main_index, i, sweep_what)
                _set(cell, try_it(text, here))
        elif i and cells[i - 1]["cell_type"] == "markdown" and i not in apps:
            # the cell that prints what its prediction asked (not a figure beside it)
            if "**Predict.**" in _source(cells[i - 1]) and "print(" in _source(cell):
                _tags(cell).append("hide-output")
    found = {(s.notebook, s.checker): s for s in sections}
    out = []
    for cell in cells:
        out.append(cell)
        checker = cell["cell_type"] == "code" and _checker_call(_source(cell))
        if not checker:
            continue
        section = found.get((f"{lesson}.ipynb", checker))
        if section is None:
            raise SiteTextError(
                f"{lesson}.ipynb calls {checker}, which course/solutions/self_checks.md "
                "has no section for"
            )
        _tags(cell).append("remove-output")
        out.append(
            {
                "cell_type": "markdown",
                "id": f"p2-site-reveal-{len(out)}",
                "metadata": {},
                "source": self_checks.reveal_markdown(section),
            }
        )
    nb["cells"] = out
    return nb

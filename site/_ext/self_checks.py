"""The self-checks' worked solutions, read from ``course/solutions/self_checks.md``.

One file says, for every self-check of the lessons, how it is solved, which answers
the checker accepts and the usual wrong answers with what the checker replies. Two
readers use it, through :func:`parse`:

- ``tests/test_solutions.py`` runs every stated answer and mistake through the lesson's
  own cell and checker, so the file and the checkers cannot disagree;
- the course site (``polar2d_site.py``), where no cell runs, folds each question's
  solution under it (:func:`reveal_markdown`): the worked solution, the accepted
  answers and a table of the usual mistakes, as a book of worked solutions does. The
  notes for the lecturer (``*For the lecturer:*``) and the test's own lines
  (``- Computed:``) stay out.

Nothing here imports Sphinx or polar2d.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["Entry", "Section", "parse", "read", "reveal_markdown", "SOLUTIONS", "RELATIVE"]

#: where the file is in the repository, and so beside the site
RELATIVE = Path("course", "solutions", "self_checks.md")
SOLUTIONS = Path(__file__).resolve().parents[2] / RELATIVE

CELL = re.compile(r"^Cell: `([^`]+)` · `([^`]+)` · `([^`]+)`$")
ANSWER = re.compile(r"^- Answer: `([^`]+)`(.*)$")
COMPUTED = re.compile(r"computed: `([^`]+)`")
NUMBER = re.compile(r"^- Computed: `([^`]+)` = `([^`]+)`")
CODE_MISTAKE = re.compile(r"^Mistake: (.+) → “(.+)”$")
FENCE = "```"
#: the lecturer's words in a mistake's description, not a student's
FOR_THE_LECTURER = re.compile(r"^\*(?:not told apart|misdiagnosis):?\*:?\s*")


@dataclass
class Entry:
    kind: str  # "answer", "mistake", or "computed": a number of the worked solution
    typed: str  # the literal, or a code block for the placeholder line
    code: bool
    line: int
    computed: str | None = None
    says: str | None = None
    note: str = ""  # an answer's remark, or what the mistake is


@dataclass
class Section:
    notebook: str
    placeholder: str
    checker: str
    line: int
    entries: list = field(default_factory=list)
    solution: list = field(default_factory=list)  # the worked solution's paragraphs


def _fenced(lines, i):
    """The code of the fenced block that starts at line ``i`` (or after blank lines)."""
    while not lines[i].strip():
        i += 1
    assert lines[i].startswith(FENCE), f"line {i + 1}: a ```python block should follow"
    end = lines.index(FENCE, i + 1)
    return "\n".join(lines[i + 1 : end])


def _cells(row):
    """The cells of a Markdown table row; ``\\|`` is a literal bar."""
    parts = re.split(r"(?<!\\)\|", row.strip())[1:-1]
    return [p.strip().replace("\\|", "|") for p in parts]


def _unquote(text, line):
    m = re.fullmatch(r"“(.+)”", text)
    assert m, f"line {line}: the checker's reply should be quoted “…”"
    return m.group(1)


def _answer_note(rest):
    """An answer line's remark, without the expression it was computed with."""
    note = COMPUTED.sub("", rest).strip().lstrip("—").strip().rstrip(";").strip()
    return note.rstrip(";").strip()


def _solution(lines):
    """The worked solution: from ``*Solution.*`` on, without the lecturer's notes."""
    text = "\n".join(lines).strip()
    if "*Solution.*" not in text:
        return []
    text = text[text.index("*Solution.*") :]
    paragraphs = re.split(r"\n\s*\n", text)
    return [p for p in paragraphs if p.strip() and not p.startswith("*For the lecturer:*")]


def parse(text):
    """The sections of the solutions file, each with its entries and its solution."""
    sections = []
    prose = None  # the lines of the current section before its first entry
    lines = text.splitlines()
    for i, line in enumerate(lines):
        n = i + 1
        if m := CELL.match(line):
            sections.append(Section(*m.groups(), line=n))
            prose = []
            continue
        if not sections:
            continue
        entries = sections[-1].entries
        if line == "Answer:":
            entries.append(Entry("answer", _fenced(lines, i + 1), True, n))
        elif m := ANSWER.match(line):
            computed = COMPUTED.search(m.group(2))
            entries.append(
                Entry(
                    "answer", m.group(1), False, n, computed and computed.group(1),
                    note=_answer_note(m.group(2)),
                )
            )  # fmt: skip
        elif m := NUMBER.match(line):
            entries.append(Entry("computed", m.group(1), False, n, m.group(2)))
        elif m := CODE_MISTAKE.match(line):
            code = _fenced(lines, i + 1)
            entries.append(Entry("mistake", code, True, n, None, m.group(2), note=m.group(1)))
        elif line.startswith("| `"):
            typed, mistake, computed, says = _cells(line)
            assert typed.startswith("`") and typed.endswith("`"), f"line {n}: {typed}"
            computed = None if computed == "—" else computed.strip("`")
            entries.append(
                Entry("mistake", typed[1:-1], False, n, computed, _unquote(says, n), note=mistake)
            )
        else:  # a line meant for the test that it cannot read must not be skipped
            assert not re.match(r"(- )?(Answer|Computed|Mistake)\b", line), f"line {n}: {line}"
            if prose is not None:
                prose.append(line)
            continue
        if prose is not None:  # the first entry ends the worked solution
            sections[-1].solution = _solution(prose)
            prose = None
    return sections


def read(path=SOLUTIONS):
    return parse(Path(path).read_text(encoding="utf-8"))


# -- the site's fold under each question


def _inline(code):
    """``code`` as inline Markdown code (backticks inside get a longer fence)."""
    fence = "``" if "`" in code else "`"
    pad = " " if fence == "``" else ""
    return f"{fence}{pad}{code}{pad}{fence}"


def _cell_text(text):
    """Text for one cell of a Markdown table (a bar is escaped)."""
    return text.replace("|", "\\|")


def _quoted(says):
    """The checker's reply in quotes; a reply quoted from its beginning ends in " …"."""
    if says.endswith("…"):
        says = says[:-1].rstrip() + " …"
    return f"“{says}”"


def _mistake(note):
    note = FOR_THE_LECTURER.sub("", note.strip())
    return note[:1].upper() + note[1:] if note else note


SUMMARY = "The answer, worked out, and the usual mistakes"


def reveal_markdown(section):
    """The Markdown of the fold the site puts under a self-check: closed until opened.

    It holds the worked solution, the answers the checker accepts and the usual wrong
    answers with the reply each gets (the reply's beginning, as the file quotes it).
    """
    out = [f'<details class="p2-reveal">\n<summary>{SUMMARY}</summary>', ""]
    out += [p + "\n" for p in section.solution]
    answers = [e for e in section.entries if e.kind == "answer"]
    code = [e for e in answers if e.code]
    typed = [e for e in answers if not e.code]
    if typed:
        forms = [_inline(e.typed) + (f" ({e.note})" if e.note else "") for e in typed]
        out.append("**Accepted:** " + ", ".join(forms) + ".\n")
    for e in code:
        out += ["**A solution:**", "", f"{FENCE}python", e.typed, FENCE, ""]
    mistakes = [e for e in section.entries if e.kind == "mistake"]
    rows = [e for e in mistakes if not e.code]
    if rows:
        out += ["**The usual mistakes**", ""]
        out += ["| typed | the mistake | the check says |", "|---|---|---|"]
        out += [
            f"| {_cell_text(_inline(e.typed))} | {_cell_text(_mistake(e.note))} | "
            f"{_cell_text(_quoted(e.says))} |"
            for e in rows
        ]
        out.append("")
    blocks = [e for e in mistakes if e.code]
    if blocks:
        out += ["**The usual mistakes**", ""] if not rows else []
        for e in blocks:
            out += [f"- {_mistake(e.note)}: the check says {_quoted(e.says)}", ""]
            out += [f"  {FENCE}python", *(f"  {ln}" for ln in e.typed.splitlines()), f"  {FENCE}"]
            out.append("")
    out.append("</details>")
    return "\n".join(out) + "\n"

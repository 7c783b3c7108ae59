"""The documents a reader or a package index sees, and the conventions of a kept project.

- No ticket numbers or stage names ("issue 17", "items 1-6", "round 3") in what a user
  reads: the README, docs/, course/, the lessons, the site, the package's own text.
- CHANGELOG.md by version, newest first, the newest being the package's version;
  ``--version``; CITATION.cff and the package agreeing; CONTRIBUTING.md naming files
  that exist; the pre-commit hooks running what ``make check`` lints.
- The package's metadata: project URLs that are URLs (or none), a long description with
  no link into files an index does not have, and the README's own links resolving in
  the repository.
"""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path

import pytest
import yaml

import polar2d
from polar2d.__main__ import main

from .test_packaging import pyproject

ROOT = Path(__file__).resolve().parents[1]

# what a user reads: documents, lessons, the site's pages, and the package's own text
# (its messages and docstrings, which help() and ?? show)
USER_FACING = [
    "README.md", "CHANGELOG.md", "CONTRIBUTING.md", "CITATION.cff", "docs/**/*.md",
    "course/**/*.md", "course/**/*.py", "course/**/*.ipynb", "notebooks/*.ipynb",
    "site/*.md", "site/conf.py", "site/_ext/*.py", "polar2d/**/*.py", "etc/**/*",
]  # fmt: skip
INTERNAL = re.compile(r"\b(issues?|items?|rounds?|tickets?)\s+#?\d+", re.I)


def user_facing_files() -> list[Path]:
    found = {p for pattern in USER_FACING for p in ROOT.glob(pattern) if p.is_file()}
    return sorted(p for p in found if "__pycache__" not in p.parts)


def test_user_facing_text_cites_no_internal_numbers():
    files = user_facing_files()
    assert len(files) > 60 and ROOT / "docs" / "performance.md" in files
    found = []
    for path in files:
        text = path.read_text(encoding="utf-8", errors="replace")
        for m in INTERNAL.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            found.append(f"{path.relative_to(ROOT)}:{line}: {m.group(0)!r}")
    assert not found, "say what changed by version (CHANGELOG.md) instead:\n" + "\n".join(found)


@pytest.mark.parametrize("text", ["as in issue 17", "items 1-6", "Round 3 (x)", "issue #4"])
def test_the_check_sees_them(text):
    assert INTERNAL.search(text)


# --------------------------------------------------------------------------- versions


def release(version: str) -> str:
    """``0.4.0.dev0`` -> ``0.4.0``: the version being prepared."""
    return re.match(r"\d+(\.\d+)*", version).group(0)


def changelog_versions() -> list[str]:
    text = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    return re.findall(r"^## (\d+\.\d+\.\d+)\b", text, re.M)


def test_the_changelog_is_by_version_newest_first():
    versions = changelog_versions()
    assert len(versions) >= 4, versions
    as_tuples = [tuple(map(int, v.split("."))) for v in versions]
    assert as_tuples == sorted(as_tuples, reverse=True) and len(set(as_tuples)) == len(versions)
    assert versions[0] == release(polar2d.__version__)
    text = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    for section in re.split(r"^## ", text, flags=re.M)[1:]:
        assert re.search(r"^- ", section, re.M), section[:60]  # each says what changed


def test_version_option(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out == f"polar2d {polar2d.__version__}\n"


def test_citation_agrees_with_the_package():
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    assert cff["cff-version"] == "1.2.0" and cff["type"] == "software"
    for key in ("message", "title", "abstract", "authors"):
        assert cff[key], key
    assert all(a.get("name") or a.get("family-names") for a in cff["authors"])
    assert str(cff["version"]) == polar2d.__version__
    assert cff["license"] == pyproject()["project"]["license"]
    assert "repository-code" not in cff or cff["repository-code"].startswith("https://")


# --------------------------------------------------------------------------- contributing


def test_contributing_says_how_to_add_a_lesson_an_app_and_a_translation():
    text = (ROOT / "CONTRIBUTING.md").read_text(encoding="utf-8")
    headings = re.findall(r"^## (.+)$", text, re.M)
    for wanted in ("Add a lesson", "Add an app", "Add a translation"):
        assert wanted in headings, headings
    paths = set(re.findall(r"`((?:[\w.-]+/)+[\w.-]+\.\w+|[\w-]+\.(?:md|cff|yaml|toml))`", text))
    assert len(paths) > 10
    for path in paths:
        if "NN_" not in path and "LANG" not in path and "lessonN" not in path:
            assert (ROOT / path).exists(), path


def makefile_lint() -> list[str]:
    make = (ROOT / "Makefile").read_text(encoding="utf-8")
    paths = re.search(r"^RUFF_PATHS := (.+)$", make, re.M).group(1).strip()
    lint = re.search(r"^define LINT\n(.*?)^endef", make, re.M | re.S).group(1)
    ruff = [ln.strip().replace("$(BIN)/", ".venv/bin/").replace("$(RUFF_PATHS)", paths)
            for ln in lint.splitlines() if "ruff" in ln]  # fmt: skip
    mypy = "$(BIN)/python -m mypy".replace("$(BIN)/", ".venv/bin/") if "mypy" in lint else None
    return [*ruff, *([mypy] if mypy else [])]


def test_pre_commit_runs_what_make_check_lints():
    config = yaml.safe_load((ROOT / ".pre-commit-config.yaml").read_text(encoding="utf-8"))
    hooks = [h for repo in config["repos"] for h in repo["hooks"]]
    assert all(repo["repo"] == "local" for repo in config["repos"])  # nothing fetched
    assert [h["entry"] for h in hooks] == makefile_lint()
    assert all(h["language"] == "system" and h["pass_filenames"] is False for h in hooks)


# --------------------------------------------------------------------------- the index


def test_project_urls_are_urls_or_none():
    for name, url in pyproject()["project"].get("urls", {}).items():
        assert re.match(r"https://[^/\s]+\.[a-z]{2,}/", url), (name, url)


def load_setup():
    spec = importlib.util.spec_from_file_location("polar2d_setup", ROOT / "setup.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)  # setup() runs only as __main__
    return mod


MD_LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def outside_code(text: str) -> str:
    return re.sub(r"^```.*?^```", "", text, flags=re.M | re.S)


def test_the_index_gets_no_link_into_the_repository():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    shown = load_setup().index_readme(readme)
    targets = MD_LINK.findall(outside_code(shown))
    assert all(re.match(r"https?://|#", t) for t in targets), targets
    assert not [t for t in targets if "OWNER/REPO" in t]  # a placeholder is not a link
    assert "in the source" in shown and shown.startswith("# polar2d")
    assert "dynamic" in pyproject()["project"] and "readme" in pyproject()["project"]["dynamic"]


def test_the_readme_links_resolve_in_the_repository():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    for target in MD_LINK.findall(outside_code(readme)):
        if not re.match(r"[a-z]+:|#", target):
            assert (ROOT / target.split("#")[0]).exists(), target
        else:
            assert "OWNER/REPO" not in target, target


def test_the_python_classifiers_are_the_tested_ones():
    classifiers = pyproject()["project"]["classifiers"]
    minors = [c.rsplit(" ", 1)[1] for c in classifiers if re.search(r"Python :: 3\.\d+$", c)]
    floor = re.search(r">=\s*3\.(\d+)", pyproject()["project"]["requires-python"]).group(1)
    assert minors and minors[0] == f"3.{floor}"
    assert f"3.{sys.version_info.minor}" in minors  # the one running this test
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    tested = re.search(r"Tested on CPython ([\d., and\n]+?) \(", readme).group(1)
    assert re.findall(r"3\.\d+", tested) == minors  # what the README says was tested

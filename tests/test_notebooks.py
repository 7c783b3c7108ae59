"""Every lesson runs top to bottom in a fresh kernel under nbval.

nbval runs on temporary copies of ``notebooks/*.ipynb`` into which the expected text
of the checked cells (cell tag ``nbval-check-output``), kept in
``tests/notebook_outputs.json``, is put back as stored output, so that nbval really
compares those cells (see the docstring of ``tests/test_notebooks_clean.py``).
``--nbval-lax`` checks no other output: widget and figure reprs change from run to run.
Any cell that raises fails its notebook.
"""

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from .lazy import lazy_import
from .test_notebooks_clean import ALL, NB_DIR, _is_checked, load_expected, run_nbval

nbformat = lazy_import("nbformat")


pytestmark = pytest.mark.notebook  # fresh kernels: make test runs these, make check not


def with_expected_outputs(src, dst, expected):
    """Copy notebook `src` to `dst`, checked cells stored as run with their expected text."""
    nb = nbformat.read(src, as_version=4)
    count = 0
    for cell in nb.cells:
        if cell.cell_type == "code":
            count += 1
            if _is_checked(cell):
                cell.execution_count = count
                cell.outputs = [
                    nbformat.v4.new_output("stream", name="stdout", text=expected[cell.id])
                ]
    nbformat.write(nb, dst)


@pytest.fixture(scope="module")
def nbval_run(tmp_path_factory):
    """Run nbval once over all the lessons; return per-notebook failures and the log."""
    work = tmp_path_factory.mktemp("nbval")
    expected = load_expected()
    for name in ALL:
        with_expected_outputs(NB_DIR / name, work / name, expected.get(name, {}))
    junit = work / "junit.xml"
    run = run_nbval([work / name for name in ALL], work, f"--junitxml={junit}")
    cases = {}
    for case in ET.parse(junit).iter("testcase"):
        nb = Path(case.get("classname", "")).name  # nbval's classname is the file name
        problems = [e for e in case if e.tag in ("failure", "error")]
        cases.setdefault(nb, []).append((case.get("name"), problems))
    return cases, run


@pytest.mark.parametrize("name", ALL)
def test_notebook_runs_and_checked_cells_match(nbval_run, name):
    cases, run = nbval_run
    assert name in cases, f"nbval collected nothing from {name}:\n{run.stdout[-3000:]}"
    failed = [(cell, p) for cell, p in cases[name] if p]
    assert not failed, "\n\n".join(
        f"{cell}:\n{(p[0].get('message') or '')[:2000]}\n{(p[0].text or '')[-3000:]}"
        for cell, p in failed
    )
    n_code = sum(c.cell_type == "code" for c in nbformat.read(NB_DIR / name, 4).cells)
    assert len(cases[name]) == n_code, "every code cell ran as a test"

# pre-commit (https://pre-commit.com): on each commit, what `make check` lints, run with
# the tools of the project's .venv (make check makes it), so that the hooks and the
# Makefile cannot drift apart in versions and nothing is fetched. Install: pip install
# pre-commit && pre-commit install. tests/test_documents.py keeps these entries and the
# Makefile's LINT in step.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/ruff check polar2d tests benchmarks site lite setup.py conftest.py hub
        language: system
        pass_filenames: false
        types_or: [python, jupyter]
      - id: ruff-format
        name: ruff format --check
        entry: .venv/bin/ruff format --check polar2d tests benchmarks site lite setup.py conftest.py hub
        language: system
        pass_filenames: false
        types_or: [python, jupyter]
      - id: mypy
        name: mypy
        entry: .venv/bin/python -m mypy
        language: system
        pass_filenames: false
        types: [python]

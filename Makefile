# The few commands people type.  Everything runs inside .venv, created on demand.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
# JupyterLab refuses to run as root without --allow-root (CI and containers run as root).
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)

.PHONY: lab test check demo bench lint clean site

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip

# The stamps re-run pip whenever pyproject.toml changes.  The package itself needs no
# Jupyter server; the lab extra brings JupyterLab and Voila (pyproject.toml).
# JupyterLab in .venv asks no "get notified about Jupyter news?" question over a lesson
# or a projected demo: etc/lab-overrides.json switches the news and update checks off.
# nbconvert in .venv puts an app's picture before its widget view, so an exported lesson
# shows a figure for every app (etc/jupyter_nbconvert_config.json).
LAB_SETTINGS := $(VENV)/share/jupyter/lab/settings
SETTINGS := etc/lab-overrides.json etc/jupyter_nbconvert_config.json
define SETTLE
	mkdir -p $(LAB_SETTINGS) && cp etc/lab-overrides.json $(LAB_SETTINGS)/overrides.json
	mkdir -p $(VENV)/etc/jupyter && cp etc/jupyter_nbconvert_config.json $(VENV)/etc/jupyter/
endef

$(VENV)/.installed: pyproject.toml $(SETTINGS) | $(BIN)/python
	$(BIN)/python -m pip install -e ".[lab]"
	$(SETTLE)
	touch $@

# The tests start JupyterLab and Voila, so they get the lab extra too. The browser tests
# inject axe-core (an accessibility checker, from npm) into the pages they open: it goes
# into tests/browser/node_modules, pinned by tests/browser/package-lock.json.
AXE := tests/browser/node_modules/axe-core/axe.min.js
$(VENV)/.installed-test: pyproject.toml $(SETTINGS) tests/browser/package-lock.json | $(BIN)/python
	$(BIN)/python -m pip install -e ".[test,lab,site]"
	$(SETTLE)
	@if command -v npm >/dev/null; then \
		echo "npm ci --prefix tests/browser"; npm ci --prefix tests/browser --no-audit --no-fund; \
	else echo "npm is missing: the accessibility checks (axe-core) of the browser tests skip"; fi
	touch $(VENV)/.installed $@

# The benchmarks also measure the one-line ipympl floor.
$(VENV)/.installed-bench: $(VENV)/.installed-test
	$(BIN)/python -m pip install -e ".[test,lab,bench]"
	touch $@

lab: $(VENV)/.installed
	$(BIN)/jupyter lab --notebook-dir=notebooks --ServerApp.ip=127.0.0.1 $(ROOT_FLAG)

# Lint and format are checked first, so CI fails on either.  The maths modules are
# type-checked once pyproject.toml has a [tool.mypy] table.
RUFF_PATHS := polar2d tests benchmarks site setup.py
define LINT
	$(BIN)/ruff check $(RUFF_PATHS)
	$(BIN)/ruff format --check $(RUFF_PATHS)
	@if grep -q '^\[tool\.mypy\]' pyproject.toml; then \
		echo "$(BIN)/python -m mypy"; $(BIN)/python -m mypy; \
	else echo "mypy: no [tool.mypy] in pyproject.toml, skipped"; fi
endef

# Everything: unit, property, doctests, the notebooks (nbval), the browser tests, the
# README's commands, the wheel in a fresh venv, and every benchmark's smoke run (which
# measures the ipympl floor too: the bench extra).  CI runs this (.ci/run).
test: $(VENV)/.installed-bench
	$(LINT)
	MPLBACKEND=Agg $(BIN)/python -m pytest

# The inner loop: lint, and every unit, property and doctest; the slow kinds (markers
# in pyproject.toml: slow, browser, notebook, site) are left to make test.  One worker a
# core (pytest-xdist).
CHECK_MARKERS := not slow and not browser and not notebook and not site
# check keeps bytecode (a shell with PYTHONDONTWRITEBYTECODE set recompiles every test
# module and pytest rewrites its asserts again on each run: ~10 s) and leaves nbval's
# plugin unloaded (it imports the notebook stack, ~7 s, for tests check does not run)
check: $(VENV)/.installed-test
	$(LINT)
	PYTHONDONTWRITEBYTECODE= MPLBACKEND=Agg $(BIN)/python -m pytest -q -n auto -p no:nbval \
		-m "$(CHECK_MARKERS)"

# Voila does not print its token, so make one and print the address to open.
# The token goes to Voila in the environment (JUPYTER_TOKEN, which jupyter_server's
# identity provider reads when Voila.auto_token is on), not on the command line,
# where `ps` would show it to every local user.
# etc/voila.json and etc/voila.py (the only Voila config read) hide the code, load
# only the lab extensions the slide needs, and cull the kernel of a page that was
# closed or reloaded (docs/performance.md, "The lecture demo under load").
DEMO_PORT ?= 8866
demo: $(VENV)/.installed
	@token=$$($(BIN)/python -c "import secrets; print(secrets.token_hex(16))"); \
	echo "Lecture demo: open http://127.0.0.1:$(DEMO_PORT)/?token=$$token"; \
	JUPYTER_TOKEN=$$token $(BIN)/voila notebooks/06_lecture_demo.ipynb --no-browser \
		--Voila.ip=127.0.0.1 --port=$(DEMO_PORT) --Voila.auto_token=True \
		--Voila.config_file_paths=$(CURDIR)/etc

bench: $(VENV)/.installed-bench
	MPLBACKEND=Agg $(BIN)/python benchmarks/run_all.py

lint: $(VENV)/.installed-test
	$(LINT)

# The course site: executes the eight lessons and writes static pages that load nothing
# from the network (README: "The course site"). Open build/site/html/index.html.
SITE_OUT := build/site
site: $(VENV)/.installed-test
	MPLBACKEND=Agg $(BIN)/sphinx-build -W --keep-going -b html -d $(SITE_OUT)/doctrees \
		site $(SITE_OUT)/html
	@echo "The course site is in $(SITE_OUT)/html (start at index.html)"

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis build *.egg-info

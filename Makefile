# The few commands people type.  Everything runs inside .venv, created on demand.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
# JupyterLab refuses to run as root without --allow-root (CI and containers run as root).
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)

.PHONY: lab test check demo bench lint clean site lite hub hub-proxy hub-settings outputs

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip

# The stamps re-run pip whenever pyproject.toml changes.  The package itself needs no
# Jupyter server; the lab extra brings JupyterLab and Voila (pyproject.toml).
# JupyterLab in .venv asks no "get notified about Jupyter news?" question over a lesson
# or a projected demo: etc/overrides.d/polar2d.json switches the news and update checks
# off. A wheel installs it there itself (pyproject.toml, data-files); an editable install
# does not (setuptools skips data files in editable mode), so it is copied here.
# nbconvert in .venv puts an app's picture before its widget view, so an exported lesson
# shows a figure for every app (etc/jupyter_nbconvert_config.json).
LAB_SETTINGS := $(VENV)/share/jupyter/lab/settings
SETTINGS := etc/overrides.d/polar2d.json etc/jupyter_nbconvert_config.json
define SETTLE
	mkdir -p $(LAB_SETTINGS)/overrides.d && cp etc/overrides.d/polar2d.json $(LAB_SETTINGS)/overrides.d/
	mkdir -p $(VENV)/etc/jupyter && cp etc/jupyter_nbconvert_config.json $(VENV)/etc/jupyter/
endef

$(VENV)/.installed: pyproject.toml $(SETTINGS) | $(BIN)/python
	$(BIN)/python -m pip install -e ".[lab]"
	$(SETTLE)
	touch $@

# The tests start JupyterLab, Voila and the class hub, so they get the lab and hub extras
# (and build the course site and the JupyterLite site). The browser tests inject axe-core
# (an accessibility checker, from npm) into the pages they open: it goes into
# tests/browser/node_modules, pinned by tests/browser/package-lock.json.
$(VENV)/.installed-test: pyproject.toml $(SETTINGS) tests/browser/package-lock.json | $(BIN)/python
	$(BIN)/python -m pip install -e ".[test,lab,site,lite,hub]"
	$(SETTLE)
	@if command -v npm >/dev/null; then \
		echo "npm ci --prefix tests/browser"; npm ci --prefix tests/browser --no-audit --no-fund; \
	else echo "npm is missing: the accessibility checks (axe-core) of the browser tests skip"; fi
	touch $(VENV)/.installed $(VENV)/.installed-lite $(VENV)/.installed-hub $@

# The class hub: the lab extra and the hub extra (JupyterHub, its idle culler, nbgrader).
$(VENV)/.installed-hub: pyproject.toml $(SETTINGS) | $(BIN)/python
	$(BIN)/python -m pip install -e ".[lab,hub]"
	$(SETTLE)
	touch $(VENV)/.installed $@

$(VENV)/.installed-lite: pyproject.toml $(SETTINGS) | $(BIN)/python
	$(BIN)/python -m pip install -e ".[lab,lite]"
	$(SETTLE)
	touch $(VENV)/.installed $@

# JupyterHub's proxy (configurable-http-proxy, Node.js) from npm into hub/node_modules, at
# the versions of hub/package-lock.json; nothing is installed globally. Node.js 20+.
HUB_PROXY := hub/node_modules/.bin/configurable-http-proxy
$(HUB_PROXY): hub/package.json hub/package-lock.json
	@command -v npm >/dev/null 2>&1 || { echo "make: the class hub's proxy is installed" \
		"with npm (Node.js 20 or newer): apt-get install nodejs npm, then try again"; exit 2; }
	cd hub && npm ci --no-audit --no-fund --loglevel=error
	touch $@
hub-proxy: $(HUB_PROXY)

# The benchmarks also measure the one-line ipympl floor.
$(VENV)/.installed-bench: $(VENV)/.installed-test
	$(BIN)/python -m pip install -e ".[test,lab,bench]"
	touch $@

lab: $(VENV)/.installed
	$(BIN)/jupyter lab --notebook-dir=notebooks --ServerApp.ip=127.0.0.1 $(ROOT_FLAG)

# Lint and format are checked first, so CI fails on either; then mypy type-checks the
# whole package ([tool.mypy] in pyproject.toml).
RUFF_PATHS := polar2d tests benchmarks site lite setup.py conftest.py hub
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
# The class hub's tests need its proxy: installed here when npm is there (without it they
# skip, and fail under CI=true).
test: $(VENV)/.installed-bench
	$(LINT)
	@if command -v npm >/dev/null 2>&1; then $(MAKE) --no-print-directory hub-proxy; \
	else echo "npm not found: the class hub's tests cannot run (apt-get install nodejs npm)"; fi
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
# only the lab extensions the slide needs, cull the kernel of a page that was closed,
# reloaded or never connected, start at most 20 kernels, and serve a page template
# that loads nothing from another machine (docs/performance.md, "The lecture demo
# under load").
DEMO_PORT ?= 8866
demo: $(VENV)/.installed
	@token=$$($(BIN)/python -c "import secrets; print(secrets.token_hex(16))"); \
	echo "Lecture demo: open http://127.0.0.1:$(DEMO_PORT)/?token=$$token"; \
	JUPYTER_TOKEN=$$token $(BIN)/voila notebooks/06_lecture_demo.ipynb --no-browser \
		--Voila.ip=127.0.0.1 --port=$(DEMO_PORT) --Voila.auto_token=True \
		--Voila.config_file_paths=$(CURDIR)/etc

# A class on JupyterHub (docs/hub.md): http://127.0.0.1:$(HUB_PORT)/, the users of
# hub/class.txt and `lecturer`, one shared password from HUB_PASSWORD. The settings are
# checked first (hub-settings, with the system's Python), so that a missing password is
# said before anything is installed. Ctrl-C stops the hub, its proxy and every server.
HUB_PORT ?= 8000
hub-settings:
	@HUB_PORT=$(HUB_PORT) $(PYTHON) hub/launch.py --check-settings
hub: hub-settings $(VENV)/.installed-hub $(HUB_PROXY)
	HUB_PORT=$(HUB_PORT) $(BIN)/python hub/launch.py

bench: $(VENV)/.installed-bench
	MPLBACKEND=Agg $(BIN)/python benchmarks/run_all.py

# The lessons' committed outputs (pictures and text, no widget view: what GitHub and
# nbconvert show) and what their checked cells print, from a fresh run of each lesson.
# After a change to what a lesson shows; tests/test_travel.py fails until it is run.
outputs: $(VENV)/.installed-test
	MPLBACKEND=Agg $(BIN)/python -m tests.test_notebooks_clean notebooks/*.ipynb

lint: $(VENV)/.installed-test
	$(LINT)

# The course site: executes the eight lessons and writes static pages that load nothing
# from the network (README: "The course site"). Open build/site/html/index.html.
SITE_OUT := build/site
site: $(VENV)/.installed-test
	MPLBACKEND=Agg $(BIN)/sphinx-build -W --keep-going -b html -d $(SITE_OUT)/doctrees \
		site $(SITE_OUT)/html
	@echo "The course site is in $(SITE_OUT)/html (start at index.html)"

# The lessons as a JupyterLite site (JupyterLab and Python in the browser, no server):
# docs/jupyterlite.md. The first build downloads the widgets' wheels once.
LITE_OUT := build/lite
lite: $(VENV)/.installed-lite
	$(BIN)/python lite/build.py --output $(LITE_OUT) --wheels build/lite-wheels

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis build *.egg-info

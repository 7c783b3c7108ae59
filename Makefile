# The few commands people type.  Everything runs inside .venv, created on demand.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
# JupyterLab refuses to run as root without --allow-root (CI and containers run as root).
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)

.PHONY: lab test demo bench lint clean site

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip

# The stamps re-run pip whenever pyproject.toml changes.
# JupyterLab in .venv asks no "get notified about Jupyter news?" question over a lesson
# or a projected demo: etc/lab-overrides.json switches the news and update checks off.
LAB_SETTINGS := $(VENV)/share/jupyter/lab/settings

$(VENV)/.installed: pyproject.toml etc/lab-overrides.json | $(BIN)/python
	$(BIN)/python -m pip install -e .
	mkdir -p $(LAB_SETTINGS) && cp etc/lab-overrides.json $(LAB_SETTINGS)/overrides.json
	touch $@

$(VENV)/.installed-test: pyproject.toml etc/lab-overrides.json | $(BIN)/python
	$(BIN)/python -m pip install -e ".[test,site]"
	mkdir -p $(LAB_SETTINGS) && cp etc/lab-overrides.json $(LAB_SETTINGS)/overrides.json
	touch $(VENV)/.installed $@

lab: $(VENV)/.installed
	$(BIN)/jupyter lab --notebook-dir=notebooks --ServerApp.ip=127.0.0.1 $(ROOT_FLAG)

# Lint and format are checked first, so CI fails on either.
RUFF_PATHS := polar2d tests benchmarks site

test: $(VENV)/.installed-test
	$(BIN)/ruff check $(RUFF_PATHS)
	$(BIN)/ruff format --check $(RUFF_PATHS)
	MPLBACKEND=Agg $(BIN)/python -m pytest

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

bench: $(VENV)/.installed-test
	MPLBACKEND=Agg $(BIN)/python benchmarks/run_all.py

lint: $(VENV)/.installed-test
	$(BIN)/ruff check $(RUFF_PATHS)
	$(BIN)/ruff format --check $(RUFF_PATHS)

# The course site: executes the seven lessons and writes static pages that load nothing
# from the network (README: "The course site"). Open build/site/html/index.html.
SITE_OUT := build/site
site: $(VENV)/.installed-test
	MPLBACKEND=Agg $(BIN)/sphinx-build -W --keep-going -b html -d $(SITE_OUT)/doctrees \
		site $(SITE_OUT)/html
	@echo "The course site is in $(SITE_OUT)/html (start at index.html)"

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis

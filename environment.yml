# conda-forge environment for polar2d (also what Binder reads).
#   conda env create -f environment.yml
#   conda activate polar2d
#   python -m pip install -e . --no-deps
# The local package is installed by pip after the environment exists (on Binder by
# the postBuild script): a "-e ." entry here would fail on Binder, which builds the
# environment before the repository is copied in.
# tests/test_environment.py checks these runtime dependencies against pyproject.toml.
name: polar2d
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - pip
  - numpy>=1.24
  - matplotlib>=3.7
  - ipywidgets>=8,<9
  - ipympl>=0.9.4
  # floors that shut out known vulnerabilities (see pyproject.toml)
  - jupyterlab>=4.2.5,<5
  - jupyter_server>=2.14.1
  - pillow>=9
  - voila>=0.5.6
  - ipycanvas>=0.13
  - anywidget>=0.9

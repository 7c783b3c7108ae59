# conda-forge environment for polar2d (also what Binder reads): the runtime
# dependencies and the lab extra of pyproject.toml, i.e. what `pip install "polar2d[lab]"`
# gives, so that JupyterLab and Voila run the lessons.
#   conda env create -f environment.yml
#   conda activate polar2d
#   python -m pip install --no-deps -e .
# The local package is installed by pip after the environment exists (on Binder by
# the postBuild script): a "-e ." entry here would fail on Binder, which builds the
# environment before the repository is copied in.
# tests/test_environment.py checks these against pyproject.toml.
name: polar2d
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - pip
  # runtime ([project] dependencies)
  - numpy>=1.24
  - matplotlib>=3.7
  - ipywidgets>=8,<9
  - traitlets>=5
  - ipycanvas>=0.13,<0.15
  - anywidget>=0.9
  - pillow>=9
  # the lab extra; floors that shut out known vulnerabilities (see pyproject.toml)
  - jupyterlab>=4.2.5,<5
  - jupyter_server>=2.14.1
  - voila>=0.5.6

# conda-forge environment for polar2d (also what Binder reads, and the image of a course
# hub, docs/hub.md): the runtime dependencies and the lab and hub extras of pyproject.toml,
# i.e. what `pip install "polar2d[lab,hub]"` gives, so that JupyterLab and Voila run the
# lessons, and a hub's single-user server and nbgrader's exchange work.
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
  # the hub extra: a single-user server for a hub, nbgrader for the hand-in (the culler
  # runs beside the hub, not in a student's image, but one list is kept)
  - jupyterhub-singleuser>=5,<7
  - jupyterhub-idle-culler>=1.4
  - nbgrader>=0.9.5

"""environment.yml (conda, and Binder) must name what ``pip install "polar2d[lab]"``
installs: the runtime dependencies of pyproject.toml plus its ``lab`` extra, with the
same version bounds. conda cannot be reached from CI, so this is what keeps the
conda/Binder route true. It names the ``hub`` extra as well: a course hub's single-user
image is built from it (docs/hub.md)."""

import re
import sys
from pathlib import Path

import pytest
import yaml

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10: the same parser, as the tomli package (the test extra has it)
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
# pip name -> conda-forge name, where they differ: an image needs the single-user part of
# JupyterHub (conda-forge splits it out; PyPI's jupyterhub holds both)
CONDA_NAME = {"jupyterhub": "jupyterhub-singleuser"}
# the extras environment.yml installs besides the runtime dependencies
CONDA_EXTRAS = ("lab", "hub")


def parse(req):
    m = re.fullmatch(r"\s*([A-Za-z0-9_.\-]+)\s*(.*?)\s*", req)
    name, spec = m.group(1).lower().replace("_", "-"), m.group(2).replace(" ", "")
    return name, ",".join(sorted(spec.split(","))) if spec else ""


def project(root=ROOT):
    return tomllib.loads((root / "pyproject.toml").read_text(encoding="utf-8"))["project"]


def as_specs(reqs, conda_names=False):
    """``{name: spec}``; with ``conda_names``, pip names become conda-forge's."""
    specs = {}
    for r in reqs:
        name, spec = parse(r)
        if conda_names:
            name = CONDA_NAME.get(name, name)
        assert name not in specs, f"{name} is listed twice"
        specs[name] = spec
    return specs


def pyproject_deps(root=ROOT):
    """Runtime dependencies plus the extras in CONDA_EXTRAS, as ``{name: spec}``."""
    data = project(root)
    extras = data["optional-dependencies"]
    reqs = data["dependencies"] + [r for x in CONDA_EXTRAS for r in extras[x]]
    return as_specs(reqs, conda_names=True)


def conda_deps(root=ROOT):
    env = yaml.safe_load((root / "environment.yml").read_text(encoding="utf-8"))
    assert env["channels"] == ["conda-forge"]
    deps = []
    for d in env["dependencies"]:
        assert isinstance(d, str), "no pip: section - the local package is installed by postBuild"
        if parse(d)[0] not in ("python", "pip"):
            deps.append(d)
    return as_specs(deps)


def test_environment_matches_pyproject():
    assert conda_deps() == pyproject_deps()


@pytest.mark.parametrize(
    "file, old, new",
    [
        ("environment.yml", "numpy>=1.24", "numpy>=1.25"),  # a changed bound
        ("environment.yml", "  - voila>=0.5.6\n", ""),  # a package missing
        ("environment.yml", "  - pip\n", "  - pip\n  - ipympl>=0.9.4\n"),  # one too many
        ("pyproject.toml", '"pillow>=9",', '"pillow>=9",\n    "scipy>=1.9",'),  # runtime grew
        ("pyproject.toml", '"voila>=0.5.6",', '"voila>=0.5.7",'),  # the lab extra changed
        ("pyproject.toml", '"jupyterhub>=5,<7",', '"jupyterhub>=6,<7",'),  # the hub extra
        ("environment.yml", "jupyterhub-singleuser", "jupyterhub"),  # the whole hub in an image
    ],
)
def test_the_comparison_sees_a_mismatch(tmp_path, file, old, new):
    # test_environment_matches_pyproject is not vacuous: each change here fails it
    for name in ("environment.yml", "pyproject.toml"):
        text = (ROOT / name).read_text(encoding="utf-8")
        if name == file:
            assert old in text, old
            text = text.replace(old, new)
        (tmp_path / name).write_text(text, encoding="utf-8")
    assert conda_deps(tmp_path) != pyproject_deps(tmp_path)


def test_python_bound_matches():
    env = yaml.safe_load((ROOT / "environment.yml").read_text(encoding="utf-8"))
    python = [d for d in env["dependencies"] if d.startswith("python")]
    assert python == ["python" + project()["requires-python"]]


def test_parse_sees_a_difference():
    assert parse("numpy>=1.24") != parse("numpy>=1.25")
    assert parse("ipywidgets>=8,<9") == parse("ipywidgets <9, >=8")


def test_runtime_holds_no_jupyter_server():
    # piplite (JupyterLite) and a course hub install the runtime: no server in it
    runtime = as_specs(project()["dependencies"])
    lab = as_specs(project()["optional-dependencies"]["lab"])
    for server in ("jupyterlab", "jupyter-server", "voila", "notebook", "ipympl"):
        assert server not in runtime, server
    assert {"jupyterlab", "jupyter-server", "voila"} <= set(lab)


def test_binder_installs_the_package():
    post = (ROOT / "postBuild").read_text(encoding="utf-8")
    assert "pip install" in post and "-e ." in post
    assert "-e ." not in (ROOT / "environment.yml").read_text(encoding="utf-8").split("name:")[1]


def test_floors_shut_out_known_vulnerabilities():
    # CVE-2024-43805 (jupyterlab), CVE-2024-35178 (jupyter_server), CVE-2024-30265 (voila)
    deps = pyproject_deps()
    assert deps["jupyterlab"] == parse("jupyterlab>=4.2.5,<5")[1]
    assert deps["jupyter-server"] == ">=2.14.1"
    assert deps["voila"] == ">=0.5.6"

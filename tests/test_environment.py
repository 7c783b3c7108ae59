"""environment.yml (conda) and pyproject.toml (pip) must name the same runtime
dependencies with the same version bounds: conda cannot be reached from CI, so this
is what keeps the conda/Binder route true."""

import re
from pathlib import Path

import tomllib
import yaml

ROOT = Path(__file__).resolve().parents[1]
# pip name -> conda-forge name, where they differ
CONDA_NAME = {}


def parse(req):
    m = re.fullmatch(r"\s*([A-Za-z0-9_.\-]+)\s*(.*?)\s*", req)
    name, spec = m.group(1).lower().replace("_", "-"), m.group(2).replace(" ", "")
    return name, ",".join(sorted(spec.split(","))) if spec else ""


def pyproject_deps():
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    return dict(parse(CONDA_NAME.get(r, r)) for r in data["project"]["dependencies"])


def conda_deps():
    env = yaml.safe_load((ROOT / "environment.yml").read_text())
    assert env["channels"] == ["conda-forge"]
    deps = {}
    for d in env["dependencies"]:
        assert isinstance(d, str), "no pip: section - the local package is installed by postBuild"
        name, spec = parse(d)
        if name not in ("python", "pip"):
            deps[name] = spec
    return deps


def test_environment_matches_pyproject():
    assert conda_deps() == pyproject_deps()


def test_python_bound_matches():
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    env = yaml.safe_load((ROOT / "environment.yml").read_text())
    python = [d for d in env["dependencies"] if d.startswith("python")]
    assert python == ["python" + data["project"]["requires-python"]]


def test_parse_sees_a_difference():
    # the comparison is not vacuous: a changed bound is a different spec
    assert parse("numpy>=1.24") != parse("numpy>=1.25")
    assert parse("ipywidgets>=8,<9") == parse("ipywidgets <9, >=8")


def test_binder_installs_the_package():
    post = (ROOT / "postBuild").read_text()
    assert "pip install" in post and "-e ." in post
    assert "-e ." not in (ROOT / "environment.yml").read_text().split("name:")[1]


def test_floors_shut_out_known_vulnerabilities():
    # CVE-2024-43805 (jupyterlab), CVE-2024-35178 (jupyter_server), CVE-2024-30265 (voila)
    deps = pyproject_deps()
    assert deps["jupyterlab"] == parse("jupyterlab>=4.2.5,<5")[1]
    assert deps["jupyter-server"] == ">=2.14.1"
    assert deps["voila"] == ">=0.5.6"

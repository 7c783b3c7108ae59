"""``make lite``: the JupyterLite site of the lessons (``lite/build.py``).

Built once into a temporary folder, then again with every network address refused (the
requirement wheels are there from the first build): the second build must succeed too.
What can be checked without Pyodide, which the browser fetches from its CDN when a
kernel starts: the lessons are the site's contents, each opening with the cell that
installs polar2d; piplite's index holds polar2d's wheel (with its lessons) and every
requirement that Pyodide does not bring; the widget front ends built into the site are
the ones in the wheels piplite serves; nothing else of this environment is in the site.
The site in a browser: tests/browser/test_lite.py.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import polar2d

ROOT = Path(__file__).resolve().parents[1]
LESSONS = sorted(p.name for p in (ROOT / "notebooks").glob("*.ipynb"))
DEAD_PROXY = "http://127.0.0.1:9"  # refuses every connection

pytestmark = pytest.mark.slow


def load_builder():
    spec = importlib.util.spec_from_file_location("lite_build", ROOT / "lite" / "build.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


builder = load_builder()


def build_lite(out: Path, wheels: Path, offline: bool = False) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    if offline:
        for name in ("http_proxy", "https_proxy", "HTTP_PROXY", "HTTPS_PROXY"):
            env[name] = DEAD_PROXY
        env["PIP_NO_INDEX"] = "1"
    cmd = [sys.executable, str(ROOT / "lite" / "build.py"), "--output", str(out),
           "--wheels", str(wheels)]  # fmt: skip
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)


@pytest.fixture(scope="session")
def lite_site(tmp_path_factory):
    """The site, built once (downloading the requirement wheels), then rebuilt offline."""
    for mod in ("jupyterlite_core", "jupyterlite_pyodide_kernel"):
        if importlib.util.find_spec(mod) is None:
            pytest.skip(f"{mod} is not installed: pip install -e '.[lab,lite]'")
    root = tmp_path_factory.mktemp("lite")
    first = build_lite(root / "first", root / "wheels")
    if first.returncode != 0 and "cannot download" in first.stderr and not os.environ.get("CI"):
        pytest.skip(f"no package index to download the widgets' wheels: {first.stderr}")
    assert first.returncode == 0, first.stdout + first.stderr
    again = build_lite(root / "site", root / "wheels", offline=True)
    assert again.returncode == 0, again.stdout + again.stderr
    assert "downloading" not in again.stdout
    return root / "site"


def config(site: Path) -> dict:
    return json.loads((site / "jupyter-lite.json").read_text())["jupyter-config-data"]


def wheel_metadata(path: Path) -> str:
    with zipfile.ZipFile(path) as zf:
        return zf.read(
            next(n for n in zf.namelist() if n.endswith(".dist-info/METADATA"))
        ).decode()


def requirement_names(meta: str) -> list[str]:
    names = []
    for line in meta.splitlines():
        if line.startswith("Requires-Dist:") and "extra ==" not in line:
            names.append(re.match(r"Requires-Dist:\s*([A-Za-z0-9_.-]+)", line).group(1))
    return [n.lower().replace("_", "-") for n in names]


def test_the_lessons_are_its_contents_each_installing_polar2d(lite_site):
    assert sorted(p.name for p in (lite_site / "files").iterdir()) == LESSONS
    listing = json.loads((lite_site / "api" / "contents" / "all.json").read_text())
    assert sorted(item["name"] for item in listing["content"]) == LESSONS
    for name in LESSONS:
        nb = json.loads((lite_site / "files" / name).read_text(encoding="utf-8"))
        first = "".join(nb["cells"][0]["source"])
        assert nb["cells"][0]["cell_type"] == "code" and "%pip install -q polar2d" in first
        lesson = json.loads((ROOT / "notebooks" / name).read_text(encoding="utf-8"))
        assert nb["cells"][1:] == lesson["cells"]  # and the lesson as it is


def test_piplite_serves_polar2d_and_what_pyodide_does_not_bring(lite_site):
    index = json.loads((lite_site / "pypi" / "all.json").read_text())
    names = {n.lower().replace("_", "-") for n in index}
    (release,) = index["polar2d"]["releases"]
    assert release == polar2d.__version__
    (entry,) = index["polar2d"]["releases"][release]
    wheel = lite_site / "pypi" / entry["url"].removeprefix("./")
    with zipfile.ZipFile(wheel) as zf:
        inside = sorted(n.split("/")[-1] for n in zf.namelist() if "/lessons/" in n)
    assert inside == LESSONS  # the wheel carries its lessons, as any wheel of polar2d
    needed = set(requirement_names(wheel_metadata(wheel)))
    assert needed, "polar2d's wheel names its requirements"
    for dist in list(needed):  # and theirs, among the served ones
        for served in (lite_site / "pypi").glob("*.whl"):
            if served.name.lower().startswith(dist.replace("-", "_") + "-"):
                needed |= set(requirement_names(wheel_metadata(served))) & {
                    d.replace("_", "-") for d in builder.SERVED
                }
    from_pyodide = {d.lower() for d in builder.FROM_PYODIDE}
    assert needed - from_pyodide <= names, sorted(needed - from_pyodide - names)
    assert not names & from_pyodide  # compiled: Pyodide's own builds, not PyPI's
    for name in names:  # every wheel piplite serves is pure Python
        (rel,) = index[name if name in index else name.replace("-", "_")]["releases"].values()
        assert rel[0]["filename"].endswith("-none-any.whl"), rel[0]["filename"]
    kernel = config(lite_site)["litePluginSettings"][
        "@jupyterlite/pyodide-kernel-extension:kernel"
    ]
    assert kernel["pipliteUrls"][0].startswith("./pypi/all.json")


def extension_versions(site: Path) -> dict[str, str]:
    out = {}
    for package in (site / "extensions").rglob("package.json"):
        data = json.loads(package.read_text())
        out[data["name"]] = data["version"]
    return out


def test_the_front_ends_are_those_of_the_served_wheels(lite_site):
    built = extension_versions(lite_site)
    assert set(built) == {
        "@jupyter-widgets/jupyterlab-manager",
        "ipycanvas",
        "anywidget",
        "@jupyterlite/pyodide-kernel-extension",
    }  # fmt: skip  (no Voila, no notebook app, nothing else of this environment)
    names = [e["name"] for e in config(lite_site)["federated_extensions"]]
    assert sorted(names) == sorted(built)
    pairs = [("ipycanvas", "ipycanvas"), ("anywidget", "anywidget"),
             ("jupyterlab_widgets", "@jupyter-widgets/jupyterlab-manager")]  # fmt: skip
    for wheel_dist, extension in pairs:
        (wheel,) = (lite_site / "pypi").glob(f"{wheel_dist}-*.whl")
        with zipfile.ZipFile(wheel) as zf:
            shipped = next(n for n in zf.namelist() if n.endswith(f"{extension}/package.json"))
            assert json.loads(zf.read(shipped))["version"] == built[extension], wheel.name
    # ipywidgets as piplite installs it accepts the jupyterlab_widgets whose front end it is
    (ipyw,) = (lite_site / "pypi").glob("ipywidgets-*.whl")
    (jlw,) = (lite_site / "pypi").glob("jupyterlab_widgets-*.whl")
    spec = re.search(r"Requires-Dist: jupyterlab_widgets\s*([^\n;]*)", wheel_metadata(ipyw))
    from packaging.specifiers import SpecifierSet

    assert jlw.name.split("-")[1] in SpecifierSet(spec.group(1).strip()), spec.group(0)


def test_no_news_toast_in_the_site_either(lite_site):
    overrides = config(lite_site)["settingsOverrides"]
    notification = overrides["@jupyterlab/apputils-extension:notification"]
    assert notification == {"fetchNews": "false", "checkForUpdates": False}

"""Build a JupyterLite site of the lessons (``make lite``): JupyterLab and a Python kernel
(Pyodide) that run in the browser, from any static web host, with no Jupyter server.

What goes in, and why (``docs/jupyterlite.md`` says what runs where, and the risks):

- the lessons, each with a first cell ``%pip install polar2d`` (in JupyterLite,
  ``%pip`` is piplite, which installs into the browser's Python);
- piplite's index (``pypi/``): polar2d's wheel, built from this checkout, and the wheels
  of its pure-Python requirements that Pyodide does not bring (:data:`SERVED`), at the
  versions installed here; numpy, matplotlib and Pillow come from Pyodide itself;
- the front ends of the widgets (JupyterLab extensions), taken from those same wheels, so
  that what the page shows and what piplite installs are one version; and the Pyodide
  kernel's own extension. Nothing else of this environment (no Voila, no notebook app).

The requirement wheels are downloaded once into ``--wheels`` (``build/lite-wheels``) and
reused; with them there, the build reads nothing from the network.

    python lite/build.py [--output build/lite] [--wheels build/lite-wheels]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# polar2d's pure-Python requirements that Pyodide does not bring, and theirs; piplite
# serves them from the site at the versions installed here
SERVED = [
    "ipywidgets",
    "jupyterlab_widgets",
    "ipycanvas",
    "anywidget",
    "traitlets",
    "psygnal",
    "comm",
]
# the wheels among them that carry a widget front end (a JupyterLab extension)
FRONT_ENDS = ["jupyterlab_widgets", "ipycanvas", "anywidget"]
# what Pyodide's own distribution provides (compiled for WebAssembly)
FROM_PYODIDE = ["numpy", "matplotlib", "pillow"]
KERNEL_EXTENSION = ("@jupyterlite", "pyodide-kernel-extension")
NEWS_SETTING = ROOT / "etc" / "overrides.d" / "polar2d.json"

INSTALL_CELL = {
    "cell_type": "code",
    "execution_count": None,
    "id": "p2-lite-install",
    "metadata": {"tags": ["jupyterlite"]},
    "outputs": [],
    "source": [
        "# JupyterLite: install polar2d into this browser's Python (once per session)\n",
        "%pip install -q polar2d",
    ],
}


def fail(message: str) -> None:
    raise SystemExit(f"make lite: error: {message}")


def wheel_name(dist: str, version: str) -> str:
    return f"{dist.replace('-', '_')}-{version}-"


def requirement_wheels(wheels: Path) -> list[Path]:
    """The wheels of :data:`SERVED` at the installed versions, downloaded if missing."""
    wanted = {}
    for dist in SERVED:
        try:
            wanted[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            fail(f"{dist} is not installed here: pip install -e '.[lab,lite]'")
    wheels.mkdir(parents=True, exist_ok=True)

    def have(dist):
        prefix = wheel_name(dist, wanted[dist]).lower()
        return [p for p in wheels.glob("*.whl") if p.name.lower().startswith(prefix)]

    missing = [d for d in SERVED if not have(d)]
    if missing:
        print(f"make lite: downloading {', '.join(missing)} into {wheels} (once)")
        cmd = [sys.executable, "-m", "pip", "download", "--no-deps", "-q", "-d", str(wheels),
               "--only-binary=:all:", "--implementation", "py", "--abi", "none",
               "--platform", "any", "--python-version", "3.12",
               *(f"{d}=={wanted[d]}" for d in missing)]  # fmt: skip
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            last = (proc.stderr.strip().splitlines() or ["pip failed"])[-1]
            fail(f"cannot download {', '.join(missing)}: {last}")
    found = [have(d) for d in SERVED]
    for dist, paths in zip(SERVED, found, strict=True):
        if len(paths) != 1 or not paths[0].name.endswith("-none-any.whl"):
            fail(f"{wheels} needs one pure-Python wheel of {dist} {wanted[dist]}")
    return [paths[0] for paths in found]


def polar2d_wheel(out: Path) -> Path:
    """polar2d's wheel, built from this checkout (no build isolation: nothing fetched)."""
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
           "-w", str(out), str(ROOT)]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        fail(f"cannot build polar2d's wheel: {proc.stderr.strip()[-400:]}")
    (wheel,) = out.glob("polar2d-*.whl")
    return wheel


def lessons_with_install_cell(dest: Path) -> list[Path]:
    """Copies of the lessons, each starting with :data:`INSTALL_CELL`."""
    dest.mkdir(parents=True)
    out = []
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        nb = json.loads(path.read_text(encoding="utf-8"))
        nb["cells"].insert(0, INSTALL_CELL)
        (dest / path.name).write_text(json.dumps(nb, indent=1) + "\n", encoding="utf-8")
        out.append(dest / path.name)
    if not out:
        fail(f"no lessons in {ROOT / 'notebooks'}")
    return out


def kernel_extension() -> Path:
    for prefix in (sys.prefix, *os.environ.get("JUPYTER_PATH", "").split(os.pathsep)):
        candidate = Path(prefix, "share", "jupyter", "labextensions", *KERNEL_EXTENSION)
        if prefix and candidate.is_dir():
            return candidate
    fail("the Pyodide kernel is not installed here: pip install -e '.[lab,lite]'")


def build(output: Path, wheels: Path) -> Path:
    """Build the site into ``output`` (replaced); return it."""
    served = requirement_wheels(wheels.resolve())
    with tempfile.TemporaryDirectory(prefix="polar2d-lite-") as tmp:
        lite_dir = Path(tmp)
        pypi = lite_dir / "pypi"  # piplite indexes every wheel of the lite dir's pypi/
        pypi.mkdir()
        for wheel in served:
            shutil.copy2(wheel, pypi)
        polar2d_wheel(pypi)
        shutil.copy2(NEWS_SETTING, lite_dir / "overrides.json")  # no "Jupyter news?"
        contents = lite_dir / "contents"
        lessons_with_install_cell(contents)
        extensions = [kernel_extension()] + [next(pypi.glob(f"{d}-*.whl")) for d in FRONT_ENDS]
        if output.exists():
            shutil.rmtree(output)
        cmd = [sys.executable, "-m", "jupyter", "lite", "build", "--lite-dir", str(lite_dir),
               "--ignore-sys-prefix", "--contents", str(contents),
               "--output-dir", str(output.resolve()),
               *(f"--LiteBuildConfig.federated_extensions={e}" for e in extensions)]  # fmt: skip
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=lite_dir)
        if proc.returncode != 0:
            fail(f"jupyter lite build failed:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    return output


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="lite/build.py", description=__doc__.split("\n")[0])
    parser.add_argument("--output", type=Path, default=ROOT / "build" / "lite")
    parser.add_argument("--wheels", type=Path, default=ROOT / "build" / "lite-wheels")
    args = parser.parse_args(argv)
    site = build(args.output, args.wheels)
    print(f"make lite: the JupyterLite site is in {site}; serve it over HTTP, e.g.")
    print(f"  python -m http.server --directory {site} 8000   # then open http://127.0.0.1:8000/")
    return 0


if __name__ == "__main__":
    sys.exit(main())

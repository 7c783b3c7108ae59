"""The command line ``python -m polar2d animate``: its errors, its help and its GIF."""

import os
import subprocess
import sys

import numpy as np
import pytest

from polar2d.__main__ import PRESET_ALIASES, build_parser, parse_matrix, resolve_preset

PIL_Image = pytest.importorskip("PIL.Image")


def run_cli(*args, cwd, env_extra=None):
    env = dict(os.environ)
    env.setdefault("MPLBACKEND", "Agg")
    env.update(env_extra or {})
    return subprocess.run(
        [sys.executable, "-m", "polar2d", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def assert_usage_error(proc, *words):
    """Exit status 2, a single line on stderr that says what was wrong, no traceback."""
    assert proc.returncode == 2, proc
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "error" in lines[0] and "Traceback" not in proc.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])


# ---------------------------------------------------------------- parsing, in-process


@pytest.mark.parametrize(
    "text, expected",
    [
        ("1,0;0,1", np.eye(2)),
        ("0 -1; 1 0", [[0, -1], [1, 0]]),
        ("[[0, -1], [1, 0]]", [[0, -1], [1, 0]]),
        ("2,0,3;0,1,-1;0,0,1;", [[2, 0, 3], [0, 1, -1], [0, 0, 1]]),
        ("1e-3, -2.5; .5, 4", [[1e-3, -2.5], [0.5, 4]]),
    ],
)
def test_parse_matrix_formats(text, expected):
    np.testing.assert_array_equal(parse_matrix(text), np.asarray(expected, dtype=float))


def test_every_alias_names_an_existing_preset():
    from polar2d.presets import PRESETS

    for alias, name in PRESET_ALIASES.items():
        assert resolve_preset(alias) == name
        assert name in PRESETS
    for name in PRESETS:  # the quoted names work too, in any case
        assert resolve_preset(name) == name
        assert resolve_preset(name.upper()) == name
    with pytest.raises(KeyError):
        resolve_preset("rotation 45°")


# ---------------------------------------------------------------- help


def test_help_explains_every_option(tmp_path):
    proc = run_cli("animate", "--help", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    text = proc.stdout
    animate = build_parser()._subparsers._group_actions[0].choices["animate"]
    options = [s for a in animate._actions for s in a.option_strings]
    assert {"--preset", "--from", "--to", "--frames", "--fps", "--output", "--force"} <= set(
        options
    )
    for opt in options:
        assert opt in text, opt
    for action in animate._actions:  # every option has a help sentence
        assert action.help, action.option_strings
    assert "examples:" in text and "python -m polar2d animate --from" in text
    assert "rot90" in text and "rotation 90°" in text  # the presets and their aliases
    assert "rows separated by ';'" in text  # the matrix format is documented

    top = run_cli("--help", cwd=tmp_path)
    assert top.returncode == 0 and "animate" in top.stdout


def test_no_command_prints_help_and_fails(tmp_path):
    proc = run_cli(cwd=tmp_path)
    assert proc.returncode == 2
    assert "animate" in proc.stderr


# ---------------------------------------------------------------- errors


@pytest.mark.parametrize(
    "matrix, words",
    [
        ("1,2;3", ["different lengths"]),
        ("a,b;c,d", ["non-number"]),
        ("1,2,3;4,5,6", ["2x3"]),
        ("nan,0;0,1", ["NaN"]),
        ("1,0,0;0,1,0;1,0,1", ["last row"]),
        ("", ["empty row"]),
        ("-x,0;0,1", ["non-number"]),  # a leading '-' is read as a matrix, not an option
    ],
)
def test_malformed_matrix_is_a_one_line_error(tmp_path, matrix, words):
    proc = run_cli("animate", "--to", matrix, cwd=tmp_path)
    assert_usage_error(proc, "--to", *words)
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_unknown_preset(tmp_path):
    proc = run_cli("animate", "--preset", "rotation 45°", cwd=tmp_path)
    assert_usage_error(proc, "unknown preset", "'rotation 45°'", "rot90")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "args, words",
    [
        (["--from", "1,0;0,1"], ["--from needs --to"]),
        (["--preset", "rot90", "--to", "0,-1;1,0"], ["not allowed with"]),
        (["--frames", "1"], ["--frames", "at least 2"]),
        (["--fps", "-3"], ["--fps", "positive"]),
        (["--output", "anim.mp4"], [".gif"]),
        (["--output", "missing/anim.gif"], ["does not exist"]),
    ],
)
def test_other_usage_errors(tmp_path, args, words):
    proc = run_cli("animate", *args, cwd=tmp_path)
    assert_usage_error(proc, *words)
    assert list(tmp_path.iterdir()) == []


def test_existing_output_is_not_overwritten_without_force(tmp_path):
    out = tmp_path / "polar2d_interpolation.gif"
    out.write_bytes(b"precious slide")
    proc = run_cli("animate", "--frames", "3", cwd=tmp_path)
    assert_usage_error(proc, "exists", "--force")
    assert out.read_bytes() == b"precious slide"
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]  # no temp file left

    proc = run_cli("animate", "--frames", "3", "--force", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    with PIL_Image.open(out) as im:
        assert im.format == "GIF" and im.n_frames == 3


# ---------------------------------------------------------------- the GIF


def test_preset_gif_has_the_requested_frames_and_rate(tmp_path):
    # an unusable MPLBACKEND must not matter: the CLI draws with Agg
    proc = run_cli(
        "animate",
        "--preset",
        "rot90",
        "--frames",
        "12",
        "--fps",
        "10",
        "-o",
        "quarter.gif",
        cwd=tmp_path,
        env_extra={"MPLBACKEND": "TkAgg", "DISPLAY": ""},
    )
    assert proc.returncode == 0, proc.stderr
    assert "quarter.gif" in proc.stdout and "12 frames" in proc.stdout
    with PIL_Image.open(tmp_path / "quarter.gif") as im:
        assert im.n_frames == 12
        assert im.info["duration"] == pytest.approx(100, abs=10)  # 10 fps
        assert min(im.size) >= 200


@pytest.mark.parametrize(
    "ends",
    [
        ["--from", "1,0;0,1", "--to", "0,-1;1,0"],
        ["--from", "-1,0;0,1", "--to", "-1,0;0,-1"],  # first entry negative
        ["--to", "[[-1, 0], [0, -1]]"],
        ["--preset", "rotation 180°"],
        ["--from", "1,0,-1;0,1,0;0,0,1", "--to", "0,-2,1;2,0,0.5;0,0,1"],
        ["--to", "0,-2,1;2,0,0.5;0,0,1", "--shape", "grid"],  # 2x2 identity start
        ["--preset", "reflection", "--shape", "circle", "--presentation"],
    ],
)
def test_gif_from_matrices(tmp_path, ends):
    proc = run_cli("animate", *ends, "--frames", "5", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    with PIL_Image.open(tmp_path / "polar2d_interpolation.gif") as im:
        assert im.n_frames == 5


def test_main_in_process_returns_zero(tmp_path):
    from polar2d.__main__ import main

    out = tmp_path / "a.gif"
    assert main(["animate", "--preset", "shear", "--frames", "2", "-o", str(out)]) == 0
    with PIL_Image.open(out) as im:
        assert im.n_frames == 2


def test_gif_gets_ordinary_file_permissions(tmp_path):
    out = tmp_path / "perm.gif"
    run = subprocess.run(
        [
            sys.executable,
            "-m",
            "polar2d",
            "animate",
            "--preset",
            "rot90",
            "--frames",
            "3",
            "--output",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stderr
    assert out.stat().st_mode & 0o044, "the GIF must be readable by others, like any new file"

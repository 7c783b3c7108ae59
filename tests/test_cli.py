"""The command line ``python -m polar2d animate``: its errors, its help and its GIF.

The usage cases run in-process (``polar2d.__main__.main(argv)``, output captured, the
exit status of argparse's ``SystemExit`` read back): an interpreter per case made this
file the slowest of the suite. A few cases need a process of their own and are marked
``slow``: signals, an unusable ``MPLBACKEND``, the full default animation, and
``python -m polar2d`` itself (one quick case of that stays unmarked).
"""

import base64
import io
import json
import os
import re
import signal
import subprocess
import sys
import time
from types import SimpleNamespace

import numpy as np
import pytest

from polar2d.__main__ import PRESET_ALIASES, build_parser, main, parse_matrix, resolve_preset
from polar2d.entry import MATRIX_GRAMMAR

PIL_Image = pytest.importorskip("PIL.Image")


def run_cli_process(*args, cwd, env_extra=None):
    """``python -m polar2d ARGS`` in a new interpreter (for what needs a process)."""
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


@pytest.fixture
def cli(capsys, monkeypatch):
    """``cli(*args, cwd=...)``: ``main(args)`` run in ``cwd``, as a finished process would
    report it: ``returncode`` (argparse's exits included), ``stdout``, ``stderr``."""

    def run(*args, cwd):
        monkeypatch.chdir(cwd)
        capsys.readouterr()  # drop anything printed before
        try:
            code = main(list(args))
        except SystemExit as exc:  # argparse: --help (0) and usage errors (2)
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        out, err = capsys.readouterr()
        return SimpleNamespace(returncode=code, stdout=out, stderr=err, args=args)

    return run


def gif_durations(im):
    """The display time of each frame of an open GIF, in milliseconds."""
    out = []
    for i in range(im.n_frames):
        im.seek(i)
        out.append(im.info["duration"])
    return out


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
        ("1/2, 0; 0, 1", [[0.5, 0], [0, 1]]),  # fractions, as in the apps
        ("−1, 0; 0, 1", [[-1, 0], [0, 1]]),  # a Unicode minus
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


def test_help_explains_every_option(cli, tmp_path):
    proc = cli("animate", "--help", cwd=tmp_path)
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
    assert " ".join(MATRIX_GRAMMAR.split()) in " ".join(text.split())  # the one grammar

    top = cli("--help", cwd=tmp_path)
    assert top.returncode == 0 and "animate" in top.stdout and "lessons" in top.stdout


def test_no_command_prints_help_and_fails(cli, tmp_path):
    proc = cli(cwd=tmp_path)
    assert proc.returncode == 2
    assert "animate" in proc.stderr and "lessons" in proc.stderr


def test_python_m_polar2d_runs(tmp_path):
    # the one process kept in the quick suite: `python -m polar2d` is the program itself
    proc = run_cli_process("--help", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "animate" in proc.stdout and "lessons" in proc.stdout
    proc = run_cli_process("animate", "--frames", "1", cwd=tmp_path)
    assert_usage_error(proc, "--frames", "at least 2")


# ---------------------------------------------------------------- errors


@pytest.mark.parametrize(
    "matrix, words",
    [
        ("1,2;3", ["row 2 has 1 entry and row 1 has 2"]),
        ("a,b;c,d", ['M1 m11: "a" is not a number']),
        ("1,2,3;4,5,6", ["2x3", "2x2 or 3x3"]),
        ("nan,0;0,1", ["not a finite number"]),
        ("1,0,0;0,1,0;1,0,1", ["last row"]),
        ("", ["M1 is empty"]),
        ("1,0;;0,1", ["row 2 is empty"]),
        ("1_000,0;0,1", ['"1_000" is not a number']),
        ("-x,0;0,1", ['"-x" is not a number']),  # a leading '-' is a matrix, not an option
    ],
)
def test_malformed_matrix_is_a_one_line_error(cli, tmp_path, matrix, words):
    proc = cli("animate", "--to", matrix, cwd=tmp_path)
    assert_usage_error(proc, "--to", *words)
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_unknown_preset(cli, tmp_path):
    proc = cli("animate", "--preset", "rotation 45°", cwd=tmp_path)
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
def test_other_usage_errors(cli, tmp_path, args, words):
    proc = cli("animate", *args, cwd=tmp_path)
    assert_usage_error(proc, *words)
    assert list(tmp_path.iterdir()) == []


def test_existing_output_is_not_overwritten_without_force(cli, tmp_path):
    out = tmp_path / "polar2d_interpolation.gif"
    out.write_bytes(b"precious slide")
    proc = cli("animate", "--frames", "3", cwd=tmp_path)
    assert_usage_error(proc, "exists", "--force")
    assert out.read_bytes() == b"precious slide"
    assert sorted(p.name for p in tmp_path.iterdir()) == [out.name]  # no temp file left

    proc = cli("animate", "--frames", "3", "--force", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    with PIL_Image.open(out) as im:
        assert im.format == "GIF" and im.n_frames == 3


# ---------------------------------------------------------------- the GIF


@pytest.mark.slow  # a process of its own, for its environment
def test_preset_gif_has_the_requested_frames_and_rate(tmp_path):
    # an unusable MPLBACKEND must not matter: the CLI draws with Agg
    proc = run_cli_process(
        "animate",
        "--preset",
        "rot90",
        "--frames",
        "13",
        "--fps",
        "10",
        "--hold",
        "0.3",
        "-o",
        "quarter.gif",
        cwd=tmp_path,
        env_extra={"MPLBACKEND": "TkAgg", "DISPLAY": ""},
    )
    assert proc.returncode == 0, proc.stderr
    assert "quarter.gif" in proc.stdout and "13 frames" in proc.stdout
    with PIL_Image.open(tmp_path / "quarter.gif") as im:
        assert im.n_frames == 13
        assert min(im.size) >= 200
        durations = gif_durations(im)
    assert durations[1:-1] == [100] * 11  # 10 fps
    assert durations[0] == durations[-1] == 100 + 300  # the ends held 0.3 s longer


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
def test_gif_from_matrices(cli, tmp_path, ends):
    proc = cli("animate", *ends, "--frames", "3", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    with PIL_Image.open(tmp_path / "polar2d_interpolation.gif") as im:
        assert im.n_frames == 3


def test_main_in_process_returns_zero(tmp_path):
    from polar2d.__main__ import main

    out = tmp_path / "a.gif"
    assert main(["animate", "--preset", "shear", "--frames", "2", "-o", str(out)]) == 0
    with PIL_Image.open(out) as im:
        assert im.n_frames == 3  # an even count gets t = 0.5 too


def test_gif_gets_ordinary_file_permissions(cli, tmp_path):
    out = tmp_path / "perm.gif"
    run = cli("animate", "--preset", "rot90", "--frames", "3", "--output", str(out), cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert out.stat().st_mode & 0o044, "the GIF must be readable by others, like any new file"


# ---------------------------------------------------------------- refusals, never a traceback


def assert_refused(proc, *words, status):
    """A non-zero exit ``status``, one line on stderr naming the problem, no traceback."""
    assert proc.returncode == status, proc
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "error" in lines[0] and "Traceback" not in proc.stderr
    assert len(lines[0]) < 400, lines[0]  # a huge argument is not echoed back whole
    for w in words:
        assert w in lines[0], (w, lines[0])


@pytest.mark.parametrize(
    "args, words",
    [
        (["--frames", "10**30"], ["--frames", "whole number", "600"]),
        (["--frames", str(10**30)], ["--frames", "too many", "600"]),
        (["--frames", "601"], ["--frames", "too many"]),
        (["--frames", "9" * 5000], ["--frames", "5000 chars"]),
        (["--dpi", "1e-9"], ["--dpi", "30 to 300"]),
        (["--dpi", "1e6"], ["--dpi", "30 to 300"]),
        (["--dpi", "nan"], ["--dpi", "30 to 300"]),
        (["--fps", "1e-9"], ["--fps", "0.1 to 50"]),
        (["--fps", "inf"], ["--fps", "0.1 to 50"]),
        (["--hold", "-1"], ["--hold", "0 to 10 seconds"]),
        (["--preset", ""], ["unknown preset ''", "rot90"]),
        (["--preset", "   "], ["unknown preset"]),
        (["--output", "anim.mp4"], [".gif or .html"]),
        (["--output", "anim"], [".gif or .html"]),
        (["--output", "a" * 300 + ".gif"], ["too long", "304 chars"]),
        (["--output", "a" * 5000 + ".html"], ["too long"]),
        (["--to", "1," * 50_000 + "1"], ["--to", "M1 is too long (100001 characters)"]),
        (["--from", "1_000,0;0,1", "--to", "1,0;0,1"], ["--from", '"1_000" is not a number']),
    ],
)
def test_refusals_are_one_line(cli, tmp_path, args, words):
    proc = cli("animate", *args, cwd=tmp_path)
    assert_refused(proc, *words, status=2)
    assert list(tmp_path.iterdir()) == []


def test_output_that_is_a_directory(cli, tmp_path):
    (tmp_path / "slides.gif").mkdir()
    proc = cli("animate", "-o", "slides.gif", "--force", cwd=tmp_path)
    assert_refused(proc, "is a directory", status=2)
    assert [p.name for p in tmp_path.iterdir()] == ["slides.gif"]


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="needs Linux /proc")
@pytest.mark.parametrize("name", ["/proc/x.gif", "/proc/x.html"])
def test_impossible_output_path_is_one_line(cli, tmp_path, name):
    proc = cli("animate", "-o", name, cwd=tmp_path)
    assert_refused(proc, "cannot write", repr(name), status=1)


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() == 0, reason="root writes anyway")
def test_unwritable_folder_is_one_line(cli, tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        proc = cli("animate", "-o", "locked/a.gif", cwd=tmp_path)
        assert_refused(proc, "cannot write", status=2)
        assert list(locked.iterdir()) == []
    finally:
        locked.chmod(0o755)


# the child starts with the signals as a terminal gives them, whatever the test run
# inherited: under `nohup make test` SIGHUP arrives ignored, and the CLI (rightly)
# leaves an ignored signal ignored
_DEFAULT_SIGNALS = (
    "import runpy, signal, sys\n"
    "for name in ('SIGTERM', 'SIGHUP'):\n"
    "    if hasattr(signal, name):\n"
    "        signal.signal(getattr(signal, name), signal.SIG_DFL)\n"
    "signal.signal(signal.SIGINT, signal.default_int_handler)\n"
)
_RUN_POLAR2D = (
    "sys.argv[0] = 'polar2d'\nrunpy.run_module('polar2d', run_name='__main__', alter_sys=True)\n"
)


def signalled_while_writing(tmp_path, out, sig, frames, ignore=()):
    """Run ``animate -o out`` in a child, send it ``sig`` once it is writing, and
    return ``(proc, stderr)`` when it ends. ``ignore``: signals the child starts with
    ignored (as under nohup)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    ignored = "".join(f"signal.signal({int(s)}, signal.SIG_IGN)\n" for s in ignore)
    code = _DEFAULT_SIGNALS + ignored + _RUN_POLAR2D
    proc = subprocess.Popen(
        [sys.executable, "-c", code, "animate", "--frames", str(frames), "--force",
         "-o", out.name],
        cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        # wait until it writes: the temporary file is there and has its first frame
        deadline = time.monotonic() + 120
        while not any(p.stat().st_size > 0 for p in tmp_path.glob(".polar2d-*")):
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "the CLI never started writing"
            time.sleep(0.05)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    return proc, err


@pytest.mark.slow  # a process to interrupt
@pytest.mark.parametrize("suffix", [".gif", ".html"])
@pytest.mark.parametrize(
    "sig",
    [signal.SIGINT, signal.SIGTERM, getattr(signal, "SIGHUP", None)],
    ids=["SIGINT", "SIGTERM", "SIGHUP"],
)
def test_signal_while_writing_leaves_no_file_behind(tmp_path, sig, suffix):
    if sig is None:
        pytest.skip("no SIGHUP here")
    out = tmp_path / f"slide{suffix}"
    out.write_bytes(b"the old slide")
    proc, err = signalled_while_writing(tmp_path, out, sig, frames=600)
    assert proc.returncode == 128 + sig, err  # 130 Ctrl-C, 143 SIGTERM, 129 SIGHUP
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert "interrupted" in err and signal.Signals(sig).name in err
    assert [p.name for p in tmp_path.iterdir()] == [out.name]  # no temporary file
    assert out.read_bytes() == b"the old slide"  # and the old file untouched


@pytest.mark.slow  # a process to hang up
@pytest.mark.skipif(not hasattr(signal, "SIGHUP"), reason="no SIGHUP here")
def test_a_hangup_under_nohup_lets_the_file_be_written(tmp_path):
    """Started with SIGHUP ignored (``nohup``), the CLI keeps it ignored: a hangup
    while it writes changes nothing, and the new file replaces the old one."""
    out = tmp_path / "slide.gif"
    out.write_bytes(b"the old slide")
    proc, err = signalled_while_writing(
        tmp_path, out, signal.SIGHUP, frames=40, ignore=[signal.SIGHUP]
    )
    assert proc.returncode == 0, err
    assert [p.name for p in tmp_path.iterdir()] == [out.name]  # no temporary file
    with PIL_Image.open(out) as im:
        assert im.format == "GIF" and im.n_frames > 1


# ---------------------------------------------------------------- GIF: t = 0.5 and the hold


def gif_frames(path):
    with PIL_Image.open(path) as im:
        durations = gif_durations(im)
        frames = []
        for i in range(im.n_frames):
            im.seek(i)
            frames.append(np.asarray(im.convert("RGB"), dtype=float))
    return frames, durations


@pytest.mark.slow  # the default: 41 frames
def test_rot180_gif_middle_frame_is_the_collapse(cli, tmp_path):
    from polar2d import export

    proc = cli("animate", "--preset", "rot180", "-o", "half.gif", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    frames, durations = gif_frames(tmp_path / "half.gif")
    n = len(frames)
    assert n == 41 and n % 2 == 1  # the default frame count is odd
    assert durations[1:-1] == [50] * (n - 2)  # 20 fps
    assert durations[0] == durations[-1] == 50 + 500  # both ends held 0.5 s
    # frame k of the GIF is the figure drawn at t = k / (n - 1): compare with fresh ones
    ts = [0.0, 0.45, 0.5, 0.55, 1.0]
    R180 = np.array([[-1.0, 0.0], [0.0, -1.0]])
    refs = [np.asarray(f, dtype=float) for f in export.render_frames(np.eye(2), R180, ts)]
    for k, expected_t in [(0, 0.0), (n // 2, 0.5), (n - 1, 1.0)]:
        diffs = [np.abs(frames[k] - r).mean() for r in refs]
        assert ts[int(np.argmin(diffs))] == expected_t, (k, diffs)
        assert min(diffs) < 1.0, diffs  # only palette rounding apart
    # at t = 0.5 the naive lerp of a half turn is the zero matrix: the shape is gone
    np.testing.assert_allclose((1 - 0.5) * np.eye(2) + 0.5 * R180, 0)


# ---------------------------------------------------------------- HTML: one file, no network


def test_html_export_is_one_self_contained_file(cli, tmp_path):
    proc = cli("animate", "--preset", "rot180", "--frames", "5", "-o", "demo.html", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "wrote demo.html (5 frames" in proc.stdout
    assert [p.name for p in tmp_path.iterdir()] == ["demo.html"]
    text = (tmp_path / "demo.html").read_text(encoding="utf-8")
    # nothing outside the file: no URL, no linked resource, no request from script
    assert not re.search(r"https?:|ftp:|<link|@import|url\(|fetch\(|XMLHttpRequest", text)
    for ref in re.findall(r"""<\w[^>]*?\b(?:src|href)\s*=\s*["']?([^"'\s>]*)""", text):
        assert ref.startswith("data:"), ref  # (the page's own tags link nothing today)
    assert "img.src = P2_FRAMES[i]" in text  # the frames come from the file itself
    frames = re.findall(r'"data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    assert len(frames) == 5
    sizes = set()
    for b64 in frames:
        with PIL_Image.open(io.BytesIO(base64.b64decode(b64))) as im:
            assert im.format == "PNG"
            sizes.add(im.size)
    assert sizes == {(800, 320)}
    times = json.loads(re.search(r"P2_TIMES = (\[[^\]]*\]);", text).group(1))
    assert times == [0, 0.25, 0.5, 0.75, 1]
    assert re.search(r'<input id="p2-t" type="range" min="0" max="4"', text)
    assert '<button id="p2-play"' in text
    assert "rotation 180°" in text  # the caption says what is shown


def test_htm_is_html_too(cli, tmp_path):
    proc = cli("animate", "--frames", "3", "-o", "a.HTM", cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "a.HTM").read_text(encoding="utf-8").startswith("<!DOCTYPE html>")

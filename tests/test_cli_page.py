"""``python -m polar2d page APP``, in-process: every app's page, and the refusals."""

import re

import pytest

from polar2d.__main__ import main
from polar2d.apps import APPS


def run(argv, capsys):
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's usage errors
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


def test_list_names_every_app(capsys):
    code, out, _ = run(["page", "--list"], capsys)
    assert code == 0
    for name, cls in APPS.items():
        assert re.search(rf"^\s+{name}\s+{re.escape(cls.title)}: sweeps ", out, re.M)


@pytest.mark.parametrize("name", list(APPS))
def test_page_of_every_app(name, tmp_path, capsys):
    out = tmp_path / "p.html"
    code, text, err = run(["page", name, "--frames", "3", "-o", str(out)], capsys)
    assert code == 0, err
    page = out.read_text(encoding="utf-8")
    n = page.count('"data:image/png;base64,')
    assert n == len(APPS[name].factory_function()().sweep_frames(3))
    assert not re.search(r"(src|href)=\"https?:", page)
    if n == 1:  # nothing to sweep: a picture, and no control that would do nothing
        assert f"wrote {out} ({APPS[name].title}: one picture" in text
        assert not re.search(r"<button|<input|id=\"p2-(play|t)\"|Drag the slider", page)
        assert 'getElementById("p2-frame").src = P2_FRAMES[0]' in page
    else:
        assert f"wrote {out} ({APPS[name].title}, {n} frames" in text
        assert '<button id="p2-play"' in page and '<input id="p2-t" type="range"' in page


def test_some_app_has_nothing_to_sweep():
    # the case above is not empty: the reflection explorer shows one matrix
    assert APPS["reflection"].sweep is None


@pytest.mark.parametrize(
    "argv, words",
    [
        (["page"], "name an app"),
        (["page", "nonsense"], "no app 'nonsense'; the apps are"),
        (["page", "knob", "-o", "{tmp}/x.gif"], "must end in .html"),
        (["page", "knob", "-o", "{tmp}/none/x.html"], "does not exist"),
        (["page", "knob", "--frames", "1"], "frames"),
        (["page", "knob", "--fps", "0"], "fps"),
    ],
)
def test_refusals_are_one_line(argv, words, tmp_path, capsys):
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    code, _, err = run(argv, capsys)
    assert code == 2
    assert words in err and len(err.strip().splitlines()) == 1, err


def test_an_existing_page_is_kept_without_force(tmp_path, capsys):
    out = tmp_path / "knob.html"
    out.write_text("mine")
    code, _, err = run(["page", "knob", "--frames", "3", "-o", str(out)], capsys)
    assert code == 2 and "--force" in err and out.read_text() == "mine"
    code, _, err = run(["page", "knob", "--frames", "3", "-o", str(out), "--force"], capsys)
    assert code == 0 and out.read_text() != "mine"

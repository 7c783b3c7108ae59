"""polar2d.export in-process: frame times, the streamed GIF and HTML writers, clean-up."""

import base64
import io
import json
import re

import numpy as np
import pytest

from polar2d import export

Image = pytest.importorskip("PIL.Image")

R90 = np.array([[0.0, -1.0], [1.0, 0.0]])


def solid_frames(colours, size=(40, 30)):
    """RGB frames: a coloured square on white, one per colour (few colours: lossless)."""
    for c in colours:
        im = Image.new("RGB", size, "white")
        im.paste(c, (5, 5, 20, 20))
        yield im


def decode_gif(data):
    with Image.open(io.BytesIO(data)) as im:
        out = []
        for i in range(im.n_frames):
            im.seek(i)
            out.append((np.asarray(im.convert("RGB")), im.info["duration"]))
        assert im.info.get("loop") == 0  # loops forever
    return out


@pytest.mark.parametrize("n", [2, 3, 4, 40, 41, 600])
def test_frame_times_always_include_half(n):
    t = export.frame_times(n)
    assert len(t) % 2 == 1 and len(t) in (n, n + 1)
    assert t[0] == 0.0 and t[-1] == 1.0 and t[len(t) // 2] == 0.5
    np.testing.assert_allclose(np.diff(t), 1 / (len(t) - 1), rtol=1e-12)


def test_gif_frames_decode_to_what_was_given_with_held_ends():
    colours = [(213, 94, 0), (0, 114, 178), (0, 114, 178), (0, 158, 115)]  # one repeat
    buf = io.BytesIO()
    assert export.write_gif(solid_frames(colours), buf, fps=25, hold=0.2) == 4
    decoded = decode_gif(buf.getvalue())
    assert len(decoded) == 4  # the repeated frame is kept, as a frame of its own
    for (pixels, _), expected in zip(decoded, solid_frames(colours), strict=True):
        np.testing.assert_array_equal(pixels, np.asarray(expected))
    assert [d for _, d in decoded] == [40 + 200, 40, 40, 40 + 200]


def test_gif_without_hold():
    buf = io.BytesIO()
    export.write_gif(solid_frames([(0, 0, 0), (255, 0, 0)]), buf, fps=10, hold=0)
    assert [d for _, d in decode_gif(buf.getvalue())] == [100, 100]


def test_html_page_embeds_every_frame():
    buf = io.StringIO()
    colours = [(0, 0, 0), (255, 0, 0), (0, 0, 255)]
    n = export.write_html(solid_frames(colours), [0.0, 0.5, 1.0], buf, fps=4, hold=1.0)
    text = buf.getvalue()
    assert n == 3 and text.rstrip().endswith("</html>")
    frames = re.findall(r'"data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    for b64, expected in zip(frames, solid_frames(colours), strict=True):
        with Image.open(io.BytesIO(base64.b64decode(b64))) as im:
            np.testing.assert_array_equal(np.asarray(im.convert("RGB")), np.asarray(expected))
    assert json.loads(re.search(r"P2_TIMES = (\[[^\]]*\]);", text).group(1)) == [0, 0.5, 1]
    assert "P2_STEP_MS = 250.0;" in text and "P2_HOLD_MS = 1000.0;" in text
    assert 'width="40" height="30"' in text


def test_render_frame_figure_size_follows_dpi():
    fig, update = export.render_frame_figure(np.eye(2), R90, dpi=50)
    update(0.5)
    fig.canvas.draw()
    assert fig.canvas.get_width_height() == (400, 160)  # 8 x 3.2 in


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"frames": 601}, "frames"),
        ({"frames": 1}, "frames"),
        ({"fps": 0}, "fps"),
        ({"dpi": 1e6}, "dpi"),
        ({"hold": 11}, "hold"),
    ],
)
def test_export_refuses_out_of_bounds(tmp_path, kwargs, words):
    with pytest.raises(ValueError, match=words):
        export.export_animation(np.eye(2), R90, tmp_path / "a.gif", **kwargs)
    assert list(tmp_path.iterdir()) == []


def test_export_refuses_unknown_extension(tmp_path):
    with pytest.raises(ValueError, match=r"\.gif, \.html"):
        export.export_animation(np.eye(2), R90, tmp_path / "a.mp4")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", ["a.gif", "a.html"])
def test_failure_while_drawing_leaves_no_file(tmp_path, monkeypatch, name):
    def failing(*args, **kwargs):
        yield from solid_frames([(0, 0, 0)])
        raise RuntimeError("the painter broke")

    monkeypatch.setattr(export, "render_frames", failing)
    (tmp_path / name).write_text("old")
    with pytest.raises(RuntimeError, match="painter"):
        export.export_animation(np.eye(2), R90, tmp_path / name, frames=5)
    assert [p.name for p in tmp_path.iterdir()] == [name]
    assert (tmp_path / name).read_text() == "old"


def test_export_writes_a_readable_file(tmp_path):
    out = tmp_path / "q.gif"
    assert export.export_animation(np.eye(2), R90, out, frames=4, dpi=40) == 5
    with Image.open(out) as im:
        assert im.n_frames == 5 and im.size == (320, 128)
    assert out.stat().st_mode & 0o044  # readable by others, like any new file

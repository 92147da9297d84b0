"""tools/png_file.py, the PNG writer of the figure scripts (issue 25, round four): what it writes decodes, by PIL's
own PNG reader (an independent decoder), to exactly the pixels it was given, opaque images as RGB and others as RGBA,
with the resolution in pHYs; and a figure saved by figure_setup.save holds exactly its Agg canvas's pixels."""
import io
import pathlib
import sys

import pytest

np = pytest.importorskip("numpy")
Image = pytest.importorskip("PIL.Image")
pytest.importorskip("matplotlib")
TOOLS = pathlib.Path(__file__).resolve().parents[2] / "tools"
sys.path.insert(0, str(TOOLS))
import figure_setup  # noqa: E402
from png_file import png_bytes  # noqa: E402


def decoded(data):
    image = Image.open(io.BytesIO(data))
    image.load()
    return image


def test_an_opaque_image_is_rgb_with_its_exact_pixels():
    rng = np.random.default_rng(7)
    rgba = rng.integers(0, 256, size=(37, 53, 4), dtype=np.uint8)
    rgba[..., 3] = 255
    image = decoded(png_bytes(rgba, 200))
    assert image.mode == "RGB" and image.size == (53, 37)
    assert np.array_equal(np.asarray(image), rgba[..., :3])
    assert image.info["dpi"] == pytest.approx((200, 200), abs=0.01)


def test_a_translucent_image_keeps_its_alpha():
    rng = np.random.default_rng(8)
    rgba = rng.integers(0, 256, size=(5, 300, 4), dtype=np.uint8)
    image = decoded(png_bytes(rgba, 72))
    assert image.mode == "RGBA"
    assert np.array_equal(np.asarray(image), rgba)
    assert image.info["dpi"] == pytest.approx((72, 72), abs=0.01)


def test_anything_but_height_width_4_bytes_is_refused():
    with pytest.raises(ValueError, match=r"\(height, width, 4\) uint8"):
        png_bytes(np.zeros((4, 4, 3), dtype=np.uint8), 200)
    with pytest.raises(ValueError, match=r"\(height, width, 4\) uint8"):
        png_bytes(np.zeros((4, 4, 4)), 200)


def test_a_saved_figure_holds_its_canvas_pixels_and_is_compressed(tmp_path):
    fig = figure_setup.figure(3.5, 2.5, left=0.5, right=0.1, bottom=0.4, top=0.1)
    ax = fig.subplots()
    t = np.linspace(0.0, 10.0, 2001)
    ax.plot(t, np.sin(t), label=r"$\hat d$")
    ax.legend()
    figure_setup.save(fig, tmp_path / "f.png", dpi=150)
    image = decoded((tmp_path / "f.png").read_bytes())
    fig.dpi = 150
    fig.canvas.draw()
    canvas = np.asarray(fig.canvas.buffer_rgba())
    assert image.size == (525, 375) and canvas.shape == (375, 525, 4)
    assert (canvas[..., 3] == 255).all() and image.mode == "RGB"
    assert np.array_equal(np.asarray(image), canvas[..., :3])
    assert (tmp_path / "f.png").stat().st_size < canvas[..., :3].size / 10  # a plot is mostly flat colour

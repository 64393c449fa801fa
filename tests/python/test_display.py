"""focal.Image and Scene._repr_png_: renders show themselves in Jupyter, through IPython's
display formatter (what a notebook cell calls on its value)."""

import struct
import zlib

import numpy as np
import pytest

import focal


def decode_png(data):
    """(H, W, 4) uint8 of an 8-bit RGBA PNG with unfiltered rows (what focal.Image writes),
    checking the signature and every chunk's CRC."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length : pos + 12 + length])
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF, kind
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour = header[:4]
    assert (depth, colour) == (8, 6)
    rows = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(height, 1 + 4 * width)
    assert not rows[:, 0].any(), "filter type 0 on every row"
    return rows[:, 1:].reshape(height, width, 4)


@pytest.fixture
def formatter():
    shell = pytest.importorskip("IPython.core.interactiveshell").InteractiveShell.instance()
    return shell.display_formatter


def test_an_image_shows_itself_as_its_png(formatter, small_demo):
    image = focal.show(small_demo)
    assert isinstance(image, focal.Image) and (image.width, image.height) == (48, 40)
    data, _ = formatter.format(image)
    assert "image/png" in data and data["text/plain"] == "focal.Image(48x40 sRGB8)"
    decoded = decode_png(data["image/png"])
    assert decoded.shape == (40, 48, 4)
    # the pixels `focal render -o x.png` writes: the render finished with the scene
    assert np.array_equal(decoded, focal.to_srgb8(focal.render(small_demo), scene=small_demo))
    assert decoded[..., :3].std() > 5, "a picture, not a flat colour"


def test_an_image_saves_the_png_the_cli_reads(tmp_path, small_demo):
    image = focal.Image(focal.render(small_demo), scene=small_demo)
    image.save(tmp_path / "a.png")
    assert np.array_equal(focal.to_srgb8(focal.read_image(tmp_path / "a.png")), np.asarray(image))
    assert np.array_equal(decode_png(image.to_png()), np.asarray(image))


def test_a_scene_with_a_volume_shows_itself_rendered(formatter, small_demo):
    data, _ = formatter.format(small_demo)
    assert decode_png(data["image/png"]).shape == (40, 48, 4)
    assert data["text/plain"].startswith("focal.Scene(")
    # a scene that names no volume has nothing to render: text only
    data, _ = formatter.format(focal.Scene({"render": {"width": 8, "height": 8}}))
    assert "image/png" not in data


def test_an_image_needs_four_channels():
    with pytest.raises(ValueError, match=r"\(H, W, 4\)"):
        focal.Image(np.zeros((4, 4, 3), np.uint8))

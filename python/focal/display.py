"""focal.Image: a finished 8-bit image that shows itself in Jupyter (IPython's `_repr_png_`,
as PIL and vedo images do), and focal.show, which renders a scene into one."""

import os
import struct
import zlib

import numpy as np

from .image import to_srgb8, write_image


def png_bytes(rgba):
    """A PNG file's bytes for (H, W, 4) uint8 straight-alpha sRGB RGBA (8 bits, colour type 6)."""
    rgba = np.ascontiguousarray(rgba, dtype=np.uint8)
    height, width = rgba.shape[:2]
    rows = np.zeros((height, 1 + 4 * width), dtype=np.uint8)  # filter byte 0 (none) per row
    rows[:, 1:] = rgba.reshape(height, 4 * width)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"sRGB", b"\x00")
        + chunk(b"IDAT", zlib.compress(rows.tobytes(), 6))
        + chunk(b"IEND", b"")
    )


class Image:
    """A finished image as a PNG holds it: (H, W, 4) uint8 sRGB, straight alpha, row 0 at the
    top. In Jupyter (or anything that asks for `_repr_png_`) it shows itself.

    Image(rgba8)                      an 8-bit image as focal.to_srgb8 gives it
    Image(focal.render(s), scene=s)   a render finished with the scene's background, exposure
                                      and tone map: the pixels `focal render -o x.png` writes
    Image(float_image)                converted as given (transparent where nothing was drawn)
    """

    __slots__ = ("rgba",)

    def __init__(self, image, scene=None, background=None):
        array = np.asarray(image)
        if array.ndim != 3 or array.shape[2] != 4:
            raise ValueError(f"focal.Image: expected an (H, W, 4) image, got shape {array.shape}")
        if array.dtype == np.uint8 and scene is None and background is None:
            self.rgba = np.array(array)
        else:
            self.rgba = to_srgb8(np.asarray(array, dtype=np.float32), background=background, scene=scene)

    @property
    def width(self):
        return self.rgba.shape[1]

    @property
    def height(self):
        return self.rgba.shape[0]

    def to_png(self):
        """The image as PNG file bytes."""
        return png_bytes(self.rgba)

    def _repr_png_(self):
        return self.to_png()

    def save(self, path):
        """Writes the image as a PNG file (focal.write_image)."""
        write_image(os.fspath(path), self.rgba)

    def __array__(self, dtype=None, copy=None):
        return self.rgba if dtype is None else self.rgba.astype(dtype)

    def __repr__(self):
        return f"focal.Image({self.width}x{self.height} sRGB8)"


def show(scene, volume=None, **options):
    """Renders `scene` (focal.render's arguments) and returns it finished as a focal.Image,
    which Jupyter displays."""
    from .render import _as_scene, render

    scene = _as_scene(scene)
    return Image(render(scene, volume, **options), scene=scene)

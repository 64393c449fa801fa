#!/usr/bin/env python3
"""Scale a PNG up to a given size as the viewer shows a reduced render (docs/viewer.md).

usage: /usr/bin/python3 scripts/figures/upsample_like_viewer.py IN.png OUT.png WIDTH HEIGHT

The viewer uploads a render's 8-bit sRGB bytes to a GL_RGB8 texture and draws it with
GL_LINEAR filtering and GL_CLAMP_TO_EDGE (apps/focal/view/image_texture.cpp): bilinear
interpolation of the sRGB bytes at each output pixel's centre, texel centres at (i + 0.5) / n,
rounded to 8 bits. This does the same on the CPU (needs numpy and Pillow).
"""
import sys

import numpy as np
from PIL import Image


def axis_weights(n_in, n_out):
    """Indices i0, i1 and weight of i1 for each output pixel along one axis."""
    x = (np.arange(n_out) + 0.5) * n_in / n_out - 0.5  # texel coordinate of the output centre
    i0 = np.floor(x).astype(int)
    w = x - i0
    return np.clip(i0, 0, n_in - 1), np.clip(i0 + 1, 0, n_in - 1), w


def upsample(rgb, width, height):
    src = rgb.astype(np.float64)
    y0, y1, wy = axis_weights(src.shape[0], height)
    x0, x1, wx = axis_weights(src.shape[1], width)
    rows = src[y0] * (1 - wy)[:, None, None] + src[y1] * wy[:, None, None]
    out = rows[:, x0] * (1 - wx)[None, :, None] + rows[:, x1] * wx[None, :, None]
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)


def main(argv):
    if len(argv) != 5:
        sys.exit(__doc__.strip().splitlines()[2])
    rgb = np.asarray(Image.open(argv[1]).convert("RGB"))
    Image.fromarray(upsample(rgb, int(argv[3]), int(argv[4]))).save(argv[2])


if __name__ == "__main__":
    main(sys.argv)

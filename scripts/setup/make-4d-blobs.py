#!/usr/bin/env python3
"""Writes the generated 4D volume of the time-series animation example (scenes/blobs-4d.json,
data/blobs-4d.mha): two soft balls orbiting each other and merging, FRAMES frames of N^3 uint8
voxels (1 mm, origin 0) in one zlib-compressed MetaImage file (NDims = 4), which focal reads
as a time series (docs/volume-io.md).

    python3 scripts/setup/make-4d-blobs.py [OUT.mha] [--size N] [--frames F]
"""
import argparse
import math
import os
import zlib

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("out", nargs="?", default=os.path.join(os.path.dirname(__file__), "..", "..", "data", "blobs-4d.mha"))
parser.add_argument("--size", type=int, default=48)
parser.add_argument("--frames", type=int, default=12)
args = parser.parse_args()

n, frames = args.size, args.frames
if os.path.dirname(args.out):
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
path = args.out
voxels = bytearray()
c = (n - 1) / 2.0
sigma = n * 0.12
for f in range(frames):
    phase = 2.0 * math.pi * f / frames
    gap = n * 0.22 * (1.0 - 0.6 * f / max(frames - 1, 1))  # the balls approach and merge
    centres = [(c + s * gap * math.cos(phase), c + s * gap * math.sin(phase), c) for s in (1.0, -1.0)]
    frame = bytearray(n * n * n)
    i = 0
    for z in range(n):
        for y in range(n):
            for x in range(n):
                v = 0.0
                for (cx, cy, cz) in centres:
                    d2 = (x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2
                    v += math.exp(-d2 / (2.0 * sigma * sigma))
                frame[i] = min(255, int(200.0 * v))
                i += 1
    voxels += frame
data = zlib.compress(bytes(voxels), 9)
header = (
    "ObjectType = Image\nNDims = 4\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
    f"CompressedData = True\nCompressedDataSize = {len(data)}\nOffset = 0 0 0 0\n"
    f"ElementSpacing = 1 1 1 1\nDimSize = {n} {n} {n} {frames}\nElementType = MET_UCHAR\n"
    "ElementDataFile = LOCAL\n"
)
with open(path, "wb") as out:
    out.write(header.encode("ascii"))
    out.write(data)
print(f"wrote {path} ({frames} frames of {n}^3 uint8)")

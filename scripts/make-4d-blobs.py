#!/usr/bin/env python3
"""Writes a generated 4D volume for the time-series animation example (scenes/blobs-4d.json):
two soft balls orbiting each other and merging, FRAMES frames of N^3 uint8 voxels (1 mm) in
one raw file named NAME_NxNxN_uint8.raw, which focal reads as a time series (docs/volume-io.md).

    python3 scripts/make-4d-blobs.py [OUT_DIR] [--size N] [--frames F]
"""
import argparse
import math
import os

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("out_dir", nargs="?", default=os.path.join(os.path.dirname(__file__), "..", "scenes", "generated"))
parser.add_argument("--size", type=int, default=48)
parser.add_argument("--frames", type=int, default=12)
args = parser.parse_args()

n, frames = args.size, args.frames
os.makedirs(args.out_dir, exist_ok=True)
path = os.path.join(args.out_dir, f"blobs_{n}x{n}x{n}_uint8.raw")
c = (n - 1) / 2.0
sigma = n * 0.12
with open(path, "wb") as out:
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
        out.write(frame)
print(f"wrote {path} ({frames} frames of {n}^3 uint8)")

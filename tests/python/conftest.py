"""Fixtures of the Python module's tests: the focal command, small scenes, volumes."""

import os
import subprocess

import numpy as np
import pytest

import focal


@pytest.fixture
def cli():
    """Runs the focal command: cli("render", ...) -> CompletedProcess (text output)."""
    binary = os.environ.get("FOCAL_BINARY", "focal")

    def run(*args, check=True):
        result = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        if check and result.returncode != 0:
            raise AssertionError(f"focal {' '.join(map(str, args))} failed: {result.stderr}")
        return result

    return run


@pytest.fixture
def source_dir():
    """The repository root."""
    return os.environ.get("FOCAL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture
def small_demo():
    """The demo scene at 48x40 pixels (DOF on, calibrated)."""
    scene = focal.Scene.demo()
    scene["render.width"] = 48
    scene["render.height"] = 40
    return scene


def ball(n=24, dtype=np.float32):
    """A (n, n, n) ball of value 1 (scaled to the dtype's range for integers) in zeros."""
    z, y, x = np.mgrid[0:n, 0:n, 0:n]
    r = np.sqrt((x - n / 2) ** 2 + (y - n / 2) ** 2 + (z - n / 2) ** 2)
    value = np.where(r < n / 3, 1.0, 0.0)
    if np.issubdtype(dtype, np.integer):
        value = value * 100
    return value.astype(dtype)


def away_from_page_end(values, order="C"):
    """A copy of `values` placed in a larger buffer so that it ends at least 64 bytes before a
    memory page's end: an array focal may share (it copies one that ends within 32 bytes of a
    page's end, where its SIMD loads could read past it), whatever numpy's allocator does."""
    import mmap

    nbytes = values.nbytes
    buffer = np.zeros(nbytes + 2 * mmap.PAGESIZE + 128, np.uint8)
    start = buffer.ctypes.data
    offset = next(o for o in range(0, 2 * mmap.PAGESIZE, 64)
                  if 64 <= (start + o + nbytes) % mmap.PAGESIZE <= mmap.PAGESIZE - 64)
    array = buffer[offset:offset + nbytes].view(values.dtype).reshape(values.shape, order=order)
    array[...] = values
    return array


def ball_scene(n=24, size=32):
    """A scene for ball(n): an opaque white TF above 0.5, anterior view, size x size pixels."""
    return focal.Scene(
        {
            "transfer_function": {
                "points": [{"value": 0.4, "alpha": 0}, {"value": 0.6, "alpha": 1}],
                "reference_length": 1,
            },
            "shading": {"model": "emission_absorption"},
            "camera": {"view": "anterior"},
            "render": {"width": size, "height": size},
        }
    )

"""Images as numpy arrays: (H, W, 4) float32 linear premultiplied RGBA, or (H, W, 4) uint8
sRGB with straight alpha; row 0 at the top (napari, pyvista, matplotlib's imshow)."""

import os

from . import _core
from .scene import Scene


def finish(image, scene=None, background=None):
    """The last step of `focal render`: the image over the background, times the exposure,
    tone mapped (render.background, render.exposure, render.tonemap of `scene`, or the
    defaults). `background` (straight RGB or RGBA in [0, 1]) replaces the scene's. Returns
    linear premultiplied float32 (H, W, 4): what an EXR stores."""
    if background is not None or scene is None:
        scene = Scene(scene) if scene is not None else Scene()
        if background is not None:
            scene["render.background"] = [float(c) for c in background]
    elif not isinstance(scene, Scene):
        scene = Scene(scene)
    return _core.finish_image(image, scene._impl)


def to_srgb8(image, background=None, scene=None):
    """8-bit sRGB RGBA (H, W, 4) uint8 with straight alpha, exactly as a PNG of focal stores it.

    With `scene` or `background` the image is finished first (focal.finish): over that
    background, with the scene's exposure and tone map, so to_srgb8(render(s), scene=s) is
    bit for bit what `focal render s.json -o x.png` writes. Without either it is converted
    as given (transparent where nothing was drawn)."""
    if background is not None or scene is not None:
        image = finish(image, scene, background)
    return _core.to_srgb8(image)


def write_image(path, image):
    """Writes `image` as PNG (8-bit sRGB, straight alpha) or EXR (linear float), by the
    path's extension. A float image is written as given: pass focal.finish(image, scene)
    for what `focal render` writes. A uint8 image is sRGB (exact for opaque pixels)."""
    _core.write_image(os.fspath(path), image)


def read_image(path):
    """Reads a PNG (sRGB to linear, premultiplied) or EXR (linear) as (H, W, 4) float32."""
    return _core.read_image(os.fspath(path))


def compare(a, b):
    """(PSNR in dB, SSIM) of two images, as `focal compare` computes them: over their 8-bit
    sRGB values (docs/design.md §7); PSNR is inf for identical images. Compare finished
    images (focal.finish) for the CLI's figures; float images count as over black."""
    return _core.compare(a, b)

"""Rendering: focal.render for one image, focal.Renderer for many (it keeps its caches)."""

import warnings

import numpy as np

from . import _core
from .scene import Scene
from .volume import Volume, read_volume


class RenderWarning(UserWarning):
    """A parameter the renderer clamped rather than rejected (the CLI prints these as
    "focal: warning: ...")."""


def _as_scene(scene):
    return scene if isinstance(scene, Scene) else Scene(scene)


def _volume_for(scene, volume, max_memory=None, progress=None):
    """The volume to render `scene` with: `volume`, an array made into one, or the scene's own."""
    if volume is None:
        return read_volume(scene, max_memory=max_memory, progress=progress)
    if isinstance(volume, Volume):
        return volume
    return Volume(np.asarray(volume))


def renderer_names():
    """The renderers this build knows: ["cpu", "gl", "reference"]."""
    return _core.renderer_names()


class Renderer:
    """A renderer made by name, kept across calls with its caches (the volume's gradients and
    min/max grid, GL textures), for loops that move the camera or the focus.

    Renderer("cpu")        the slice renderer on the CPU (multithreaded, SIMD)
    Renderer("gl")         the slice renderer in OpenGL (EGL headless)
    Renderer("reference")  the thin-lens Monte Carlo reference (ground truth, slow)

    An unknown name, or one this build or machine cannot make, raises focal.InputError. One
    render runs at a time per Renderer; renderers in different threads run at once.
    """

    def __init__(self, name="cpu", **unexpected):
        if unexpected:
            _no_backend("Renderer", unexpected)
        self._impl = _core.Renderer(name)
        #: What the last render did: renderer, slices, warnings, lens (R, focal length,
        #: f-number), setup_ms, draw_ms, lens_samples (the reference: mean lens samples per
        #: pixel; 0 for the slice renderers).
        self.last_stats = None

    @property
    def name(self):
        """The name make_renderer knows it by."""
        return self._impl.name

    def render(self, scene, volume=None, progress=None):
        """Renders `scene` (a Scene, dict, JSON text or path) with `volume` (a Volume, a 3D
        array, or None: the scene's volume.path or demo) and returns the image: a numpy array
        of shape (H, W, 4), float32, linear premultiplied RGBA before the background, row 0 at
        the top. The scene's render.renderer is not consulted: this renderer draws.

        progress: callable(fraction) or None, called with the GIL from the render's threads.
        The GIL is released while rendering; Ctrl-C (or an exception in `progress`) stops a
        reference render. Invalid parameters raise focal.InputError, limits
        focal.ResourceLimitError; clamped ones warn (RenderWarning).
        """
        return self._render(_as_scene(scene), volume, progress)

    def _render(self, scene, volume, progress):
        """render() for a Scene; warnings point at the caller of render() or focal.render()."""
        volume = _volume_for(scene, volume)
        image, stats = self._impl.render(scene._impl, volume._impl, progress)
        self.last_stats = stats
        for message in stats["warnings"]:
            warnings.warn(message, RenderWarning, stacklevel=3)
        return image

    def __repr__(self):
        return f"focal.Renderer({self.name!r})"


def _no_backend(function, unexpected):
    """The TypeError for keyword arguments `function` does not take; `backend`, the older
    spelling of the renderer ("cpu" | "gl" with renderer "slice" | "reference"), says what
    replaced it. Only scene files written before the renderer was one name still read it."""
    if "backend" in unexpected:
        raise TypeError(
            f"{function}() got an unexpected keyword argument 'backend': the renderer is one name now, "
            f"use renderer= (one of {', '.join(_core.renderer_names())})"
        )
    name = next(iter(unexpected))
    raise TypeError(f"{function}() got an unexpected keyword argument '{name}'")


def _error(source, location, message):
    error = _core.InputError(f"{source}:{location}: {message}")
    error.source, error.location, error.message = source, location, message
    return error


_requested_threads = None


def set_threads(threads):
    """Limits focal's thread pool to `threads` worker threads (0: every hardware thread).
    Images do not depend on it. Waits for running renders to finish."""
    global _requested_threads
    _core.set_threads(int(threads))
    _requested_threads = int(threads)


def thread_count():
    """The threads focal's pool runs on now."""
    return _core.thread_count()


def render(
    scene,
    volume=None,
    renderer=None,
    lens_samples=None,
    lens_noise=None,
    threads=None,
    progress=None,
    max_memory=None,
    **unexpected,
):
    """Renders one image of `scene` and returns it as a numpy array of shape (H, W, 4),
    float32, linear premultiplied RGBA before the background and tone map, row 0 at the top
    (focal.to_srgb8(image, scene=scene) gives what `focal render -o x.png` writes).

    scene         a Scene, a dict of scene keys, JSON text or a scene file's path
    volume        a Volume, a 3D array (nz, ny, nx), or None: the scene's volume (path or demo)
    renderer      "cpu", "gl" or "reference" (focal.renderer_names()); None: the scene's
                  render.renderer. The older backend= spelling raises TypeError.
    lens_samples  reference renderer: lens samples per pixel (render.lens_samples), the most
                  per pixel when adaptive
    lens_noise    reference renderer: adaptive sampling until each pixel's standard error is
                  below this (render.lens_noise; 0: off)
    threads       size of focal's thread pool (set_threads), kept for later renders
    progress      callable(fraction) or None
    max_memory    bytes a volume read from the scene may take

    A new renderer is made for each call; use focal.Renderer to keep caches across renders.
    The GIL is released while rendering; Ctrl-C interrupts a long (reference) render with
    KeyboardInterrupt. Invalid parameters raise focal.InputError with the CLI's message.
    """
    if unexpected:
        _no_backend("render", unexpected)
    scene = _as_scene(scene)
    if renderer is not None and renderer not in _core.renderer_names():
        names = ", ".join(_core.renderer_names())
        raise _error("render()", "renderer", f'unknown renderer "{renderer}" (expected one of {names})')
    if renderer is not None or lens_samples is not None or lens_noise is not None:
        scene = scene.copy()
        if renderer is not None:
            scene["render.renderer"] = renderer
        if lens_samples is not None:
            scene["render.lens_samples"] = lens_samples
        if lens_noise is not None:
            scene["render.lens_noise"] = lens_noise
    if threads is not None and threads != _requested_threads:
        set_threads(threads)
    volume = _volume_for(scene, volume, max_memory, progress)
    return Renderer(scene["render.renderer"])._render(scene, volume, progress)


def pick_focus(scene, volume, x, y):
    """The focus rule of `focal render --focus-pixel` and the viewer's click: the first point
    along pixel (x, y)'s ray (slices of the scene, no DOF) where accumulated opacity reaches
    0.5, as a world point (x, y, z); None when it never does. Pixel (0, 0) is the top-left
    corner; set it with scene.dof.focus = point."""
    scene = _as_scene(scene)
    volume = _volume_for(scene, volume)
    return _core.pick_focus(scene._impl, volume._impl, float(x), float(y))

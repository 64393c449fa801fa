"""focal: depth of field for direct volume rendering (Schott et al. 2010), from Python.

Volumes come in as numpy arrays of shape (nz, ny, nx) or from files; scenes are the JSON
scene format (docs/scene-format.md) as dicts, JSON text or files; images come out as numpy
arrays of shape (H, W, 4), float32 linear premultiplied RGBA, row 0 at the top; animation
files (docs/animation.md) render frame by frame with focal.animate.

    import focal
    scene = focal.Scene.demo()
    scene.dof.R = 0.05
    image = focal.render(scene)                       # (H, W, 4) float32
    rgba = focal.to_srgb8(image, scene=scene)         # (H, W, 4) uint8, as a PNG holds it
    focal.show(scene)                                 # a focal.Image: Jupyter displays it

A Scene with a volume displays itself rendered in Jupyter too; focal.Scene.for_volume(v)
is what `focal render VOLUME` renders (calibrated depth of field focused at the centre).

See docs/python.md for a tutorial.
"""

from ._core import InputError, ResourceLimitError, __version__
from .animation import Animation, animate
from .display import Image, show
from .image import compare, finish, read_image, to_srgb8, write_image
from .render import RenderWarning, Renderer, pick_focus, render, renderer_names, set_threads, thread_count
from .scene import Scene, scene_keys
from .volume import Volume, demo_volume, read_volume

__all__ = [
    "Animation",
    "Image",
    "InputError",
    "ResourceLimitError",
    "RenderWarning",
    "Renderer",
    "Scene",
    "Volume",
    "animate",
    "compare",
    "demo_volume",
    "finish",
    "pick_focus",
    "read_image",
    "read_volume",
    "render",
    "renderer_names",
    "scene_keys",
    "set_threads",
    "show",
    "thread_count",
    "to_srgb8",
    "write_image",
]

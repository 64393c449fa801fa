"""Animations: focal.Animation reads an animation file (docs/animation.md), focal.animate
renders its frames, as `focal animate` does, one Renderer for every frame."""

import os
import warnings

import numpy as np

from . import _core
from .render import Renderer, RenderWarning, _error
from .scene import Scene
from .volume import Volume, read_volume

#: Source named in the errors of animations made from dicts and JSON text, and of set().
SOURCE = "animation"


def _wrap_scene(impl):
    scene = Scene()
    object.__setattr__(scene, "_impl", impl)
    return scene


def _frame_renderer(volume=None, renderer=None):
    """The library's frame loop body (animation/frame_renderer.h), as `focal animate` renders
    each frame: `volume` for every frame when given, else each scene's own (volume.path and
    volume.frame, or the demo), loaded when it changes, one in memory; `renderer` (a
    focal.Renderer) for every frame, else one of render.renderer, made again when it changes."""
    if volume is not None and not isinstance(volume, Volume):
        volume = Volume(np.asarray(volume))
    return _Frames(
        _core.FrameRenderer(None if volume is None else volume._impl, None if renderer is None else renderer._impl),
        volume,
    )


class _Frames:
    """A _core.FrameRenderer and the volume it was given (None: each scene's own)."""

    __slots__ = ("impl", "given")

    def __init__(self, impl, given):
        self.impl, self.given = impl, given


class Animation:
    """An animation: a base scene and keyframe tracks over scene keys (docs/animation.md),
    read and validated as `focal animate` reads it: a bad file raises focal.InputError with
    the CLI's message, naming the file and the JSON path ("anim.json:tracks[0].keys[1].time:
    ...").

    Animation("anim.json")     from a file (a str path or os.PathLike); the base scene's
                               relative paths resolve against the file's folder
    Animation({"scene": ...})  from a dict
    Animation('{"scene": ...') from JSON text (a str starting with "{")

    base_dir: for a dict or JSON text, the folder that a "scene" file name and relative
    volume paths resolve against (default: the working directory).

    Focus keys given as a pixel or "auto" are picked on the volume, once, when a frame's scene
    is first asked for (scene(), focal.animate); set() changes the base scene as
    `focal animate --set` does, before that.
    """

    __slots__ = ("_impl", "_resolved_with")

    def __init__(self, source, base_dir=None):
        base = "" if base_dir is None else os.fspath(base_dir)
        if isinstance(source, dict):
            impl = _core.Animation.from_value(source, SOURCE, base)
        elif isinstance(source, str) and source.lstrip().startswith("{"):
            impl = _core.Animation.from_json(source, SOURCE, base)
        elif isinstance(source, (str, os.PathLike)):
            impl = _core.Animation.from_file(os.fspath(source))
        else:
            raise TypeError(f"focal.Animation: expected a dict, JSON text or a path, got {type(source).__name__}")
        self._impl = impl
        self._resolved_with = None

    @property
    def frame_count(self):
        """Frames: floor(duration * fps) + 1, or the file's "frames"."""
        return self._impl.frame_count

    @property
    def fps(self):
        """Frames per second; frame i is at time i / fps."""
        return self._impl.fps

    @property
    def duration(self):
        """Seconds from the first frame to the last."""
        return (self.frame_count - 1) / self.fps

    @property
    def source(self):
        """The file, or "animation" for a dict or JSON text: what errors name."""
        return self._impl.source

    @property
    def tracks(self):
        """The scene keys the tracks set, in the file's order."""
        return self._impl.track_keys

    @property
    def base_scene(self):
        """The base scene (a copy), before the tracks set their keys."""
        return _wrap_scene(self._impl.base_scene())

    def set(self, key_path, value):
        """Sets a key of the base scene, as `focal animate --set key=value` does (a track of
        the same key still sets it on top): set("render.width", 96). Validated as a scene
        file is; an invalid value raises focal.InputError and changes nothing."""
        self._impl.set(key_path, value, SOURCE)

    def time_of(self, frame):
        """The time of frame `frame`, in seconds."""
        return frame / self.fps

    def _resolve(self, frames):
        """Picks the focus of pixel and "auto" keys (and fits a camera view) with the volumes of
        `frames` (a _frame_renderer), unless done already with the same volume."""
        if self._impl.resolved and self._resolved_with is not None and self._resolved_with[0] is frames.given:
            return
        self._impl.resolve(frames.impl.volume)
        self._resolved_with = (frames.given,)

    def scene(self, frame, volume=None):
        """The scene of frame `frame` (time frame / fps): the base scene with every track's
        value at that time. Pixel and "auto" focus keys are picked on `volume` (a Volume or 3D
        array), or on the scene's own volume when None, as focal.animate does."""
        self._resolve(_frame_renderer(volume))
        return _wrap_scene(self._impl.scene(int(frame)))

    def __len__(self):
        return self.frame_count

    def __repr__(self):
        return f"focal.Animation({self.source!r}: {self.frame_count} frames at {self.fps:g} fps, tracks {self.tracks})"


def _frame_list(frames, count):
    if frames is None:
        return list(range(count))
    if isinstance(frames, (int, np.integer)):
        frames = [frames]
    elif isinstance(frames, slice):
        frames = range(count)[frames]
    frames = [int(f) for f in frames]
    for f in frames:
        if f < 0 or f >= count:
            raise _error(
                "animate()",
                "frames",
                f"frame {f} is not within 0:{count - 1} (the animation has {count} frame{'' if count == 1 else 's'})",
            )
    return frames


def animate(animation, volume=None, renderer=None, frames=None, output=None, progress=None):
    """Renders the frames of `animation` and yields them one by one, in order: numpy arrays
    of shape (H, W, 4), float32, linear premultiplied RGBA before the background (as
    focal.render returns; focal.finish(image, animation.scene(i)) or
    focal.to_srgb8(image, scene=animation.scene(i)) give what `focal animate` writes, bit for
    bit).

    animation  a focal.Animation, or what Animation() takes (a path, dict, JSON text)
    volume     a Volume or 3D array for every frame, or None: each frame's scene's own volume
               (volume.path and volume.frame, or the demo), loaded when it changes
    renderer   "cpu", "gl", "reference" or a focal.Renderer, used for every frame (its caches
               are kept between frames); None: the scene's render.renderer
    frames     None (every frame), a frame number, a slice or an iterable of frame numbers
    output     None, or where to write the frames as `focal animate -o` does: a video
               (.mp4, .mov, .mkv: H.264; .webm: VP9; needs ffmpeg) or numbered files
               ("frames/%04d.png", "frames/%04d.exr"); the video is complete once the last
               frame has been yielded, and a run stopped early leaves none
    progress   callable(fraction) called after each frame, or None

    Arguments, the output and pixel focus keys are checked before the first frame is
    yielded. The GIL is released while each frame renders; Ctrl-C stops the animation with
    KeyboardInterrupt after the frame in progress. Errors raise focal.InputError with the
    CLI's message ("... (animation frame N)" for a frame's volume or render).

        for i, image in enumerate(focal.animate("scenes/demo-focus-pull.json")): ...
        video = np.stack(list(focal.animate(anim, output="pull.mp4")))
    """
    if not isinstance(animation, Animation):
        animation = Animation(animation)
    chosen = _frame_list(frames, animation.frame_count)
    if isinstance(renderer, str):
        renderer = Renderer(renderer)
    elif renderer is not None and not isinstance(renderer, Renderer):
        raise TypeError(f"animate(): renderer: expected a name or a focal.Renderer, got {type(renderer).__name__}")
    out = None if output is None else _core.FrameOutput(os.fspath(output), animation.fps, "animate()", "output")
    frames = _frame_renderer(volume, renderer)
    animation._resolve(frames)
    return _frames(animation, chosen, frames, renderer, out, progress)


def _frames(animation, frames, renderer_of, renderer, out, progress):
    try:
        for done, frame in enumerate(frames, 1):
            image, finished, stats = renderer_of.impl.render(animation._impl.scene(frame), frame)
            if renderer is not None:
                renderer.last_stats = stats
            for message in stats["warnings"]:
                warnings.warn(message, RenderWarning, stacklevel=2)
            if out is not None:
                out.write(frame, finished)
            if progress is not None:
                progress(done / len(frames))
            yield image
        if out is not None:
            out.finish()
    finally:
        out = None  # an unfinished video is removed now, not when the traceback goes

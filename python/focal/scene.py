"""focal.Scene: the scene file format (docs/scene-format.md) as a Python object.

Every key of the format works, through the library's own JSON reader and writer: a wrong key,
type or range raises focal.InputError with the message `focal render` prints for the same
scene file.
"""

import os
import re

from . import _core


def scene_keys():
    """Every scene key, from the library's key table: a list of dicts with path, type,
    default, range, choices, flag (the command line's) and help (docs/scene-format.md)."""
    return _core.scene_keys()


#: The sections of a scene, reachable as attributes: scene.dof.R, scene.camera.eye, ...
SECTIONS = tuple(dict.fromkeys(key["path"].split(".")[0] for key in _core.scene_keys()))
_KEYS = {key["path"] for key in _core.scene_keys()}

#: Source named in the errors of scenes made from dicts and JSON text, and of changes.
SOURCE = "scene"

_STEP = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def _steps(key_path):
    """'camera.eye[2]' -> ['camera', 'eye', 2]."""
    return [int(index) if index else key for key, index in _STEP.findall(key_path)]


class Scene:
    """Everything a render needs besides the voxels: volume source, transfer function, shading,
    camera, depth of field and image settings (docs/scene-format.md).

    Scene()                      the defaults (the camera fitted to the volume from the front)
    Scene.for_volume(volume)     what `focal render VOLUME` renders for that volume
    Scene({"dof": {...}, ...})   from a dict of scene keys
    Scene('{"dof": ...}')        from JSON text (a str starting with "{")
    Scene("scene.json")          from a file (a str path or os.PathLike); a relative
                                 volume.path is resolved against the file's folder
    Scene(other_scene)           a copy

    Keys are read and set by key path or as attributes of the sections:

        scene["dof.R"] = 0.08          scene.dof.R = 0.08
        scene["camera.eye[2]"]         scene.camera.eye
        scene.dof = {"enabled": True}  (a whole section)

    Every change is validated as a scene file is; an invalid one raises focal.InputError and
    leaves the scene unchanged. Setting a key of an exclusive pair drops the other side
    (camera.view replaces eye/target/up), and None restores a key's default.
    """

    __slots__ = ("_impl",)

    def __init__(self, source=None):
        if source is None:
            impl = _core.Scene()
        elif isinstance(source, Scene):
            impl = source._impl.copy()
        elif isinstance(source, dict):
            impl = _core.Scene.from_value(source, SOURCE)
        elif isinstance(source, str) and source.lstrip().startswith("{"):
            impl = _core.Scene.from_json(source, SOURCE)
        elif isinstance(source, (str, os.PathLike)):
            impl = _core.Scene.from_file(os.fspath(source))
        else:
            raise TypeError(f"focal.Scene: expected a dict, JSON text, a path or a Scene, got {type(source).__name__}")
        object.__setattr__(self, "_impl", impl)

    @classmethod
    def from_dict(cls, value):
        """A scene from a dict of scene keys."""
        return cls(dict(value))

    @classmethod
    def from_json(cls, text):
        """A scene from JSON text (// and /* */ comments allowed)."""
        scene = cls()
        object.__setattr__(scene, "_impl", _core.Scene.from_json(text, SOURCE))
        return scene

    @classmethod
    def from_file(cls, path):
        """A scene from a scene file; a relative volume.path is resolved against its folder."""
        scene = cls()
        object.__setattr__(scene, "_impl", _core.Scene.from_file(os.fspath(path)))
        return scene

    @classmethod
    def demo(cls):
        """The scene of the built-in demo volume (calibrated DOF focused on the torus)."""
        scene = cls()
        object.__setattr__(scene, "_impl", _core.Scene.demo())
        return scene

    @classmethod
    def for_volume(cls, volume):
        """What `focal render VOLUME` renders: Phong, a camera fitted from the anterior side,
        a white ramp TF over the upper three quarters of the value range, calibrated depth of
        field focused where the centre pixel's ray reaches opacity 0.5, with an R that blurs
        the volume's farthest corner by 1.5 % of the image height. `volume`: a focal.Volume,
        a 3D array, or a file's path (then volume.path names it)."""
        from .volume import Volume, read_volume

        if isinstance(volume, (str, os.PathLike)):
            volume = read_volume(volume)
        elif not isinstance(volume, Volume):
            volume = Volume(volume)
        scene = cls()
        object.__setattr__(scene, "_impl", _core.Scene.for_volume(volume._impl))
        return scene

    def _repr_png_(self):
        """The scene rendered (with its own volume: volume.path or the demo) as PNG bytes, for
        Jupyter; None for a scene that names no volume."""
        source = self.to_dict().get("volume", {})
        if not source.get("demo") and not source.get("path"):
            return None
        from .display import show

        return show(self).to_png()

    def to_dict(self):
        """Every key of the scene as a dict (what to_json writes)."""
        return self._impl.to_value()

    def to_json(self, indent=2):
        """The scene as JSON text, as `focal render --save-scene` writes it."""
        return self._impl.to_json(indent)

    def save(self, path):
        """Writes the scene as a JSON scene file (atomically)."""
        self._impl.save(os.fspath(path))

    def copy(self):
        """An independent copy."""
        return Scene(self)

    __copy__ = copy

    def __deepcopy__(self, memo):
        return Scene(self)

    def update(self, values=None, **sections):
        """Sets several keys at once: update({"dof.R": 0.1, "render.width": 64}) or
        update(dof={"enabled": True}); all or nothing."""
        changed = self.copy()
        for key, value in {**(values or {}), **sections}.items():
            changed[key] = value
        object.__setattr__(self, "_impl", changed._impl)

    def __getitem__(self, key_path):
        """The value at a key path ("dof.R", "camera.eye[0]"); None for a key that is valid but
        unset (dof.focus without a focus); KeyError for a key the format does not have."""
        steps = _steps(key_path)
        if not steps or steps[0] not in SECTIONS or (len(steps) > 1 and f"{steps[0]}.{steps[1]}" not in _KEYS):
            section = [key for key in sorted(_KEYS) if key.startswith(f"{steps[0]}.")] if steps else []
            raise KeyError(f"{SOURCE}:{key_path}: unknown key (expected one of {', '.join(section or SECTIONS)})")
        node = self.to_dict()
        for step in steps:
            try:
                node = node[step]
            except (KeyError, IndexError, TypeError):
                return None
        return node

    def __setitem__(self, key_path, value):
        self._impl.set(key_path, value, SOURCE)

    def __getattr__(self, name):
        if name in SECTIONS:
            return _Section(self, name)
        raise AttributeError(f"focal.Scene has no attribute {name!r} (sections: {', '.join(SECTIONS)})")

    def __setattr__(self, name, value):
        if name not in SECTIONS:
            raise AttributeError(f"focal.Scene has no attribute {name!r} (sections: {', '.join(SECTIONS)})")
        self[name] = value

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(SECTIONS))

    def __eq__(self, other):
        return isinstance(other, Scene) and self.to_dict() == other.to_dict()

    def __repr__(self):
        return f"focal.Scene({self.to_dict()!r})"


class _Section:
    """One section of a Scene (scene.dof, scene.render, ...): its keys as attributes."""

    __slots__ = ("_scene", "_name")

    def __init__(self, scene, name):
        object.__setattr__(self, "_scene", scene)
        object.__setattr__(self, "_name", name)

    def __getattr__(self, key):
        try:
            return self._scene[f"{self._name}.{key}"]
        except KeyError as error:
            raise AttributeError(error.args[0]) from None

    def __setattr__(self, key, value):
        self._scene[f"{self._name}.{key}"] = value

    def __getitem__(self, key):
        return self._scene[f"{self._name}.{key}"]

    def __setitem__(self, key, value):
        self._scene[f"{self._name}.{key}"] = value

    def to_dict(self):
        """The section's keys as a dict."""
        return self._scene.to_dict().get(self._name, {})

    def __dir__(self):
        return sorted(key.split(".", 1)[1] for key in _KEYS if key.startswith(f"{self._name}."))

    def __repr__(self):
        return f"{self._name}: {self.to_dict()!r}"

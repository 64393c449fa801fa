"""focal.Volume: a 3D scalar volume, from a numpy array or a file."""

import os

import numpy as np

from . import _core


class Volume:
    """A 3D scalar volume with its place in world space.

    Volume(array, spacing=(sz, sy, sx), origin=(x, y, z), direction=None, copy=None)

    array      any 3D numpy array (or array-like) in C order, shape (nz, ny, nx): x varies
               fastest, as nibabel (after .T), napari and SimpleITK users hold volumes.
               uint8, int8, uint16, int16 and float32 are kept as stored; other integer and
               floating-point types are converted to float32. NaN and infinite voxels are
               transparent (as in files); an array with no finite voxel is an error.
    spacing    voxel size along the array's axes (z, y, x), as napari's `scale`, > 0.
    origin     world position (x, y, z) of voxel [0, 0, 0], in the same world frame as the
               scene's camera and focus points (docs/design.md §1).
    direction  3x3 matrix whose columns are the world directions of the x, y and z index
               axes (default: identity).
    copy       None: share the array's memory when it can (the dtype is kept as stored, the
               array is C-contiguous and aligned, and it does not end within 32 bytes of a
               memory page's end, which focal's SIMD loads may read), copy otherwise; True:
               always copy; False: never copy (ValueError saying why when it cannot share).

    A volume that shares memory keeps the array alive; np.shares_memory(volume.array, array)
    tells. After writing into a shared array, call volume.modified(): renderers key their
    caches (gradients, min/max grid) on the voxels' identity, not their contents.
    """

    __slots__ = ("_impl",)

    def __init__(self, array, spacing=(1.0, 1.0, 1.0), origin=(0.0, 0.0, 0.0), direction=None, copy=None):
        self._impl = _core.Volume(array, tuple(spacing), tuple(origin), direction, copy)

    @classmethod
    def _wrap(cls, impl):
        volume = cls.__new__(cls)
        volume._impl = impl
        return volume

    @property
    def array(self):
        """The voxels as stored, a read-only numpy view of shape (nz, ny, nx); data values are
        array * scale + offset (scale 1, offset 0 except for rescaled integer files)."""
        return self._impl.array

    @property
    def shape(self):
        """(nz, ny, nx)."""
        return self._impl.shape

    dims = shape

    @property
    def dtype(self):
        """The numpy dtype the voxels are kept in."""
        return self._impl.array.dtype

    @property
    def stored_type(self):
        """The voxel type of the source (file or array), e.g. "int16", "float64"."""
        return self._impl.stored_type

    @property
    def spacing(self):
        """Voxel size along (z, y, x), world units (mm for medical data)."""
        return self._impl.spacing

    @property
    def origin(self):
        """World position (x, y, z) of voxel [0, 0, 0]."""
        return self._impl.origin

    @property
    def direction(self):
        """3x3 matrix; columns are the world directions of the x, y and z index axes."""
        return self._impl.direction

    @property
    def world_center(self):
        """World position (x, y, z) of the centre of the volume's box (the default focus)."""
        return self._impl.world_center

    @property
    def range(self):
        """(min, max) of the finite data values."""
        return self._impl.range

    @property
    def scale(self):
        """Data units per stored unit."""
        return self._impl.scale

    @property
    def offset(self):
        """Data value of a stored 0."""
        return self._impl.offset

    @property
    def is_view(self):
        """Whether the voxels are the memory of the array the volume was made from (no copy)."""
        return self._impl.is_view

    @property
    def format(self):
        """"NRRD", "NIfTI-1", "MetaImage", "DICOM", "raw", "procedural" or "numpy"."""
        return self._impl.format

    @property
    def path(self):
        """The file read ("" for arrays and the demo)."""
        return self._impl.path

    @property
    def frame(self):
        """Index of this frame in its time series."""
        return self._impl.frame

    @property
    def frame_count(self):
        """Frames in the file."""
        return self._impl.frame_count

    def histogram(self, bins=64):
        """(counts, edges) of the finite data values over `range`, like numpy.histogram:
        `bins` counts (uint64) and bins + 1 edges."""
        counts = self._impl.histogram(int(bins))
        lo, hi = self.range
        return counts, np.linspace(lo, hi, int(bins) + 1)

    def modified(self):
        """Declares that the shared array's memory was written: recomputes the range and makes
        renderers rebuild what they derived from the voxels."""
        self._impl.modified()

    def __repr__(self):
        nz, ny, nx = self.shape
        return (
            f"focal.Volume({nz}x{ny}x{nx} (z, y, x) {self.dtype}, spacing {self.spacing}, "
            f"range {self.range}, {self.format}{' ' + self.path if self.path else ''})"
        )


def read_volume(path, frame=0, max_memory=None, progress=None):
    """Reads a volume file or DICOM folder: NRRD, NIfTI, MetaImage, DICOM series, raw
    (docs/volume-io.md). Given a focal.Scene instead of a path, reads the scene's volume
    (volume.path and volume.frame, or the built-in demo), as `focal render scene.json` does.

    frame       frame of a 4D file or time series (not with a scene)
    max_memory  bytes the decoded frame may take (default: half the physical memory); more
                raises focal.ResourceLimitError
    progress    callable(fraction) hearing the load's progress, or None

    Errors in the file raise focal.InputError with the CLI's message (file and field). The
    GIL is released while reading; Ctrl-C interrupts it.
    """
    from .scene import Scene

    if isinstance(path, Scene):
        return Volume._wrap(_core.load_scene_volume(path._impl, max_memory, progress))
    return Volume._wrap(_core.read_volume(os.fspath(path), int(frame), max_memory, progress))


def demo_volume(size=160):
    """The built-in procedural demo volume (size^3 voxels), as `focal render --demo` uses."""
    return Volume._wrap(_core.demo_volume(int(size)))

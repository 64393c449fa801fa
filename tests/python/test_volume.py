"""focal.Volume: dtypes, zero-copy, lifetime, malformed arrays, metadata, files."""

import gc
import sys
import weakref

import numpy as np
import pytest

import focal
from conftest import away_from_page_end, ball

KEPT = [np.uint8, np.int8, np.uint16, np.int16, np.float32]
CONVERTED = [np.uint32, np.int32, np.int64, np.float64, np.float16]


@pytest.mark.parametrize("dtype", KEPT)
def test_kept_dtypes_share_memory(dtype):
    array = away_from_page_end(ball(16, dtype))
    volume = focal.Volume(array)
    assert volume.dtype == np.dtype(dtype)
    assert volume.is_view
    assert np.shares_memory(volume.array, array)
    assert np.array_equal(volume.array, array)


@pytest.mark.parametrize("dtype", CONVERTED)
def test_other_dtypes_become_float32_copies(dtype):
    array = ball(16, dtype)
    volume = focal.Volume(array)
    assert volume.dtype == np.float32
    assert not np.shares_memory(volume.array, array)
    assert np.array_equal(volume.array, array.astype(np.float32))
    with pytest.raises(ValueError, match="cannot share memory.*converted to float32"):
        focal.Volume(array, copy=False)


def test_stored_type_records_the_arrays_dtype():
    assert focal.Volume(ball(8, np.float64)).stored_type == "float64"
    assert focal.Volume(ball(8, np.int16)).stored_type == "int16"


def test_range_is_over_data_values():
    array = ball(16, np.int16)
    array[0, 0, 0] = -7
    assert focal.Volume(array).range == (-7.0, 100.0)


def test_non_contiguous_arrays_are_copied_contiguously():
    array = ball(16, np.float32)
    view = array[:, ::2, :]  # strided
    volume = focal.Volume(view)
    assert volume.shape == view.shape
    assert not np.shares_memory(volume.array, array)
    assert volume.array.flags["C_CONTIGUOUS"]
    assert np.array_equal(volume.array, view)
    fortran = np.asfortranarray(array)
    assert np.array_equal(focal.Volume(fortran).array, array)
    with pytest.raises(ValueError, match="not C-contiguous"):
        focal.Volume(view, copy=False)


def test_transposed_nibabel_style_arrays_share_memory():
    xyz = away_from_page_end(ball(12, np.int16).transpose(2, 1, 0), order="F")  # (nx, ny, nz), Fortran order
    volume = focal.Volume(xyz.T)  # (nz, ny, nx), C order: no copy
    assert np.shares_memory(volume.array, xyz)


def test_big_endian_arrays_are_converted():
    array = ball(8, np.float32).astype(">f4")
    volume = focal.Volume(array)
    assert volume.dtype == np.float32
    assert np.array_equal(volume.array, array)


def test_copy_true_always_copies():
    array = ball(8, np.uint8)
    volume = focal.Volume(array, copy=True)
    assert not volume.is_view
    assert not np.shares_memory(volume.array, array)


def test_the_view_is_read_only():
    volume = focal.Volume(ball(8, np.float32))
    with pytest.raises(ValueError):
        volume.array[0, 0, 0] = 1


def test_a_volume_keeps_its_array_alive():
    array = ball(16, np.uint16)
    expected = array.copy()
    before = sys.getrefcount(array)
    volume = focal.Volume(array)
    assert sys.getrefcount(array) == before + 1, "the volume holds one reference"
    base = weakref.ref(array.base if array.base is not None else array)
    del array
    gc.collect()
    assert base() is not None
    assert np.array_equal(volume.array, expected)
    del volume
    gc.collect()
    assert base() is None, "released with the volume"


def test_a_view_keeps_its_volume_alive():
    array = ball(16, np.int16)
    volume = focal.Volume(array)
    view = volume.array
    del volume, array
    gc.collect()
    assert view.sum() == ball(16, np.int16).sum()


def test_a_copy_view_outlives_its_volume():
    volume = focal.Volume(ball(16, np.float64))
    view = volume.array
    del volume
    gc.collect()
    assert np.array_equal(view, ball(16, np.float32))


def test_modified_updates_range():
    array = ball(8, np.float32)
    volume = focal.Volume(array)
    array[0, 0, 0] = 5
    volume.modified()
    assert volume.range == (0.0, 5.0)


@pytest.mark.parametrize(
    "array, message",
    [
        (np.zeros((4, 4)), r"expected a 3D array \(nz, ny, nx\), got shape \(4, 4\)"),
        (np.zeros((2, 3, 4, 5)), r"got shape \(2, 3, 4, 5\)"),
        (np.zeros((0, 4, 4)), r"every axis needs at least one voxel, got shape \(0, 4, 4\)"),
        (np.zeros((4, 4, 0), np.uint8), r"at least one voxel"),
        (np.full((4, 4, 4), np.nan), r"no finite value"),
        (np.full((4, 4, 4), np.inf, np.float32), r"no finite value"),
    ],
)
def test_malformed_arrays_are_clear_errors(array, message):
    with pytest.raises(ValueError, match=message):
        focal.Volume(array)


def test_some_nan_voxels_are_transparent_as_in_files():
    array = ball(8, np.float32)
    array[0, 0, 0] = np.nan
    assert focal.Volume(array).range == (0.0, 1.0)


@pytest.mark.parametrize("dtype", [np.complex64, np.bool_, object])
def test_non_numeric_dtypes_are_rejected(dtype):
    with pytest.raises(TypeError, match="unsupported dtype"):
        focal.Volume(np.zeros((2, 2, 2), dtype))


def test_geometry_is_in_array_axis_order_and_world_xyz():
    volume = focal.Volume(np.zeros((4, 5, 6), np.float32) + 1, spacing=(3.0, 2.0, 1.0), origin=(10, 20, 30))
    assert volume.shape == (4, 5, 6)
    assert volume.dims == (4, 5, 6)
    assert volume.spacing == (3.0, 2.0, 1.0)
    assert volume.origin == (10.0, 20.0, 30.0)
    # centre of the box of voxel centres: x = 10 + 1*(6-1)/2, y = 20 + 2*(5-1)/2, z = 30 + 3*(4-1)/2
    assert volume.world_center == pytest.approx((12.5, 24.0, 34.5))
    assert np.array_equal(volume.direction, np.eye(3))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"spacing": (1, 0, 1)}, "spacing: expected numbers > 0"),
        ({"spacing": (1, np.nan, 1)}, "spacing: expected finite"),
        ({"origin": (0, np.inf, 0)}, "origin: expected finite"),
        ({"direction": np.zeros((3, 3))}, "singular"),
        ({"direction": np.eye(2)}, "3x3"),
    ],
)
def test_bad_geometry_is_a_clear_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        focal.Volume(np.ones((2, 2, 2), np.float32), **kwargs)


def test_histogram_counts_every_finite_voxel():
    array = ball(16, np.float32)
    counts, edges = focal.Volume(array).histogram(4)
    assert counts.sum() == array.size
    assert counts[0] == (array == 0).sum() and counts[-1] == (array == 1).sum()
    assert len(edges) == 5 and edges[0] == 0 and edges[-1] == 1


def test_read_volume_of_a_nifti_matches_nibabel(tmp_path):
    nib = pytest.importorskip("nibabel")
    xyz = ball(12, np.int16).transpose(2, 1, 0)
    path = tmp_path / "ball.nii.gz"
    nib.save(nib.Nifti1Image(xyz, np.diag([2.0, 1.5, 1.0, 1.0])), str(path))
    volume = focal.read_volume(path)
    assert volume.format == "NIfTI-1"
    assert volume.shape == (12, 12, 12)
    assert volume.spacing == (1.0, 1.5, 2.0)
    assert np.array_equal(volume.array * volume.scale + volume.offset, xyz.T)


def test_read_volume_errors_are_the_clis(tmp_path, cli):
    path = tmp_path / "bad.nhdr"
    path.write_text("NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: hex\ndata file: x.raw\n")
    expected = cli("info", path, check=False).stderr.strip().removeprefix("focal: error: ")
    with pytest.raises(focal.InputError) as error:
        focal.read_volume(path)
    assert str(error.value) == expected
    assert error.value.source == str(path)
    assert isinstance(error.value, ValueError)


def test_read_volume_memory_limit_is_a_resource_limit_error(tmp_path):
    nib = pytest.importorskip("nibabel")
    path = tmp_path / "ball.nii"
    nib.save(nib.Nifti1Image(ball(16, np.float32), np.eye(4)), str(path))
    with pytest.raises(focal.ResourceLimitError):
        focal.read_volume(path, max_memory=100)


def test_an_array_ending_at_a_page_end_is_copied_not_overread():
    import mmap

    page = mmap.mmap(-1, mmap.PAGESIZE)  # one page; the next one is not ours
    at_end = np.frombuffer(page, np.uint8, count=64, offset=mmap.PAGESIZE - 64).reshape(4, 4, 4)
    volume = focal.Volume(at_end)
    assert not volume.is_view, "focal's SIMD loads read 32 bytes past the last voxel"
    with pytest.raises(ValueError, match="memory page"):
        focal.Volume(at_end, copy=False)
    mid_page = np.frombuffer(page, np.uint8, count=64, offset=0).reshape(4, 4, 4)
    assert focal.Volume(mid_page).is_view
    del volume, at_end, mid_page

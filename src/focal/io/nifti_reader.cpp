// NIfTI-1 and NIfTI-2 (.nii, .nii.gz, .hdr/.img pairs). The header is decoded and
// checked first (dims, datatype, vox_offset: nifti_header.cpp), then that the voxel bytes
// are present; integer NIfTI-1 voxels are then read by ITK's NiftiImageIO, NIfTI-2 voxels
// (which ITK 5.2 cannot read) and floating-point NIfTI-1 voxels (ITK turns NaN into 0) by
// focal itself.
//
// World space is the file's own RAS+ space (NIfTI's "scanner/MNI" x = right, y =
// anterior, z = superior), not ITK's LPS: sform when sform_code > 0, else qform when
// qform_code > 0, else spacing pixdim with identity direction (NIfTI-1 "method 1"). This
// is the order nibabel and most tools use; see docs/volume-io.md.
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include <focal/core/error.h>
#include <focal/io/io_helpers.h>
#include <focal/io/itk_image_io.h>
#include <focal/io/memory_limits.h>
#include <focal/io/nifti_reader.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

std::size_t all_frames_bytes(const NiftiHeader& h, const std::string& path) {
  return checked_mul(h.frame_bytes, static_cast<std::size_t>(h.frame_count), path, "dim", "byte count");
}

void check_nifti_data(const std::string& path, const NiftiHeader& h) {
  const std::size_t bytes = all_frames_bytes(h, path);
  if (is_gzip(h.data_path))
    inflate_checked(h.data_path, 0, checked_add(h.vox_offset, bytes, path, "vox_offset", "byte count"), nullptr, path,
                    "data");
  else
    require_bytes(h.data_path, h.vox_offset, bytes, path, "data");
}

VolumeInfo to_info(const std::string& path, const NiftiHeader& h) {
  VolumeInfo info;
  info.path = path;
  info.format = h.version == 1 ? "NIfTI-1" : "NIfTI-2";
  info.geometry = h.geometry;
  info.stored_type = h.type;
  info.frame_count = h.frame_count;
  info.rescale_slope = h.slope;
  info.rescale_intercept = h.intercept;
  info.stored_bytes = h.frame_bytes;
  info.compression = is_gzip(h.data_path) ? "gzip" : "none";
  return info;
}

/// Frames decoded by focal: NIfTI-2 (ITK 5.2's NiftiImageIO only knows NIfTI-1) and
/// floating-point NIfTI-1, for which ITK's nifti1_io (nifti_read_buffer) replaces every
/// NaN/Inf voxel with 0: NaN voxels must stay NaN (transparent, outside the value range;
/// nibabel's resampled_anat_moved.nii came out with 153 voxels of 0).
VoxelBuffer read_nifti_frame(const std::string& path, const NiftiHeader& h, int frame) {
  VoxelBuffer out(h.type, h.geometry.voxel_count());
  std::vector<std::byte> scratch;
  std::byte* const bytes = voxel_read_target(out, h.type, scratch);
  const std::uintmax_t offset = h.vox_offset + static_cast<std::uintmax_t>(frame) * h.frame_bytes;
  if (is_gzip(h.data_path)) {
    std::unique_ptr<gzFile_s, int (*)(gzFile)> f(gzopen(h.data_path.c_str(), "rb"), gzclose);
    if (!f || gzseek(f.get(), static_cast<z_off_t>(offset), SEEK_SET) < 0)
      throw InputError(path, "data", "cannot seek to the voxels in the gzip stream");
    for (std::size_t done = 0; done < h.frame_bytes;) {
      const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(h.frame_bytes - done, 1u << 30));
      const int n = gzread(f.get(), bytes + done, chunk);
      if (n <= 0) throw InputError(path, "data", "truncated or corrupt gzip data");
      done += static_cast<std::size_t>(n);
    }
  } else {
    read_bytes(h.data_path, offset, h.frame_bytes, bytes, path);
  }
  finish_voxels(bytes, h.type, h.endian, h.slope, h.intercept, out);
  return out;
}

} // namespace

VolumeInfo read_nifti_info(const std::string& path, const ReadOptions&) {
  const NiftiHeader h = parse_nifti_header(path);
  check_nifti_data(path, h);
  return to_info(path, h);
}

Volume read_nifti(const std::string& path, const ReadOptions& options) {
  const NiftiHeader h = parse_nifti_header(path);
  check_nifti_data(path, h);
  const VolumeInfo info = to_info(path, h);
  const int frame = checked_frame(options, info.frame_count, path);
  if (h.version == 2 || h.type == VoxelType::float32 || h.type == VoxelType::float64) {
    check_memory(voxel_read_bytes(h.type, h.geometry.voxel_count(), path, "dim"), options, path);
    return make_volume(info, frame, read_nifti_frame(path, h, frame));
  }
  const ItkHeader itk = itk_read_header(ItkFormat::nifti, path);
  for (int axis = 0; axis < 3; ++axis)
    if (itk.size[axis] != static_cast<std::size_t>(h.geometry.dims[axis]) ||
        itk.size[3] != static_cast<std::size_t>(h.frame_count))
      throw InputError(path, "dim", "ITK reads different dimensions than the header declares");
  VoxelBuffer voxels = itk_read_frame(ItkFormat::nifti, path, itk, frame, options);
  // ITK applies scl_slope/scl_inter itself when it reads a rescaled file as float; integer
  // voxels keep their stored values with the rescale as the buffer's mapping.
  if (itk.component != VoxelType::float32 && itk.component != VoxelType::float64 &&
      (h.slope != 1.0 || h.intercept != 0.0)) {
    if (voxels.type() == VoxelType::float32) { // a 32-bit integer type, converted
      float* v = voxels.data<float>();
      for (std::size_t i = 0; i < voxels.size(); ++i) v[i] = static_cast<float>(v[i] * h.slope + h.intercept);
    } else {
      voxels.set_mapping(static_cast<float>(h.slope), static_cast<float>(h.intercept));
    }
  }
  return make_volume(info, frame, std::move(voxels));
}

} // namespace focal::detail

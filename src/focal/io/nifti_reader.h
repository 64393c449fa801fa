#pragma once
// NIfTI-1/-2 header decoding (internal to the NIfTI reader; exposed for its tests).
#include <cstdint>
#include <string>

#include <focal/io/volume_reader.h>

namespace focal::detail {

struct NiftiHeader {
  int version = 1;                    ///< 1 or 2
  std::string header_path, data_path; ///< the same file for .nii/.nii.gz
  bool gzip = false;
  Endian endian = Endian::little;
  VolumeGeometry geometry; ///< file's RAS+ space (sform, else qform, else pixdim)
  std::string transform;   ///< "sform", "qform" or "none": where geometry came from
  VoxelType type = VoxelType::uint8;
  int frame_count = 1;                 ///< dim[4]
  double slope = 1.0, intercept = 0.0; ///< scl_slope/scl_inter (slope 0 → identity)
  std::uintmax_t vox_offset = 0;       ///< byte of the first voxel in data_path (decoded bytes for gzip)
  std::size_t frame_bytes = 0;         ///< one 3D frame in the stored type
};

/// Decodes and checks the header of a .nii, .nii.gz, .hdr or .img path.
NiftiHeader parse_nifti_header(const std::string& path);

} // namespace focal::detail

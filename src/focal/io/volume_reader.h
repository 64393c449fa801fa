#pragma once
// Reading volumes: the one entry point over every format (NRRD, NIfTI, MetaImage, DICOM
// series, raw). Headers are checked before anything is allocated.
#include <cstddef>
#include <optional>

#include <focal/core/progress.h>
#include <string>

#include <glm/vec3.hpp>

#include <focal/volume/volume.h>

namespace focal {

enum class Endian { little, big };
template <> struct EnumLabels<Endian> {
  static constexpr std::array<std::pair<Endian, std::string_view>, 2> table{
      {{Endian::little, "little"}, {Endian::big, "big"}}};
};

/// Explicit layout of a headerless raw file (`--dims/--type/--spacing/--endian`). Unset
/// fields are taken from a `name_WxHxD_type.raw` file name when it has them.
struct RawLayout {
  std::optional<glm::ivec3> dims;
  std::optional<VoxelType> type;
  glm::dvec3 spacing{1.0};
  Endian endian = Endian::little;
  std::size_t header_bytes = 0; ///< bytes to skip at the start of the file
};

/// How long read_volume's phases took, for callers that report them (`focal bench`).
struct ReadTimes {
  double read_ms = 0.0;  ///< the file's voxels into memory: reading, decompressing, converting
  double range_ms = 0.0; ///< Volume::update_range over them
};

struct ReadOptions {
  int frame = 0;                ///< frame of a 4D file / time series
  std::size_t max_memory = 0;   ///< bytes the decoded frame may take; 0: default_max_memory()
  std::optional<RawLayout> raw; ///< force the raw reader with this layout
  /// Hears how much of read_volume is done (core/progress.h): per slice for DICOM series, per
  /// chunk for raw data, and at the end for the formats ITK reads in one call.
  ProgressCallback progress;
  ReadTimes* times = nullptr; ///< where given, read_volume fills it in
};

/// Default memory cap: half the physical RAM (documented; `--max-memory` raises it).
std::size_t default_max_memory();

/// What a file holds, from its header alone (no voxel data read).
struct VolumeInfo {
  std::string path;
  std::string format; ///< "NRRD", "NIfTI-1", "NIfTI-2", "MetaImage", "DICOM", "raw"
  VolumeGeometry geometry;
  VoxelType stored_type = VoxelType::uint8;
  int frame_count = 1;
  double rescale_slope = 1.0, rescale_intercept = 0.0;
  std::size_t stored_bytes = 0; ///< bytes of one frame in the file's voxel type
  std::string compression;      ///< "none", "gzip", "bzip2", transfer syntax, ...
};

/// Reads the header of `path` (a file or a DICOM folder). Throws InputError naming the
/// file and field on anything malformed.
VolumeInfo read_volume_info(const std::string& path, const ReadOptions& options = {});

/// Reads one frame into data units (rescale applied), float32; range computed without
/// NaN/Inf. Throws InputError / ResourceLimitError.
Volume read_volume(const std::string& path, const ReadOptions& options = {});

} // namespace focal

// The one entry point over every volume format: picks a reader by path (folder → DICOM,
// extension, then magic bytes) and shares the checks every reader runs on its header.
#include <focal/io/volume_reader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <glm/matrix.hpp>

#include <focal/core/error.h>
#include <focal/io/volume_reader_detail.h>

namespace focal {

namespace detail {

void validate_spacing(const glm::dvec3& spacing, const std::string& source, const std::string& location) {
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(spacing[axis]) || spacing[axis] <= 0.0) {
      char value[64];
      std::snprintf(value, sizeof value, "%g", spacing[axis]);
      throw InputError(source, location,
                       "spacing of axis " + std::to_string(axis) + " is " + value + " (expected a finite value > 0)");
    }
}

void validate_placement(const glm::dvec3& origin, const glm::dmat3& direction, const std::string& source,
                        const std::string& location) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(origin[axis]))
      throw InputError(source, location, "origin is not finite (expected finite coordinates)");
    for (int row = 0; row < 3; ++row)
      if (!std::isfinite(direction[axis][row])) throw InputError(source, location, "direction matrix is not finite");
  }
  // Columns are unit vectors here, so |det| is the volume of the parallelepiped they span.
  if (std::abs(glm::determinant(direction)) < 1e-6)
    throw InputError(source, location, "direction matrix is singular (index axes are not independent)");
}

int checked_frame(const ReadOptions& options, int frame_count, const std::string& source) {
  if (options.frame < 0 || options.frame >= frame_count)
    throw InputError(source, "frame",
                     "frame " + std::to_string(options.frame) + " is out of range (the file has " +
                         std::to_string(frame_count) + " frame" + (frame_count == 1 ? "" : "s") + ": 0.." +
                         std::to_string(frame_count - 1) + ")");
  return options.frame;
}

Volume make_volume(const VolumeInfo& info, int frame, VoxelBuffer voxels) {
  Volume volume;
  volume.geometry = info.geometry;
  volume.voxels = std::move(voxels);
  volume.stored_type = info.stored_type;
  volume.format = info.format;
  volume.path = info.path;
  volume.frame = frame;
  volume.frame_count = info.frame_count;
  volume.update_range();
  return volume;
}

} // namespace detail

namespace {

enum class Format { nrrd, nifti, metaimage, dicom, raw };

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// First 132 bytes, for magic numbers (NRRD, NIfTI sizeof_hdr, DICOM "DICM" at 128).
std::string head_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(132, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return bytes;
}

Format detect_format(const std::string& path, const ReadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "file not found");
  if (std::filesystem::is_directory(path, ec)) return Format::dicom;
  if (options.raw) return Format::raw;
  const std::string name = lower(std::filesystem::path(path).filename().string());
  if (ends_with(name, ".nrrd") || ends_with(name, ".nhdr")) return Format::nrrd;
  if (ends_with(name, ".nii") || ends_with(name, ".nii.gz") || ends_with(name, ".hdr") || ends_with(name, ".img"))
    return Format::nifti;
  if (ends_with(name, ".mhd") || ends_with(name, ".mha")) return Format::metaimage;
  if (ends_with(name, ".dcm")) return Format::dicom;
  if (ends_with(name, ".raw")) return Format::raw;
  const std::string head = head_bytes(path);
  if (head.rfind("NRRD", 0) == 0) return Format::nrrd;
  if (head.size() >= 132 && head.compare(128, 4, "DICM") == 0) return Format::dicom;
  if (head.size() >= 4) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(head.data());
    const unsigned le = b[0] | b[1] << 8 | b[2] << 16 | static_cast<unsigned>(b[3]) << 24;
    const unsigned be = b[3] | b[2] << 8 | b[1] << 16 | static_cast<unsigned>(b[0]) << 24;
    if (le == 348 || be == 348 || le == 540 || be == 540) return Format::nifti;
  }
  throw InputError(path,
                   "unknown volume format (expected .nrrd/.nhdr, .nii/.nii.gz/.hdr, .mhd/.mha, a DICOM "
                   "folder, or a raw file with --dims WxHxD --type T or a name like head_256x256x128_uint16.raw)");
}

} // namespace

VolumeInfo read_volume_info(const std::string& path, const ReadOptions& options) {
  switch (detect_format(path, options)) {
  case Format::nrrd: return detail::read_nrrd_info(path, options);
  case Format::nifti: return detail::read_nifti_info(path, options);
  case Format::metaimage: return detail::read_metaimage_info(path, options);
  case Format::dicom: return detail::read_dicom_info(path, options);
  case Format::raw: return detail::read_raw_info(path, options);
  }
  throw InputError(path, "unknown volume format");
}

Volume read_volume(const std::string& path, const ReadOptions& options) {
  switch (detect_format(path, options)) {
  case Format::nrrd: return detail::read_nrrd(path, options);
  case Format::nifti: return detail::read_nifti(path, options);
  case Format::metaimage: return detail::read_metaimage(path, options);
  case Format::dicom: return detail::read_dicom(path, options);
  case Format::raw: return detail::read_raw(path, options);
  }
  throw InputError(path, "unknown volume format");
}

} // namespace focal

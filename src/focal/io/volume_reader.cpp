// The one entry point over every volume format: the reader detect_volume_format picks from
// the table in volume_formats.cpp, and the checks every reader runs on its header.
#include <focal/io/volume_reader.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include <glm/matrix.hpp>

#include <focal/core/error.h>
#include <focal/io/volume_format.h>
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
  return volume;
}

} // namespace detail

VolumeInfo read_volume_info(const std::string& path, const ReadOptions& options) {
  return detail::detect_volume_format(path, options).read_info(path, options);
}

Volume read_volume(const std::string& path, const ReadOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  Volume volume = detail::detect_volume_format(path, options).read(path, options);
  const auto t1 = clock::now();
  volume.update_range();
  if (options.times) {
    options.times->read_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    options.times->range_ms = std::chrono::duration<double, std::milli>(clock::now() - t1).count();
  }
  if (options.progress) options.progress(1.0);
  return volume;
}

} // namespace focal

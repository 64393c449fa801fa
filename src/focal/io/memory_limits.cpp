#include <focal/io/memory_limits.h>

#include <unistd.h>

#include <cstdio>
#include <limits>

#include <focal/core/error.h>

namespace focal {

std::size_t default_max_memory() {
  // Half the physical RAM: a volume plus the renderer's buffers must still fit. sysconf
  // can fail (returns -1) in odd containers; then fall back to 4 GiB.
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0) return std::size_t{4} << 30;
  return static_cast<std::size_t>(pages) / 2 * static_cast<std::size_t>(page_size);
}

namespace detail {

std::size_t checked_mul(std::size_t a, std::size_t b, const std::string& source, const std::string& location,
                        const std::string& what) {
  std::size_t out = 0;
  if (__builtin_mul_overflow(a, b, &out))
    throw InputError(source, location,
                     what + " overflows: " + std::to_string(a) + " × " + std::to_string(b) +
                         " does not fit in 64 bits");
  return out;
}

std::size_t checked_add(std::size_t a, std::size_t b, const std::string& source, const std::string& location,
                        const std::string& what) {
  std::size_t out = 0;
  if (__builtin_add_overflow(a, b, &out))
    throw InputError(source, location,
                     what + " overflows: " + std::to_string(a) + " + " + std::to_string(b) +
                         " does not fit in 64 bits");
  return out;
}

std::size_t checked_voxel_count(glm::ivec3 dims, const std::string& source, const std::string& location) {
  for (int axis = 0; axis < 3; ++axis)
    if (dims[axis] <= 0)
      throw InputError(source, location,
                       "dimension " + std::to_string(axis) + " is " + std::to_string(dims[axis]) + " (expected > 0)");
  const std::size_t xy =
      checked_mul(static_cast<std::size_t>(dims.x), static_cast<std::size_t>(dims.y), source, location, "voxel count");
  return checked_mul(xy, static_cast<std::size_t>(dims.z), source, location, "voxel count");
}

std::size_t memory_limit(const ReadOptions& options) {
  return options.max_memory != 0 ? options.max_memory : default_max_memory();
}

void check_memory(std::size_t bytes, const ReadOptions& options, const std::string& source) {
  const std::size_t limit = memory_limit(options);
  if (bytes <= limit) return;
  throw ResourceLimitError(source, "reading the voxels needs " + format_bytes(bytes) +
                                       ", more than the memory limit of " + format_bytes(limit) +
                                       " (raise it with --max-memory BYTES)");
}

std::string format_bytes(std::size_t bytes) {
  static constexpr const char* units[] = {"bytes", "KB", "MB", "GB", "TB", "PB", "EB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1000.0 && unit < 6) {
    value /= 1000.0;
    ++unit;
  }
  char buffer[96];
  if (unit == 0)
    std::snprintf(buffer, sizeof buffer, "%zu bytes", bytes);
  else
    std::snprintf(buffer, sizeof buffer, "%.1f %s (%zu bytes)", value, units[unit], bytes);
  return buffer;
}

} // namespace detail
} // namespace focal

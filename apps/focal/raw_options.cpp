#include "raw_options.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <focal/core/error.h>

namespace focal::app {

namespace {

const std::string command_line = "command line";

glm::ivec3 parse_dims(const std::string& text) {
  glm::ivec3 dims{0};
  char x1 = 0, x2 = 0;
  std::istringstream in(text);
  long long w = 0, h = 0, d = 0;
  if (!(in >> w >> x1 >> h >> x2 >> d) || (x1 != 'x' && x1 != 'X') || (x2 != 'x' && x2 != 'X') || !in.eof())
    throw InputError(command_line, "--dims", "\"" + text + "\" (expected WxHxD, e.g. 256x256x128)");
  for (long long v : {w, h, d})
    if (v <= 0 || v > 2147483647LL)
      throw InputError(command_line, "--dims", "\"" + text + "\": every dimension must be in 1..2147483647");
  dims = {static_cast<int>(w), static_cast<int>(h), static_cast<int>(d)};
  return dims;
}

glm::dvec3 parse_spacing(const std::string& text) {
  glm::dvec3 spacing{1.0};
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> spacing.x >> c1 >> spacing.y >> c2 >> spacing.z) || c1 != ',' || c2 != ',' || !in.eof())
    throw InputError(command_line, "--spacing", "\"" + text + "\" (expected x,y,z, e.g. 1,1,2.5)");
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(spacing[axis]) || spacing[axis] <= 0.0)
      throw InputError(command_line, "--spacing", "\"" + text + "\": spacings must be finite and > 0");
  return spacing;
}

} // namespace

std::size_t parse_byte_size(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  std::string suffix = end ? std::string(end) : std::string();
  if (!suffix.empty() && (suffix.back() == 'B' || suffix.back() == 'b')) suffix.pop_back();
  double scale = 1.0;
  static const std::pair<const char*, double> units[] = {
      {"", 1.0},   {"k", 1e3},     {"K", 1e3},        {"M", 1e6},           {"G", 1e9},
      {"T", 1e12}, {"Ki", 1024.0}, {"Mi", 1048576.0}, {"Gi", 1073741824.0}, {"Ti", 1099511627776.0}};
  bool known = false;
  for (const auto& [name, factor] : units)
    if (suffix == name) {
      scale = factor;
      known = true;
    }
  const double bytes = value * scale;
  if (end == text.c_str() || !known || !std::isfinite(bytes) || bytes < 1.0 || bytes > 1.8e19)
    throw InputError(command_line, option,
                     "\"" + text + "\" (expected a positive size in bytes, e.g. 8000000000, 8G or 512Mi)");
  return static_cast<std::size_t>(bytes);
}

void add_read_options(CLI::App& command, ReadCliOptions& options) {
  command.add_option("--frame", options.frame, "frame of a 4D file / time series (0-based)");
  command.add_option("--max-memory", options.max_memory,
                     "largest decoded volume in bytes (suffix k/M/G/T or Ki/Mi/Gi/Ti; default: half the RAM)");
  command.add_option("--dims", options.dims, "raw file: dimensions WxHxD");
  command.add_option("--type", options.type, "raw file: voxel type " + enum_choices<VoxelType>());
  command.add_option("--spacing", options.spacing, "raw file: voxel spacing x,y,z (default 1,1,1)");
  command.add_option("--endian", options.endian, "raw file: byte order little|big (default little)");
  command.add_option("--header-bytes", options.header_bytes, "raw file: bytes to skip before the voxels");
}

ReadOptions to_read_options(const ReadCliOptions& options) {
  ReadOptions out;
  if (options.frame < 0)
    throw InputError(command_line, "--frame", std::to_string(options.frame) + " (expected a frame index >= 0)");
  out.frame = options.frame;
  if (!options.max_memory.empty()) out.max_memory = parse_byte_size(options.max_memory, "--max-memory");
  const bool raw = !options.dims.empty() || !options.type.empty() || !options.spacing.empty() ||
                   !options.endian.empty() || options.header_bytes != 0;
  if (!raw) return out;
  RawLayout layout;
  if (!options.dims.empty()) layout.dims = parse_dims(options.dims);
  if (!options.type.empty()) {
    layout.type = parse_enum<VoxelType>(options.type);
    if (!layout.type)
      throw InputError(command_line, "--type", "\"" + options.type + "\" (expected " + enum_choices<VoxelType>() + ")");
  }
  if (!options.spacing.empty()) layout.spacing = parse_spacing(options.spacing);
  if (!options.endian.empty()) {
    const auto endian = parse_enum<Endian>(options.endian);
    if (!endian)
      throw InputError(command_line, "--endian",
                       "\"" + options.endian + "\" (expected " + enum_choices<Endian>() + ")");
    layout.endian = *endian;
  }
  layout.header_bytes = options.header_bytes;
  out.raw = layout;
  return out;
}

} // namespace focal::app

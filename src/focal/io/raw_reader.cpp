// The raw reader: a plain read (raw_stream.h read_bytes) after checking the file holds exactly
// the bytes the layout asks for (a multiple of one frame: several frames form a time series).
#include <focal/io/raw_reader.h>

#include <filesystem>
#include <regex>

#include <focal/core/error.h>
#include <focal/io/memory_limits.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal {

std::optional<RawLayout> parse_raw_file_name(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  // e.g. head_256x256x128_uint16.raw; the dims group allows any digits, checked later.
  static const std::regex pattern(R"(.*_(\d+)x(\d+)x(\d+)_([a-z0-9]+)\.raw$)", std::regex::icase);
  std::smatch m;
  if (!std::regex_match(name, m, pattern)) return std::nullopt;
  const auto type = parse_enum<VoxelType>(m[4].str());
  if (!type) return std::nullopt;
  RawLayout layout;
  glm::ivec3 dims;
  for (int axis = 0; axis < 3; ++axis) {
    const std::string digits = m[axis + 1].str();
    if (digits.size() > 9) return std::nullopt; // would overflow int; reported as "needs --dims"
    dims[axis] = std::stoi(digits);
  }
  layout.dims = dims;
  layout.type = type;
  return layout;
}

namespace detail {

namespace {

/// The explicit layout with unset fields filled from the file name.
RawLayout resolve_layout(const std::string& path, const ReadOptions& options) {
  RawLayout layout = options.raw.value_or(RawLayout{});
  const auto from_name = parse_raw_file_name(path);
  if (!layout.dims && from_name) layout.dims = from_name->dims;
  if (!layout.type && from_name) layout.type = from_name->type;
  if (!layout.dims || !layout.type)
    throw InputError(path, std::string("raw file without ") + (!layout.dims ? "dimensions" : "voxel type") +
                               " (expected --dims WxHxD and --type " + enum_choices<VoxelType>() +
                               ", or a file name like head_256x256x128_uint16.raw)");
  return layout;
}

} // namespace

VolumeInfo read_raw_info(const std::string& path, const ReadOptions& options) {
  const RawLayout layout = resolve_layout(path, options);
  VolumeInfo info;
  info.path = path;
  info.format = "raw";
  info.compression = "none";
  info.stored_type = *layout.type;
  info.geometry.dims = *layout.dims;
  info.geometry.spacing = layout.spacing;
  const std::size_t voxels = checked_voxel_count(*layout.dims, path, "dims");
  validate_spacing(layout.spacing, path, "spacing");
  info.stored_bytes = checked_mul(voxels, voxel_size(*layout.type), path, "dims", "byte count");
  const std::uintmax_t size = file_size_checked(path, path);
  if (size < layout.header_bytes || size - layout.header_bytes < info.stored_bytes)
    throw InputError(path, "dims",
                     "truncated data: " + std::to_string(voxels) + " voxels of " +
                         std::string(to_string(*layout.type)) + " need " + std::to_string(info.stored_bytes) +
                         " bytes after a " + std::to_string(layout.header_bytes) + "-byte header but the file has " +
                         std::to_string(size) + " bytes");
  const std::uintmax_t data = size - layout.header_bytes;
  if (data % info.stored_bytes != 0)
    throw InputError(path, "dims",
                     "the file's " + std::to_string(data) + " data bytes are not a whole number of " +
                         std::to_string(info.stored_bytes) + "-byte frames (check --dims, --type and --header-bytes)");
  info.frame_count = static_cast<int>(std::min<std::uintmax_t>(data / info.stored_bytes, 1u << 30));
  return info;
}

Volume read_raw(const std::string& path, const ReadOptions& options) {
  const VolumeInfo info = read_raw_info(path, options);
  const RawLayout layout = resolve_layout(path, options);
  const int frame = checked_frame(options, info.frame_count, path);
  const std::size_t voxels = info.geometry.voxel_count();
  check_memory(voxel_read_bytes(info.stored_type, voxels, path, "dims"), options, path);
  VoxelBuffer out(info.stored_type, voxels);
  std::vector<std::byte> scratch;
  std::byte* const bytes = voxel_read_target(out, info.stored_type, scratch);
  const std::uintmax_t offset = layout.header_bytes + static_cast<std::uintmax_t>(frame) * info.stored_bytes;
  read_bytes(path, offset, info.stored_bytes, bytes, path, options.progress);
  finish_voxels(bytes, info.stored_type, layout.endian, 1.0, 0.0, out);
  return make_volume(info, frame, std::move(out));
}

} // namespace detail
} // namespace focal

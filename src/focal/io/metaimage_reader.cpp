// MetaImage (.mhd + data file, .mha with local data, raw or zlib-compressed). The header
// is checked here (NDims, DimSize, ElementType, data file, byte counts) before ITK's
// MetaImageIO reads geometry and voxels.
//
// World space is the file's own: Offset and TransformMatrix as ITK's MetaImageIO reports
// them (MetaImage has no space field; ITK and 3D Slicer treat it as LPS, focal does not
// convert anything), DESIGN §1.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <focal/core/error.h>
#include <focal/io/itk_image_io.h>
#include <focal/io/memory_limits.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

struct MetaHeader {
  int ndims = 0;
  glm::ivec3 dims{1};
  int frame_count = 1;
  VoxelType type = VoxelType::uint8;
  bool compressed = false;
  std::string data_file;
  std::uintmax_t data_offset = 0;
  bool data_at_end = false; ///< HeaderSize = -1: the voxels are the last bytes of the file
  std::size_t frame_bytes = 0;
  /// CompressedDataSize: MetaIO allocates this many bytes for the zlib stream before
  /// reading it, so it is checked against the file like the voxel bytes.
  std::optional<std::uintmax_t> compressed_size;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::optional<VoxelType> meta_type(const std::string& t) {
  static const std::map<std::string, VoxelType> types{
      {"MET_UCHAR", VoxelType::uint8},   {"MET_CHAR", VoxelType::int8},     {"MET_USHORT", VoxelType::uint16},
      {"MET_SHORT", VoxelType::int16},   {"MET_UINT", VoxelType::uint32},   {"MET_INT", VoxelType::int32},
      {"MET_FLOAT", VoxelType::float32}, {"MET_DOUBLE", VoxelType::float64}};
  const auto it = types.find(t);
  return it == types.end() ? std::nullopt : std::optional(it->second);
}

MetaHeader parse_meta_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::map<std::string, std::pair<std::string, int>> fields;
  std::string line;
  int number = 0;
  bool found_data_file = false;
  while (std::getline(in, line)) {
    ++number;
    if (number > 10000) throw InputError(path, std::to_string(number), "header longer than 10000 lines");
    // Header lines are text. MetaIO skips blanks differently from trim() here (it keeps a
    // leading CR: "ElementDataFile =\r LOCAL" names a data file for MetaIO, whose failed
    // open then leaks, found by fuzz_metaimage), so control characters are refused; only
    // tabs and a CRLF line end are allowed.
    for (std::size_t i = 0; i < line.size(); ++i) {
      const auto c = static_cast<unsigned char>(line[i]);
      if (c < 0x20 && c != '\t' && !(c == '\r' && i + 1 == line.size())) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", c);
        throw InputError(path, std::to_string(number),
                         std::string("control character ") + hex +
                             " in the header (expected a text line \"Key = Value\")");
      }
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      if (trim(line).empty()) continue;
      throw InputError(path, std::to_string(number), "cannot parse \"" + trim(line) + "\" (expected \"Key = Value\")");
    }
    const std::string key = trim(line.substr(0, eq));
    // MetaIO copies a field name into a 255-byte buffer with strcpy (a 400-byte name of
    // non-ASCII bytes overflowed it, found by fuzz_metaimage): names are short identifiers
    if (key.size() > 64 ||
        key.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      throw InputError(path, std::to_string(number),
                       "\"" + (key.size() > 64 ? key.substr(0, 64) + "..." : key) +
                           "\" is not a field name (expected up to 64 letters, digits or underscores)");
    // MetaIO reads every occurrence of a field in turn, with the sizes of the earlier ones
    // (a second NDims = -3 after NDims = 4 made it read numbers forever, found by
    // fuzz_metaimage): a field appears once
    if (const auto seen = fields.find(key); seen != fields.end())
      throw InputError(path, std::to_string(number),
                       "field " + key + " repeated (first on line " + std::to_string(seen->second.second) + ")");
    fields[key] = {trim(line.substr(eq + 1)), number};
    if (key == "ElementDataFile") { // always the last field; LOCAL data starts on the next line
      found_data_file = true;
      break;
    }
  }
  if (!found_data_file) throw InputError(path, "ElementDataFile", "missing required field");
  const auto value = [&](const std::string& key) -> std::optional<std::string> {
    if (auto it = fields.find(key); it != fields.end()) return it->second.first;
    return std::nullopt;
  };
  const auto where = [&](const std::string& key) {
    auto it = fields.find(key);
    return it == fields.end() ? key : std::to_string(it->second.second);
  };
  const auto require = [&](const std::string& key) {
    if (auto v = value(key)) return *v;
    throw InputError(path, key, "missing required field");
  };
  MetaHeader h;
  h.ndims = std::atoi(require("NDims").c_str());
  if (h.ndims != 3 && h.ndims != 4)
    throw InputError(path, where("NDims"), "NDims " + require("NDims") + " is not supported (expected 3 or 4)");
  std::istringstream sizes(require("DimSize"));
  std::array<long long, 4> size{1, 1, 1, 1};
  for (int axis = 0; axis < h.ndims; ++axis) {
    if (!(sizes >> size[axis]))
      throw InputError(path, where("DimSize"), "DimSize: expected " + std::to_string(h.ndims) + " integers");
    if (size[axis] <= 0 || size[axis] > 2147483647LL)
      throw InputError(path, "DimSize",
                       "dimension " + std::to_string(axis) + " is " + std::to_string(size[axis]) + " (expected > 0)");
  }
  h.dims = {static_cast<int>(size[0]), static_cast<int>(size[1]), static_cast<int>(size[2])};
  h.frame_count = static_cast<int>(size[3]);
  const std::string type = require("ElementType");
  const auto vt = meta_type(type);
  if (!vt)
    throw InputError(
        path, where("ElementType"),
        "unsupported ElementType \"" + type +
            "\" (expected MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, MET_INT, MET_FLOAT, MET_DOUBLE)");
  h.type = *vt;
  if (auto channels = value("ElementNumberOfChannels"); channels && std::atoi(channels->c_str()) != 1)
    throw InputError(path, where("ElementNumberOfChannels"), "multi-channel voxels are not supported (expected 1)");
  if (auto spacing = value("ElementSpacing")) {
    std::istringstream s(*spacing);
    glm::dvec3 sp{1.0};
    for (int axis = 0; axis < 3; ++axis)
      if (!(s >> sp[axis]))
        throw InputError(path, where("ElementSpacing"),
                         "ElementSpacing: expected " + std::to_string(h.ndims) + " numbers");
    validate_spacing(sp, path, where("ElementSpacing"));
  }
  // MetaIO reads a boolean from its first character ("Trre" is true for it, found by
  // fuzz_metaimage: the compressed-data checks below were skipped and MetaIO's inflate loop
  // never ended), so only the spellings both agree on are accepted
  for (const char* key : {"CompressedData", "BinaryData", "BinaryDataByteOrderMSB", "ElementByteOrderMSB"})
    if (auto c = value(key); c && *c != "True" && *c != "true" && *c != "TRUE" && *c != "1" && *c != "False" &&
                             *c != "false" && *c != "FALSE" && *c != "0")
      throw InputError(path, where(key), std::string(key) + ": \"" + *c + "\" (expected True or False)");
  if (auto c = value("CompressedData")) h.compressed = (*c == "True" || *c == "true" || *c == "TRUE" || *c == "1");
  if (auto c = value("CompressedDataSize")) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long n = std::strtoull(c->c_str(), &end, 10);
    if (c->empty() || !std::isdigit(static_cast<unsigned char>((*c)[0])) || *end != '\0' || errno == ERANGE)
      throw InputError(path, where("CompressedDataSize"),
                       "CompressedDataSize \"" + *c + "\" (expected a byte count >= 0)");
    if (n > 0) h.compressed_size = n; // 0: "the rest of the file" (MetaIO)
  }
  const std::string data = require("ElementDataFile");
  if (data == "LIST" || data.find('%') != std::string::npos)
    throw InputError(path, where("ElementDataFile"), "file lists are not supported (expected LOCAL or one file name)");
  long long header_size = 0;
  if (auto hs = value("HeaderSize")) header_size = std::atoll(hs->c_str());
  if (header_size < -1)
    throw InputError(path, where("HeaderSize"), "HeaderSize " + std::to_string(header_size) + " (expected >= -1)");
  if (data == "LOCAL") {
    h.data_file = path;
    h.data_offset = static_cast<std::uintmax_t>(in.tellg());
  } else {
    std::filesystem::path file = data;
    if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
    h.data_file = file.string();
  }
  if (header_size == -1) {
    if (h.compressed) throw InputError(path, where("HeaderSize"), "HeaderSize -1 needs uncompressed data");
    h.data_at_end = true;
  } else {
    h.data_offset += static_cast<std::uintmax_t>(header_size);
  }
  const std::size_t voxels = checked_voxel_count(h.dims, path, "DimSize");
  h.frame_bytes = checked_mul(voxels, voxel_size(h.type), path, "DimSize", "byte count");
  return h;
}

void check_meta_data(const std::string& path, const MetaHeader& h) {
  const std::size_t bytes =
      checked_mul(h.frame_bytes, static_cast<std::size_t>(h.frame_count), path, "DimSize", "byte count");
  if (h.compressed && h.compressed_size)
    require_bytes(h.data_file, h.data_offset, *h.compressed_size, path, "CompressedDataSize");
  if (h.compressed)
    inflate_checked(h.data_file, h.data_offset, bytes, nullptr, path, "ElementDataFile", StreamEnd::required);
  else if (h.data_at_end)
    require_bytes(h.data_file, 0, bytes, path, "ElementDataFile");
  else
    require_bytes(h.data_file, h.data_offset, bytes, path, "ElementDataFile");
}

VolumeInfo meta_info(const std::string& path, const MetaHeader& h, const ItkHeader& itk) {
  VolumeInfo info;
  info.path = path;
  info.format = "MetaImage";
  info.geometry.dims = h.dims;
  info.geometry.spacing = itk.spacing;
  info.geometry.origin = itk.origin;
  info.geometry.direction = itk.direction;
  validate_spacing(info.geometry.spacing, path, "ElementSpacing");
  validate_placement(info.geometry.origin, info.geometry.direction, path, "TransformMatrix");
  info.stored_type = h.type;
  info.frame_count = h.frame_count;
  info.stored_bytes = h.frame_bytes;
  info.compression = h.compressed ? "zlib" : "none";
  return info;
}

} // namespace

VolumeInfo read_metaimage_info(const std::string& path, const ReadOptions&) {
  const MetaHeader h = parse_meta_header(path);
  check_meta_data(path, h);
  return meta_info(path, h, itk_read_header(ItkFormat::metaimage, path));
}

Volume read_metaimage(const std::string& path, const ReadOptions& options) {
  const MetaHeader h = parse_meta_header(path);
  check_meta_data(path, h);
  const ItkHeader itk = itk_read_header(ItkFormat::metaimage, path);
  const VolumeInfo info = meta_info(path, h, itk);
  const int frame = checked_frame(options, info.frame_count, path);
  if (itk.size[0] != static_cast<std::size_t>(h.dims.x) || itk.size[1] != static_cast<std::size_t>(h.dims.y) ||
      itk.size[2] != static_cast<std::size_t>(h.dims.z) || itk.size[3] != static_cast<std::size_t>(h.frame_count))
    throw InputError(path, "DimSize", "ITK reads different sizes than the header declares");
  return make_volume(info, frame, itk_read_frame(ItkFormat::metaimage, path, itk, frame, options));
}

} // namespace focal::detail

// NRRD (.nrrd attached, .nhdr detached): the header is parsed and checked here (sizes,
// type, encoding, endian, data file, byte counts) so that ITK's NrrdImageIO only ever
// sees files whose voxel bytes exist; ITK then decodes them.
//
// World space is the file's own: `space directions` columns and `space origin` as
// written (not converted to LPS as ITK does for RAS files), DESIGN §1.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>

#include <focal/core/error.h>
#include <focal/io/itk_image_io.h>
#include <focal/io/memory_limits.h>
#include <focal/io/nrrd_reader.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

/// Largest line/byte skip: 1 TiB, far beyond any real file, small enough for exact integer
/// arithmetic on offsets (a double beyond 2^63 cannot be cast to an integer).
constexpr double k_max_skip = 1099511627776.0;

/// A field with its 1-based header line, for "file:line: message" errors.
struct Field {
  std::string value;
  int line = 0;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::optional<VoxelType> parse_nrrd_type(const std::string& t) {
  static const std::map<std::string, VoxelType> types{{"uchar", VoxelType::uint8},
                                                      {"unsigned char", VoxelType::uint8},
                                                      {"uint8", VoxelType::uint8},
                                                      {"uint8_t", VoxelType::uint8},
                                                      {"signed char", VoxelType::int8},
                                                      {"int8", VoxelType::int8},
                                                      {"int8_t", VoxelType::int8},
                                                      {"short", VoxelType::int16},
                                                      {"short int", VoxelType::int16},
                                                      {"signed short", VoxelType::int16},
                                                      {"signed short int", VoxelType::int16},
                                                      {"int16", VoxelType::int16},
                                                      {"int16_t", VoxelType::int16},
                                                      {"ushort", VoxelType::uint16},
                                                      {"unsigned short", VoxelType::uint16},
                                                      {"unsigned short int", VoxelType::uint16},
                                                      {"uint16", VoxelType::uint16},
                                                      {"uint16_t", VoxelType::uint16},
                                                      {"int", VoxelType::int32},
                                                      {"signed int", VoxelType::int32},
                                                      {"int32", VoxelType::int32},
                                                      {"int32_t", VoxelType::int32},
                                                      {"uint", VoxelType::uint32},
                                                      {"unsigned int", VoxelType::uint32},
                                                      {"uint32", VoxelType::uint32},
                                                      {"uint32_t", VoxelType::uint32},
                                                      {"float", VoxelType::float32},
                                                      {"double", VoxelType::float64}};
  const auto it = types.find(t);
  return it == types.end() ? std::nullopt : std::optional(it->second);
}

/// Fields focal reads or knowingly ignores; anything else is a misspelling (an error).
bool known_field(const std::string& key) {
  static const char* known[] = {"type",
                                "dimension",
                                "sizes",
                                "spacings",
                                "space directions",
                                "space origin",
                                "space",
                                "space dimension",
                                "endian",
                                "encoding",
                                "data file",
                                "datafile",
                                "byte skip",
                                "byteskip",
                                "line skip",
                                "lineskip",
                                "kinds",
                                "centers",
                                "centerings",
                                "labels",
                                "units",
                                "space units",
                                "thicknesses",
                                "axis mins",
                                "axismins",
                                "axis maxs",
                                "axismaxs",
                                "content",
                                "min",
                                "max",
                                "old min",
                                "oldmin",
                                "old max",
                                "oldmax",
                                "sample units",
                                "sampleunits",
                                "measurement frame",
                                "number",
                                "block size",
                                "blocksize"};
  for (const char* k : known)
    if (key == k) return true;
  return false;
}

/// "(1,0,0) (0,1,0) (0,0,2.5)" → vectors; "none" is not supported for the 3 spatial axes.
std::vector<glm::dvec3> parse_vectors(const Field& f, const std::string& path, const std::string& key) {
  std::vector<glm::dvec3> out;
  std::istringstream in(f.value);
  std::string token;
  while (in >> std::ws && !in.eof()) {
    if (in.peek() != '(') {
      in >> token;
      throw InputError(path, std::to_string(f.line),
                       key + ": \"" + token + "\" is not a vector (expected (x,y,z) for each spatial axis)");
    }
    std::getline(in, token, ')');
    glm::dvec3 v;
    char c1 = 0, c2 = 0;
    std::istringstream vin(token.substr(1));
    if (!(vin >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',')
      throw InputError(path, std::to_string(f.line), key + ": cannot parse \"" + token + ")\" (expected (x,y,z))");
    out.push_back(v);
  }
  return out;
}

std::vector<double> parse_numbers(const Field& f, const std::string& path, const std::string& key) {
  std::vector<double> out;
  std::istringstream in(f.value);
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0')
      throw InputError(path, std::to_string(f.line), key + ": \"" + token + "\" is not a number");
    out.push_back(v);
  }
  return out;
}

} // namespace

NrrdHeader parse_nrrd_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::string line;
  std::getline(in, line);
  if (line.rfind("NRRD000", 0) != 0)
    throw InputError(path, "1", "not a NRRD file (expected a first line like NRRD0004)");
  std::map<std::string, Field> fields;
  std::map<std::string, int> first_line; ///< field name without spaces → its line
  int number = 1;
  bool blank = false;
  while (std::getline(in, line)) {
    ++number;
    if (number > 10000) throw InputError(path, std::to_string(number), "header longer than 10000 lines");
    const std::string t = trim(line);
    if (t.empty()) {
      blank = true;
      break;
    }
    if (t[0] == '#' || t.find(":=") != std::string::npos) continue; // comments, key/value pairs
    const auto colon = t.find(": ");
    if (colon == std::string::npos)
      throw InputError(path, std::to_string(number), "cannot parse \"" + t + "\" (expected \"field: value\")");
    const std::string key = t.substr(0, colon);
    if (!known_field(key)) throw InputError(path, std::to_string(number), "unknown field \"" + key + "\"");
    // A field may appear once (NRRD spec; "datafile" is "data file"). Teem refuses a repeat
    // ("already set") and leaks on that path, so it must not see one (fuzz_nrrd/fuzz_nhdr).
    std::string canonical = key == "centerings" ? "centers" : key;
    std::erase(canonical, ' ');
    if (const auto [it, inserted] = first_line.try_emplace(canonical, number); !inserted)
      throw InputError(path, std::to_string(number),
                       "field \"" + key + "\" is repeated (first given on line " + std::to_string(it->second) +
                           "; each field may appear once)");
    fields[key] = Field{trim(t.substr(colon + 2)), number};
  }
  const auto get = [&](const char* a, const char* b = nullptr) -> const Field* {
    if (auto it = fields.find(a); it != fields.end()) return &it->second;
    if (b)
      if (auto it = fields.find(b); it != fields.end()) return &it->second;
    return nullptr;
  };
  const auto require = [&](const char* key) -> const Field& {
    if (const Field* f = get(key)) return *f;
    throw InputError(path, key, "missing required field");
  };
  const auto where = [&](const Field& f) { return std::to_string(f.line); };

  NrrdHeader h;
  const Field& type = require("type");
  const auto vt = parse_nrrd_type(type.value);
  if (!vt)
    throw InputError(path, where(type),
                     "unsupported type \"" + type.value + "\" (expected " + enum_choices<VoxelType>() + ")");
  h.type = *vt;
  const Field& dimension = require("dimension");
  if (dimension.value != "3")
    throw InputError(path, where(dimension), "dimension " + dimension.value + " is not supported (expected 3)");
  const Field& sizes = require("sizes");
  const auto size_values = parse_numbers(sizes, path, "sizes");
  if (size_values.size() != 3)
    throw InputError(path, where(sizes), "sizes: " + std::to_string(size_values.size()) + " values (expected 3)");
  for (int axis = 0; axis < 3; ++axis) {
    const double s = size_values[axis];
    if (!(s > 0.0) || s != std::floor(s) || s > 2147483647.0) {
      // %g, not a cast: NaN or 1e300 do not fit an integer (casting them is undefined).
      char value[32];
      std::snprintf(value, sizeof value, "%g", s);
      throw InputError(path, "sizes",
                       "dimension " + std::to_string(axis) + " is " + value +
                           (s > 0.0 ? " (expected an integer < 2^31)" : " (expected > 0)"));
    }
    h.geometry.dims[axis] = static_cast<int>(s);
  }
  const Field& encoding = require("encoding");
  if (encoding.value == "raw")
    h.encoding = "none";
  else if (encoding.value == "gzip" || encoding.value == "gz")
    h.encoding = "gzip";
  else if (encoding.value == "bzip2" || encoding.value == "bz2")
    h.encoding = "bzip2";
  else
    throw InputError(path, where(encoding),
                     "unsupported encoding \"" + encoding.value + "\" (expected raw, gzip, bzip2)");
  if (const Field* endian = get("endian")) {
    if (endian->value == "little")
      h.endian = Endian::little;
    else if (endian->value == "big")
      h.endian = Endian::big;
    else
      throw InputError(path, where(*endian), "endian \"" + endian->value + "\" (expected little or big)");
  } else if (voxel_size(h.type) > 1) {
    throw InputError(path, "endian",
                     "missing (required for the " + std::to_string(voxel_size(h.type)) + "-byte type " +
                         std::string(to_string(h.type)) + "; expected little or big)");
  }
  const Field* directions = get("space directions");
  const Field* spacings = get("spacings");
  if (directions) {
    const auto columns = parse_vectors(*directions, path, "space directions");
    if (columns.size() != 3)
      throw InputError(path, where(*directions),
                       "space directions: " + std::to_string(columns.size()) + " vectors (expected 3)");
    for (int axis = 0; axis < 3; ++axis) {
      const double length = glm::length(columns[axis]);
      if (!std::isfinite(length) || length <= 0.0)
        throw InputError(path, where(*directions),
                         "space directions: vector " + std::to_string(axis) + " has length " + std::to_string(length) +
                             " (expected a finite value > 0)");
      h.geometry.spacing[axis] = length;
      h.geometry.direction[axis] = columns[axis] / length;
    }
  } else if (spacings) {
    const auto values = parse_numbers(*spacings, path, "spacings");
    if (values.size() != 3)
      throw InputError(path, where(*spacings), "spacings: " + std::to_string(values.size()) + " values (expected 3)");
    h.geometry.spacing = {values[0], values[1], values[2]};
    validate_spacing(h.geometry.spacing, path, where(*spacings));
  }
  if (const Field* origin = get("space origin")) {
    const auto v = parse_vectors(*origin, path, "space origin");
    if (v.size() != 1) throw InputError(path, where(*origin), "space origin: expected one vector (x,y,z)");
    h.geometry.origin = v[0];
  }
  validate_placement(h.geometry.origin, h.geometry.direction, path, directions ? where(*directions) : "space origin");
  if (const Field* space = get("space")) h.space = space->value;

  // Where the voxel bytes are: the data file (relative to the header) or after the blank line.
  if (const Field* file = get("data file", "datafile")) {
    if (file->value.rfind("LIST", 0) == 0 || file->value.find('%') != std::string::npos)
      throw InputError(path, where(*file), "data file lists are not supported (expected one file name)");
    std::filesystem::path data = file->value;
    if (data.is_relative()) data = std::filesystem::path(path).parent_path() / data;
    h.data_file = data.string();
    h.data_offset = 0;
  } else {
    if (!blank)
      throw InputError(path, std::to_string(number), "no data: the header has no blank line and no data file");
    h.data_file = path;
    h.data_offset = static_cast<std::uintmax_t>(in.tellg());
  }
  if (const Field* skip = get("line skip", "lineskip")) {
    const auto n = parse_numbers(*skip, path, "line skip");
    if (n.size() != 1 || !(n[0] >= 0 && n[0] <= k_max_skip) || n[0] != std::floor(n[0]))
      throw InputError(path, where(*skip), "line skip: expected one integer in [0, 2^40]");
    std::ifstream data(h.data_file, std::ios::binary);
    data.seekg(static_cast<std::streamoff>(h.data_offset));
    for (long long k = 0; k < static_cast<long long>(n[0]) && std::getline(data, line); ++k) {
    }
    if (!data) throw InputError(path, where(*skip), "line skip goes past the end of the data file");
    h.data_offset = static_cast<std::uintmax_t>(data.tellg());
  }
  if (const Field* skip = get("byte skip", "byteskip")) {
    const auto n = parse_numbers(*skip, path, "byte skip");
    if (n.size() != 1 || !(n[0] >= -1 && n[0] <= k_max_skip) || n[0] != std::floor(n[0]))
      throw InputError(path, where(*skip), "byte skip: expected one integer in [-1, 2^40]");
    h.byte_skip = static_cast<long long>(n[0]);
    if (h.byte_skip == -1 && h.encoding != "none")
      throw InputError(path, where(*skip), "byte skip -1 is only allowed with raw encoding");
  }
  const std::size_t voxels = checked_voxel_count(h.geometry.dims, path, "sizes");
  h.stored_bytes = checked_mul(voxels, voxel_size(h.type), path, "sizes", "byte count");
  return h;
}

} // namespace focal::detail

namespace focal::detail {

namespace {

/// Checks that the voxel bytes are present without decoding into a volume-sized buffer.
void check_nrrd_data(const std::string& path, const NrrdHeader& h) {
  const std::string location = "data file";
  if (h.encoding == "none") {
    if (h.byte_skip == -1)
      require_bytes(h.data_file, 0, h.stored_bytes, path, location);
    else
      require_bytes(h.data_file, h.data_offset + static_cast<std::uintmax_t>(h.byte_skip), h.stored_bytes, path,
                    location);
  } else if (h.encoding == "gzip") {
    const std::size_t expected =
        checked_add(h.stored_bytes, static_cast<std::size_t>(h.byte_skip), path, location, "byte count");
    inflate_checked(h.data_file, h.data_offset, expected, nullptr, path, location);
  } else { // bzip2: decoded by us, ITK 5.2's bundled NrrdIO is built without libbz2
    const std::size_t expected =
        checked_add(h.stored_bytes, static_cast<std::size_t>(h.byte_skip), path, location, "byte count");
    bunzip2_checked(h.data_file, h.data_offset, expected, nullptr, path, location);
  }
}

// bzip2 data: the decoded bytes (after `byte skip`) in a VoxelBuffer.
VoxelBuffer read_bzip2_voxels(const std::string& path, const NrrdHeader& h, const ReadOptions& options) {
  const std::size_t skip = static_cast<std::size_t>(h.byte_skip);
  const std::size_t decoded = checked_add(h.stored_bytes, skip, path, "data file", "byte count");
  const std::size_t voxels = h.stored_bytes / voxel_size(h.type);
  check_memory(checked_add(decoded, voxel_read_bytes(h.type, voxels, path, "sizes"), path, "sizes", "byte count"),
               options, path);
  std::vector<std::byte> bytes(decoded);
  bunzip2_checked(h.data_file, h.data_offset, decoded, bytes.data(), path, "data file");
  VoxelBuffer out(h.type, voxels);
  if (out.type() == h.type) {
    std::memcpy(out.bytes(), bytes.data() + skip, out.byte_size());
    finish_voxels(out.bytes(), h.type, h.endian, 1.0, 0.0, out);
  } else {
    finish_voxels(bytes.data() + skip, h.type, h.endian, 1.0, 0.0, out);
  }
  return out;
}

VolumeInfo to_info(const std::string& path, const NrrdHeader& h) {
  VolumeInfo info;
  info.path = path;
  info.format = "NRRD";
  info.geometry = h.geometry;
  info.stored_type = h.type;
  info.stored_bytes = h.stored_bytes;
  info.compression = h.encoding;
  return info;
}

} // namespace

VolumeInfo read_nrrd_info(const std::string& path, const ReadOptions&) {
  const NrrdHeader h = parse_nrrd_header(path);
  check_nrrd_data(path, h);
  return to_info(path, h);
}

Volume read_nrrd(const std::string& path, const ReadOptions& options) {
  const NrrdHeader h = parse_nrrd_header(path);
  if (h.encoding == "bzip2") { // decoding is the check
    const VolumeInfo info = to_info(path, h);
    const int frame = checked_frame(options, info.frame_count, path);
    return make_volume(info, frame, read_bzip2_voxels(path, h, options));
  }
  check_nrrd_data(path, h);
  const VolumeInfo info = to_info(path, h);
  const int frame = checked_frame(options, info.frame_count, path);
  const ItkHeader itk = itk_read_header(ItkFormat::nrrd, path);
  for (int axis = 0; axis < 3; ++axis)
    if (itk.size[axis] != static_cast<std::size_t>(h.geometry.dims[axis]) || itk.size[3] != 1)
      throw InputError(path, "sizes", "ITK reads different sizes than the header declares");
  VoxelBuffer voxels = itk_read_frame(ItkFormat::nrrd, path, itk, frame, options);
  return make_volume(info, frame, std::move(voxels));
}

} // namespace focal::detail

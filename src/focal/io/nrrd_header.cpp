// The NRRD header: its lines are read into the fields of one table (header_fields.h: name,
// spelling without spaces, what absence means, the parser that checks it and fills
// NrrdHeader), which also lists the fields focal knowingly ignores; anything else is a
// misspelling. The parsers run in table order, so the first error is the one reported.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

#include <glm/geometric.hpp>

#include <focal/core/error.h>
#include <focal/io/header_fields.h>
#include <focal/io/io_helpers.h>
#include <focal/io/memory_limits.h>
#include <focal/io/nrrd_reader.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

/// Largest line/byte skip: 1 TiB, far beyond any real file, small enough for exact integer
/// arithmetic on offsets (a double beyond 2^63 cannot be cast to an integer).
constexpr double k_max_skip = 1099511627776.0;

/// What the parsers share: the file, the fields read, where the header ended, the result.
struct NrrdParse {
  const std::string& path;
  const HeaderValues& fields;      ///< by table name
  bool blank = false;              ///< the header ended with a blank line (attached data follows)
  int last_line = 0;               ///< the last header line read
  std::uintmax_t after_header = 0; ///< byte after the header
  NrrdHeader h;
  const HeaderValue* get(std::string_view name) const { return find_value(fields, name); }
};

using Field = HeaderValue;
using NrrdField = FieldRule<NrrdParse>;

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

/// "(1,0,0) (0,1,0) (0,0,2.5)" → vectors; "none" is not supported for the 3 spatial axes.
std::vector<glm::dvec3> parse_vectors(const Field& f, const std::string& path, const std::string& key) {
  std::vector<glm::dvec3> out;
  std::istringstream in(f.value);
  std::string token;
  while (in >> std::ws && !in.eof()) {
    if (in.peek() != '(') {
      in >> token;
      throw InputError(path, f.where(),
                       key + ": \"" + token + "\" is not a vector (expected (x,y,z) for each spatial axis)");
    }
    std::getline(in, token, ')');
    glm::dvec3 v;
    char c1 = 0, c2 = 0;
    std::istringstream vin(token.substr(1));
    if (!(vin >> v.x >> c1 >> v.y >> c2 >> v.z) || c1 != ',' || c2 != ',')
      throw InputError(path, f.where(), key + ": cannot parse \"" + token + ")\" (expected (x,y,z))");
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
      throw InputError(path, f.where(), key + ": \"" + token + "\" is not a number");
    out.push_back(v);
  }
  return out;
}

/// One integer in [min, 2^40] (a line or byte skip), else `message` at the field's line.
long long parse_skip(const Field& f, const std::string& path, const std::string& key, double min,
                     const std::string& message) {
  const auto n = parse_numbers(f, path, key);
  if (n.size() != 1 || !(n[0] >= min && n[0] <= k_max_skip) || n[0] != std::floor(n[0]))
    throw InputError(path, f.where(), message);
  return static_cast<long long>(n[0]);
}

void parse_type(const Field* f, NrrdParse& p) {
  const auto vt = parse_nrrd_type(f->value);
  if (!vt)
    throw InputError(p.path, f->where(),
                     "unsupported type \"" + f->value + "\" (expected " + enum_choices<VoxelType>() + ")");
  p.h.type = *vt;
}

void parse_dimension(const Field* f, NrrdParse& p) {
  if (f->value != "3") throw InputError(p.path, f->where(), "dimension " + f->value + " is not supported (expected 3)");
}

void parse_sizes(const Field* f, NrrdParse& p) {
  const auto size_values = parse_numbers(*f, p.path, "sizes");
  if (size_values.size() != 3)
    throw InputError(p.path, f->where(), "sizes: " + std::to_string(size_values.size()) + " values (expected 3)");
  for (int axis = 0; axis < 3; ++axis) {
    const double s = size_values[axis];
    if (!(s > 0.0) || s != std::floor(s) || s > 2147483647.0) {
      // %g, not a cast: NaN or 1e300 do not fit an integer (casting them is undefined).
      char value[32];
      std::snprintf(value, sizeof value, "%g", s);
      throw InputError(p.path, "sizes",
                       "dimension " + std::to_string(axis) + " is " + value +
                           (s > 0.0 ? " (expected an integer < 2^31)" : " (expected > 0)"));
    }
    p.h.geometry.dims[axis] = static_cast<int>(s);
  }
}

void parse_encoding(const Field* f, NrrdParse& p) {
  static const std::map<std::string_view, std::string> encodings{
      {"raw", "none"}, {"gzip", "gzip"}, {"gz", "gzip"}, {"bzip2", "bzip2"}, {"bz2", "bzip2"}};
  const auto it = encodings.find(f->value);
  if (it == encodings.end())
    throw InputError(p.path, f->where(), "unsupported encoding \"" + f->value + "\" (expected raw, gzip, bzip2)");
  p.h.encoding = it->second;
}

void parse_endian(const Field* f, NrrdParse& p) {
  if (!f) {
    if (voxel_size(p.h.type) > 1)
      throw InputError(p.path, "endian",
                       "missing (required for the " + std::to_string(voxel_size(p.h.type)) + "-byte type " +
                           std::string(to_string(p.h.type)) + "; expected little or big)");
    return;
  }
  const auto endian = parse_enum<Endian>(f->value);
  if (!endian) throw InputError(p.path, f->where(), "endian \"" + f->value + "\" (expected little or big)");
  p.h.endian = *endian;
}

void parse_space_directions(const Field* f, NrrdParse& p) {
  const auto columns = parse_vectors(*f, p.path, "space directions");
  if (columns.size() != 3)
    throw InputError(p.path, f->where(),
                     "space directions: " + std::to_string(columns.size()) + " vectors (expected 3)");
  for (int axis = 0; axis < 3; ++axis) {
    const double length = glm::length(columns[axis]);
    if (!std::isfinite(length) || length <= 0.0)
      throw InputError(p.path, f->where(),
                       "space directions: vector " + std::to_string(axis) + " has length " + std::to_string(length) +
                           " (expected a finite value > 0)");
    p.h.geometry.spacing[axis] = length;
    p.h.geometry.direction[axis] = columns[axis] / length;
  }
}

/// `spacings` without `space directions` (which give the spacing as their lengths).
void parse_spacings(const Field* f, NrrdParse& p) {
  if (p.get("space directions")) return;
  const auto values = parse_numbers(*f, p.path, "spacings");
  if (values.size() != 3)
    throw InputError(p.path, f->where(), "spacings: " + std::to_string(values.size()) + " values (expected 3)");
  p.h.geometry.spacing = {values[0], values[1], values[2]};
  validate_spacing(p.h.geometry.spacing, p.path, f->where());
}

/// The origin, then the placement (origin and directions) as a whole.
void parse_space_origin(const Field* f, NrrdParse& p) {
  if (f) {
    const auto v = parse_vectors(*f, p.path, "space origin");
    if (v.size() != 1) throw InputError(p.path, f->where(), "space origin: expected one vector (x,y,z)");
    p.h.geometry.origin = v[0];
  }
  const Field* directions = p.get("space directions");
  validate_placement(p.h.geometry.origin, p.h.geometry.direction, p.path,
                     directions ? directions->where() : "space origin");
}

void parse_space(const Field* f, NrrdParse& p) { p.h.space = f->value; }

/// Where the voxel bytes are: the data file (relative to the header) or after the blank line.
void parse_data_file(const Field* f, NrrdParse& p) {
  if (!f) {
    if (!p.blank)
      throw InputError(p.path, std::to_string(p.last_line), "no data: the header has no blank line and no data file");
    p.h.data_file = p.path;
    p.h.data_offset = p.after_header;
    return;
  }
  if (f->value.rfind("LIST", 0) == 0 || f->value.find('%') != std::string::npos)
    throw InputError(p.path, f->where(), "data file lists are not supported (expected one file name)");
  std::filesystem::path data = f->value;
  if (data.is_relative()) data = std::filesystem::path(p.path).parent_path() / data;
  p.h.data_file = data.string();
  p.h.data_offset = 0;
}

void parse_line_skip(const Field* f, NrrdParse& p) {
  const long long lines = parse_skip(*f, p.path, "line skip", 0, "line skip: expected one integer in [0, 2^40]");
  std::ifstream data(p.h.data_file, std::ios::binary);
  data.seekg(static_cast<std::streamoff>(p.h.data_offset));
  std::string line;
  for (long long k = 0; k < lines && std::getline(data, line); ++k) {
  }
  if (!data) throw InputError(p.path, f->where(), "line skip goes past the end of the data file");
  p.h.data_offset = static_cast<std::uintmax_t>(data.tellg());
}

void parse_byte_skip(const Field* f, NrrdParse& p) {
  p.h.byte_skip = parse_skip(*f, p.path, "byte skip", -1, "byte skip: expected one integer in [-1, 2^40]");
  if (p.h.byte_skip == -1 && p.h.encoding != "none")
    throw InputError(p.path, f->where(), "byte skip -1 is only allowed with raw encoding");
}

/// Every field focal reads or knowingly ignores, in the order they are checked.
constexpr NrrdField k_fields[] = {
    {"type", {}, Absent::error, parse_type},
    {"dimension", {}, Absent::error, parse_dimension},
    {"sizes", {}, Absent::error, parse_sizes},
    {"encoding", {}, Absent::error, parse_encoding},
    {"endian", {}, Absent::parse, parse_endian},
    {"space directions", {}, Absent::skip, parse_space_directions},
    {"spacings", {}, Absent::skip, parse_spacings},
    {"space origin", {}, Absent::parse, parse_space_origin},
    {"space", {}, Absent::skip, parse_space},
    {"data file", "datafile", Absent::parse, parse_data_file},
    {"line skip", "lineskip", Absent::skip, parse_line_skip},
    {"byte skip", "byteskip", Absent::skip, parse_byte_skip},
    {"space dimension"},
    {"kinds"},
    {"centers", "centerings"},
    {"labels"},
    {"units"},
    {"space units"},
    {"thicknesses"},
    {"axis mins", "axismins"},
    {"axis maxs", "axismaxs"},
    {"content"},
    {"min"},
    {"max"},
    {"old min", "oldmin"},
    {"old max", "oldmax"},
    {"sample units", "sampleunits"},
    {"measurement frame"},
    {"number"},
    {"block size", "blocksize"},
};

} // namespace

NrrdHeader parse_nrrd_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::string line;
  std::getline(in, line);
  if (line.rfind("NRRD000", 0) != 0)
    throw InputError(path, "1", "not a NRRD file (expected a first line like NRRD0004)");
  HeaderValues fields;
  NrrdParse p{path, fields};
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (number > 10000) throw InputError(path, std::to_string(number), "header longer than 10000 lines");
    const std::string t = trim(line);
    if (t.empty()) {
      p.blank = true;
      break;
    }
    if (t[0] == '#' || t.find(":=") != std::string::npos) continue; // comments, key/value pairs
    const auto colon = t.find(": ");
    if (colon == std::string::npos)
      throw InputError(path, std::to_string(number), "cannot parse \"" + t + "\" (expected \"field: value\")");
    const std::string key = t.substr(0, colon);
    const NrrdField* field = find_rule<NrrdParse>(k_fields, key);
    if (!field) throw InputError(path, std::to_string(number), "unknown field \"" + key + "\"");
    // A field may appear once (NRRD spec; "datafile" is "data file"). Teem refuses a repeat
    // ("already set") and leaks on that path, so it must not see one (fuzz_nrrd/fuzz_nhdr).
    if (const auto [it, inserted] =
            fields.try_emplace(std::string(field->name), Field{key, trim(t.substr(colon + 2)), number});
        !inserted)
      throw InputError(path, std::to_string(number),
                       "field \"" + key + "\" is repeated (first given on line " + std::to_string(it->second.line) +
                           "; each field may appear once)");
  }
  p.last_line = number;
  if (p.blank) p.after_header = static_cast<std::uintmax_t>(in.tellg());
  run_rules<NrrdParse>(k_fields, fields, p, path);
  const std::size_t voxels = checked_voxel_count(p.h.geometry.dims, path, "sizes");
  p.h.stored_bytes = checked_mul(voxels, voxel_size(p.h.type), path, "sizes", "byte count");
  return p.h;
}

} // namespace focal::detail

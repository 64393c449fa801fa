// The MetaImage header: "Key = Value" lines up to ElementDataFile, checked as text, then
// the fields focal reads, each by the parser of its entry in one table (header_fields.h:
// name, what its absence means, parser). The parsers run in table order, so the first error a header has
// is the one reported; fields not in the table are left to MetaIO.
#include <focal/io/metaimage_header.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include <focal/core/error.h>
#include <focal/io/header_fields.h>
#include <focal/io/io_helpers.h>
#include <focal/io/memory_limits.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

/// What the parsers share: the file, the fields read, where the header ended, the result.
struct MetaParse {
  const std::string& path;
  const HeaderValues& fields;
  std::uintmax_t after_header = 0; ///< byte after the ElementDataFile line (LOCAL data)
  MetaHeader h;
};

using Field = HeaderValue;
using MetaField = FieldRule<MetaParse>;

std::optional<VoxelType> meta_type(const std::string& t) {
  static const std::map<std::string, VoxelType> types{
      {"MET_UCHAR", VoxelType::uint8},   {"MET_CHAR", VoxelType::int8},     {"MET_USHORT", VoxelType::uint16},
      {"MET_SHORT", VoxelType::int16},   {"MET_UINT", VoxelType::uint32},   {"MET_INT", VoxelType::int32},
      {"MET_FLOAT", VoxelType::float32}, {"MET_DOUBLE", VoxelType::float64}};
  const auto it = types.find(t);
  return it == types.end() ? std::nullopt : std::optional(it->second);
}

void parse_ndims(const Field* f, MetaParse& p) {
  p.h.ndims = std::atoi(f->value.c_str());
  if (p.h.ndims != 3 && p.h.ndims != 4)
    throw InputError(p.path, f->where(), "NDims " + f->value + " is not supported (expected 3 or 4)");
}

void parse_dim_size(const Field* f, MetaParse& p) {
  std::istringstream sizes(f->value);
  std::array<long long, 4> size{1, 1, 1, 1};
  for (int axis = 0; axis < p.h.ndims; ++axis) {
    if (!(sizes >> size[axis]))
      throw InputError(p.path, f->where(), "DimSize: expected " + std::to_string(p.h.ndims) + " integers");
    if (size[axis] <= 0 || size[axis] > 2147483647LL)
      throw InputError(p.path, "DimSize",
                       "dimension " + std::to_string(axis) + " is " + std::to_string(size[axis]) + " (expected > 0)");
  }
  p.h.dims = {static_cast<int>(size[0]), static_cast<int>(size[1]), static_cast<int>(size[2])};
  p.h.frame_count = static_cast<int>(size[3]);
}

void parse_element_type(const Field* f, MetaParse& p) {
  const auto vt = meta_type(f->value);
  if (!vt)
    throw InputError(
        p.path, f->where(),
        "unsupported ElementType \"" + f->value +
            "\" (expected MET_UCHAR, MET_CHAR, MET_USHORT, MET_SHORT, MET_UINT, MET_INT, MET_FLOAT, MET_DOUBLE)");
  p.h.type = *vt;
}

void parse_channels(const Field* f, MetaParse& p) {
  if (std::atoi(f->value.c_str()) != 1)
    throw InputError(p.path, f->where(), "multi-channel voxels are not supported (expected 1)");
}

/// Checked only: the spacing focal uses is ITK's (meta_info validates it again).
void parse_element_spacing(const Field* f, MetaParse& p) {
  std::istringstream s(f->value);
  glm::dvec3 sp{1.0};
  for (int axis = 0; axis < 3; ++axis)
    if (!(s >> sp[axis]))
      throw InputError(p.path, f->where(), "ElementSpacing: expected " + std::to_string(p.h.ndims) + " numbers");
  validate_spacing(sp, p.path, f->where());
}

/// MetaIO reads a boolean from its first character ("Trre" is true for it, found by
/// fuzz_metaimage: the compressed-data checks were skipped and MetaIO's inflate loop never
/// ended), so only the spellings both agree on are accepted.
bool parse_boolean(const Field& f, MetaParse& p) {
  static constexpr std::string_view yes[] = {"True", "true", "TRUE", "1"}, no[] = {"False", "false", "FALSE", "0"};
  for (const std::string_view v : yes)
    if (f.value == v) return true;
  for (const std::string_view v : no)
    if (f.value == v) return false;
  throw InputError(p.path, f.where(), f.key + ": \"" + f.value + "\" (expected True or False)");
}

void parse_compressed_data(const Field* f, MetaParse& p) { p.h.compressed = parse_boolean(*f, p); }

void check_boolean(const Field* f, MetaParse& p) { parse_boolean(*f, p); }

void parse_compressed_size(const Field* f, MetaParse& p) {
  const std::string& c = f->value;
  char* end = nullptr;
  errno = 0;
  const unsigned long long n = std::strtoull(c.c_str(), &end, 10);
  if (c.empty() || !std::isdigit(static_cast<unsigned char>(c[0])) || *end != '\0' || errno == ERANGE)
    throw InputError(p.path, f->where(), "CompressedDataSize \"" + c + "\" (expected a byte count >= 0)");
  if (n > 0) p.h.compressed_size = n; // 0: "the rest of the file" (MetaIO)
}

void parse_data_file(const Field* f, MetaParse& p) {
  const std::string& data = f->value;
  if (data == "LIST" || data.find('%') != std::string::npos)
    throw InputError(p.path, f->where(), "file lists are not supported (expected LOCAL or one file name)");
  if (data == "LOCAL") {
    p.h.data_file = p.path;
    p.h.data_offset = p.after_header;
  } else {
    std::filesystem::path file = data;
    if (file.is_relative()) file = std::filesystem::path(p.path).parent_path() / file;
    p.h.data_file = file.string();
  }
}

/// Bytes before the voxels in the data file (0 when absent); -1: the voxels end the file.
void parse_header_size(const Field* f, MetaParse& p) {
  const long long header_size = f ? std::atoll(f->value.c_str()) : 0;
  const std::string where = f ? f->where() : "HeaderSize";
  if (header_size < -1)
    throw InputError(p.path, where, "HeaderSize " + std::to_string(header_size) + " (expected >= -1)");
  if (header_size == -1) {
    if (p.h.compressed) throw InputError(p.path, where, "HeaderSize -1 needs uncompressed data");
    p.h.data_at_end = true;
  } else {
    p.h.data_offset += static_cast<std::uintmax_t>(header_size);
  }
}

/// The fields focal reads, in the order they are checked.
constexpr MetaField k_fields[] = {
    {"NDims", {}, Absent::error, parse_ndims},
    {"DimSize", {}, Absent::error, parse_dim_size},
    {"ElementType", {}, Absent::error, parse_element_type},
    {"ElementNumberOfChannels", {}, Absent::skip, parse_channels},
    {"ElementSpacing", {}, Absent::skip, parse_element_spacing},
    {"CompressedData", {}, Absent::skip, parse_compressed_data},
    {"BinaryData", {}, Absent::skip, check_boolean},
    {"BinaryDataByteOrderMSB", {}, Absent::skip, check_boolean},
    {"ElementByteOrderMSB", {}, Absent::skip, check_boolean},
    {"CompressedDataSize", {}, Absent::skip, parse_compressed_size},
    {"ElementDataFile", {}, Absent::error, parse_data_file},
    {"HeaderSize", {}, Absent::parse, parse_header_size},
};

/// Header lines are text. MetaIO skips blanks differently from trim() (it keeps a leading
/// CR: "ElementDataFile =\r LOCAL" names a data file for MetaIO, whose failed open then
/// leaks, found by fuzz_metaimage), so control characters are refused; only tabs and a CRLF
/// line end are allowed.
void check_text_line(const std::string& line, const std::string& path, int number) {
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
}

/// MetaIO copies a field name into a 255-byte buffer with strcpy (a 400-byte name of
/// non-ASCII bytes overflowed it, found by fuzz_metaimage): names are short identifiers.
void check_key(const std::string& key, const std::string& path, int number) {
  if (key.size() > 64 ||
      key.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    throw InputError(path, std::to_string(number),
                     "\"" + (key.size() > 64 ? key.substr(0, 64) + "..." : key) +
                         "\" is not a field name (expected up to 64 letters, digits or underscores)");
}

/// The header's fields by key, up to and including ElementDataFile (always the last field;
/// LOCAL data starts on the next line, where `in` is left).
HeaderValues read_fields(std::ifstream& in, const std::string& path) {
  HeaderValues fields;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number > 10000) throw InputError(path, std::to_string(number), "header longer than 10000 lines");
    check_text_line(line, path, number);
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      if (trim(line).empty()) continue;
      throw InputError(path, std::to_string(number), "cannot parse \"" + trim(line) + "\" (expected \"Key = Value\")");
    }
    const std::string key = trim(line.substr(0, eq));
    check_key(key, path, number);
    // MetaIO reads every occurrence of a field in turn, with the sizes of the earlier ones
    // (a second NDims = -3 after NDims = 4 made it read numbers forever, found by
    // fuzz_metaimage): a field appears once
    if (const auto [seen, inserted] = fields.try_emplace(key, Field{key, trim(line.substr(eq + 1)), number}); !inserted)
      throw InputError(path, std::to_string(number),
                       "field " + key + " repeated (first on line " + std::to_string(seen->second.line) + ")");
    if (key == "ElementDataFile") return fields;
  }
  throw InputError(path, "ElementDataFile", "missing required field");
}

} // namespace

MetaHeader parse_meta_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  const HeaderValues fields = read_fields(in, path);
  MetaParse p{path, fields, static_cast<std::uintmax_t>(in.tellg())};
  run_rules<MetaParse>(k_fields, fields, p, path);
  const std::size_t voxels = checked_voxel_count(p.h.dims, path, "DimSize");
  p.h.frame_bytes = checked_mul(voxels, voxel_size(p.h.type), path, "DimSize", "byte count");
  return p.h;
}

} // namespace focal::detail

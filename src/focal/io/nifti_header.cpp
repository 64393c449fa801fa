// The NIfTI-1/-2 header: the fields focal reads are a table of where each one is in
// either version (offset, stored type, count), decoded into NiftiFields; the checks then
// run as a list in a fixed order, so the first error a header has is the one reported.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string_view>

#include <glm/geometric.hpp>

#include <focal/core/error.h>
#include <focal/io/io_helpers.h>
#include <focal/io/memory_limits.h>
#include <focal/io/nifti_reader.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

/// Up to `count` decoded bytes from the start of a plain or gzip file.
std::vector<unsigned char> read_head(const std::string& path, std::size_t count) {
  std::unique_ptr<gzFile_s, int (*)(gzFile)> f(gzopen(path.c_str(), "rb"), gzclose);
  if (!f) throw InputError(path, "cannot open the file");
  std::vector<unsigned char> out(count);
  const int n = gzread(f.get(), out.data(), static_cast<unsigned>(count));
  if (n < 0) {
    int code = 0;
    throw InputError(path, "header", std::string("corrupt compressed data: ") + gzerror(f.get(), &code));
  }
  out.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  return out;
}

enum class Stored { i16, i32, i64, f32, f64 };

/// Where a field's first value is and how it is stored; further values follow it.
struct Place {
  std::size_t offset;
  Stored type;
};

/// A header field focal reads: its NIfTI-1 and NIfTI-2 places and how many values it has.
struct NiftiField {
  std::string_view name;
  Place v1, v2;
  int count = 1;
};

constexpr NiftiField k_dim{"dim", {40, Stored::i16}, {16, Stored::i64}, 8};
constexpr NiftiField k_datatype{"datatype", {70, Stored::i16}, {12, Stored::i16}};
constexpr NiftiField k_pixdim{"pixdim", {76, Stored::f32}, {104, Stored::f64}, 8};
constexpr NiftiField k_vox_offset{"vox_offset", {108, Stored::f32}, {168, Stored::i64}};
constexpr NiftiField k_scl_slope{"scl_slope", {112, Stored::f32}, {176, Stored::f64}};
constexpr NiftiField k_scl_inter{"scl_inter", {116, Stored::f32}, {184, Stored::f64}};
constexpr NiftiField k_qform_code{"qform_code", {252, Stored::i16}, {344, Stored::i32}};
constexpr NiftiField k_sform_code{"sform_code", {254, Stored::i16}, {348, Stored::i32}};
/// quatern_b, quatern_c, quatern_d, qoffset_x, qoffset_y, qoffset_z
constexpr NiftiField k_quatern{"quatern", {256, Stored::f32}, {352, Stored::f64}, 6};
/// srow_x, srow_y, srow_z: 4 values each, row by row
constexpr NiftiField k_srow{"srow", {280, Stored::f32}, {400, Stored::f64}, 12};

constexpr std::size_t stored_size(Stored type) {
  return type == Stored::i16 ? 2 : type == Stored::i32 || type == Stored::f32 ? 4 : 8;
}

/// The raw header bytes in the file's byte order.
class HeaderBytes {
public:
  HeaderBytes(const unsigned char* bytes, bool swap, bool v1) : bytes_(bytes), swap_(swap), v1_(v1) {}

  long long integer(const NiftiField& field, int index = 0) const {
    const Place p = place(field);
    const std::size_t at = p.offset + stored_size(p.type) * static_cast<std::size_t>(index);
    switch (p.type) {
    case Stored::i16: return get<int16_t>(at);
    case Stored::i32: return get<int32_t>(at);
    default: return get<int64_t>(at);
    }
  }

  double real(const NiftiField& field, int index = 0) const {
    const Place p = place(field);
    const std::size_t at = p.offset + stored_size(p.type) * static_cast<std::size_t>(index);
    if (p.type == Stored::f32) return get<float>(at);
    if (p.type == Stored::f64) return get<double>(at);
    return static_cast<double>(integer(field, index));
  }

private:
  Place place(const NiftiField& field) const { return v1_ ? field.v1 : field.v2; }
  template <class T> T get(std::size_t offset) const {
    unsigned char b[sizeof(T)];
    std::memcpy(b, bytes_ + offset, sizeof(T));
    if (swap_) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  const unsigned char* bytes_;
  bool swap_, v1_;
};

/// The fields, decoded (the header checks read these, not the bytes).
struct NiftiFields {
  std::array<long long, 8> dim{};
  std::array<double, 8> pixdim{};
  int datatype = 0, qform_code = 0, sform_code = 0;
  double vox_offset = 0;
  std::array<double, 6> quatern{};
  std::array<double, 12> srow{};
  int header_size = 348; ///< sizeof_hdr
};

NiftiFields decode(const HeaderBytes& b, int header_size) {
  NiftiFields f;
  f.header_size = header_size;
  for (int n = 0; n < 8; ++n) {
    f.dim[n] = b.integer(k_dim, n);
    f.pixdim[n] = b.real(k_pixdim, n);
  }
  f.datatype = static_cast<int>(b.integer(k_datatype));
  f.vox_offset = b.real(k_vox_offset);
  f.qform_code = static_cast<int>(b.integer(k_qform_code));
  f.sform_code = static_cast<int>(b.integer(k_sform_code));
  for (int k = 0; k < 6; ++k) f.quatern[k] = b.real(k_quatern, k);
  for (int k = 0; k < 12; ++k) f.srow[k] = b.real(k_srow, k);
  return f;
}

std::optional<VoxelType> nifti_type(int datatype) {
  switch (datatype) {
  case 2: return VoxelType::uint8;
  case 4: return VoxelType::int16;
  case 8: return VoxelType::int32;
  case 16: return VoxelType::float32;
  case 64: return VoxelType::float64;
  case 256: return VoxelType::int8;
  case 512: return VoxelType::uint16;
  case 768: return VoxelType::uint32;
  default: return std::nullopt;
  }
}

/// Largest magnitude of a geometry value (pixdim, quatern, qoffset, srow). ITK's
/// NiftiImageIO builds the 4x4 sform/qform in single precision and takes its SVD
/// (vnl_svd<float>); values near FLT_MAX overflow there to Inf/NaN, on which LINPACK's
/// ssvdc never converges (a hang, found by fuzz_nifti, docs/robustness.md). 1e9 (1000 km in
/// mm) is far beyond real data; ITK itself rejects offsets from about 1e8 ("not orthonormal").
constexpr double k_max_geometry = 1e9;

/// Finite and |value| <= k_max_geometry, else InputError naming the field and the value.
void check_geometry_value(double value, const std::string& path, const std::string& field) {
  if (std::isfinite(value) && std::abs(value) <= k_max_geometry) return;
  char text[64];
  std::snprintf(text, sizeof text, "%g", value);
  throw InputError(path, field.substr(0, field.find('[')),
                   field + " = " + text + " (expected a finite value with magnitude <= 1e9)");
}

/// Quaternion (b,c,d) → rotation matrix, NIfTI-1 header comments ("method 2").
glm::dmat3 quaternion_matrix(double b, double c, double d, double qfac) {
  const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
  glm::dmat3 r;
  r[0] = {a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)};
  r[1] = {2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)};
  r[2] = qfac * glm::dvec3{2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b};
  return r;
}

void check_dims(const NiftiFields& f, const std::string& path, NiftiHeader& h) {
  std::array<long long, 8> dim = f.dim;
  if (dim[0] < 1 || dim[0] > 7)
    throw InputError(path, "dim", "dim[0] = " + std::to_string(dim[0]) + " (expected 1..7)");
  for (int n = 1; n <= 4; ++n) {
    if (n > dim[0]) dim[n] = 1;
    if (dim[n] <= 0)
      throw InputError(path, "dim",
                       "dimension " + std::to_string(n - 1) + " is " + std::to_string(dim[n]) + " (expected > 0)");
    if (dim[n] > 2147483647LL) throw InputError(path, "dim", "dimension " + std::to_string(n - 1) + " is too large");
  }
  for (int n = 5; n <= dim[0]; ++n)
    if (dim[n] != 1)
      throw InputError(path, "dim",
                       "dim[" + std::to_string(n) + "] = " + std::to_string(dim[n]) +
                           ": vector or multi-component data is not supported (expected scalar voxels)");
  h.geometry.dims = {static_cast<int>(dim[1]), static_cast<int>(dim[2]), static_cast<int>(dim[3])};
  h.frame_count = static_cast<int>(dim[4]);
}

void check_datatype(const NiftiFields& f, const std::string& path, NiftiHeader& h) {
  const auto type = nifti_type(f.datatype);
  if (!type)
    throw InputError(path, "datatype",
                     std::to_string(f.datatype) + " is not supported (expected " + enum_choices<VoxelType>() + ")");
  h.type = *type;
}

/// NIfTI: slope 0 means "no scaling"; so does a NaN/Inf slope for nifti1_io (FIXED_FLOAT)
/// and nibabel, which then also ignore the intercept.
void check_scaling(const NiftiFields&, const std::string& path, NiftiHeader& h) {
  if (h.slope == 0.0 || !std::isfinite(h.slope)) {
    h.slope = 1.0;
    h.intercept = 0.0;
  } else if (!std::isfinite(h.intercept)) {
    throw InputError(path, "scl_inter", "not finite with scl_slope " + std::to_string(h.slope));
  }
}

void check_vox_offset(const NiftiFields& f, const std::string& path, NiftiHeader& h) {
  // The upper bound (2^53, exact in a double) keeps the cast below defined.
  if (!std::isfinite(f.vox_offset) || f.vox_offset < 0 || f.vox_offset > 9007199254740992.0 ||
      (h.data_path == h.header_path && f.vox_offset < f.header_size))
    throw InputError(path, "vox_offset",
                     std::to_string(f.vox_offset) + " (expected an offset >= " + std::to_string(f.header_size) + ")");
  h.vox_offset = static_cast<std::uintmax_t>(f.vox_offset);
}

/// sform when sform_code > 0, else qform when qform_code > 0, else pixdim spacing.
void place_volume(const NiftiFields& f, const std::string& path, NiftiHeader& h) {
  VolumeGeometry& g = h.geometry;
  if (f.sform_code > 0) {
    h.transform = "sform";
    for (int axis = 0; axis < 3; ++axis) {
      const glm::dvec3 column{f.srow[axis], f.srow[4 + axis], f.srow[8 + axis]};
      g.spacing[axis] = glm::length(column);
      if (std::isfinite(g.spacing[axis]) && g.spacing[axis] > 0) g.direction[axis] = column / g.spacing[axis];
    }
    g.origin = {f.srow[3], f.srow[7], f.srow[11]};
  } else {
    g.spacing = {f.pixdim[1], f.pixdim[2], f.pixdim[3]};
    if (f.qform_code > 0) {
      h.transform = "qform";
      g.direction = quaternion_matrix(f.quatern[0], f.quatern[1], f.quatern[2], f.pixdim[0] < 0 ? -1.0 : 1.0);
      g.origin = {f.quatern[3], f.quatern[4], f.quatern[5]};
    } else {
      h.transform = "none";
    }
  }
  validate_spacing(g.spacing, path, h.transform == "sform" ? "srow" : "pixdim");
  validate_placement(g.origin, g.direction, path, h.transform);
}

/// NIFTI_XFORM_UNKNOWN .. NIFTI_XFORM_TEMPLATE_OTHER; any other code is a corrupt header.
void check_xform_codes(const NiftiFields& f, const std::string& path, NiftiHeader&) {
  for (const auto& [code, field] : {std::pair{f.qform_code, k_qform_code}, std::pair{f.sform_code, k_sform_code}})
    if (code < 0 || code > 5)
      throw InputError(path, std::string(field.name), std::to_string(code) + " (expected 0..5, a NIFTI_XFORM_* code)");
}

/// Every value nifti1_io puts into the qform/sform matrices, whichever of them focal uses.
void check_geometry_values(const NiftiFields& f, const std::string& path, NiftiHeader&) {
  for (int n = 1; n <= 3; ++n) check_geometry_value(f.pixdim[n], path, "pixdim[" + std::to_string(n) + "]");
  if (f.qform_code > 0) {
    static const char* names[] = {"quatern_b", "quatern_c", "quatern_d", "qoffset_x", "qoffset_y", "qoffset_z"};
    for (int k = 0; k < 6; ++k) check_geometry_value(f.quatern[k], path, names[k]);
  }
  if (f.sform_code > 0)
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 4; ++col)
        check_geometry_value(f.srow[4 * row + col], path,
                             std::string("srow_") + "xyz"[row] + "[" + std::to_string(col) + "]");
}

/// The checks, in the order they run.
constexpr void (*k_checks[])(const NiftiFields&, const std::string&,
                             NiftiHeader&) = {check_dims,   check_datatype,    check_scaling,        check_vox_offset,
                                              place_volume, check_xform_codes, check_geometry_values};

/// The .hdr/.img pair of `path` (either name), or the file itself twice.
void set_paths(const std::string& path, NiftiHeader& h) {
  h.header_path = path;
  h.data_path = path;
  const std::string name = std::filesystem::path(path).filename().string();
  if (name.ends_with(".img")) h.header_path = std::filesystem::path(path).replace_extension(".hdr").string();
  if (name.ends_with(".hdr")) h.data_path = std::filesystem::path(path).replace_extension(".img").string();
}

/// sizeof_hdr, in either byte order, gives the version and the byte order; then the magic.
HeaderBytes identify(const std::vector<unsigned char>& head, const std::string& path, NiftiHeader& h, int& size) {
  if (head.size() < 348)
    throw InputError(path, "header", "truncated: " + std::to_string(head.size()) + " bytes (expected at least 348)");
  int32_t sizeof_hdr;
  std::memcpy(&sizeof_hdr, head.data(), 4);
  const int32_t swapped = static_cast<int32_t>(__builtin_bswap32(static_cast<uint32_t>(sizeof_hdr)));
  const bool swap = sizeof_hdr != 348 && sizeof_hdr != 540;
  size = swap ? swapped : sizeof_hdr;
  if (size != 348 && size != 540)
    throw InputError(path, "sizeof_hdr", std::to_string(sizeof_hdr) + " (expected 348 for NIfTI-1 or 540 for NIfTI-2)");
  h.version = size == 348 ? 1 : 2;
  if (h.version == 2 && head.size() < 540)
    throw InputError(path, "header", "truncated NIfTI-2 header (expected 540 bytes)");
  h.endian = (swap == (native_endian() == Endian::little)) ? Endian::big : Endian::little;
  const bool v1 = h.version == 1;
  const std::string magic(reinterpret_cast<const char*>(head.data()) + (v1 ? 344 : 4), 3);
  if (magic != (v1 ? "n+1" : "n+2") && magic != (v1 ? "ni1" : "ni2"))
    throw InputError(path, "magic",
                     "\"" + magic + "\" (expected n+" + std::to_string(h.version) + " or ni" +
                         std::to_string(h.version) + "; Analyze 7.5 files are not supported)");
  if (magic[1] == 'i' && h.data_path == h.header_path)
    throw InputError(path, "magic", "a two-file NIfTI header (ni" + std::to_string(h.version) + ") needs its .img");
  return HeaderBytes(head.data(), swap, v1);
}

} // namespace

NiftiHeader parse_nifti_header(const std::string& path) {
  NiftiHeader h;
  set_paths(path, h);
  file_size_checked(h.header_path, path, "header");
  h.gzip = is_gzip(h.header_path);
  const std::vector<unsigned char> head = read_head(h.header_path, 540);
  int size = 0;
  const HeaderBytes bytes = identify(head, path, h, size);
  const NiftiFields fields = decode(bytes, size);
  h.slope = bytes.real(k_scl_slope);
  h.intercept = bytes.real(k_scl_inter);
  for (const auto check : k_checks) check(fields, path, h);
  const std::size_t voxels = checked_voxel_count(h.geometry.dims, path, "dim");
  h.frame_bytes = checked_mul(voxels, voxel_size(h.type), path, "dim", "byte count");
  return h;
}

} // namespace focal::detail

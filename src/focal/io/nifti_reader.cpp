// NIfTI-1 and NIfTI-2 (.nii, .nii.gz, .hdr/.img pairs). The header is decoded and
// checked here (dims, datatype, vox_offset, bytes present); integer NIfTI-1 voxels are then
// read by ITK's NiftiImageIO, NIfTI-2 voxels (which ITK 5.2 cannot read) and floating-point
// NIfTI-1 voxels (ITK turns NaN into 0) by focal itself.
//
// World space is the file's own RAS+ space (NIfTI's "scanner/MNI" x = right, y =
// anterior, z = superior), not ITK's LPS: sform when sform_code > 0, else qform when
// qform_code > 0, else spacing pixdim with identity direction (NIfTI-1 "method 1"). This
// is the order nibabel and most tools use; see docs/volume-io.md.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <glm/geometric.hpp>

#include <focal/core/error.h>
#include <focal/io/itk_image_io.h>
#include <focal/io/memory_limits.h>
#include <focal/io/nifti_reader.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

bool is_gzip(const std::string& path) {
  unsigned char magic[2] = {0, 0};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
  return f && std::fread(magic, 1, 2, f.get()) == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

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

/// Little-endian or swapped field access into the raw header bytes.
struct Fields {
  const unsigned char* bytes;
  bool swap;
  template <class T> T get(std::size_t offset) const {
    unsigned char b[sizeof(T)];
    std::memcpy(b, bytes + offset, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
};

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

} // namespace

NiftiHeader parse_nifti_header(const std::string& path) {
  NiftiHeader h;
  h.header_path = path;
  h.data_path = path;
  const std::string name = std::filesystem::path(path).filename().string();
  const auto ends = [&](const char* s) { return name.size() >= std::strlen(s) && name.ends_with(s); };
  if (ends(".img")) h.header_path = std::filesystem::path(path).replace_extension(".hdr").string();
  if (ends(".hdr")) h.data_path = std::filesystem::path(path).replace_extension(".img").string();
  file_size_checked(h.header_path, path, "header");
  h.gzip = is_gzip(h.header_path);

  const std::vector<unsigned char> head = read_head(h.header_path, 540);
  if (head.size() < 348)
    throw InputError(path, "header", "truncated: " + std::to_string(head.size()) + " bytes (expected at least 348)");
  int32_t sizeof_hdr;
  std::memcpy(&sizeof_hdr, head.data(), 4);
  const int32_t swapped = static_cast<int32_t>(__builtin_bswap32(static_cast<uint32_t>(sizeof_hdr)));
  const bool swap = sizeof_hdr != 348 && sizeof_hdr != 540;
  const int32_t size = swap ? swapped : sizeof_hdr;
  if (size != 348 && size != 540)
    throw InputError(path, "sizeof_hdr", std::to_string(sizeof_hdr) + " (expected 348 for NIfTI-1 or 540 for NIfTI-2)");
  h.version = size == 348 ? 1 : 2;
  if (h.version == 2 && head.size() < 540)
    throw InputError(path, "header", "truncated NIfTI-2 header (expected 540 bytes)");
  h.endian = (swap == (native_endian() == Endian::little)) ? Endian::big : Endian::little;
  const Fields f{head.data(), swap};
  const bool v1 = h.version == 1;
  const std::string magic(reinterpret_cast<const char*>(head.data()) + (v1 ? 344 : 4), 3);
  if (magic != (v1 ? "n+1" : "n+2") && magic != (v1 ? "ni1" : "ni2"))
    throw InputError(path, "magic",
                     "\"" + magic + "\" (expected n+" + std::to_string(h.version) + " or ni" +
                         std::to_string(h.version) + "; Analyze 7.5 files are not supported)");
  if (magic[1] == 'i' && h.data_path == h.header_path)
    throw InputError(path, "magic", "a two-file NIfTI header (ni" + std::to_string(h.version) + ") needs its .img");

  std::array<long long, 8> dim{};
  std::array<double, 8> pixdim{};
  for (int n = 0; n < 8; ++n) {
    dim[n] = v1 ? f.get<int16_t>(40 + 2 * n) : f.get<int64_t>(16 + 8 * n);
    pixdim[n] = v1 ? f.get<float>(76 + 4 * n) : f.get<double>(104 + 8 * n);
  }
  const int datatype = v1 ? f.get<int16_t>(70) : f.get<int16_t>(12);
  const double vox_offset = v1 ? f.get<float>(108) : static_cast<double>(f.get<int64_t>(168));
  h.slope = v1 ? f.get<float>(112) : f.get<double>(176);
  h.intercept = v1 ? f.get<float>(116) : f.get<double>(184);
  const int qform_code = v1 ? f.get<int16_t>(252) : f.get<int32_t>(344);
  const int sform_code = v1 ? f.get<int16_t>(254) : f.get<int32_t>(348);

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
  const auto type = nifti_type(datatype);
  if (!type)
    throw InputError(path, "datatype",
                     std::to_string(datatype) + " is not supported (expected " + enum_choices<VoxelType>() + ")");
  h.type = *type;
  // NIfTI: slope 0 means "no scaling"; so does a NaN/Inf slope for nifti1_io (FIXED_FLOAT)
  // and nibabel, which then also ignore the intercept.
  if (h.slope == 0.0 || !std::isfinite(h.slope)) {
    h.slope = 1.0;
    h.intercept = 0.0;
  } else if (!std::isfinite(h.intercept)) {
    throw InputError(path, "scl_inter", "not finite with scl_slope " + std::to_string(h.slope));
  }
  // The upper bound (2^53, exact in a double) keeps the cast below defined.
  if (!std::isfinite(vox_offset) || vox_offset < 0 || vox_offset > 9007199254740992.0 ||
      (h.data_path == h.header_path && vox_offset < size))
    throw InputError(path, "vox_offset",
                     std::to_string(vox_offset) + " (expected an offset >= " + std::to_string(size) + ")");
  h.vox_offset = static_cast<std::uintmax_t>(vox_offset);

  if (sform_code > 0) {
    h.transform = "sform";
    for (int axis = 0; axis < 3; ++axis) {
      glm::dvec3 column;
      for (int row = 0; row < 3; ++row)
        column[row] = v1 ? f.get<float>(280 + 16 * row + 4 * axis) : f.get<double>(400 + 32 * row + 8 * axis);
      h.geometry.spacing[axis] = glm::length(column);
      if (std::isfinite(h.geometry.spacing[axis]) && h.geometry.spacing[axis] > 0)
        h.geometry.direction[axis] = column / h.geometry.spacing[axis];
    }
    for (int row = 0; row < 3; ++row)
      h.geometry.origin[row] = v1 ? f.get<float>(280 + 16 * row + 12) : f.get<double>(400 + 32 * row + 24);
  } else {
    h.geometry.spacing = {pixdim[1], pixdim[2], pixdim[3]};
    if (qform_code > 0) {
      h.transform = "qform";
      const auto q = [&](int k) { return v1 ? f.get<float>(256 + 4 * k) : f.get<double>(352 + 8 * k); };
      h.geometry.direction = quaternion_matrix(q(0), q(1), q(2), pixdim[0] < 0 ? -1.0 : 1.0);
      h.geometry.origin = {q(3), q(4), q(5)};
    } else {
      h.transform = "none";
    }
  }
  validate_spacing(h.geometry.spacing, path, h.transform == "sform" ? "srow" : "pixdim");
  validate_placement(h.geometry.origin, h.geometry.direction, path, h.transform);
  // NIFTI_XFORM_UNKNOWN .. NIFTI_XFORM_TEMPLATE_OTHER; any other code is a corrupt header.
  for (const auto& [code, name] : {std::pair{qform_code, "qform_code"}, std::pair{sform_code, "sform_code"}})
    if (code < 0 || code > 5)
      throw InputError(path, name, std::to_string(code) + " (expected 0..5, a NIFTI_XFORM_* code)");
  // Every value nifti1_io puts into the qform/sform matrices, whichever of them focal uses.
  for (int n = 1; n <= 3; ++n) check_geometry_value(pixdim[n], path, "pixdim[" + std::to_string(n) + "]");
  if (qform_code > 0) {
    static const char* names[] = {"quatern_b", "quatern_c", "quatern_d", "qoffset_x", "qoffset_y", "qoffset_z"};
    for (int k = 0; k < 6; ++k)
      check_geometry_value(v1 ? f.get<float>(256 + 4 * k) : f.get<double>(352 + 8 * k), path, names[k]);
  }
  if (sform_code > 0)
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 4; ++col)
        check_geometry_value(v1 ? f.get<float>(280 + 16 * row + 4 * col) : f.get<double>(400 + 32 * row + 8 * col),
                             path, std::string("srow_") + "xyz"[row] + "[" + std::to_string(col) + "]");
  const std::size_t voxels = checked_voxel_count(h.geometry.dims, path, "dim");
  h.frame_bytes = checked_mul(voxels, voxel_size(h.type), path, "dim", "byte count");
  return h;
}

} // namespace focal::detail

namespace focal::detail {

namespace {

std::size_t all_frames_bytes(const NiftiHeader& h, const std::string& path) {
  return checked_mul(h.frame_bytes, static_cast<std::size_t>(h.frame_count), path, "dim", "byte count");
}

void check_nifti_data(const std::string& path, const NiftiHeader& h) {
  const std::size_t bytes = all_frames_bytes(h, path);
  if (is_gzip(h.data_path))
    inflate_checked(h.data_path, 0, checked_add(h.vox_offset, bytes, path, "vox_offset", "byte count"), nullptr, path,
                    "data");
  else
    require_bytes(h.data_path, h.vox_offset, bytes, path, "data");
}

VolumeInfo to_info(const std::string& path, const NiftiHeader& h) {
  VolumeInfo info;
  info.path = path;
  info.format = h.version == 1 ? "NIfTI-1" : "NIfTI-2";
  info.geometry = h.geometry;
  info.stored_type = h.type;
  info.frame_count = h.frame_count;
  info.rescale_slope = h.slope;
  info.rescale_intercept = h.intercept;
  info.stored_bytes = h.frame_bytes;
  info.compression = is_gzip(h.data_path) ? "gzip" : "none";
  return info;
}

/// Frames decoded by focal: NIfTI-2 (ITK 5.2's NiftiImageIO only knows NIfTI-1) and
/// floating-point NIfTI-1, for which ITK's nifti1_io (nifti_read_buffer) replaces every
/// NaN/Inf voxel with 0: NaN voxels must stay NaN (transparent, outside the value range;
/// nibabel's resampled_anat_moved.nii came out with 153 voxels of 0).
VoxelBuffer read_nifti_frame(const std::string& path, const NiftiHeader& h, int frame) {
  VoxelBuffer out(h.type, h.geometry.voxel_count());
  std::vector<std::byte> scratch;
  std::byte* const bytes = voxel_read_target(out, h.type, scratch);
  const std::uintmax_t offset = h.vox_offset + static_cast<std::uintmax_t>(frame) * h.frame_bytes;
  if (is_gzip(h.data_path)) {
    std::unique_ptr<gzFile_s, int (*)(gzFile)> f(gzopen(h.data_path.c_str(), "rb"), gzclose);
    if (!f || gzseek(f.get(), static_cast<z_off_t>(offset), SEEK_SET) < 0)
      throw InputError(path, "data", "cannot seek to the voxels in the gzip stream");
    for (std::size_t done = 0; done < h.frame_bytes;) {
      const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(h.frame_bytes - done, 1u << 30));
      const int n = gzread(f.get(), bytes + done, chunk);
      if (n <= 0) throw InputError(path, "data", "truncated or corrupt gzip data");
      done += static_cast<std::size_t>(n);
    }
  } else {
    read_bytes(h.data_path, offset, h.frame_bytes, bytes, path);
  }
  finish_voxels(bytes, h.type, h.endian, h.slope, h.intercept, out);
  return out;
}

} // namespace

VolumeInfo read_nifti_info(const std::string& path, const ReadOptions&) {
  const NiftiHeader h = parse_nifti_header(path);
  check_nifti_data(path, h);
  return to_info(path, h);
}

Volume read_nifti(const std::string& path, const ReadOptions& options) {
  const NiftiHeader h = parse_nifti_header(path);
  check_nifti_data(path, h);
  const VolumeInfo info = to_info(path, h);
  const int frame = checked_frame(options, info.frame_count, path);
  if (h.version == 2 || h.type == VoxelType::float32 || h.type == VoxelType::float64) {
    check_memory(voxel_read_bytes(h.type, h.geometry.voxel_count(), path, "dim"), options, path);
    return make_volume(info, frame, read_nifti_frame(path, h, frame));
  }
  const ItkHeader itk = itk_read_header(ItkFormat::nifti, path);
  for (int axis = 0; axis < 3; ++axis)
    if (itk.size[axis] != static_cast<std::size_t>(h.geometry.dims[axis]) ||
        itk.size[3] != static_cast<std::size_t>(h.frame_count))
      throw InputError(path, "dim", "ITK reads different dimensions than the header declares");
  VoxelBuffer voxels = itk_read_frame(ItkFormat::nifti, path, itk, frame, options);
  // ITK applies scl_slope/scl_inter itself when it reads a rescaled file as float; integer
  // voxels keep their stored values with the rescale as the buffer's mapping.
  if (itk.component != VoxelType::float32 && itk.component != VoxelType::float64 &&
      (h.slope != 1.0 || h.intercept != 0.0)) {
    if (voxels.type() == VoxelType::float32) { // a 32-bit integer type, converted
      float* v = voxels.data<float>();
      for (std::size_t i = 0; i < voxels.size(); ++i) v[i] = static_cast<float>(v[i] * h.slope + h.intercept);
    } else {
      voxels.set_mapping(static_cast<float>(h.slope), static_cast<float>(h.intercept));
    }
  }
  return make_volume(info, frame, std::move(voxels));
}

} // namespace focal::detail

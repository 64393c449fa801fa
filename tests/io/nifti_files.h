#pragma once
// A NIfTI-1/-2 writer for the reader tests: headers by hand (sform, qform, scl_slope, 4D,
// both byte orders, .hdr/.img pairs, gzip) around the test pattern.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "io/volume_files.h"

namespace focal::test {

struct NiftiSpec {
  int version = 1;
  glm::ivec3 dims{5, 4, 3};
  int frames = 1;
  VoxelType type = VoxelType::int16;
  int datatype = 4;
  Endian endian = Endian::little;
  glm::dvec3 pixdim{1.0};
  float qfac = 1.0f;
  int qform_code = 0, sform_code = 0;
  std::array<double, 3> quatern{0, 0, 0}, qoffset{0, 0, 0};
  std::array<std::array<double, 4>, 3> srow{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
  double slope = 0.0, intercept = 0.0;
  bool gzip = false, pair = false;
  long truncate = 0;
};

/// Stores `value` at `offset` of the header bytes in byte order `endian`.
template <class T> void put(std::vector<unsigned char>& h, std::size_t offset, T value, Endian endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if ((endian == Endian::little) != (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
  std::memcpy(h.data() + offset, b, sizeof(T));
}

/// Writes `s` as dir/name(.nii, .nii.gz or .hdr + .img) and returns the path to read.
inline std::filesystem::path write_nifti(const std::filesystem::path& dir, const std::string& name,
                                         const NiftiSpec& s) {
  const bool v1 = s.version == 1;
  const std::size_t size = v1 ? 348 : 540, offset = s.pair ? 0 : (v1 ? 352 : 544);
  std::vector<unsigned char> h(offset == 0 ? size : offset, 0);
  const Endian e = s.endian;
  put<int32_t>(h, 0, static_cast<int32_t>(size), e);
  const long long dim[8] = {s.frames > 1 ? 4 : 3, s.dims.x, s.dims.y, s.dims.z, s.frames, 1, 1, 1};
  const double pixdim[8] = {s.qfac, s.pixdim.x, s.pixdim.y, s.pixdim.z, 1, 1, 1, 1};
  const char* magic = s.pair ? (v1 ? "ni1" : "ni2") : (v1 ? "n+1" : "n+2");
  if (v1) {
    for (int n = 0; n < 8; ++n) put<int16_t>(h, 40 + 2 * n, static_cast<int16_t>(dim[n]), e);
    for (int n = 0; n < 8; ++n) put<float>(h, 76 + 4 * n, static_cast<float>(pixdim[n]), e);
    put<int16_t>(h, 70, static_cast<int16_t>(s.datatype), e);
    put<int16_t>(h, 72, static_cast<int16_t>(8 * voxel_size(s.type)), e);
    put<float>(h, 108, static_cast<float>(offset), e);
    put<float>(h, 112, static_cast<float>(s.slope), e);
    put<float>(h, 116, static_cast<float>(s.intercept), e);
    put<int16_t>(h, 252, static_cast<int16_t>(s.qform_code), e);
    put<int16_t>(h, 254, static_cast<int16_t>(s.sform_code), e);
    for (int k = 0; k < 3; ++k) put<float>(h, 256 + 4 * k, static_cast<float>(s.quatern[k]), e);
    for (int k = 0; k < 3; ++k) put<float>(h, 268 + 4 * k, static_cast<float>(s.qoffset[k]), e);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) put<float>(h, 280 + 16 * r + 4 * c, static_cast<float>(s.srow[r][c]), e);
    std::memcpy(h.data() + 344, magic, 4);
  } else {
    std::memcpy(h.data() + 4, magic, 3);
    const unsigned char tail[5] = {'\r', '\n', 0x1a, '\n', 0};
    std::memcpy(h.data() + 7, tail, 5);
    put<int16_t>(h, 12, static_cast<int16_t>(s.datatype), e);
    put<int16_t>(h, 14, static_cast<int16_t>(8 * voxel_size(s.type)), e);
    for (int n = 0; n < 8; ++n) put<int64_t>(h, 16 + 8 * n, dim[n], e);
    for (int n = 0; n < 8; ++n) put<double>(h, 104 + 8 * n, pixdim[n], e);
    put<int64_t>(h, 168, static_cast<int64_t>(offset), e);
    put<double>(h, 176, s.slope, e);
    put<double>(h, 184, s.intercept, e);
    put<int32_t>(h, 344, s.qform_code, e);
    put<int32_t>(h, 348, s.sform_code, e);
    for (int k = 0; k < 3; ++k) put<double>(h, 352 + 8 * k, s.quatern[k], e);
    for (int k = 0; k < 3; ++k) put<double>(h, 376 + 8 * k, s.qoffset[k], e);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) put<double>(h, 400 + 32 * r + 8 * c, s.srow[r][c], e);
  }
  auto data = pattern_bytes(s.dims, s.type, s.endian, s.frames);
  data.resize(data.size() - static_cast<std::size_t>(s.truncate));
  if (s.pair) {
    write_file(dir / (name + ".hdr"), h);
    write_file(dir / (name + ".img"), data);
    return dir / (name + ".hdr");
  }
  auto file = concat(h, data);
  const auto path = dir / (name + (s.gzip ? ".nii.gz" : ".nii"));
  write_file(path, s.gzip ? gzip(file) : file);
  return path;
}

} // namespace focal::test

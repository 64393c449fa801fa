#pragma once
// Writers for the volume files the reader tests make themselves: a closed-form voxel
// pattern in every type and byte order, raw bytes, gzip, and hand-written headers.
#include <bzlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/io/volume_reader.h>

#include "support/gzip_bytes.h"

namespace focal::test {

/// The test pattern: small integers representable in every voxel type (int8 included).
inline double pattern_value(int i, int j, int k, VoxelType type) {
  const int v = (i + 3 * j + 7 * k) % 100;
  return (type == VoxelType::int8 || type == VoxelType::int16 || type == VoxelType::int32) ? v - 50 : v;
}

/// Voxels of `dims` in `type`, x fastest, in byte order `endian`.
inline std::vector<unsigned char> pattern_bytes(glm::ivec3 dims, VoxelType type, Endian endian, int frames = 1) {
  std::vector<unsigned char> out;
  for (int t = 0; t < frames; ++t)
    for (int k = 0; k < dims.z; ++k)
      for (int j = 0; j < dims.y; ++j)
        for (int i = 0; i < dims.x; ++i)
          visit_voxel_type(type, [&](auto tag) {
            using T = typename decltype(tag)::type;
            const T value = static_cast<T>(pattern_value(i, j, k, type) + t);
            unsigned char b[sizeof(T)];
            std::memcpy(b, &value, sizeof(T));
            const bool native_little = std::endian::native == std::endian::little;
            if ((endian == Endian::little) != native_little) std::reverse(b, b + sizeof(T));
            out.insert(out.end(), b, b + sizeof(T));
          });
  return out;
}

/// Expects `volume` to hold pattern_value (+ frame) at every voxel, times slope plus intercept.
inline void expect_pattern(const Volume& volume, VoxelType type, int frame = 0, double slope = 1.0,
                           double intercept = 0.0) {
  const glm::ivec3 d = volume.dims();
  ASSERT_EQ(volume.voxels.size(), static_cast<std::size_t>(d.x) * d.y * d.z);
  int wrong = 0;
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i) {
        const double expected = (pattern_value(i, j, k, type) + frame) * slope + intercept;
        if (std::abs(volume.at(i, j, k) - expected) > 1e-4 && wrong++ < 5)
          ADD_FAILURE() << "voxel (" << i << "," << j << "," << k << ") = " << volume.at(i, j, k) << ", expected "
                        << expected;
      }
  EXPECT_EQ(wrong, 0);
}

inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_file(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  write_file(path, std::string(bytes.begin(), bytes.end()));
}

/// bzip2-compressed copy of `bytes` (libbz2, block size 9).
inline std::vector<unsigned char> bzip2(const std::vector<unsigned char>& bytes) {
  unsigned int size = static_cast<unsigned int>(bytes.size() + bytes.size() / 100 + 600);
  std::vector<unsigned char> out(size);
  std::vector<unsigned char> in = bytes;
  BZ2_bzBuffToBuffCompress(reinterpret_cast<char*>(out.data()), &size, reinterpret_cast<char*>(in.data()),
                           static_cast<unsigned int>(in.size()), 9, 0, 0);
  out.resize(size);
  return out;
}

inline std::vector<unsigned char> concat(std::vector<unsigned char> a, const std::vector<unsigned char>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// Expects `f` to throw E whose what() contains `needle`.
template <class E = InputError, class F> void expect_error(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected an error containing \"" << needle << "\"";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << "message: " << e.what();
  }
}

} // namespace focal::test

#pragma once
// The voxels of one frame as the file stores them (DESIGN §1: values are data units): a
// uint8 CT stays 1 byte per voxel in memory, and value(i) = stored·scale + offset maps to
// data units (the file's rescale slope and intercept). Types wider than 16 bits and
// float64 are stored as float32 data units (scale 1, offset 0).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <focal/core/check.h>
#include <focal/volume/voxel_type.h>

namespace focal {

class VoxelBuffer {
public:
  /// Bytes allocated past the last voxel, so SIMD kernels may load 32 bytes at any voxel.
  static constexpr std::size_t k_padding = 32;

  VoxelBuffer() = default;
  /// float32 data units.
  explicit VoxelBuffer(const std::vector<float>& values);
  /// `count` zero voxels of the type that holds a file's `file_type` (storage_type()).
  VoxelBuffer(VoxelType file_type, std::size_t count);

  /// The type voxels of `file_type` are kept in: itself for 8- and 16-bit integers and
  /// float32, float32 for the rest.
  static VoxelType storage_type(VoxelType file_type);

  VoxelType type() const { return m_type; }
  std::size_t size() const { return m_count; }
  bool empty() const { return m_count == 0; }
  std::size_t byte_size() const { return m_count * voxel_size(m_type); }
  std::byte* bytes() { return m_bytes.data(); }
  const std::byte* bytes() const { return m_bytes.data(); }

  /// Data units per stored unit and at stored 0.
  float scale() const { return m_scale; }
  float offset() const { return m_offset; }
  void set_mapping(float scale, float offset) { m_scale = scale, m_offset = offset; }

  /// The typed voxels; T must be type()'s C++ type.
  template <class T> T* data() {
    FOCAL_CHECK(sizeof(T) == voxel_size(m_type));
    return reinterpret_cast<T*>(m_bytes.data());
  }
  template <class T> const T* data() const {
    FOCAL_CHECK(sizeof(T) == voxel_size(m_type));
    return reinterpret_cast<const T*>(m_bytes.data());
  }

  /// Voxel i in data units.
  float value(std::size_t i) const {
    switch (m_type) {
    case VoxelType::uint8: return load<std::uint8_t>(i);
    case VoxelType::int8: return load<std::int8_t>(i);
    case VoxelType::uint16: return load<std::uint16_t>(i);
    case VoxelType::int16: return load<std::int16_t>(i);
    default: return reinterpret_cast<const float*>(m_bytes.data())[i] * m_scale + m_offset;
    }
  }

  /// Calls f(const T* voxels) with the stored type (one dispatch for a whole loop).
  template <class F> decltype(auto) visit(F&& f) const {
    switch (m_type) {
    case VoxelType::uint8: return f(reinterpret_cast<const std::uint8_t*>(m_bytes.data()));
    case VoxelType::int8: return f(reinterpret_cast<const std::int8_t*>(m_bytes.data()));
    case VoxelType::uint16: return f(reinterpret_cast<const std::uint16_t*>(m_bytes.data()));
    case VoxelType::int16: return f(reinterpret_cast<const std::int16_t*>(m_bytes.data()));
    default: return f(reinterpret_cast<const float*>(m_bytes.data()));
    }
  }

  /// Calls f(float value) for every voxel in order, in data units.
  template <class F> void for_each_value(F&& f) const {
    visit([&](const auto* v) {
      for (std::size_t i = 0; i < m_count; ++i) f(static_cast<float>(v[i]) * m_scale + m_offset);
    });
  }

private:
  template <class T> float load(std::size_t i) const {
    return static_cast<float>(reinterpret_cast<const T*>(m_bytes.data())[i]) * m_scale + m_offset;
  }

  VoxelType m_type = VoxelType::float32;
  std::size_t m_count = 0;
  std::vector<std::byte> m_bytes; ///< byte_size() + k_padding
  float m_scale = 1.0f, m_offset = 0.0f;
};

} // namespace focal

#pragma once
// Voxel types a file may store; values are converted to float data units on load.
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include <focal/core/enum_labels.h>

namespace focal {

enum class VoxelType { uint8, int8, uint16, int16, uint32, int32, float32, float64 };

template <> struct EnumLabels<VoxelType> {
  static constexpr std::array<std::pair<VoxelType, std::string_view>, 8> table{{
      {VoxelType::uint8, "uint8"},
      {VoxelType::int8, "int8"},
      {VoxelType::uint16, "uint16"},
      {VoxelType::int16, "int16"},
      {VoxelType::uint32, "uint32"},
      {VoxelType::int32, "int32"},
      {VoxelType::float32, "float32"},
      {VoxelType::float64, "float64"},
  }};
};

template <class T> struct TypeTag { using type = T; };

/// Calls f(TypeTag<T>{}) with the C++ type of `type`: with visit_stored_type below, the one
/// place that dispatches over voxel types (docs/conventions.md "Kernels").
template <class F> decltype(auto) visit_voxel_type(VoxelType type, F&& f) {
  switch (type) {
  case VoxelType::uint8: return f(TypeTag<std::uint8_t>{});
  case VoxelType::int8: return f(TypeTag<std::int8_t>{});
  case VoxelType::uint16: return f(TypeTag<std::uint16_t>{});
  case VoxelType::int16: return f(TypeTag<std::int16_t>{});
  case VoxelType::uint32: return f(TypeTag<std::uint32_t>{});
  case VoxelType::int32: return f(TypeTag<std::int32_t>{});
  case VoxelType::float32: return f(TypeTag<float>{});
  case VoxelType::float64: return f(TypeTag<double>{});
  }
  return f(TypeTag<std::uint8_t>{});
}

/// The same over the types a VoxelBuffer keeps voxels in (8- and 16-bit integers as stored,
/// float32 for everything else: VoxelBuffer::storage_type).
template <class F> decltype(auto) visit_stored_type(VoxelType type, F&& f) {
  switch (type) {
  case VoxelType::uint8: return f(TypeTag<std::uint8_t>{});
  case VoxelType::int8: return f(TypeTag<std::int8_t>{});
  case VoxelType::uint16: return f(TypeTag<std::uint16_t>{});
  case VoxelType::int16: return f(TypeTag<std::int16_t>{});
  default: return f(TypeTag<float>{});
  }
}

/// The VoxelType of C++ type T.
template <class T> constexpr VoxelType voxel_type_of() {
  if constexpr (std::is_same_v<T, std::uint8_t>)
    return VoxelType::uint8;
  else if constexpr (std::is_same_v<T, std::int8_t>)
    return VoxelType::int8;
  else if constexpr (std::is_same_v<T, std::uint16_t>)
    return VoxelType::uint16;
  else if constexpr (std::is_same_v<T, std::int16_t>)
    return VoxelType::int16;
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return VoxelType::uint32;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return VoxelType::int32;
  else if constexpr (std::is_same_v<T, float>)
    return VoxelType::float32;
  else {
    static_assert(std::is_same_v<T, double>, "not a voxel type");
    return VoxelType::float64;
  }
}

inline std::size_t voxel_size(VoxelType type) {
  return visit_voxel_type(type, [](auto tag) { return sizeof(typename decltype(tag)::type); });
}

} // namespace focal

#include <focal/volume/voxel_buffer.h>

#include <cstring>

namespace focal {

VoxelType VoxelBuffer::storage_type(VoxelType file_type) {
  switch (file_type) {
  case VoxelType::uint8:
  case VoxelType::int8:
  case VoxelType::uint16:
  case VoxelType::int16: return file_type;
  default: return VoxelType::float32;
  }
}

VoxelBuffer::VoxelBuffer(VoxelType file_type, std::size_t count)
    : m_type(storage_type(file_type)), m_count(count), m_bytes(count * voxel_size(m_type) + k_padding) {}

VoxelBuffer::VoxelBuffer(const std::vector<float>& values) : VoxelBuffer(VoxelType::float32, values.size()) {
  if (!values.empty()) std::memcpy(m_bytes.data(), values.data(), values.size() * sizeof(float));
}

} // namespace focal

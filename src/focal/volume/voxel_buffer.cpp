#include <focal/volume/voxel_buffer.h>

#include <atomic>
#include <cstring>
#include <utility>

namespace focal {

std::uint64_t VoxelBuffer::next_id() {
  static std::atomic<std::uint64_t> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

VoxelBuffer::VoxelBuffer(const VoxelBuffer& other)
    : m_type(other.m_type), m_count(other.m_count), m_bytes(other.m_bytes), m_scale(other.m_scale),
      m_offset(other.m_offset) {}

VoxelBuffer& VoxelBuffer::operator=(const VoxelBuffer& other) {
  if (this != &other) {
    m_type = other.m_type, m_count = other.m_count, m_bytes = other.m_bytes;
    m_scale = other.m_scale, m_offset = other.m_offset;
    touch();
  }
  return *this;
}

VoxelBuffer::VoxelBuffer(VoxelBuffer&& other) noexcept
    : m_type(other.m_type), m_count(std::exchange(other.m_count, 0)), m_bytes(std::move(other.m_bytes)),
      m_scale(other.m_scale), m_offset(other.m_offset), m_id(std::exchange(other.m_id, next_id())) {}

VoxelBuffer& VoxelBuffer::operator=(VoxelBuffer&& other) noexcept {
  if (this != &other) {
    m_type = other.m_type, m_count = std::exchange(other.m_count, 0), m_bytes = std::move(other.m_bytes);
    m_scale = other.m_scale, m_offset = other.m_offset;
    m_id = std::exchange(other.m_id, next_id());
  }
  return *this;
}

VoxelType VoxelBuffer::storage_type(VoxelType file_type) {
  return visit_stored_type(file_type, [](auto tag) { return voxel_type_of<typename decltype(tag)::type>(); });
}

VoxelBuffer::VoxelBuffer(VoxelType file_type, std::size_t count)
    : m_type(storage_type(file_type)), m_count(count), m_bytes(count * voxel_size(m_type) + k_padding) {}

VoxelBuffer::VoxelBuffer(const std::vector<float>& values) : VoxelBuffer(VoxelType::float32, values.size()) {
  if (!values.empty()) std::memcpy(m_bytes.data(), values.data(), values.size() * sizeof(float));
}

} // namespace focal

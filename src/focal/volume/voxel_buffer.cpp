#include <focal/volume/voxel_buffer.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace focal {

namespace detail {

std::byte* ZeroedBytes::allocate(std::size_t n) {
  // calloc takes large blocks fresh from mmap, zero already: no pass over them here
  void* p = std::calloc(n > 0 ? n : 1, 1);
  if (!p) throw std::bad_alloc();
  return static_cast<std::byte*>(p);
}

void ZeroedBytes::deallocate(std::byte* p, std::size_t) noexcept { std::free(p); }

} // namespace detail

std::uint64_t VoxelBuffer::next_id() {
  static std::atomic<std::uint64_t> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

VoxelBuffer::Bytes VoxelBuffer::owned_copy(const VoxelBuffer& other) {
  if (!other.m_view) return other.m_bytes;
  Bytes bytes(other.byte_size() + k_padding);
  if (other.m_count > 0) std::memcpy(bytes.data(), other.m_view, other.byte_size());
  return bytes;
}

VoxelBuffer::VoxelBuffer(const VoxelBuffer& other)
    : m_type(other.m_type), m_count(other.m_count), m_bytes(owned_copy(other)), m_scale(other.m_scale),
      m_offset(other.m_offset) {}

VoxelBuffer& VoxelBuffer::operator=(const VoxelBuffer& other) {
  if (this != &other) {
    m_type = other.m_type, m_count = other.m_count, m_bytes = owned_copy(other);
    m_view = nullptr, m_owner.reset();
    m_scale = other.m_scale, m_offset = other.m_offset;
    touch();
  }
  return *this;
}

VoxelBuffer::VoxelBuffer(VoxelBuffer&& other) noexcept
    : m_type(other.m_type), m_count(std::exchange(other.m_count, 0)), m_bytes(std::move(other.m_bytes)),
      m_view(std::exchange(other.m_view, nullptr)), m_owner(std::move(other.m_owner)), m_scale(other.m_scale),
      m_offset(other.m_offset), m_id(std::exchange(other.m_id, next_id())) {}

VoxelBuffer& VoxelBuffer::operator=(VoxelBuffer&& other) noexcept {
  if (this != &other) {
    m_type = other.m_type, m_count = std::exchange(other.m_count, 0), m_bytes = std::move(other.m_bytes);
    m_view = std::exchange(other.m_view, nullptr), m_owner = std::move(other.m_owner);
    m_scale = other.m_scale, m_offset = other.m_offset;
    m_id = std::exchange(other.m_id, next_id());
  }
  return *this;
}

VoxelBuffer VoxelBuffer::view(VoxelType type, std::size_t count, const std::byte* data,
                              std::shared_ptr<const void> owner) {
  FOCAL_CHECK(storage_type(type) == type);
  FOCAL_CHECK(data != nullptr);
  VoxelBuffer out;
  out.m_type = type, out.m_count = count, out.m_view = data, out.m_owner = std::move(owner);
  return out;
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

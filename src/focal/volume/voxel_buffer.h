#pragma once
// The voxels of one frame as the file stores them (docs/design.md §1: values are data units): a
// uint8 CT stays 1 byte per voxel in memory, and value(i) = stored·scale + offset maps to
// data units (the file's rescale slope and intercept). Types wider than 16 bits and
// float64 are stored as float32 data units (scale 1, offset 0).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include <focal/core/check.h>
#include <focal/volume/voxel_type.h>

namespace focal {

namespace detail {
/// Zeroed bytes for VoxelBuffer without a pass that writes them: calloc, whose large blocks
/// are fresh pages the kernel zeroes as they are first touched (so a reader's write is the
/// only pass over a large volume). Elements are default-initialised: std::vector adds no
/// zeroing of its own.
struct ZeroedBytes {
  using value_type = std::byte;
  template <class U> struct rebind {
    using other = ZeroedBytes; // only ever bytes
  };
  std::byte* allocate(std::size_t n);
  void deallocate(std::byte* p, std::size_t n) noexcept;
  template <class U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
  template <class U, class... A> void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
  bool operator==(const ZeroedBytes&) const = default;
};
} // namespace detail

class VoxelBuffer {
public:
  /// Bytes allocated past the last voxel, so SIMD kernels may load 32 bytes at any voxel.
  static constexpr std::size_t k_padding = 32;

  VoxelBuffer() = default;
  /// float32 data units.
  explicit VoxelBuffer(const std::vector<float>& values);
  /// `count` zero voxels of the type that holds a file's `file_type` (storage_type()).
  VoxelBuffer(VoxelType file_type, std::size_t count);
  /// A copy is new contents as far as caches go: it gets its own id().
  VoxelBuffer(const VoxelBuffer& other);
  VoxelBuffer& operator=(const VoxelBuffer& other);
  /// Moving carries the id along; the moved-from buffer gets a new one.
  VoxelBuffer(VoxelBuffer&& other) noexcept;
  VoxelBuffer& operator=(VoxelBuffer&& other) noexcept;
  ~VoxelBuffer() = default;

  /// A read-only view of `count` voxels of `type` (a type kept as stored: storage_type(type)
  /// == type) at `data`, without a copy; `owner` keeps the memory alive. The caller promises
  /// that the k_padding bytes past the last voxel can be read (the SIMD kernels' loads reach
  /// them; their values are never used) and calls mark_changed() after writing the memory.
  /// Copying a view makes an owned buffer.
  static VoxelBuffer view(VoxelType type, std::size_t count, const std::byte* data, std::shared_ptr<const void> owner);
  /// Whether the voxels are a view of memory the buffer does not own.
  bool is_view() const { return m_view != nullptr; }
  /// The voxels were changed through memory the buffer does not control (a view's owner):
  /// gives a new id(), so caches of derived data rebuild.
  void mark_changed() { touch(); }

  /// The type voxels of `file_type` are kept in: itself for 8- and 16-bit integers and
  /// float32, float32 for the rest.
  static VoxelType storage_type(VoxelType file_type);

  VoxelType type() const { return m_type; }
  std::size_t size() const { return m_count; }
  bool empty() const { return m_count == 0; }
  std::size_t byte_size() const { return m_count * voxel_size(m_type); }
  /// Identifies the contents: unique within the process, and replaced on construction, copy
  /// and every mutable access (bytes(), data<T>(), set_mapping()), so that a cache of data
  /// derived from the voxels (min/max grid, gradients, GPU textures) that keys on it never
  /// serves another frame's data, even one whose buffer reuses the same address.
  std::uint64_t id() const { return m_id; }
  /// Writable voxels; not for a view.
  std::byte* bytes() {
    FOCAL_CHECK(m_view == nullptr);
    touch();
    return m_bytes.data();
  }
  const std::byte* bytes() const { return storage(); }

  /// Data units per stored unit and at stored 0.
  float scale() const { return m_scale; }
  float offset() const { return m_offset; }
  void set_mapping(float scale, float offset) {
    touch();
    m_scale = scale, m_offset = offset;
  }

  /// The typed voxels; T must be type()'s C++ type.
  template <class T> T* data() {
    FOCAL_CHECK(sizeof(T) == voxel_size(m_type));
    FOCAL_CHECK(m_view == nullptr);
    touch();
    return reinterpret_cast<T*>(m_bytes.data());
  }
  template <class T> const T* data() const {
    FOCAL_CHECK(sizeof(T) == voxel_size(m_type));
    return reinterpret_cast<const T*>(storage());
  }

  /// Calls f(const T* voxels) with the stored type (one dispatch for a whole loop).
  template <class F> decltype(auto) visit(F&& f) const {
    return visit_stored_type(
        m_type, [&](auto tag) { return f(reinterpret_cast<const typename decltype(tag)::type*>(storage())); });
  }

  /// Voxel i in data units.
  float value(std::size_t i) const {
    return visit([&](const auto* p) { return static_cast<float>(p[i]) * m_scale + m_offset; });
  }

  /// Calls f(float value) for every voxel in order, in data units.
  template <class F> void for_each_value(F&& f) const {
    visit([&](const auto* v) {
      for (std::size_t i = 0; i < m_count; ++i) f(static_cast<float>(v[i]) * m_scale + m_offset);
    });
  }

private:
  static std::uint64_t next_id();
  void touch() { m_id = next_id(); }
  const std::byte* storage() const { return m_view ? m_view : m_bytes.data(); }
  /// The voxels and padding of `other`, owned.
  using Bytes = std::vector<std::byte, detail::ZeroedBytes>;
  static Bytes owned_copy(const VoxelBuffer& other);

  VoxelType m_type = VoxelType::float32;
  std::size_t m_count = 0;
  Bytes m_bytes;                       ///< byte_size() + k_padding; empty for a view
  const std::byte* m_view = nullptr;   ///< a view's voxels
  std::shared_ptr<const void> m_owner; ///< keeps a view's memory alive
  float m_scale = 1.0f, m_offset = 0.0f;
  std::uint64_t m_id = next_id();
};

} // namespace focal

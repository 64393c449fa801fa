#pragma once
// Size arithmetic and the memory cap for readers: every size a header claims is checked
// (overflow, zero, the cap) before a single byte is allocated.
#include <cstddef>
#include <string>

#include <glm/vec3.hpp>

#include <focal/io/volume_reader.h>

namespace focal::detail {

/// a·b, or InputError(source, location, "<what> overflows ...") when it does not fit in size_t.
std::size_t checked_mul(std::size_t a, std::size_t b, const std::string& source, const std::string& location,
                        const std::string& what);

/// a+b, or InputError when it overflows.
std::size_t checked_add(std::size_t a, std::size_t b, const std::string& source, const std::string& location,
                        const std::string& what);

/// Voxels of one frame: every dimension must be > 0 and the product must fit in size_t.
/// `location` names the header field ("sizes", "dim", "DimSize").
std::size_t checked_voxel_count(glm::ivec3 dims, const std::string& source, const std::string& location);

/// The cap in bytes: options.max_memory, or default_max_memory() when it is 0.
std::size_t memory_limit(const ReadOptions& options);

/// Throws ResourceLimitError when `bytes` (what one read allocates) exceeds the cap; the
/// message names both sizes and how to raise the cap (`--max-memory`).
void check_memory(std::size_t bytes, const ReadOptions& options, const std::string& source);

/// "34.8 MB (34816000 bytes)": human size for messages and `focal info`.
std::string format_bytes(std::size_t bytes);

} // namespace focal::detail

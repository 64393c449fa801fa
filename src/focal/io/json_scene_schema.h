#pragma once
// Limits of the scene file's lists (the keys themselves are the table in scene/scene_keys.h).
#include <cstddef>

namespace focal::detail {

/// Longest transfer-function lists a scene file or ParaView preset may hold
/// (ResourceLimitError beyond): not for memory but for the rasterisation's work, 1024 bins ×
/// points (1D) and 1024 × 256 bins × primitives (2D). Real TFs have tens.
inline constexpr std::size_t k_max_tf_points = 65536;
inline constexpr std::size_t k_max_tf_primitives = 256;

} // namespace focal::detail

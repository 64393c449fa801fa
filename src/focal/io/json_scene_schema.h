#pragma once
// Scene-file keys that exclude each other (docs/scene-format.md). One table feeds both the
// parser (rejects a scene that sets both sides) and apply_override (setting a key of one
// side drops the other, so "camera.view=left" works on a scene with an explicit eye).
#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace focal::detail {

/// Longest transfer-function lists a scene file or ParaView preset may hold
/// (ResourceLimitError beyond): not for memory but for the rasterisation's work, 1024 bins ×
/// points (1D) and 1024 × 256 bins × primitives (2D). Real TFs have tens.
inline constexpr std::size_t k_max_tf_points = 65536;
inline constexpr std::size_t k_max_tf_primitives = 256;

struct ExclusiveKeys {
  std::string_view section;
  std::array<std::string_view, 3> first;  ///< unused slots are empty
  std::array<std::string_view, 3> second; ///< unused slots are empty
};

inline constexpr std::array<ExclusiveKeys, 5> k_exclusive_scene_keys{{
    {"volume", {"demo"}, {"path", "frame"}},
    {"camera", {"view"}, {"eye", "target", "up"}},
    {"transfer_function", {"paraview_preset", "preset_name", "preset_range"}, {"points"}},
    {"dof", {"f_number"}, {"R"}},
    {"dof", {"focal_plane"}, {"focus", "tilt_x", "tilt_y"}},
}};

inline bool contains_key(const std::array<std::string_view, 3>& keys, std::string_view key) {
  return !key.empty() && std::find(keys.begin(), keys.end(), key) != keys.end();
}

} // namespace focal::detail

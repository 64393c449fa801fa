#pragma once
// Depth-of-field parameters (docs/design.md §4–5; paper eqs. 7–8).
#include <array>
#include <optional>
#include <utility>

#include <glm/vec3.hpp>

#include <focal/core/enum_labels.h>

namespace focal {

enum class DofMode { paper, calibrated };
template <> struct EnumLabels<DofMode> {
  static constexpr std::array<std::pair<DofMode, std::string_view>, 2> table{
      {{DofMode::paper, "paper"}, {DofMode::calibrated, "calibrated"}}};
};

struct DofSettings {
  bool enabled = false;
  DofMode mode = DofMode::paper;
  /// Focus point in world space; unset: the volume's centre. Its view depth is z_f.
  std::optional<glm::dvec3> focus;
  /// Rate of growth of the view-space circle of confusion: C = R·|z − z_f| (paper eq. 7).
  double rate = 0.0;
  /// Sample grid n × n for the incremental filter (paper: 2 × 2).
  int grid = 2;
};

} // namespace focal

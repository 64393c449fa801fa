#include "animation_state.h"

#include <algorithm>
#include <cstddef>

namespace focal::view {

std::optional<double> AnimationState::preview_time(double now) {
  if (!previewing || keys.empty()) return std::nullopt;
  const double t = now - preview_start;
  if (t > keys.back().time) previewing = false;
  return std::min(t, keys.back().time);
}

void AnimationState::remove(std::size_t index) {
  if (index < keys.size()) keys.erase(keys.begin() + static_cast<std::ptrdiff_t>(index));
}

} // namespace focal::view

#pragma once
// The SIMD-versus-scalar comparisons: a guard that restores the SIMD switch whatever a test does
// with it, and the tolerance for one shaded sample.
#include <cmath>

#include <glm/vec4.hpp>

#include <focal/kernels/simd.h>

namespace focal::test {

struct SimdGuard {
  bool saved = simd_enabled();
  SimdGuard() = default;
  SimdGuard(const SimdGuard&) = delete;
  SimdGuard& operator=(const SimdGuard&) = delete;
  ~SimdGuard() { set_simd_enabled(saved); }
};

/// |a − b| small against the sample's own scale (samples are premultiplied, α ≤ 1).
inline bool samples_close(glm::vec4 a, glm::vec4 b) {
  for (int c = 0; c < 4; ++c)
    if (!(std::abs(a[c] - b[c]) <= 2e-5f + 2e-4f * std::abs(b[c]))) return false;
  return true;
}

} // namespace focal::test

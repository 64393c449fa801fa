#include <focal/kernels/simd.h>

#include <atomic>
#include <cstdlib>
#include <string_view>

#include <hwy/highway.h>
#include <hwy/targets.h>

namespace focal {

namespace {

// FOCAL_SIMD: unset / "1" / "on" (the best target), "0" / "off" / "scalar", or a target
// to cap the kernels at ("avx2", "sse4": every better one is disabled), for comparisons.
bool enabled_from_environment() {
  const char* value = std::getenv("FOCAL_SIMD");
  if (value == nullptr) return true;
  const std::string_view v(value);
  if (v == "0" || v == "off" || v == "scalar" || v == "false") return false;
  if (v == "avx2") hwy::DisableTargets(HWY_AVX2 - 1); // the bits below a target are the better ones
  if (v == "sse4") hwy::DisableTargets(HWY_SSE4 - 1);
  return true;
}

std::atomic<bool>& enabled_flag() {
  static std::atomic<bool> flag{enabled_from_environment()};
  return flag;
}

} // namespace

bool simd_enabled() { return enabled_flag().load(std::memory_order_relaxed); }
void set_simd_enabled(bool enabled) { enabled_flag().store(enabled, std::memory_order_relaxed); }

std::string simd_target() {
  if (!simd_enabled()) return "scalar";
  // the best target both compiled in and supported by this CPU: what HWY_DYNAMIC_DISPATCH picks
  const std::int64_t targets = hwy::SupportedTargets() & HWY_TARGETS;
  for (std::int64_t bit = 1; bit != 0 && bit <= targets; bit <<= 1)
    if (targets & bit) return hwy::TargetName(bit);
  return "scalar";
}

} // namespace focal

#include <focal/core/simd.h>

#include <atomic>
#include <cstdlib>
#include <string_view>

#include <hwy/highway.h>
#include <hwy/targets.h>

namespace focal {

namespace {

bool enabled_from_environment() {
  const char* value = std::getenv("FOCAL_SIMD");
  if (value == nullptr) return true;
  const std::string_view v(value);
  return !(v == "0" || v == "off" || v == "scalar" || v == "false");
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

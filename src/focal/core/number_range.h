#pragma once
// An allowed interval for a number, each end open, closed or absent: the range of a scene
// key (scene/scene_keys.cpp) and of any other checked number.
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

namespace focal {

struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;

  static constexpr NumberRange any() { return {}; }
  static constexpr NumberRange at_least(double lo) { return {lo}; }
  static constexpr NumberRange above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true}; }
  static constexpr NumberRange closed(double lo, double hi) { return {lo, hi}; }
  static constexpr NumberRange open(double lo, double hi) { return {lo, hi, true, true}; }
  static constexpr NumberRange unit() { return closed(0.0, 1.0); }

  bool bounded_below() const { return std::isfinite(min); }
  bool bounded_above() const { return std::isfinite(max); }
  bool contains(double x) const { return (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max); }
  /// "in [0, 1]", ">= 0", "> 0", "<= 5"; empty for any().
  std::string describe() const {
    if (bounded_below() && bounded_above())
      return fmt::format("in {}{}, {}{}", min_open ? '(' : '[', min, max, max_open ? ')' : ']');
    if (bounded_below()) return fmt::format("{} {}", min_open ? ">" : ">=", min);
    if (bounded_above()) return fmt::format("{} {}", max_open ? "<" : "<=", max);
    return {};
  }
};

} // namespace focal

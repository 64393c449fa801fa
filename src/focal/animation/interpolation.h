#pragma once
// Interpolation of keyframed numbers over time (docs/animation.md "Interpolation").
#include <array>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <focal/core/enum_labels.h>

namespace focal {

/// How a track moves between its keys: hold the previous key, straight line, ease in and
/// out (smoothstep between each pair of keys, so the value rests at every key), or a
/// Catmull-Rom spline through every key (centripetal tangents are not used: the tangent at
/// key i is the slope between keys i−1 and i+1 over their time span).
enum class Interpolation { step, linear, smooth, catmull_rom };
template <> struct EnumLabels<Interpolation> {
  static constexpr std::array<std::pair<Interpolation, std::string_view>, 4> table{{
      {Interpolation::step, "step"},
      {Interpolation::linear, "linear"},
      {Interpolation::smooth, "smooth"},
      {Interpolation::catmull_rom, "catmull_rom"},
  }};
};

/// smoothstep 3u² − 2u³ of u clamped to [0, 1]: 0 and 1 at the ends, zero slope there, monotone.
double smooth_ease(double u);

/// The value at time `t` of one channel with keys (times[i], values[i]); `times` strictly
/// increasing, at least one key. Before the first key and after the last the end values hold.
double interpolate(std::span<const double> times, std::span<const double> values, Interpolation mode, double t);

/// The same for keys of several channels (values[i] is key i, all of one size).
std::vector<double> interpolate(std::span<const double> times, std::span<const std::vector<double>> values,
                                Interpolation mode, double t);

} // namespace focal

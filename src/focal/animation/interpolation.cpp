#include <focal/animation/interpolation.h>

#include <algorithm>

#include <focal/core/check.h>

namespace focal {

double smooth_ease(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

namespace {

// Cubic Hermite on [t0, t1] with slopes m0, m1 (per unit time).
double hermite(double t0, double t1, double v0, double v1, double m0, double m1, double t) {
  const double h = t1 - t0, u = (t - t0) / h;
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * h * m0 + (-2 * u3 + 3 * u2) * v1 + (u3 - u2) * h * m1;
}

// Catmull-Rom slope at key i for non-uniform times: the chord from i−1 to i+1; at an end, the
// one-sided chord.
double slope(std::span<const double> times, std::span<const double> values, std::size_t i) {
  const std::size_t lo = i == 0 ? 0 : i - 1, hi = std::min(i + 1, times.size() - 1);
  return (values[hi] - values[lo]) / (times[hi] - times[lo]);
}

} // namespace

double interpolate(std::span<const double> times, std::span<const double> values, Interpolation mode, double t) {
  FOCAL_CHECK(!times.empty() && times.size() == values.size());
  if (times.size() == 1 || t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  // the segment [times[i], times[i+1]) holding t
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double t0 = times[i], t1 = times[i + 1], v0 = values[i], v1 = values[i + 1];
  const double u = (t - t0) / (t1 - t0);
  switch (mode) {
  case Interpolation::step: return v0;
  case Interpolation::linear: return v0 + (v1 - v0) * u;
  case Interpolation::smooth: return v0 + (v1 - v0) * smooth_ease(u);
  case Interpolation::catmull_rom:
    return hermite(t0, t1, v0, v1, slope(times, values, i), slope(times, values, i + 1), t);
  }
  return v0;
}

std::vector<double> interpolate(std::span<const double> times, std::span<const std::vector<double>> values,
                                Interpolation mode, double t) {
  FOCAL_CHECK(!values.empty());
  std::vector<double> out(values.front().size());
  std::vector<double> channel(values.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    for (std::size_t k = 0; k < values.size(); ++k) channel[k] = values[k][c];
    out[c] = interpolate(times, channel, mode, t);
  }
  return out;
}

} // namespace focal

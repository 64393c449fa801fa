#include <focal/volume/transfer_function.h>

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace focal {

glm::vec4 TransferFunction1D::evaluate(double value) const {
  if (points.empty()) return glm::vec4(0.0f);
  if (value <= points.front().value) return points.front().rgba;
  if (value >= points.back().value) return points.back().rgba;
  auto hi =
      std::upper_bound(points.begin(), points.end(), value, [](double v, const TfPoint& p) { return v < p.value; });
  auto lo = hi - 1;
  const double span = hi->value - lo->value;
  const float t = span > 0.0 ? static_cast<float>((value - lo->value) / span) : 1.0f;
  return glm::mix(lo->rgba, hi->rgba, t);
}

float Tf2DPrimitive::weight(glm::dvec2 p) const {
  const glm::dvec2 d = p - center;
  switch (shape) {
  case Tf2DShape::box: return (std::abs(d.x) <= half_size.x && std::abs(d.y) <= half_size.y) ? 1.0f : 0.0f;
  case Tf2DShape::triangle: {
    if (p.y < 0.0 || p.y > half_size.y || half_size.y <= 0.0) return 0.0f;
    const double half_width = half_size.x * (p.y / half_size.y);
    if (half_width <= 0.0) return std::abs(d.x) < 1e-12 ? 1.0f : 0.0f;
    return static_cast<float>(std::max(0.0, 1.0 - std::abs(d.x) / half_width));
  }
  case Tf2DShape::gaussian: {
    const glm::dvec2 q = d / glm::max(half_size, glm::dvec2(1e-12));
    return static_cast<float>(std::exp(-0.5 * glm::dot(q, q)));
  }
  }
  return 0.0f;
}

glm::vec4 TransferFunction2D::evaluate(double value, double gradient_magnitude) const {
  glm::vec4 sum(0.0f);
  for (const auto& prim : primitives) {
    const float w = prim.weight({value, gradient_magnitude});
    sum += w * prim.rgba;
  }
  return glm::clamp(sum, glm::vec4(0.0f), glm::vec4(1.0f));
}

namespace {
// The rasterised 1D TF's linear interpolant passes through the TF at each control point
// strictly inside the range (docs/design.md §2): the two bins around a control point at bin
// coordinate c move by the same amount, so a slab whose value is a kink of the TF (a peak, a
// corner of a plateau) gets the TF's own value there, not the chord between the bin centres.
// An entry never goes below zero (an edge rising from α = 0 stays transparent on its left).
void make_control_points_exact(const TransferFunction& tf, TfLut& lut) {
  const double width = (lut.value_max - lut.value_min) / lut.value_bins;
  for (const TfPoint& point : tf.tf1d.points) {
    const double c = (point.value - lut.value_min) / width - 0.5; // bin-centre coordinate
    if (!(c > 0.0 && c < lut.value_bins - 1)) continue;
    const int i = static_cast<int>(c);
    const float t = static_cast<float>(c - i);
    if (t == 0.0f) continue; // on a bin centre: exact already
    glm::vec4 exact = tf.tf1d.evaluate(point.value);
    if (tf.opacity_scale != 1.0) exact.a = std::min(1.0f, exact.a * static_cast<float>(tf.opacity_scale));
    glm::vec4& lo = lut.table[i];
    glm::vec4& hi = lut.table[i + 1];
    const glm::vec4 shift = exact - (lo + t * (hi - lo));
    lo = glm::clamp(lo + shift, glm::vec4(0.0f), glm::vec4(1.0f));
    hi = glm::clamp(hi + shift, glm::vec4(0.0f), glm::vec4(1.0f));
  }
}
} // namespace

TfLut make_tf_lut(const TransferFunction& tf, double value_min, double value_max, double gradient_max, int value_bins,
                  int gradient_bins) {
  TfLut lut;
  lut.value_bins = std::max(value_bins, 2);
  lut.gradient_bins = tf.kind == TfKind::two_d ? std::max(gradient_bins, 2) : 1;
  // the first and the last bin centre lie on the ends of the data range, so the volume's
  // extreme values read the TF there, not half a bin inside it
  const double span = value_max > value_min ? value_max - value_min : 1.0;
  const double half_bin = 0.5 * span / (lut.value_bins - 1);
  lut.value_min = value_min - half_bin;
  lut.value_max = value_min + span + half_bin;
  lut.gradient_max = gradient_max > 0.0 ? gradient_max : 1.0;
  lut.table.resize(static_cast<std::size_t>(lut.value_bins) * lut.gradient_bins);
  lut.value_scale = static_cast<float>(lut.value_bins / (lut.value_max - lut.value_min));
  lut.gradient_scale = static_cast<float>(lut.gradient_bins / lut.gradient_max);
  for (int g = 0; g < lut.gradient_bins; ++g) {
    const double gm = (g + 0.5) / lut.gradient_bins * lut.gradient_max;
    for (int v = 0; v < lut.value_bins; ++v) {
      const double value = lut.value_min + (v + 0.5) / lut.value_bins * (lut.value_max - lut.value_min);
      glm::vec4 rgba = tf.kind == TfKind::two_d ? tf.tf2d.evaluate(value, gm) : tf.tf1d.evaluate(value);
      if (tf.opacity_scale != 1.0) rgba.a = std::min(1.0f, rgba.a * static_cast<float>(tf.opacity_scale));
      lut.table[static_cast<std::size_t>(g) * lut.value_bins + v] = rgba;
    }
  }
  if (tf.kind == TfKind::one_d) make_control_points_exact(tf, lut);
  for (int v = 0; v < lut.value_bins; ++v)
    if (lut.bin_visible(v)) {
      if (lut.last_visible < lut.first_visible) lut.first_visible = v;
      lut.last_visible = v;
    }
  return lut;
}

void TfLut::visible_coords(float& lo, float& hi) const {
  if (last_visible < first_visible) {
    lo = INFINITY, hi = -INFINITY; // nothing passes
    return;
  }
  // α > 0 needs bin i0 or i1 = i0 + 1 visible, i0 = floor(coord − 0.5): coord ∈ [first − 0.5, last + 1.5)
  lo = first_visible == 0 ? -INFINITY : static_cast<float>(first_visible) - 0.75f;
  hi = last_visible == value_bins - 1 ? INFINITY : static_cast<float>(last_visible) + 1.75f;
}

} // namespace focal

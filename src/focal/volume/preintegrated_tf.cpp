#include <focal/volume/preintegrated_tf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <focal/core/parallel.h>

namespace focal {

namespace {
float bin_coordinate(float coord, int bins) {
  const float x = coord - 0.5f;
  return x >= 0.0f ? std::min(x, static_cast<float>(bins - 1)) : 0.0f; // NaN → 0, as TfLut
}
} // namespace

glm::vec4 PreintegratedTf::row_mean(float xf, float xb, int row) const {
  const float lo = std::min(xf, xb), hi = std::max(xf, xb);
  const glm::vec4* p = &prefix[static_cast<std::size_t>(row) * value_bins];
  const glm::vec4* b = &node[static_cast<std::size_t>(row) * value_bins];
  const int last = value_bins - 2;
  const int il = std::min(static_cast<int>(lo), last), ih = std::min(static_cast<int>(hi), last);
  const float tl = lo - static_cast<float>(il), th = hi - static_cast<float>(ih);
  const auto at = [&](int i, float t) { return b[i] + t * (b[i + 1] - b[i]); };
  // within one bin the integrand is linear: its mean is its value halfway (no division)
  if (ih == il) return at(il, 0.5f * (tl + th));
  // the rest of the first bin, the whole bins between (prefix sums), the start of the last bin:
  // each term positive, so nothing cancels however short the run
  const glm::vec4 integral = (1.0f - tl) * at(il, 0.5f * (1.0f + tl)) + (p[ih] - p[il + 1]) + th * at(ih, 0.5f * th);
  return integral / (hi - lo);
}

glm::vec4 PreintegratedTf::classify(float coord_front, float coord_back, float gradient_coord) const {
  const float xf = bin_coordinate(coord_front, value_bins), xb = bin_coordinate(coord_back, value_bins);
  glm::vec4 mean;
  if (gradient_bins <= 1) {
    mean = row_mean(xf, xb, 0);
  } else {
    const float g = bin_coordinate(gradient_coord, gradient_bins);
    const int g0 = std::min(static_cast<int>(g), gradient_bins - 1), g1 = std::min(g0 + 1, gradient_bins - 1);
    const glm::vec4 a = row_mean(xf, xb, g0), c = row_mean(xf, xb, g1);
    mean = a + (g - static_cast<float>(g0)) * (c - a);
  }
  if (!(mean.x > 0.0f)) return glm::vec4(0.0f);
  return {glm::vec3(mean.y, mean.z, mean.w) / mean.x, 1.0f - std::exp(-mean.x)};
}

namespace {
// The nodes and prefix sums of one gradient row, starting at node `row`: τ = −ln(1 − α_tf),
// the prefix by the trapezoid rule, in double.
void build_row(const TfLut& lut, std::size_t row, PreintegratedTf& p) {
  glm::dvec4 sum(0.0), previous(0.0);
  for (int v = 0; v < lut.value_bins; ++v) {
    const glm::vec4 e = lut.table[row + v];
    const double a = std::clamp(static_cast<double>(e.a), 0.0, 1.0);
    const double tau = a >= 1.0 ? k_opaque_extinction : std::min(-std::log1p(-a), double{k_opaque_extinction});
    const glm::dvec4 here(tau, tau * e.r, tau * e.g, tau * e.b);
    if (v > 0) sum += 0.5 * (previous + here);
    previous = here;
    p.node[row + v] = glm::vec4(here);
    p.prefix[row + v] = glm::vec4(sum);
  }
}
} // namespace

PreintegratedTf make_preintegrated_tf(const TfLut& lut) {
  PreintegratedTf p;
  p.value_bins = lut.value_bins, p.gradient_bins = lut.gradient_bins;
  p.node.resize(lut.table.size());
  p.prefix.resize(lut.table.size());
  // rows are independent (a 2D TF has 256 of 1024 nodes each: ~10 ms on one core)
  parallel_for(lut.gradient_bins, 8, [&](std::int64_t g0, std::int64_t g1) {
    for (std::int64_t g = g0; g < g1; ++g) build_row(lut, static_cast<std::size_t>(g) * lut.value_bins, p);
  });
  return p;
}

} // namespace focal

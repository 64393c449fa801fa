#include "volume_histogram.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>

#include <focal/volume/gradient_field.h>
#include <focal/volume/histogram.h>

namespace focal::view {

namespace {

void log_normalise(std::vector<float>& counts) {
  const float peak = *std::max_element(counts.begin(), counts.end());
  const float scale = peak > 0.0f ? 1.0f / std::log1p(peak) : 0.0f;
  for (float& c : counts) c = std::log1p(c) * scale;
}

} // namespace

VolumeHistogram compute_histogram(const Volume& volume) {
  VolumeHistogram h;
  h.value_min = volume.range.min;
  h.value_max = volume.range.max > volume.range.min ? volume.range.max : volume.range.min + 1.0;
  h.counts.assign(static_cast<std::size_t>(h.value_bins), 0.0f);
  h.counts_2d.assign(static_cast<std::size_t>(h.value_bins_2d) * h.gradient_bins, 0.0f);
  const glm::ivec3 d = volume.dims();
  if (volume.voxels.empty() || d.x < 1 || d.y < 1 || d.z < 1) return h;

  // a stride per axis that keeps the visited voxels near 2M
  const double total = static_cast<double>(volume.geometry.voxel_count());
  const int stride = std::max(1, static_cast<int>(std::ceil(std::cbrt(total / 2.0e6))));
  const glm::vec3 inv_2h(0.5 / volume.geometry.spacing);
  const ValueRange range{h.value_min, h.value_max};

  struct Sample {
    float value, gradient;
  };
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(total / (stride * stride * stride)) + 16);
  for (int k = 0; k < d.z; k += stride)
    for (int j = 0; j < d.y; j += stride)
      for (int i = 0; i < d.x; i += stride) {
        const float v = volume.at(i, j, k);
        if (!std::isfinite(v)) continue;
        // the renderer's gradient (|∇v| does not depend on the orthonormal direction matrix)
        const float gm = glm::length(voxel_gradient(volume, inv_2h, i, j, k));
        samples.push_back({v, std::isfinite(gm) ? gm : 0.0f});
      }
  if (samples.empty()) return h;

  std::vector<float> gradients(samples.size());
  for (std::size_t s = 0; s < samples.size(); ++s) gradients[s] = samples[s].gradient;
  const auto nth = gradients.begin() + static_cast<std::ptrdiff_t>(0.995 * (gradients.size() - 1));
  std::nth_element(gradients.begin(), nth, gradients.end());
  h.gradient_max = *nth > 0.0f ? *nth : 1.0;

  for (const Sample& s : samples) {
    h.counts[static_cast<std::size_t>(value_bin(range, s.value, h.value_bins))] += 1.0f;
    const int bx = value_bin(range, s.value, h.value_bins_2d);
    const int by = std::clamp(static_cast<int>(s.gradient / h.gradient_max * h.gradient_bins), 0, h.gradient_bins - 1);
    h.counts_2d[static_cast<std::size_t>(by) * h.value_bins_2d + bx] += 1.0f;
  }
  log_normalise(h.counts);
  log_normalise(h.counts_2d);
  return h;
}

} // namespace focal::view

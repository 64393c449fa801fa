#include <focal/volume/histogram.h>

#include <cmath>

namespace focal {

std::vector<std::size_t> value_histogram(const Volume& volume, int bins) {
  std::vector<std::size_t> counts(static_cast<std::size_t>(bins), 0);
  volume.voxels.for_each_value([&](float v) {
    if (std::isfinite(v)) counts[static_cast<std::size_t>(value_bin(volume.range, v, bins))]++;
  });
  return counts;
}

} // namespace focal

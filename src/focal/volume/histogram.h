#pragma once
// Value histograms of a volume's finite voxels (`focal info`, the viewer's TF editors).
#include <cstddef>
#include <vector>

#include <focal/volume/volume.h>

namespace focal {

/// Bin of value v among `bins` equal bins over [range.min, range.max] (the maximum in the
/// last; a flat range all in bin 0).
inline int value_bin(const ValueRange& range, double v, int bins) {
  const double width = range.max - range.min;
  const int bin = width > 0 ? static_cast<int>((v - range.min) / width * bins) : 0;
  return bin < 0 ? 0 : bin >= bins ? bins - 1 : bin;
}

/// Counts of finite voxels per value_bin over volume.range.
std::vector<std::size_t> value_histogram(const Volume& volume, int bins);

} // namespace focal

#pragma once
// Histograms under the transfer-function editors: value counts (1D editor) and value ×
// gradient magnitude counts (2D editor), log-scaled to [0,1]. Computed on the loader thread.
#include <vector>

#include <focal/volume/volume.h>

namespace focal::view {

struct VolumeHistogram {
  double value_min = 0.0, value_max = 1.0;
  int value_bins = 256;
  std::vector<float> counts; ///< value_bins, log(1 + n) / log(1 + max n)
  /// 2D: value (fastest) × gradient magnitude, |∇v| as the renderer computes it
  /// (voxel_gradient), in data units per world unit over
  /// [0, gradient_max] where gradient_max is the 99.5th percentile of the sampled |∇v|.
  int gradient_bins = 64, value_bins_2d = 128;
  double gradient_max = 1.0;
  std::vector<float> counts_2d;
};

/// Histograms of `volume`, subsampling large grids (at most ~2M voxels visited).
VolumeHistogram compute_histogram(const Volume& volume);

} // namespace focal::view

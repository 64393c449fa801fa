#pragma once
// The taps of the paper's grid filter along one axis (docs/design.md §4): for grid radius r
// the n offsets r·g_i, each split into a whole pixel offset and the fraction a bilinear fetch
// blends with the next pixel. The CPU blur kernels (kernels/grid_blur.h) filter with
// them; back-set culling (back_set_culling.h) measures how far a blur spreads light.
#include <vector>

namespace focal {

/// The n taps along one axis for grid radius r: tap i reads (1−frac)·p[x+offset] + frac·p[x+offset+1].
struct BlurTaps {
  std::vector<int> offset;
  std::vector<float> frac;
  float inv_n = 1.0f;
  int reach_lo = 0, reach_hi = 0; ///< smallest and largest pixel offset read
};

BlurTaps make_blur_taps(double radius, int n);
/// The same into `taps`, reusing its storage (for taps that change along a row).
void set_blur_taps(BlurTaps& taps, double radius, int n);

} // namespace focal

#include <focal/kernels/blur_taps.h>

#include <algorithm>
#include <cmath>

#include <focal/frame/circle_of_confusion.h>

namespace focal {

BlurTaps make_blur_taps(double radius, int n) {
  BlurTaps taps;
  set_blur_taps(taps, radius, n);
  return taps;
}

void set_blur_taps(BlurTaps& taps, double radius, int n) {
  taps.offset.clear();
  taps.frac.clear();
  taps.inv_n = 1.0f / static_cast<float>(n);
  taps.reach_lo = 0;
  taps.reach_hi = 0;
  for (int i = 0; i < n; ++i) {
    const double o = radius * grid_factor(i, n);
    const double fl = std::floor(o);
    taps.offset.push_back(static_cast<int>(fl));
    taps.frac.push_back(static_cast<float>(o - fl));
    taps.reach_lo = std::min(taps.reach_lo, static_cast<int>(fl));
    taps.reach_hi = std::max(taps.reach_hi, static_cast<int>(fl) + 1);
  }
}

} // namespace focal

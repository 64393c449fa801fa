#include <focal/frame/tilted_filters.h>

#include <algorithm>
#include <cmath>

#include <focal/frame/circle_of_confusion.h>

namespace focal {

namespace {
double squared(double x) { return x * x; }
constexpr int k_merge_checks = 16; // steps of L over the image for the merge test

} // namespace

double TiltedFilters::coc(const TiltedSet& set, double l, double inv_depth) const {
  return rate_pixels * std::max(set.reach(l, inv_depth), 0.0);
}

double TiltedFilters::radius(const TiltedSet& set, const TiltedSlice& slice, double l) const {
  if (!slice.blur) return 0.0;
  if (mode == DofMode::paper) return std::min(coc(set, l, slice.inv_depth), radius_limit);
  const double owed = (squared(coc(set, l, slice.blur_inv_depth)) - squared(coc(set, l, slice.owed_inv_depth))) / 4.0;
  return std::min(table(owed), radius_limit);
}

double TiltedFilters::max_radius(const TiltedSet& set, const TiltedSlice& slice, PixelRect rect) const {
  if (!slice.blur || rect.empty()) return 0.0;
  double best = 0.0;
  for (const int x : {rect.x0, rect.x1 - 1})
    for (const int y : {rect.y0, rect.y1 - 1}) best = std::max(best, radius(set, slice, field.at(x, y)));
  return best;
}

double TiltedFilters::dilation(const TiltedSet& set, const TiltedSlice& slice, const SliceFootprint& footprint,
                               int width, int height) const {
  const auto largest = [&](PixelRect r) {
    double best = 0.0;
    if (r.empty()) return best;
    for (const int x : {r.x0, r.x1 - 1})
      for (const int y : {r.y0, r.y1 - 1}) best = std::max(best, coc(set, field.at(x, y), slice.inv_depth));
    return std::min(best, radius_limit);
  };
  return largest(footprint.bounds(largest(footprint.bounds(0.0, width, height)), width, height));
}

TiltedFilters tilted_filters(const SlicePlan& plan, const View& view, const FocalPlane& plane, double aperture,
                             DofMode mode, int grid, double merge_variance, double merge_fraction) {
  TiltedFilters f;
  f.field = inverse_depth_field(plane, view);
  f.rate_pixels = aperture * view.pixels_per_unit;
  f.mode = mode;
  f.grid = grid;
  const double diagonal = std::hypot(double(view.width), double(view.height));
  f.table = GridRadiusTable(grid, diagonal);
  f.radius_limit = diagonal;
  // L over the image: its extremes are at the corners
  double l_lo = INFINITY, l_hi = -INFINITY;
  for (const double x : {0.0, view.width - 1.0})
    for (const double y : {0.0, view.height - 1.0}) {
      l_lo = std::min(l_lo, f.field.at(x, y));
      l_hi = std::max(l_hi, f.field.at(x, y));
    }
  const int count = plan.slice_count();
  const auto build = [&](TiltedSet& set, int side, int begin, int end, int step) {
    set.side = side;
    // g = side·(L − 1/z) is largest at the corner with the largest side·L
    const double l_far = side > 0 ? l_hi : l_lo;
    double from = 0.0; // 1/z_j of the last run's end (or the set's first slice)
    bool first = true;
    std::size_t run_begin = 0; // index in set.slices of the run's first slice
    for (int k = begin; k != end; k += step) {
      TiltedSlice s;
      s.k = k;
      s.inv_depth = 1.0 / plan.depths[k];
      s.samples = set.takes(set.reach(l_far, s.inv_depth));
      if (first) {
        if (!s.samples) continue; // nothing reaches this set yet
        from = s.inv_depth, first = false;
      }
      if (mode == DofMode::paper) {
        s.blur_inv_depth = s.inv_depth;
        s.blur = f.coc(set, l_far, s.inv_depth) > 0.0;
      } else {
        // A run goes on while every pixel is owed less than merge_variance or, where its CoC
        // is wide, merge_fraction of the CoC's variance (L over the image in steps, the
        // corners included); its variance is applied at its slice where half of it has
        // accrued at l_far, so content composited in the run gets at most about half of it
        // too much or too little. Once no pixel takes samples any more, what is owed is
        // applied at once.
        // the variance owed at l_far between the run's start and inverse depth `inv`
        const double rho_from = squared(f.coc(set, l_far, from));
        const auto owed_to = [&](double inv) { return (rho_from - squared(f.coc(set, l_far, inv))) / 4.0; };
        const double owed = owed_to(s.inv_depth);
        bool due = false;
        for (int i = 0; i <= k_merge_checks && !due; ++i) {
          const double l = l_lo + (l_hi - l_lo) * i / k_merge_checks;
          const double rho = f.coc(set, l, s.inv_depth);
          const double owed_here = (squared(f.coc(set, l, from)) - squared(rho)) / 4.0;
          due = owed_here >= std::max(merge_variance, merge_fraction * rho * rho / 4.0);
        }
        s.blur_inv_depth = s.owed_inv_depth = from;
        if (owed > 0.0 && (due || k + step == end || !s.samples)) {
          // the run's slices are set.slices[run_begin..] and s; the blur goes to the first
          // whose owed variance since `from` reaches half of the run's
          TiltedSlice* at = &s;
          for (std::size_t i = run_begin; i < set.slices.size(); ++i)
            if (owed_to(set.slices[i].inv_depth) >= 0.5 * owed) {
              at = &set.slices[i];
              break;
            }
          at->blur = true;
          at->blur_inv_depth = from;
          at->owed_inv_depth = s.inv_depth;
          from = s.inv_depth;
          run_begin = set.slices.size() + ((s.samples || s.blur) ? 1 : 0);
        }
      }
      if (s.samples || s.blur) set.slices.push_back(s);
      if (!s.samples) break; // no pixel takes a nearer (back) or farther (front) slice either
    }
  };
  build(f.back, +1, count - 1, -1, -1);
  build(f.front, -1, 0, count, +1);
  return f;
}

} // namespace focal

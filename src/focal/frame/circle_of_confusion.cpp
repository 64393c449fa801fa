#include <focal/frame/circle_of_confusion.h>

#include <algorithm>
#include <cmath>

namespace focal {

double bilinear_tap_variance(double offset) {
  const double o = std::abs(offset);
  const double i = std::floor(o);
  const double f = o - i;
  return i * i + (2.0 * i + 1.0) * f;
}

double grid_filter_variance(double radius, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += bilinear_tap_variance(radius * grid_factor(i, n));
  return sum / n;
}

double grid_radius_for_variance(double variance, int n) {
  if (variance <= 0.0 || n < 2) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (grid_filter_variance(hi, n) < variance) hi *= 2.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (grid_filter_variance(mid, n) < variance ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

GridRadiusTable::GridRadiusTable(int n, double max_radius) : m_n(n) {
  if (n <= 2) return;
  m_radius.push_back(0.0);
  for (int i = 0; i < n; ++i) {
    const double g = std::abs(grid_factor(i, n));
    if (g == 0.0) continue;
    for (int m = 1; m / g <= max_radius; ++m) m_radius.push_back(m / g);
  }
  std::sort(m_radius.begin(), m_radius.end());
  m_radius.erase(std::unique(m_radius.begin(), m_radius.end()), m_radius.end());
  m_variance.reserve(m_radius.size());
  for (const double r : m_radius) m_variance.push_back(grid_filter_variance(r, n));
}

double GridRadiusTable::operator()(double variance) const {
  if (!(variance > 0.0) || m_n < 2) return 0.0;
  if (m_n == 2) {
    auto i = static_cast<double>(static_cast<long long>(std::sqrt(variance)));
    while ((i + 1.0) * (i + 1.0) <= variance) i += 1.0;
    while (i > 0.0 && i * i > variance) i -= 1.0;
    return 2.0 * (i + (variance - i * i) / (2.0 * i + 1.0));
  }
  const auto hi = std::upper_bound(m_variance.begin(), m_variance.end(), variance);
  if (hi == m_variance.end() || hi == m_variance.begin()) return grid_radius_for_variance(variance, m_n);
  const auto i = static_cast<std::size_t>(hi - m_variance.begin());
  const double t = (variance - m_variance[i - 1]) / (m_variance[i] - m_variance[i - 1]);
  return m_radius[i - 1] + t * (m_radius[i] - m_radius[i - 1]);
}

double upsample_variance(int level) { return 0.1875 * std::ldexp(1.0, 2 * level); }

double downsample_variance(int level) { return (std::ldexp(1.0, 2 * level) - 1.0) / 12.0; }

double level_change_variance(int level) {
  return upsample_variance(level) + downsample_variance(level) - downsample_variance(level - 1);
}

SliceFilters slice_filters(const SlicePlan& plan, const DofSettings& dof, double pixels_per_unit, double merge_variance,
                           double merge_fraction, int levels) {
  const int count = plan.slice_count();
  SliceFilters out;
  out.radius.assign(count, 0.0);
  out.dilation.assign(count, 0.0);
  out.level.assign(count, 0);
  for (int k = 0; k < count; ++k)
    out.dilation[k] = coc_pixels(plan.depths[k], plan.focus_depth, dof.rate, pixels_per_unit);
  // each set towards the focal plane: the coarsest level the CoC allows, never coarser than
  // the slice before (a set's buffer only ever gets finer)
  const auto assign_levels = [&](int begin, int end, int step) {
    int previous = dof.grid > 1 ? levels : 0;
    for (int k = begin; k != end; k += step) {
      int level = 0;
      while (level < previous && out.dilation[k] >= k_level_coc * std::ldexp(1.0, level + 1)) ++level;
      out.level[k] = previous = level;
    }
  };
  assign_levels(0, plan.first_back, +1);
  assign_levels(count - 1, plan.first_back - 1, -1);
  if (dof.mode == DofMode::paper) {
    out.radius = out.dilation;
    return out;
  }
  // calibrated: walk each set towards the focal plane. Slice k owes (ρ_{k−1}² − ρ_k²)/4;
  // a run ends at the first slice where its owed sum reaches the merge bound, or at the
  // set's last slice so nothing owed is dropped, and its sum is applied at the run's slice
  // where half of it has accrued
  const auto owed_at = [&](int k, int step) {
    const double before = out.dilation[k - step], here = out.dilation[k];
    return std::max((before * before - here * here) / 4.0, 0.0);
  };
  // a level change before slice k blurs everything composited so far by its
  // level_change_variance: paid out of what is owed (a credit while the sum is negative)
  const auto upsampled_at = [&](int k, int step) {
    double v = 0.0;
    for (int level = out.level[k - step]; level > out.level[k]; --level) v += level_change_variance(level);
    return v;
  };
  const auto walk = [&](int begin, int end, int step) {
    if (begin == end) return;
    double owed = 0.0;
    int run_begin = begin + step; // the run's first slice that owes anything
    bool credit = false;          // an upsample has paid ahead of what is owed
    for (int k = begin + step; k != end; k += step) {
      owed += owed_at(k, step);
      if (const double v = upsampled_at(k, step); v > 0.0) owed -= v, credit = true;
      if (credit && !(owed > 0.0)) {
        run_begin = k + step;
        continue;
      }
      credit = false;
      const double rho = out.dilation[k];
      const bool last = k + step == end;
      if (!(owed > 0.0) || (owed < std::max(merge_variance, merge_fraction * rho * rho / 4.0) && !last)) continue;
      int at = run_begin;
      for (double half = owed_at(at, step); half < 0.5 * owed && at != k;) half += owed_at(at += step, step);
      const double scale = std::ldexp(1.0, out.level[at]); // full-resolution pixels per level pixel
      out.radius[at] = scale * grid_radius_for_variance(owed / (scale * scale), dof.grid);
      owed = 0.0;
      run_begin = k + step;
    }
  };
  walk(0, plan.first_back, +1);             // front set: near → far
  walk(count - 1, plan.first_back - 1, -1); // back set: far → near
  return out;
}

} // namespace focal

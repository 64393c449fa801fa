#include <focal/render/circle_of_confusion.h>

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
  if (n == 2 || n < 2) return;
  constexpr int k_entries = 4096;
  const double top = std::sqrt(grid_filter_variance(max_radius, n));
  m_step = top / k_entries;
  m_radius.resize(k_entries + 1);
  for (int i = 0; i <= k_entries; ++i) m_radius[i] = grid_radius_for_variance(std::pow(i * m_step, 2), n);
}

double GridRadiusTable::operator()(double variance) const {
  if (!(variance > 0.0) || m_n < 2) return 0.0;
  if (m_n == 2) {
    auto i = static_cast<double>(static_cast<long long>(std::sqrt(variance)));
    while ((i + 1.0) * (i + 1.0) <= variance) i += 1.0;
    while (i > 0.0 && i * i > variance) i -= 1.0;
    return 2.0 * (i + (variance - i * i) / (2.0 * i + 1.0));
  }
  const double u = std::sqrt(variance) / m_step;
  const auto last = static_cast<double>(m_radius.size() - 1);
  if (!(u < last)) return grid_radius_for_variance(variance, m_n);
  const auto i = static_cast<std::size_t>(u);
  const double t = u - static_cast<double>(i);
  return m_radius[i] + t * (m_radius[i + 1] - m_radius[i]);
}

SliceFilters slice_filters(const SlicePlan& plan, const DofSettings& dof, double pixels_per_unit,
                           double merge_variance) {
  const int count = plan.slice_count();
  SliceFilters out;
  out.radius.assign(count, 0.0);
  out.dilation.assign(count, 0.0);
  for (int k = 0; k < count; ++k)
    out.dilation[k] = coc_pixels(plan.depths[k], plan.focus_depth, dof.rate, pixels_per_unit);
  if (dof.mode == DofMode::paper) {
    out.radius = out.dilation;
    return out;
  }
  // calibrated: walk each set towards the focal plane; a blur is applied at the first slice
  // where the variance owed since the last blur reaches merge_variance, and at the last
  // slice of the set so nothing owed is dropped
  const auto walk = [&](int begin, int end, int step) {
    double previous = -1.0, owed = 0.0;
    for (int k = begin; k != end; k += step) {
      const double rho = out.dilation[k];
      owed += previous < 0.0 ? 0.0 : std::max((previous * previous - rho * rho) / 4.0, 0.0);
      previous = rho;
      if (owed > 0.0 && (owed >= merge_variance || k + step == end)) {
        out.radius[k] = grid_radius_for_variance(owed, dof.grid);
        owed = 0.0;
      }
    }
  };
  walk(0, plan.first_back, +1);             // front set: near → far
  walk(count - 1, plan.first_back - 1, -1); // back set: far → near
  return out;
}

} // namespace focal

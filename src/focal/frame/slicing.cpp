#include <focal/frame/slicing.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <focal/core/error.h>

namespace focal {

SlicePlan plan_slices(const View& view, const VolumeGeometry& geometry, double focus_depth, double delta,
                      int max_slices) {
  SlicePlan plan;
  plan.focus_depth = focus_depth;
  plan.delta = delta;
  double zmin = INFINITY, zmax = -INFINITY;
  for (const auto& c : geometry.world_corners()) {
    const double z = view.depth(c);
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  }
  const double near = std::max(k_near_depth_fraction * std::max(zmax, 1e-12), 1e-9);
  zmin = std::max(zmin, near);
  if (!(zmax >= zmin) || !(delta > 0.0)) return plan;
  const double kmin = std::ceil((zmin - focus_depth) / delta);
  const double kmax = std::floor((zmax - focus_depth) / delta);
  const double count = kmax - kmin + 1.0;
  if (count > max_slices)
    throw ResourceLimitError(
        "render", "slice_distance",
        fmt::format("{:g} gives {:.0f} slices, more than the limit of {}", delta, count, max_slices));
  if (count <= 0) return plan;
  plan.depths.reserve(static_cast<std::size_t>(count));
  for (double k = kmin; k <= kmax; k += 1.0) plan.depths.push_back(focus_depth + k * delta);
  plan.first_back =
      static_cast<int>(std::lower_bound(plan.depths.begin(), plan.depths.end(), focus_depth) - plan.depths.begin());
  return plan;
}

bool SliceFootprint::contains(double px, double py, double dilation) const {
  if (empty()) return false;
  for (const auto& e : edges)
    if (e.x * px + e.y * py + e.z > dilation) return false;
  return true;
}

PixelRect SliceFootprint::bounds(double dilation, int width, int height) const {
  if (empty()) return {};
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const auto& v : vertices) {
    lo_x = std::min(lo_x, v.x), lo_y = std::min(lo_y, v.y);
    hi_x = std::max(hi_x, v.x), hi_y = std::max(hi_y, v.y);
  }
  // the dilated polygon (edges pushed out by `dilation`) lies inside the bbox grown by
  // dilation / sin(half the smallest corner angle); 4× covers corners down to ~29°, and the
  // per-pixel contains() test decides exactly.
  const double grow = 4.0 * dilation + 1.0;
  const auto clampi = [](double v, int lo, int hi) {
    return static_cast<int>(std::clamp(v, static_cast<double>(lo), static_cast<double>(hi)));
  };
  return {clampi(std::floor(lo_x - grow), 0, width), clampi(std::floor(lo_y - grow), 0, height),
          clampi(std::ceil(hi_x + grow), 0, width), clampi(std::ceil(hi_y + grow), 0, height)};
}

bool SliceFootprint::row_span(double py, double dilation, int width, int& x0, int& x1) const {
  x0 = x1 = 0;
  if (empty()) return false;
  // each edge n·p + c <= d bounds px from one side (or rejects/accepts the whole row)
  double lo = -INFINITY, hi = INFINITY;
  for (const auto& e : edges) {
    const double rhs = dilation - e.z - e.y * py;
    if (std::abs(e.x) < 1e-12) {
      if (rhs < 0.0) return false;
      continue;
    }
    const double bound = rhs / e.x;
    if (e.x > 0.0)
      hi = std::min(hi, bound);
    else
      lo = std::max(lo, bound);
  }
  if (!(lo <= hi)) return false;
  // pixel x is inside when lo <= x + 0.5 <= hi
  const double first = std::ceil(lo - 0.5), last = std::floor(hi - 0.5);
  x0 = static_cast<int>(std::clamp(first, 0.0, static_cast<double>(width)));
  x1 = static_cast<int>(std::clamp(last + 1.0, 0.0, static_cast<double>(width)));
  return x1 > x0;
}

SliceFootprint slice_footprint(const View& view, const VolumeGeometry& geometry, double depth) {
  SliceFootprint fp;
  const auto corners = geometry.world_corners();
  std::array<glm::dvec3, 8> v;
  for (int i = 0; i < 8; ++i) v[i] = view.to_view(corners[i]);
  const double plane_z = -depth;
  std::vector<glm::dvec3> points;
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (a & bit) continue;
      const int b = a | bit; // the 12 box edges
      const double da = v[a].z - plane_z, db = v[b].z - plane_z;
      if ((da < 0.0) == (db < 0.0) && da != 0.0) continue;
      if (da == db) continue;
      const double t = da / (da - db);
      if (t < 0.0 || t > 1.0) continue;
      points.push_back(v[a] + t * (v[b] - v[a]));
    }
  if (points.size() < 3) return fp;
  std::vector<glm::dvec2> px;
  for (const auto& p : points) px.push_back(view.project(p));
  glm::dvec2 c(0.0);
  for (const auto& p : px) c += p;
  c /= static_cast<double>(px.size());
  std::sort(px.begin(), px.end(), [&](const glm::dvec2& a, const glm::dvec2& b) {
    return std::atan2(a.y - c.y, a.x - c.x) < std::atan2(b.y - c.y, b.x - c.x);
  });
  // drop near-duplicate vertices (a plane through a box corner)
  std::vector<glm::dvec2> unique;
  for (const auto& p : px)
    if (unique.empty() || glm::length(p - unique.back()) > 1e-9) unique.push_back(p);
  if (unique.size() > 1 && glm::length(unique.front() - unique.back()) <= 1e-9) unique.pop_back();
  if (unique.size() < 3) return fp;
  fp.vertices = unique;
  for (std::size_t i = 0; i < unique.size(); ++i) {
    const glm::dvec2 a = unique[i], b = unique[(i + 1) % unique.size()];
    glm::dvec2 n(b.y - a.y, -(b.x - a.x));
    const double len = glm::length(n);
    if (len < 1e-12) continue;
    n /= len;
    if (glm::dot(n, c - a) > 0.0) n = -n; // outward
    fp.edges.push_back({n.x, n.y, -glm::dot(n, a)});
  }
  return fp;
}

} // namespace focal

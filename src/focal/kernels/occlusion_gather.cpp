#include <focal/kernels/occlusion_gather.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace focal {

GatherStencil gather_stencil(float radius, const std::vector<glm::vec2>& taps) {
  // in double, normalised: the weights' rounding would otherwise compound over the slices
  std::map<std::pair<int, int>, double> weights;
  const double per_tap = 1.0 / static_cast<double>(std::max<std::size_t>(taps.size(), 1));
  for (const glm::vec2& t : taps) {
    const double ox = radius * static_cast<double>(t.x), oy = radius * static_cast<double>(t.y);
    const double fx = std::floor(ox), fy = std::floor(oy);
    const double ax = ox - fx, ay = oy - fy;
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    weights[{ix, iy}] += per_tap * (1.0 - ax) * (1.0 - ay);
    weights[{ix + 1, iy}] += per_tap * ax * (1.0 - ay);
    weights[{ix, iy + 1}] += per_tap * (1.0 - ax) * ay;
    weights[{ix + 1, iy + 1}] += per_tap * ax * ay;
  }
  if (taps.empty()) weights[{0, 0}] = 1.0;
  double total = 0.0;
  for (const auto& entry : weights) total += entry.second;
  GatherStencil s;
  for (const auto& [offset, w] : weights) {
    if (w <= 0.0) continue;
    s.entries.push_back({offset.first, offset.second, static_cast<float>(w / total)});
    s.reach = std::max({s.reach, std::abs(offset.first), std::abs(offset.second)});
  }
  return s;
}

namespace {

// The stencil within one texel of the centre (a disk of radius under one texel: most slices of
// most scenes) as nine fixed weights: one pass per row whose terms the compiler keeps in vector
// registers, where the general loop reads and writes the row once per entry.
void gather_rows_3x3(const GatherStencil& stencil, const float* src, float* dst, int width, int height, int y0,
                     int y1) {
  float w[3][3] = {};
  for (const GatherStencil::Entry& e : stencil.entries) w[e.dy + 1][e.dx + 1] = e.weight;
  for (int y = y0; y < y1; ++y) {
    const float* rows[3];
    for (int j = 0; j < 3; ++j)
      rows[j] = src + static_cast<std::ptrdiff_t>(std::clamp(y + j - 1, 0, height - 1)) * width;
    float* __restrict out = dst + static_cast<std::ptrdiff_t>(y) * width;
    const auto at = [&](int x) {
      float sum = 0.0f;
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) sum += w[j][i] * rows[j][std::clamp(x + i - 1, 0, width - 1)];
      return sum;
    };
    out[0] = at(0);
    const float *a = rows[0], *b = rows[1], *c = rows[2];
    for (int x = 1; x < width - 1; ++x)
      out[x] = w[0][0] * a[x - 1] + w[0][1] * a[x] + w[0][2] * a[x + 1] + w[1][0] * b[x - 1] + w[1][1] * b[x] +
               w[1][2] * b[x + 1] + w[2][0] * c[x - 1] + w[2][1] * c[x] + w[2][2] * c[x + 1];
    if (width > 1) out[width - 1] = at(width - 1);
  }
}

} // namespace

void gather_rows(const GatherStencil& stencil, const float* src, float* dst, int width, int height, int y0, int y1) {
  const int reach = stencil.reach;
  if (reach <= 1) return gather_rows_3x3(stencil, src, dst, width, height, y0, y1);
  // columns whose every tap lies inside the row: no clamp there
  const int in0 = std::min(reach, width), in1 = std::max(in0, width - reach);
  for (int y = y0; y < y1; ++y) {
    float* out = dst + static_cast<std::ptrdiff_t>(y) * width;
    std::fill(out, out + width, 0.0f);
    for (const GatherStencil::Entry& e : stencil.entries) {
      const int sy = std::clamp(y + e.dy, 0, height - 1);
      const float* row = src + static_cast<std::ptrdiff_t>(sy) * width;
      const float w = e.weight;
      const float* shifted = row + e.dx;
      for (int x = in0; x < in1; ++x) out[x] += w * shifted[x];
      for (int x = 0; x < in0; ++x) out[x] += w * row[std::clamp(x + e.dx, 0, width - 1)];
      for (int x = in1; x < width; ++x) out[x] += w * row[std::clamp(x + e.dx, 0, width - 1)];
    }
  }
}

RayShift ray_shift(float ox, float oy) {
  const float fx = std::floor(ox), fy = std::floor(oy);
  const float ax = ox - fx, ay = oy - fy;
  return {static_cast<int>(fx), static_cast<int>(fy), (1.0f - ax) * (1.0f - ay),
          ax * (1.0f - ay),     (1.0f - ax) * ay,     ax * ay};
}

void advance_ray_rows(const std::vector<RayShift>& shifts, const float* const* src, float* const* dst,
                      const float* factor, float* o, int width, int height, int y0, int y1) {
  const auto share = 1.0f / static_cast<float>(std::max<std::size_t>(shifts.size(), 1));
  const auto row = [&](const float* plane, int y) { return plane + static_cast<std::ptrdiff_t>(y) * width; };
  for (int y = y0; y < y1; ++y) {
    float* out = o + static_cast<std::ptrdiff_t>(y) * width;
    std::fill(out, out + width, 0.0f);
    for (std::size_t i = 0; i < shifts.size(); ++i) {
      const RayShift& s = shifts[i];
      const int ya = std::clamp(y + s.dy, 0, height - 1), yb = std::clamp(y + s.dy + 1, 0, height - 1);
      const float *a = row(src[i], ya), *b = row(src[i], yb), *fa = row(factor, ya), *fb = row(factor, yb);
      float* d = dst[i] + static_cast<std::ptrdiff_t>(y) * width;
      // columns whose reads x + dx and x + dx + 1 both lie inside the row: no clamp there
      const int in0 = std::clamp(-s.dx, 0, width), in1 = std::clamp(width - 1 - s.dx, in0, width);
      const auto at = [&](int x) {
        const int xa = std::clamp(x + s.dx, 0, width - 1), xb = std::clamp(x + s.dx + 1, 0, width - 1);
        return s.w00 * a[xa] * fa[xa] + s.w10 * a[xb] * fa[xb] + s.w01 * b[xa] * fb[xa] + s.w11 * b[xb] * fb[xb];
      };
      for (int x = 0; x < in0; ++x) d[x] = at(x);
      const float *a0 = a + s.dx, *b0 = b + s.dx, *fa0 = fa + s.dx, *fb0 = fb + s.dx;
      for (int x = in0; x < in1; ++x)
        d[x] = s.w00 * a0[x] * fa0[x] + s.w10 * a0[x + 1] * fa0[x + 1] + s.w01 * b0[x] * fb0[x] +
               s.w11 * b0[x + 1] * fb0[x + 1];
      for (int x = in1; x < width; ++x) d[x] = at(x);
      for (int x = 0; x < width; ++x) out[x] += share * d[x];
    }
  }
}

} // namespace focal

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

void gather_rows(const GatherStencil& stencil, const float* src, float* dst, int width, int height, int y0, int y1) {
  const int reach = stencil.reach;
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

float bilinear_u8(const std::uint8_t* plane, int width, int height, float x, float y) {
  x = std::clamp(x, 0.0f, static_cast<float>(width - 1));
  y = std::clamp(y, 0.0f, static_cast<float>(height - 1));
  const int x0 = std::min(static_cast<int>(x), width - 1), y0 = std::min(static_cast<int>(y), height - 1);
  const int x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
  const float ax = x - static_cast<float>(x0), ay = y - static_cast<float>(y0);
  const std::uint8_t* r0 = plane + static_cast<std::ptrdiff_t>(y0) * width;
  const std::uint8_t* r1 = plane + static_cast<std::ptrdiff_t>(y1) * width;
  const float top = static_cast<float>(r0[x0]) + ax * (static_cast<float>(r0[x1]) - static_cast<float>(r0[x0]));
  const float bottom = static_cast<float>(r1[x0]) + ax * (static_cast<float>(r1[x1]) - static_cast<float>(r1[x0]));
  return (top + ay * (bottom - top)) * (1.0f / 255.0f);
}

} // namespace focal

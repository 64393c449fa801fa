#include <focal/kernels/upsample.h>

#include <algorithm>

#include <focal/core/check.h>
#include <focal/core/parallel.h>

namespace focal::cpu {

PixelRect upsample_2x(const Image& coarse, PixelRect content, Image& fine, int workers) {
  FOCAL_CHECK(coarse.width == (fine.width + 1) / 2 && coarse.height == (fine.height + 1) / 2);
  content = intersect(content, {0, 0, coarse.width, coarse.height});
  if (content.empty()) return {};
  // fine pixel 2i reads coarse i and i − 1, 2i + 1 reads i and i + 1: a coarse pixel reaches
  // the fine pixels [2i − 1, 2i + 3)
  const PixelRect out = intersect({2 * content.x0 - 1, 2 * content.y0 - 1, 2 * content.x1 + 1, 2 * content.y1 + 1},
                                  {0, 0, fine.width, fine.height});
  const auto neighbour = [](int x, int limit) { // the coarse pixel and its neighbour towards fine pixel x
    const int i = x / 2;
    return std::pair{i, std::clamp(x % 2 == 0 ? i - 1 : i + 1, 0, limit - 1)};
  };
  parallel_for_each(
      out.y1 - out.y0,
      [&](std::int64_t r) {
        const int y = out.y0 + static_cast<int>(r);
        const auto [j, jn] = neighbour(y, coarse.height);
        const glm::vec4* near_row = &coarse.pixels[static_cast<std::size_t>(j) * coarse.width];
        const glm::vec4* far_row = &coarse.pixels[static_cast<std::size_t>(jn) * coarse.width];
        glm::vec4* dst = &fine.pixels[static_cast<std::size_t>(y) * fine.width];
        for (int x = out.x0; x < out.x1; ++x) {
          const auto [i, in] = neighbour(x, coarse.width);
          dst[x] = 0.5625f * near_row[i] + 0.1875f * (near_row[in] + far_row[i]) + 0.0625f * far_row[in];
        }
      },
      workers);
  return out;
}

} // namespace focal::cpu

#include <focal/backends/gl/blur_regions.h>

#include <algorithm>
#include <utility>

namespace focal::gl {

std::vector<PixelRect> grown_rows_union(const std::vector<PixelRect>& rects, int reach, int height) {
  std::vector<PixelRect> grown;
  std::vector<int> ys;
  for (const PixelRect& r : rects) {
    const PixelRect g{r.x0, std::max(r.y0 - reach, 0), r.x1, std::min(r.y1 + reach, height)};
    if (g.empty()) continue;
    grown.push_back(g);
    ys.push_back(g.y0);
    ys.push_back(g.y1);
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  // between two consecutive boundaries the set of grown rectangles crossing a row is fixed:
  // one band, its x spans merged
  std::vector<PixelRect> out;
  std::vector<std::pair<int, int>> spans;
  for (std::size_t b = 0; b + 1 < ys.size(); ++b) {
    const int y0 = ys[b], y1 = ys[b + 1];
    spans.clear();
    for (const PixelRect& g : grown)
      if (g.y0 <= y0 && g.y1 >= y1) spans.emplace_back(g.x0, g.x1);
    std::sort(spans.begin(), spans.end());
    for (std::size_t i = 0; i < spans.size();) {
      int x0 = spans[i].first, x1 = spans[i].second;
      for (++i; i < spans.size() && spans[i].first <= x1; ++i) x1 = std::max(x1, spans[i].second);
      out.push_back({x0, y0, x1, y1});
    }
  }
  return out;
}

} // namespace focal::gl

#include <focal/backends/gl/content_rows.h>

#include <algorithm>
#include <climits>

namespace focal::gl {

void ContentRows::grow(int reach) {
  if (reach <= 0) return;
  const int height = static_cast<int>(m_x0.size());
  m_scratch0.assign(m_x0.size(), INT_MAX);
  m_scratch1.assign(m_x1.size(), INT_MIN);
  for (int y = 0; y < height; ++y) {
    if (m_x0[y] >= m_x1[y]) continue;
    // row y's content reaches rows y - reach .. y + reach
    for (int t = std::max(y - reach, 0); t <= std::min(y + reach, height - 1); ++t) {
      m_scratch0[t] = std::min(m_scratch0[t], m_x0[y] - reach);
      m_scratch1[t] = std::max(m_scratch1[t], m_x1[y] + reach);
    }
  }
  for (int y = 0; y < height; ++y) {
    if (m_scratch0[y] < m_scratch1[y])
      m_x0[y] = m_scratch0[y], m_x1[y] = m_scratch1[y];
    else
      m_x0[y] = m_x1[y] = 0;
  }
}

void ContentRows::upsample(int fine_height) {
  const int height = static_cast<int>(m_x0.size());
  m_scratch0.assign(static_cast<std::size_t>(fine_height), INT_MAX);
  m_scratch1.assign(static_cast<std::size_t>(fine_height), INT_MIN);
  for (int y = 0; y < height; ++y) {
    if (m_x0[y] >= m_x1[y]) continue;
    for (int t = std::max(2 * y - 1, 0); t <= std::min(2 * y + 2, fine_height - 1); ++t) {
      m_scratch0[t] = std::min(m_scratch0[t], 2 * m_x0[y] - 1);
      m_scratch1[t] = std::max(m_scratch1[t], 2 * m_x1[y] + 1);
    }
  }
  m_x0.assign(static_cast<std::size_t>(fine_height), 0);
  m_x1.assign(static_cast<std::size_t>(fine_height), 0);
  for (int y = 0; y < fine_height; ++y)
    if (m_scratch0[y] < m_scratch1[y]) m_x0[y] = m_scratch0[y], m_x1[y] = m_scratch1[y];
}

void ContentRows::add(PixelRect r) {
  if (r.empty()) return;
  const int height = static_cast<int>(m_x0.size());
  for (int y = std::max(r.y0, 0); y < std::min(r.y1, height); ++y) {
    if (m_x0[y] >= m_x1[y]) {
      m_x0[y] = r.x0, m_x1[y] = r.x1;
    } else {
      m_x0[y] = std::min(m_x0[y], r.x0), m_x1[y] = std::max(m_x1[y], r.x1);
    }
  }
}

bool ContentRows::meets(PixelRect r) const {
  const int height = static_cast<int>(m_x0.size());
  for (int y = std::max(r.y0, 0); y < std::min(r.y1, height); ++y)
    if (m_x0[y] < m_x1[y] && m_x0[y] < r.x1 && r.x0 < m_x1[y]) return true;
  return false;
}

} // namespace focal::gl

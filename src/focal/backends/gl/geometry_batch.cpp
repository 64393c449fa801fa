#include <focal/backends/gl/geometry_batch.h>

#include <algorithm>

#include <focal/backends/gl/gl_check.h>

namespace focal::gl {

std::vector<glm::dvec2> clip_rect(PixelRect r, const std::vector<glm::dvec3>& edges, double offset) {
  std::vector<glm::dvec2> poly{{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}, next;
  if (r.empty()) return {};
  for (const glm::dvec3& e : edges) {
    const auto f = [&](glm::dvec2 p) { return e.x * p.x + e.y * p.y + e.z - offset; };
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
      const double fa = f(a), fb = f(b);
      if (fa <= 0.0) next.push_back(a);
      if ((fa <= 0.0) != (fb <= 0.0)) next.push_back(a + (b - a) * (fa / (fa - fb)));
    }
    poly.swap(next);
    if (poly.size() < 3) return {};
  }
  return poly;
}

VertexRange GeometryBatch::add(const PixelRect* rects, std::size_t n) {
  const auto first = static_cast<int>(m_vertices.size());
  for (std::size_t i = 0; i < n; ++i) {
    const PixelRect& r = rects[i];
    const glm::vec2 a(r.x0, r.y0), b(r.x1, r.y0), c(r.x0, r.y1), d(r.x1, r.y1);
    for (const glm::vec2 v : {a, b, c, c, b, d}) m_vertices.push_back(v);
  }
  return {first, static_cast<int>(m_vertices.size()) - first};
}

VertexRange GeometryBatch::add_polygon(const std::vector<glm::dvec2>& polygon) {
  const auto first = static_cast<int>(m_vertices.size());
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    for (const glm::dvec2 v : {polygon[0], polygon[i], polygon[i + 1]}) m_vertices.emplace_back(v);
  return {first, static_cast<int>(m_vertices.size()) - first};
}

void GeometryBatch::upload() {
  if (!m_vertex_array) {
    m_vertex_array = VertexArray::create();
    m_buffer = Buffer::create();
    glBindVertexArray(m_vertex_array.id());
    glBindBuffer(GL_ARRAY_BUFFER, m_buffer.id());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
    glBindVertexArray(0);
  }
  const std::size_t bytes = m_vertices.size() * sizeof(glm::vec2);
  glBindBuffer(GL_ARRAY_BUFFER, m_buffer.id());
  if (bytes > m_capacity) {
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_DRAW);
    m_capacity = bytes;
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), m_vertices.data());
  check_gl_allocation("slice geometry");
}

} // namespace focal::gl

#pragma once
// The frame's 2D geometry in one vertex buffer: pixel rectangles (a slice's occupied tiles,
// two triangles each) and convex polygons (a slice's dilated footprint, a fan), corners in
// pixels. A slice is then one draw call over a range of the buffer, and a frame uploads its
// geometry once. Rectangles with shared edges cover each pixel once (their edges lie on pixel
// boundaries, centres at +0.5).
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <focal/backends/gl/gl_objects.h>
#include <focal/frame/pixel_rect.h>

namespace focal::gl {

/// The convex polygon `rect` ∩ {p : n·p + c ≤ offset} over `edges` (n.x, n.y, c), corners in
/// pixels (Sutherland–Hodgman); empty when nothing is left.
std::vector<glm::dvec2> clip_rect(PixelRect rect, const std::vector<glm::dvec3>& edges, double offset);

/// A range of vertices (whole triangles) in a GeometryBatch.
struct VertexRange {
  int first = 0, count = 0;
  [[nodiscard]] bool empty() const { return count == 0; }
};

class GeometryBatch {
public:
  void clear() { m_vertices.clear(); }
  /// Appends rectangles; returns their vertices.
  VertexRange add(const PixelRect* rects, std::size_t n);
  /// Appends a convex polygon (as a triangle fan); returns its vertices.
  VertexRange add_polygon(const std::vector<glm::dvec2>& polygon);
  /// Uploads everything added since clear(); attribute 0 = the corner in pixels.
  void upload();
  /// Binds the batch's vertex array.
  void bind() const { glBindVertexArray(m_vertex_array.id()); }
  /// Draws a range (the batch must be bound).
  static void draw(VertexRange range) {
    if (!range.empty()) glDrawArrays(GL_TRIANGLES, range.first, range.count);
  }

private:
  VertexArray m_vertex_array;
  Buffer m_buffer;
  std::vector<glm::vec2> m_vertices;
  std::size_t m_capacity = 0; ///< bytes
};

} // namespace focal::gl

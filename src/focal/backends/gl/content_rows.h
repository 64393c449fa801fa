#pragma once
// Where a DOF buffer may be non-zero, row by row (gl_renderer.cpp plan_set): a blurring
// slice need not draw its blur-only tiles where the buffer it reads is still zero. One
// bounding rectangle of the content overestimates it at the corners of an oblique view's
// hexagonal footprints; one span per image row follows their outline.
#include <vector>

#include <focal/frame/pixel_rect.h>

namespace focal::gl {

class ContentRows {
public:
  /// `height` rows, all zero.
  explicit ContentRows(int height) : m_x0(static_cast<std::size_t>(height), 0), m_x1(m_x0.size(), 0) {}

  /// After a blur that reads at most `reach` pixels away along each axis: every row's span
  /// becomes the union of the spans `reach` rows around it, widened by `reach`.
  void grow(int reach);
  /// After the buffer is upsampled into the next finer level (kernels/upsample.h), of
  /// `fine_height` rows: coarse pixel (x, y) reaches the fine pixels 2x − 1 … 2x + 2 of the
  /// rows 2y − 1 … 2y + 2.
  void upsample(int fine_height);
  /// The pixels of `r` may now be non-zero.
  void add(PixelRect r);
  /// Whether `r` meets a row span (some pixel of it may be non-zero).
  [[nodiscard]] bool meets(PixelRect r) const;

private:
  std::vector<int> m_x0, m_x1; ///< per row: [x0, x1), empty when x0 >= x1
  std::vector<int> m_scratch0, m_scratch1;
};

} // namespace focal::gl

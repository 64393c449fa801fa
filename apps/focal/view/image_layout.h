#pragma once
// Where the rendered image sits in the window: the render area (the window minus the panel
// column), the image fitted into it with its aspect kept, and the window size the viewer asks
// for once its first scene has loaded. ImGui coordinates (screen units).
#include <optional>

#include <glm/vec2.hpp>

namespace focal::view {

/// Where the rendered image sits in the window (ImGui coordinates).
struct ImageRect {
  glm::dvec2 origin{0.0}, size{1.0};
  /// Window point → continuous pixel of an image `w`×`h`.
  glm::dvec2 to_image(glm::dvec2 window, int w, int h) const { return (window - origin) / size * glm::dvec2(w, h); }
  /// Continuous pixel of the image → window point, for `fraction` = pixel / image size.
  glm::dvec2 to_window(glm::dvec2 fraction) const { return origin + fraction * size; }
};

struct ImageLayout {
  ImageRect rect;
  glm::dvec2 area_origin{0.0}, area_size{1.0}; ///< the render area (window minus panel)
  std::optional<glm::ivec2> window_request;    ///< asked once, taken by the UI loop
  bool window_sized = false;                   ///< the first scene has set the window size
  bool follow_window = false;                  ///< the image size follows the render area

  /// The render area of a `display`-sized window with a panel `panel_width` wide on the right.
  void set_area(glm::dvec2 display, double panel_width);
  /// The image size that fills the render area, framebuffer pixels (at least 16×16).
  glm::ivec2 area_pixels(glm::dvec2 framebuffer_scale) const;
  /// Fits an image `w`×`h` into the render area, centred.
  void fit(int w, int h);
  /// `window` lies inside the render area.
  bool in_area(glm::dvec2 window) const;
};

} // namespace focal::view

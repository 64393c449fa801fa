#pragma once
// Pinhole camera and its view transform (docs/design.md §1).
#include <array>
#include <utility>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <focal/core/enum_labels.h>

namespace focal {

/// Largest |shift_x|, |shift_y| (Camera): a window a whole image width off the axis.
inline constexpr double k_max_shift = 1.0;

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 1.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y = 30.0; ///< vertical field of view, degrees
  /// Lens shift (an off-centre frustum): the image window moves right / up by these
  /// fractions of the image width / height, the optical axis stays (docs/design.md §1).
  double shift_x = 0.0, shift_y = 0.0;
};

/// The camera turned into a right-handed view frame for a W×H image: camera at the origin
/// looking down −z, view depth z > 0 along the optical axis.
struct View {
  glm::dvec3 eye{0.0};
  glm::dmat3 world_to_view_rot{1.0}; ///< rows: right, up, back (= −forward)
  int width = 1, height = 1;
  double tan_half_fov = 1.0;
  double aspect = 1.0;
  double shift_x = 0.0, shift_y = 0.0; ///< Camera::shift_x, shift_y
  double pixels_per_unit = 1.0;        ///< s = (H/2) / tan(fov_y/2): pixels = length · s / z

  static View make(const Camera& camera, int width, int height);

  /// The same frustum at half the resolution, ⌈W/2⌉ × ⌈H/2⌉ pixels: pixel (i, j) is the 2 × 2
  /// block of pixels (2i … 2i+1, 2j … 2j+1), so continuous coordinates halve (an odd W's
  /// last pixel reaches half a pixel past the image). A DOF set's coarser buffers (§4).
  View halved() const;

  glm::dvec3 to_view(glm::dvec3 world) const { return world_to_view_rot * (world - eye); }
  glm::dvec3 to_world(glm::dvec3 view) const;
  /// View depth of a world point (distance along the optical axis).
  double depth(glm::dvec3 world) const { return -to_view(world).z; }
  /// The ray direction of pixel (x,y) in view space, with z = −1 (docs/design.md §1).
  glm::dvec3 pixel_dir(double x, double y) const;
  /// Projects a view-space point to continuous pixel coordinates (centres at +0.5).
  glm::dvec2 project(glm::dvec3 view_point) const;
  /// The optical centre (where the optical axis meets the image) in continuous pixel
  /// coordinates: the image centre unless the lens is shifted.
  glm::dvec2 optical_centre() const;
};

/// Named standard views for an automatic fit of a volume (patient axes: +x left→right is
/// "right", +y posterior→anterior is "anterior", +z inferior→superior is "superior",
/// in world space).
enum class NamedView { anterior, posterior, left, right, superior, inferior };
template <> struct EnumLabels<NamedView> {
  static constexpr std::array<std::pair<NamedView, std::string_view>, 6> table{{
      {NamedView::anterior, "anterior"},
      {NamedView::posterior, "posterior"},
      {NamedView::left, "left"},
      {NamedView::right, "right"},
      {NamedView::superior, "superior"},
      {NamedView::inferior, "inferior"},
  }};
};

/// A camera that looks at the box from the named side, far enough that the whole box fits
/// the image with a small margin.
Camera fit_camera(const std::array<glm::dvec3, 8>& world_corners, NamedView view, double fov_y, double aspect);

} // namespace focal

#pragma once
// The plane of sharp focus (docs/design.md §4.6): fronto-parallel through the focus point, or
// tilted (Scheimpflug) by angles about the image axes or through three world points.
#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include <focal/camera/camera.h>
#include <focal/scene/dof_settings.h>

namespace focal {

/// In view space: the plane's depth at view-space (X, Y) is depth0 + Y·tan_x + X·tan_y.
struct FocalPlane {
  double depth0 = 1.0; ///< depth where the plane meets the optical axis
  double tan_x = 0.0;  ///< depth per unit of view-space Y (tilt about the image's horizontal axis)
  double tan_y = 0.0;  ///< depth per unit of view-space X (tilt about its vertical axis)

  bool tilted() const { return tan_x != 0.0 || tan_y != 0.0; }
  /// 1 / z_f(p) for the ray of view-space direction `dir` (dir.z = −1): the inverse depth
  /// at which it meets the plane.
  double inverse_depth(glm::dvec3 dir) const { return (1.0 - dir.y * tan_x - dir.x * tan_y) / depth0; }
  /// z_f(p): the view depth at which the ray of direction `dir` meets the plane.
  double depth_along(glm::dvec3 dir) const { return 1.0 / inverse_depth(dir); }
  /// The plane scaled about the eye by `s` (a focus `s` times as far along every ray).
  FocalPlane scaled(double s) const { return {depth0 * s, tan_x, tan_y}; }
};

/// L(x, y) = 1 / z_f of pixel (x, y) (indices, centres at +0.5), affine in the pixel:
/// l00 + lx·x + ly·y.
struct InverseDepthField {
  double l00 = 0.0, lx = 0.0, ly = 0.0;
  double at(double x, double y) const { return l00 + lx * x + ly * y; }
};
InverseDepthField inverse_depth_field(const FocalPlane& plane, const View& view);

/// The plane of `dof` for `view`, through the world point `focus` unless dof.focal_plane
/// gives three points, in which case `focus` is replaced by the point where the optical
/// axis meets their plane. Throws InputError (naming dof.tilt_x, dof.tilt_y or
/// dof.focal_plane) for a tilt of 90° or more, collinear points, a plane through or behind
/// the eye, or one that some pixel's ray meets behind the camera.
FocalPlane resolve_focal_plane(const DofSettings& dof, const View& view, glm::dvec3& focus);

/// Where the plane cuts the box of `world_corners` (VolumeGeometry::world_corners order:
/// corner i has bit 0, 1, 2 set for the far x, y, z end), in view space, counter-clockwise
/// as seen from the eye; empty when the plane misses the box. For the viewer's overlay.
std::vector<glm::dvec3> plane_box_section(const FocalPlane& plane, const View& view,
                                          const std::array<glm::dvec3, 8>& world_corners);

} // namespace focal

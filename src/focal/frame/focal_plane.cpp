#include <focal/frame/focal_plane.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <focal/core/error.h>

namespace focal {

namespace {
[[noreturn]] void fail(const char* parameter, const std::string& message) {
  throw InputError("render", parameter, message);
}

double tilt_tangent(double degrees, const char* parameter) {
  if (!(std::isfinite(degrees) && std::abs(degrees) < 90.0))
    fail(parameter, fmt::format("must be in (-90, 90) degrees, got {}", degrees));
  return std::tan(degrees * std::numbers::pi / 180.0);
}

FocalPlane plane_through_points(const std::array<glm::dvec3, 3>& world, const View& view) {
  std::array<glm::dvec3, 3> p;
  for (int i = 0; i < 3; ++i) {
    p[i] = view.to_view(world[i]);
    if (!(std::isfinite(p[i].x) && std::isfinite(p[i].y) && std::isfinite(p[i].z)))
      fail("dof.focal_plane", "the points must be finite");
  }
  const glm::dvec3 a = p[1] - p[0], b = p[2] - p[0];
  const glm::dvec3 n = glm::cross(a, b);
  if (!(glm::length(n) > 1e-9 * glm::length(a) * glm::length(b)) || glm::length(a) == 0.0 || glm::length(b) == 0.0)
    fail("dof.focal_plane", "the three points are collinear (or repeated): they do not define a plane");
  // n·P = n·p0 with depth = −P.z: depth = (n.x X + n.y Y − n·p0) / n.z
  if (!(std::abs(n.z) > 1e-6 * glm::length(n)))
    fail("dof.focal_plane", "the plane contains the view direction (a tilt of 90 degrees)");
  return {-glm::dot(n, p[0]) / n.z, n.y / n.z, n.x / n.z};
}
} // namespace

InverseDepthField inverse_depth_field(const FocalPlane& plane, const View& view) {
  const glm::dvec3 d00 = view.pixel_dir(0.0, 0.0);
  InverseDepthField f;
  f.l00 = plane.inverse_depth(d00);
  f.lx = plane.inverse_depth(view.pixel_dir(1.0, 0.0)) - f.l00;
  f.ly = plane.inverse_depth(view.pixel_dir(0.0, 1.0)) - f.l00;
  return f;
}

FocalPlane resolve_focal_plane(const DofSettings& dof, const View& view, glm::dvec3& focus) {
  FocalPlane plane;
  const char* parameter = "dof.focal_plane";
  if (dof.focal_plane) {
    plane = plane_through_points(*dof.focal_plane, view);
    if (!(plane.depth0 > 0.0))
      fail(parameter, fmt::format("the plane meets the optical axis behind the camera (depth {:.4g})", plane.depth0));
    focus = view.to_world({0.0, 0.0, -plane.depth0});
  } else {
    const glm::dvec3 f = view.to_view(focus);
    plane.tan_x = tilt_tangent(dof.tilt_x, "dof.tilt_x");
    plane.tan_y = tilt_tangent(dof.tilt_y, "dof.tilt_y");
    plane.depth0 = -f.z - f.y * plane.tan_x - f.x * plane.tan_y;
    parameter = dof.tilt_x != 0.0 ? "dof.tilt_x" : "dof.tilt_y";
    if (plane.tilted() && !(plane.depth0 > 0.0))
      fail(parameter, fmt::format("the tilted plane through the focus passes through or behind the eye "
                                  "(it meets the optical axis at depth {:.4g}); tilt less",
                                  plane.depth0));
  }
  if (!plane.tilted()) return plane;
  // L is affine in the pixel, so it is positive over the image when it is at the corners
  const InverseDepthField l = inverse_depth_field(plane, view);
  double lowest = INFINITY;
  for (const double x : {0.0, view.width - 1.0})
    for (const double y : {0.0, view.height - 1.0}) lowest = std::min(lowest, l.at(x, y));
  if (!(lowest > 0.0))
    fail(parameter, "the tilted plane of focus does not meet every pixel's ray in front of the camera "
                    "(part of the image would focus beyond infinity); tilt less");
  return plane;
}

std::vector<glm::dvec3> plane_box_section(const FocalPlane& plane, const View& view,
                                          const std::array<glm::dvec3, 8>& world_corners) {
  // signed distance-like value: zero on the plane (−Z = depth0 + Y·tan_x + X·tan_y)
  const auto side = [&](glm::dvec3 v) { return -v.z - plane.depth0 - v.y * plane.tan_x - v.x * plane.tan_y; };
  std::array<glm::dvec3, 8> c;
  std::array<double, 8> d;
  for (int i = 0; i < 8; ++i) c[i] = view.to_view(world_corners[i]), d[i] = side(c[i]);
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int j = i | bit;
      if (j == i || (d[i] > 0.0) == (d[j] > 0.0)) continue; // an edge (i, j) the plane crosses
      const double t = d[i] / (d[i] - d[j]);
      points.push_back(c[i] + t * (c[j] - c[i]));
    }
  if (points.size() < 3) return {};
  // order by angle about the centroid, in the image plane (x right, y up)
  glm::dvec3 centre(0.0);
  for (const glm::dvec3& p : points) centre += p / static_cast<double>(points.size());
  const auto angle = [&](glm::dvec3 p) {
    return std::atan2(p.y / -p.z - centre.y / -centre.z, p.x / -p.z - centre.x / -centre.z);
  };
  std::sort(points.begin(), points.end(), [&](glm::dvec3 a, glm::dvec3 b) { return angle(a) < angle(b); });
  return points;
}

} // namespace focal

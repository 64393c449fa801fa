#pragma once
// A slice's sample positions and ray directions as affine functions of the pixel, walked
// with additions by the CPU traversals.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <focal/camera/camera.h>
#include <focal/volume/volume.h>

namespace focal {

/// Index coordinates and light direction along one image row of one slice: both are
/// affine/constant in x, so a row is walked with additions only (float: 512 steps of a
/// 256-voxel axis lose ~1e-5 voxel).
struct RowWalk {
  glm::vec3 u0{0.0f}, du{0.0f};     ///< index coordinates at x = 0 and per pixel
  glm::vec3 dir0{0.0f}, ddir{0.0f}; ///< world ray direction (unnormalised) at x = 0 and per pixel

  glm::vec3 index(int x) const { return u0 + static_cast<float>(x) * du; }
  /// Unit direction from the sample towards the eye.
  glm::vec3 to_eye(int x) const { return -glm::normalize(dir0 + static_cast<float>(x) * ddir); }
};

/// The same over a whole slice (a plane at one view depth): index coordinates and ray
/// direction are affine in the pixel (x, y), so each row's walk is a few additions (in double)
/// instead of the camera and volume transforms.
struct SliceWalk {
  glm::dvec3 u00{0.0}, du{0.0}, dv{0.0};           ///< index coordinates at pixel (0, 0), per x, per y
  glm::dvec3 dir00{0.0}, ddir_x{0.0}, ddir_y{0.0}; ///< world ray direction at (0, 0), per x, per y

  SliceWalk() = default;
  SliceWalk(const View& view, const VolumeGeometry& geometry, double depth) {
    const auto at = [&](double x, double y) { return view.to_world(depth * view.pixel_dir(x, y)); };
    const glm::dvec3 w00 = at(0.0, 0.0), w10 = at(1.0, 0.0), w01 = at(0.0, 1.0);
    u00 = geometry.world_to_index(w00);
    du = geometry.world_to_index(w10) - u00, dv = geometry.world_to_index(w01) - u00;
    dir00 = w00 - view.eye, ddir_x = w10 - w00, ddir_y = w01 - w00;
  }
  RowWalk row(int y) const {
    const double yd = y;
    return {glm::vec3(u00 + yd * dv), glm::vec3(du), glm::vec3(dir00 + yd * ddir_y), glm::vec3(ddir_x)};
  }
};

} // namespace focal

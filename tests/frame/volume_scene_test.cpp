// The scene a bare volume opens with (frame/volume_scene.h): calibrated depth of field,
// focused where the centre pixel's ray reaches opacity 0.5, with R sized to the volume.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <focal/frame/pick_focus.h>
#include <focal/frame/volume_scene.h>

#include "support/test_volumes.h"

namespace focal {

namespace {

// A ball of value 100 (radius 0.35 of the smallest side) in zeros, anisotropic voxels.
Volume ball_volume(glm::ivec3 dims, glm::dvec3 spacing) {
  return test::make_volume(dims, spacing, [&](int i, int j, int k) {
    const glm::dvec3 p = (glm::dvec3(i, j, k) - 0.5 * glm::dvec3(dims - 1)) * spacing;
    const double r = 0.35 * std::min({dims.x * spacing.x, dims.y * spacing.y, dims.z * spacing.z});
    return glm::length(p) < r ? 100.0f : 0.0f;
  });
}

// The largest CoC in pixels over the volume's corners (docs/design.md §4: ρ = R·|z − z_f|·s/z).
double largest_coc_px(const Scene& scene, const Volume& volume) {
  const View view = View::make(resolve_camera(scene, volume), scene.render.width, scene.render.height);
  const double z_f = view.depth(resolve_focus(scene, volume));
  double rho = 0.0;
  for (const glm::dvec3& c : volume.geometry.world_corners()) {
    const double z = view.depth(c);
    rho = std::max(rho, scene.dof.rate * std::abs(z - z_f) * view.pixels_per_unit / z);
  }
  return rho;
}

} // namespace

TEST(VolumeScene, OpensWithCalibratedDofFocusedOnTheCentrePixel) {
  const Volume v = ball_volume({40, 32, 24}, {1.0, 1.5, 2.0});
  const Scene s = default_scene_for_volume(v);
  EXPECT_TRUE(s.dof.enabled);
  EXPECT_EQ(s.dof.mode, DofMode::calibrated);
  EXPECT_EQ(s.camera_fit, NamedView::anterior);
  EXPECT_GT(s.dof.rate, 0.0);
  ASSERT_TRUE(s.dof.focus.has_value());
  // the --focus-pixel rule at the image centre, on the ball's near surface
  Scene probe = s;
  probe.dof.focus.reset();
  const auto hit = pick_focus(probe, v, 0.5 * s.render.width, 0.5 * s.render.height);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*s.dof.focus, *hit);
  // on the ball's surface (radius 0.35 · 40), a few voxels in where the opacity reaches 0.5
  EXPECT_NEAR(glm::distance(*s.dof.focus, v.geometry.world_center()), 0.35 * 40.0, 2.5);
}

TEST(VolumeScene, RateBlursTheFarthestCornerByTheDefaultFractionAtAnySize) {
  const Volume v = ball_volume({24, 40, 32}, {2.0, 1.0, 0.5});
  for (const auto [w, h] : {std::pair{512, 512}, std::pair{200, 100}, std::pair{90, 160}}) {
    Scene s = default_scene_base({});
    s.render.width = w;
    s.render.height = h;
    complete_scene_for_volume(s, v);
    EXPECT_NEAR(largest_coc_px(s, v), k_default_blur_fraction * h, 1e-9 * h) << w << "x" << h;
  }
}

TEST(VolumeScene, TheRateDoesNotDependOnTheVolumesScale) {
  // the same shape at ten times the size: the same picture, so the same R
  const Volume small = ball_volume({32, 32, 32}, glm::dvec3(0.5));
  const Volume large = ball_volume({32, 32, 32}, glm::dvec3(5.0));
  const double a = default_scene_for_volume(small).dof.rate, b = default_scene_for_volume(large).dof.rate;
  EXPECT_GT(a, 0.0);
  EXPECT_NEAR(a, b, 1e-6 * a);
}

TEST(VolumeScene, LeavesWhatItIsNotAskedToFill) {
  const Volume v = ball_volume({24, 24, 24}, glm::dvec3(1.0));
  Scene s = default_scene_base({});
  s.transfer_function = test::step_tf(50.0, 1.0, {1, 0, 0, 1});
  s.dof.focus = glm::dvec3(1, 2, 3);
  s.dof.rate = 0.5;
  const Scene before = s;
  complete_scene_for_volume(s, v, {.transfer_function = false, .focus = false, .rate = false});
  EXPECT_EQ(s.transfer_function.tf1d.points.size(), before.transfer_function.tf1d.points.size());
  EXPECT_EQ(s.dof.focus, before.dof.focus);
  EXPECT_EQ(s.dof.rate, before.dof.rate);
}

TEST(VolumeScene, NoFocusWhenTheCentreRayMissesEverything) {
  // one bright voxel in a corner: the centre pixel's ray passes only zeros
  const Volume v = test::make_volume({16, 16, 16}, glm::dvec3(1.0),
                                     [](int i, int j, int k) { return i + j + k == 0 ? 100.0f : 0.0f; });
  const Scene s = default_scene_for_volume(v);
  EXPECT_FALSE(s.dof.focus.has_value()) << "unset: the volume's centre";
  EXPECT_GE(s.dof.rate, 0.0);
}

} // namespace focal

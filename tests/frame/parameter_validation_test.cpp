// Render parameters at and beyond their documented ranges (docs/scene-format.md
// "Ranges at render time"): prepare_frame rejects each with an InputError naming the parameter, a slice
// count over k_max_slices is a ResourceLimitError, and a circle of confusion wider than the
// image is clamped with a warning.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/frame/frame_setup.h>
#include <focal/scene/render_settings.h>

#include "support/test_volumes.h"

namespace focal {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double k_inf = std::numeric_limits<double>::infinity();

const Volume& cube() { // 9³ voxels of spacing 1: world box [0, 8]³, centre (4, 4, 4)
  static const Volume v = test::make_volume(glm::ivec3(9), glm::dvec3(1.0),
                                            [](int i, int j, int k) { return static_cast<float>(i + j + k); });
  return v;
}

Scene valid_scene() {
  Scene s = test::axis_scene(cube(), 20.0, 16, test::step_tf(5.0, 1.0, {1, 1, 1, 0.5}));
  s.dof.enabled = true;
  s.dof.rate = 0.05;
  return s;
}

/// Expects prepare_frame to throw E whose location() is `parameter`.
template <class E = InputError>
void expect_rejected(const Scene& scene, const std::string& parameter, const Volume& volume = cube()) {
  try {
    prepare_frame(scene, volume);
    ADD_FAILURE() << "expected an error naming " << parameter;
  } catch (const E& e) {
    EXPECT_NE(e.location().find(parameter), std::string::npos) << e.what();
  }
}

} // namespace

TEST(ParameterValidation, ValidSceneIsAccepted) {
  const FrameSetup f = prepare_frame(valid_scene(), cube());
  EXPECT_GT(f.plan.slice_count(), 0);
  EXPECT_TRUE(f.warnings.empty());
}

TEST(ParameterValidation, EyeEqualToTargetIsAnError) {
  Scene s = valid_scene();
  s.camera.eye = s.camera.target;
  expect_rejected(s, "camera.eye");
}

TEST(ParameterValidation, UpParallelToTheViewDirectionIsAnError) {
  Scene s = valid_scene();
  s.camera.up = s.camera.target - s.camera.eye; // along the view direction
  expect_rejected(s, "camera.up");
  s.camera.up = -s.camera.up; // and against it
  expect_rejected(s, "camera.up");
  s.camera.up = glm::dvec3(0.0);
  expect_rejected(s, "camera.up");
}

TEST(ParameterValidation, NonFiniteCameraIsAnError) {
  Scene s = valid_scene();
  s.camera.eye.x = k_nan;
  expect_rejected(s, "camera");
}

TEST(ParameterValidation, FieldOfViewOutsideOpenZeroTo180IsAnError) {
  for (double fov : {0.0, -10.0, 180.0, 200.0, k_nan, k_inf}) {
    Scene s = valid_scene();
    s.camera.fov_y = fov;
    SCOPED_TRACE(fov);
    expect_rejected(s, "camera.fov_y");
  }
  Scene s = valid_scene();
  s.camera.fov_y = 179.0;
  EXPECT_NO_THROW(prepare_frame(s, cube()));
}

TEST(ParameterValidation, ImageSizeZeroOrBeyondTheLimitIsAnError) {
  for (int size : {0, -1, k_max_image_size + 1}) {
    SCOPED_TRACE(size);
    Scene s = valid_scene();
    s.render.width = size;
    expect_rejected(s, "render.width");
    s = valid_scene();
    s.render.height = size;
    expect_rejected(s, "render.height");
  }
  Scene s = valid_scene(); // the limit itself is allowed (prepare_frame allocates no image)
  s.render.width = s.render.height = k_max_image_size;
  EXPECT_NO_THROW(prepare_frame(s, cube()));
}

TEST(ParameterValidation, NegativeOrNonFiniteSliceDistanceIsAnError) {
  for (double delta : {-0.5, k_nan, k_inf, -k_inf}) {
    SCOPED_TRACE(delta);
    Scene s = valid_scene();
    s.render.slice_distance = delta;
    expect_rejected(s, "render.slice_distance");
  }
  Scene s = valid_scene(); // 0 means automatic: half the smallest spacing
  s.render.slice_distance = 0.0;
  EXPECT_DOUBLE_EQ(prepare_frame(s, cube()).plan.delta, 0.5);
}

TEST(ParameterValidation, SliceDistanceGivingTooManySlicesIsAResourceLimit) {
  // The box spans ~13.9 world units of depth: Δ just above depth/k_max_slices passes, far
  // below it fails.
  Scene s = valid_scene();
  s.render.slice_distance = 16.0 / k_max_slices;
  EXPECT_LE(prepare_frame(s, cube()).plan.slice_count(), k_max_slices);
  s.render.slice_distance = 1e-6;
  expect_rejected<ResourceLimitError>(s, "slice_distance");
}

TEST(ParameterValidation, NegativeOrNonFiniteRateIsAnError) {
  for (double rate : {-1.0, -1e-9, k_nan, k_inf}) {
    SCOPED_TRACE(rate);
    Scene s = valid_scene();
    s.dof.rate = rate;
    expect_rejected(s, "dof.R");
  }
}

TEST(ParameterValidation, HugeRateIsClampedToTheImageWithAWarning) {
  for (DofMode mode : {DofMode::paper, DofMode::calibrated}) {
    Scene s = valid_scene();
    s.dof.mode = mode;
    s.dof.rate = 1e12;
    const FrameSetup f = prepare_frame(s, cube());
    const double diagonal = std::hypot(16.0, 16.0);
    for (std::size_t k = 0; k < f.untilted_filters().radius.size(); ++k) {
      EXPECT_LE(f.untilted_filters().radius[k], diagonal);
      EXPECT_LE(f.untilted_filters().dilation[k], diagonal);
      EXPECT_TRUE(std::isfinite(f.untilted_filters().radius[k]));
    }
    ASSERT_EQ(f.warnings.size(), 1u);
    EXPECT_NE(f.warnings[0].find("dof.R"), std::string::npos) << f.warnings[0];
  }
}

TEST(ParameterValidation, GridOutsideOneToMaxIsAnError) {
  for (int grid : {0, -3, k_max_grid + 1, 1 << 30}) {
    SCOPED_TRACE(grid);
    Scene s = valid_scene();
    s.dof.grid = grid;
    expect_rejected(s, "dof.grid");
  }
  Scene s = valid_scene();
  s.dof.grid = k_max_grid;
  EXPECT_NO_THROW(prepare_frame(s, cube()));
}

TEST(ParameterValidation, FocusBehindTheCameraIsAnError) {
  Scene s = valid_scene(); // camera at z = 24 looking down −z
  s.dof.enabled = true;
  s.dof.focus = glm::dvec3(4.0, 4.0, 30.0);
  expect_rejected(s, "dof.focus");
  s.dof.focus = glm::dvec3(4.0, 4.0, 24.0); // in the camera plane: depth 0
  expect_rejected(s, "dof.focus");
}

TEST(ParameterValidation, UnusedFocusBehindTheCameraFallsBackToTheVolumeCentre) {
  Scene s = valid_scene();
  s.dof.enabled = false; // the focus only anchors the slices
  s.dof.focus = glm::dvec3(4.0, 4.0, 30.0);
  const FrameSetup f = prepare_frame(s, cube());
  EXPECT_GT(f.plan.slice_count(), 0);
  EXPECT_DOUBLE_EQ(f.plan.focus_depth, f.view.depth(cube().geometry.world_center()));
}

TEST(ParameterValidation, FocusOutsideTheVolumeIsAllowed) {
  Scene s = valid_scene();
  s.dof.focus = glm::dvec3(4.0, 4.0, -50.0); // far behind the volume: everything in front
  const FrameSetup f = prepare_frame(s, cube());
  EXPECT_EQ(f.plan.first_back, f.plan.slice_count());
  s.dof.focus = glm::dvec3(100.0, -40.0, 20.0); // beside it, in front of the camera
  EXPECT_NO_THROW(prepare_frame(s, cube()));
}

TEST(ParameterValidation, CameraInsideTheVolumeDropsSlicesBehindIt) {
  Scene s = valid_scene();
  s.camera.eye = glm::dvec3(4.0, 4.0, 5.0);
  s.camera.target = glm::dvec3(4.0, 4.0, 0.0);
  s.dof.focus = glm::dvec3(4.0, 4.0, 2.0);
  s.dof.rate = 0.5; // slices just in front of the eye have ρ ∝ 1/z: clamped, finite
  const FrameSetup f = prepare_frame(s, cube());
  ASSERT_GT(f.plan.slice_count(), 0);
  for (double z : f.plan.depths) EXPECT_GT(z, 0.0);
  EXPECT_LE(f.plan.depths.back(), 5.0 + 1e-9); // the far face z = 0 is 5 away
  for (double r : f.untilted_filters().radius) EXPECT_TRUE(std::isfinite(r));
}

TEST(ParameterValidation, NonFiniteVoxelsAreLeftOutOfTheRange) {
  Volume v = test::make_volume(glm::ivec3(5), glm::dvec3(1.0), [](int i, int, int) {
    return i == 0   ? std::numeric_limits<float>::quiet_NaN()
           : i == 1 ? std::numeric_limits<float>::infinity()
                    : static_cast<float>(i);
  });
  EXPECT_FLOAT_EQ(v.range.min, 2.0f);
  EXPECT_FLOAT_EQ(v.range.max, 4.0f);
  const FrameSetup f = prepare_frame(test::axis_scene(v, 10.0, 8, test::step_tf(2.5, 0.5, {1, 1, 1, 1})), v);
  // the TF table's first and last bin centres lie on the range's ends
  const double half_bin = 0.5 * (f.lut.value_max - f.lut.value_min) / f.lut.value_bins;
  EXPECT_FLOAT_EQ(static_cast<float>(f.lut.value_min + half_bin), 2.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(f.lut.value_max - half_bin), 4.0f);
}

} // namespace focal

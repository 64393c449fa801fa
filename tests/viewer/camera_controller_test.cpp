// Camera motion of the viewer: orbit about the target, pan in the image plane, dolly, and
// the mouse-drag controller that applies them (view/camera_controller.h).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "view/camera_controller.h"

namespace focal::view {

namespace {

Camera test_camera() {
  Camera c;
  c.eye = {10.0, 20.0, 130.0};
  c.target = {10.0, 20.0, 30.0};
  c.up = {0.0, 1.0, 0.0};
  c.fov_y = 40.0;
  return c;
}

void expect_near(glm::dvec3 a, glm::dvec3 b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

} // namespace

TEST(CameraOrbit, KeepsTheTargetAndTheDistanceToIt) {
  const Camera c = test_camera();
  for (const auto& [yaw, pitch] : {std::pair{30.0, 0.0}, {0.0, -45.0}, {123.0, 17.0}}) {
    const Camera o = orbit(c, yaw, pitch);
    expect_near(o.target, c.target);
    EXPECT_NEAR(glm::length(o.eye - o.target), 100.0, 1e-9) << yaw << " " << pitch;
    EXPECT_NEAR(glm::length(o.up), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(o.up, glm::normalize(o.target - o.eye)), 0.0, 1e-9); // up stays orthogonal
  }
}

TEST(CameraOrbit, APositiveYawMovesTheEyeLeftAndBackRestoresIt) {
  const Camera c = test_camera();
  const Camera o = orbit(c, 90.0, 0.0);
  expect_near(o.eye, {-90.0, 20.0, 30.0}, 1e-9); // a quarter turn: the eye now on -x
  expect_near(orbit(o, -90.0, 0.0).eye, c.eye, 1e-9);
  const Camera up = orbit(c, 0.0, 90.0);
  expect_near(up.eye, {10.0, 120.0, 30.0}, 1e-9); // positive pitch: the eye moves up
}

TEST(CameraPan, MovesEyeAndTargetTogetherByImagePixels) {
  const Camera c = test_camera();
  const int height = 200;
  const View before = View::make(c, height, height);
  const Camera p = pan(c, {20.0, -10.0}, height);
  expect_near(p.eye - c.eye, p.target - c.target);
  // a point on the target plane moves by the panned pixels: content follows the mouse
  const View after = View::make(p, height, height);
  const glm::dvec2 moved = after.project(after.to_view(c.target)) - before.project(before.to_view(c.target));
  EXPECT_NEAR(moved.x, 20.0, 1e-9);
  EXPECT_NEAR(moved.y, -10.0, 1e-9);
}

TEST(CameraDolly, ScalesTheDistanceAndStopsShortOfTheTarget) {
  const Camera c = test_camera();
  EXPECT_NEAR(glm::length(dolly(c, 0.5).eye - c.target), 50.0, 1e-9);
  EXPECT_NEAR(glm::length(dolly(c, 2.0).eye - c.target), 200.0, 1e-9);
  EXPECT_NEAR(glm::length(dolly(c, 0.0).eye - c.target), 0.1, 1e-12); // 1e-3 of the distance
  expect_near(glm::normalize(dolly(c, 0.25).eye - c.target), glm::normalize(c.eye - c.target));
}

TEST(CameraController, DragsOrbitByDegreesPerPixelAndPanByImagePixels) {
  const Camera c = test_camera();
  CameraController controller;
  EXPECT_FALSE(controller.dragging());
  Camera cam = c;
  EXPECT_FALSE(controller.drag(cam, {5.0, 5.0}, 200, 1.0)); // no drag: nothing moves
  controller.begin(DragMode::orbit, {100.0, 100.0});
  EXPECT_TRUE(controller.dragging());
  EXPECT_FALSE(controller.drag(cam, {100.0, 100.0}, 200, 1.0)); // no motion
  EXPECT_TRUE(controller.drag(cam, {110.0, 95.0}, 200, 1.0));
  expect_near(cam.eye, orbit(c, 10.0 * 0.4, -5.0 * 0.4).eye);
  controller.end();
  EXPECT_EQ(controller.mode(), DragMode::none);
  cam = c;
  controller.begin(DragMode::pan, {0.0, 0.0});
  EXPECT_TRUE(controller.drag(cam, {4.0, 2.0}, 200, 2.5)); // window → image pixels
  expect_near(cam.eye, pan(c, {10.0, 5.0}, 200).eye);
}

TEST(CameraTrueUp, IsOrthonormalToTheViewDirection) {
  Camera c = test_camera();
  c.up = {0.3, 1.0, 0.4};
  const glm::dvec3 up = true_up(c);
  EXPECT_NEAR(glm::length(up), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(up, glm::normalize(c.target - c.eye)), 0.0, 1e-12);
  EXPECT_GT(glm::dot(up, c.up), 0.0);
}

} // namespace focal::view

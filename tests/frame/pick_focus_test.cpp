// The focus rule of --focus-pixel and click-to-focus.
#include <gtest/gtest.h>

#include <focal/frame/pick_focus.h>

#include "support/test_volumes.h"

namespace focal {

TEST(PickFocus, FindsFirstPointWhereOpacityReachesHalf) {
  // an opaque slab filling k >= 30 of a 33×33×41 volume, seen down −z from z = 90
  Volume v = test::make_volume({33, 33, 41}, glm::dvec3(1.0), [](int, int, int k) { return k <= 30 ? 1.0f : 0.0f; });
  Scene scene = test::axis_scene(v, 70.0, 33, test::step_tf(0.5, 0.01, {1, 1, 1, 1}));
  const auto hit = pick_focus(scene, v, 16, 16);
  ASSERT_TRUE(hit.has_value());
  // the surface (value 0.5) is at z = 30.5; the first slice with α ≥ 0.5 is within one slice
  EXPECT_NEAR(hit->z, 30.5, 0.5 + 1e-9);
  EXPECT_NEAR(hit->x, 16.0, 1e-6);
  EXPECT_NEAR(hit->y, 16.0, 1e-6);
}

TEST(PickFocus, MissIsNullopt) {
  Volume v = test::make_volume({9, 9, 9}, glm::dvec3(1.0), [](int, int, int) { return 0.0f; });
  Scene scene = test::axis_scene(v, 30.0, 17, test::step_tf(0.5, 0.01, {1, 1, 1, 1}));
  EXPECT_FALSE(pick_focus(scene, v, 8, 8).has_value());
}

} // namespace focal

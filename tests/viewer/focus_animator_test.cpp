// The focus glide (smoothstep over its duration) and the click marker's fade.
#include <gtest/gtest.h>

#include "view/focus_animator.h"

namespace focal::view {

TEST(FocusAnimator, GlidesFromStartToTargetWithSmoothstep) {
  FocusAnimator a;
  EXPECT_FALSE(a.value(0.0).has_value());
  a.start({0.0, 0.0, 0.0}, {10.0, 20.0, -40.0}, 5.0, 0.4);
  EXPECT_TRUE(a.active(5.0));
  EXPECT_EQ(*a.value(5.0), glm::dvec3(0.0));
  const glm::dvec3 mid = *a.value(5.2);
  EXPECT_NEAR(mid.x, 5.0, 1e-9); // smoothstep(0.5) = 0.5
  const glm::dvec3 quarter = *a.value(5.1);
  EXPECT_NEAR(quarter.x, 10.0 * 0.15625, 1e-9); // 3t^2 - 2t^3 at t = 1/4: eased in
  EXPECT_FALSE(a.value(5.4).has_value());       // done: the scene holds the target
  EXPECT_FALSE(a.active(5.4));
  EXPECT_EQ(a.target(), glm::dvec3(10.0, 20.0, -40.0));
}

TEST(FocusAnimator, CancelEndsTheGlide) {
  FocusAnimator a;
  a.start({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 0.0);
  a.cancel();
  EXPECT_FALSE(a.active(0.1));
  EXPECT_FALSE(a.value(0.1).has_value());
}

TEST(FocusMarker, FadesFromOneToZeroOverItsLife) {
  FocusMarker m;
  EXPECT_EQ(m.fade(0.0), 0.0f); // never shown
  m.shown_at = 2.0;
  EXPECT_FLOAT_EQ(m.fade(2.0), 1.0f);
  EXPECT_FLOAT_EQ(m.fade(2.6), 0.5f);
  EXPECT_EQ(m.fade(3.3), 0.0f);
  EXPECT_EQ(m.fade(1.9), 0.0f);
}

} // namespace focal::view

// The viewer's interaction state: the three-point plane pick, and the autofocus owed once the
// camera settles.
#include <gtest/gtest.h>

#include "view/interaction.h"

namespace focal::view {

TEST(PlanePicker, TheThirdPointReturnsTheThreeAndEndsThePick) {
  PlanePicker p;
  EXPECT_FALSE(p.active());
  p.start();
  EXPECT_TRUE(p.active());
  EXPECT_FALSE(p.add({1.0, 0.0, 0.0}).has_value());
  EXPECT_FALSE(p.add({0.0, 1.0, 0.0}).has_value());
  EXPECT_EQ(p.count(), 2u);
  const auto points = p.add({0.0, 0.0, 1.0});
  ASSERT_TRUE(points.has_value());
  EXPECT_EQ((*points)[0], glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_EQ((*points)[2], glm::dvec3(0.0, 0.0, 1.0));
  EXPECT_FALSE(p.active());
  EXPECT_EQ(p.count(), 0u);
}

TEST(PlanePicker, StartingAgainForgetsThePointsPickedBefore) {
  PlanePicker p;
  p.start();
  p.add({1.0, 0.0, 0.0});
  p.cancel();
  EXPECT_FALSE(p.active());
  p.start();
  EXPECT_EQ(p.count(), 0u);
}

TEST(CameraMotion, AutofocusIsDueOnceWhenTheCameraHasSettled) {
  Interaction i;
  i.autofocus = true;
  i.camera_moved(1.0);
  EXPECT_TRUE(i.moving(1.1));
  EXPECT_TRUE(i.motion.autofocus_pending());
  EXPECT_FALSE(i.motion.take_autofocus(1.1, false));                   // still settling
  EXPECT_FALSE(i.motion.take_autofocus(1.0 + k_settle_seconds, true)); // dragging
  EXPECT_FALSE(i.moving(1.0 + k_settle_seconds));
  EXPECT_TRUE(i.motion.take_autofocus(1.0 + k_settle_seconds, false));
  EXPECT_FALSE(i.motion.take_autofocus(2.0, false)); // once
}

TEST(CameraMotion, NoAutofocusWhileOffOrPickingAPlane) {
  Interaction i;
  i.camera_moved(0.0);
  EXPECT_FALSE(i.motion.autofocus_pending());
  i.autofocus = true;
  i.plane.start();
  i.camera_moved(0.0);
  EXPECT_FALSE(i.motion.autofocus_pending());
}

TEST(Interaction, DraggingOrAFocusGlideCountsAsMoving) {
  Interaction i;
  EXPECT_FALSE(i.moving(100.0));
  i.controller.begin(DragMode::orbit, {0.0, 0.0});
  EXPECT_TRUE(i.moving(100.0));
  i.controller.end();
  i.focus.start({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 100.0);
  EXPECT_TRUE(i.moving(100.1));
  EXPECT_FALSE(i.moving(101.0));
}

} // namespace focal::view

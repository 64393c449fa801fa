// The viewer's animation state: the preview plays the keyframes back once, stopping at the
// last, and keyframes are removed by index.
#include <gtest/gtest.h>

#include "view/animation_state.h"

namespace focal::view {

namespace {
ViewerKeyframe key_at(double time) {
  ViewerKeyframe k;
  k.time = time;
  return k;
}
} // namespace

TEST(AnimationState, ThePreviewPlaysTheKeysOnceAndStopsAtTheEnd) {
  AnimationState a;
  EXPECT_FALSE(a.preview_time(0.0).has_value()); // not previewing
  a.toggle_preview(10.0);
  EXPECT_FALSE(a.preview_time(10.5).has_value()); // no keys
  a.keys = {key_at(0.0), key_at(2.0)};
  EXPECT_DOUBLE_EQ(a.end(), 2.0);
  EXPECT_DOUBLE_EQ(*a.preview_time(11.5), 1.5);
  EXPECT_TRUE(a.previewing);
  EXPECT_DOUBLE_EQ(*a.preview_time(12.5), 2.0); // clamped to the end, where it stops
  EXPECT_FALSE(a.previewing);
  EXPECT_FALSE(a.preview_time(13.0).has_value());
}

TEST(AnimationState, RemovingAKeyframeOutOfRangeDoesNothing) {
  AnimationState a;
  a.keys = {key_at(0.0), key_at(1.0), key_at(2.0)};
  a.remove(5);
  EXPECT_EQ(a.keys.size(), 3u);
  a.remove(1);
  ASSERT_EQ(a.keys.size(), 2u);
  EXPECT_DOUBLE_EQ(a.keys[1].time, 2.0);
  EXPECT_DOUBLE_EQ(AnimationState{}.end(), 0.0);
}

} // namespace focal::view

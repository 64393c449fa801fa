// Time-series playback: requests wrap around, playback moves on at its frame rate once the
// shown frame has loaded, and a failed load stops it.
#include <gtest/gtest.h>

#include "view/frame_playback.h"

namespace focal::view {

TEST(FramePlayback, RequestsWrapAroundTheSeries) {
  FramePlayback p;
  p.request(7, 5);
  EXPECT_EQ(p.wanted, 2);
  p.request(-1, 5);
  EXPECT_EQ(p.wanted, 4);
  p.request(3, 0); // no series: frame 0
  EXPECT_EQ(p.wanted, 0);
}

TEST(FramePlayback, PlaysAtItsFrameRateOnceEachFrameIsShown) {
  FramePlayback p;
  p.reset(2);
  p.fps = 4.0;
  EXPECT_EQ(p.want(0.0, 3), 2); // paused
  EXPECT_TRUE(p.settled());
  p.playing = true;
  EXPECT_FALSE(p.settled());
  EXPECT_EQ(p.want(0.0, 3), 0); // wraps to the first frame
  EXPECT_EQ(p.want(0.1, 3), 0); // still loading: asks for the same one
  p.show_wanted(0.1);
  EXPECT_EQ(p.shown, 0);
  EXPECT_DOUBLE_EQ(p.next_time, 0.35);
  EXPECT_EQ(p.want(0.3, 3), 0); // not yet its time
  EXPECT_EQ(p.want(0.35, 3), 1);
}

TEST(FramePlayback, AFailedLoadStaysOnTheShownFrameAndStops) {
  FramePlayback p;
  p.reset(1);
  p.playing = true;
  p.request(3, 4);
  p.fail();
  EXPECT_EQ(p.wanted, 1);
  EXPECT_FALSE(p.playing);
  EXPECT_TRUE(p.settled());
}

} // namespace focal::view

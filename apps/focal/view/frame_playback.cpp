#include "frame_playback.h"

#include <algorithm>

namespace focal::view {

void FramePlayback::request(int frame, int count) {
  count = std::max(count, 1);
  wanted = ((frame % count) + count) % count;
}

int FramePlayback::want(double now, int count) {
  if (playing && wanted == shown && now >= next_time) wanted = (shown + 1) % count;
  return wanted;
}

void FramePlayback::show_wanted(double now) {
  shown = wanted;
  next_time = now + 1.0 / fps;
}

} // namespace focal::view

#include <focal/frame/segment_lengths.h>

#include <focal/core/parallel.h>

namespace focal {

const std::vector<float>& segment_lengths(const FrameSetup& frame, std::vector<float>& seg) {
  return segment_lengths(frame.view, frame.plan.delta, seg);
}

const std::vector<float>& segment_lengths(const View& view, double delta, std::vector<float>& seg) {
  seg.resize(static_cast<std::size_t>(view.width) * view.height);
  parallel_for(view.height, 16, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t y = a; y < b; ++y)
      for (int x = 0; x < view.width; ++x)
        seg[y * view.width + x] = static_cast<float>(delta * pixel_dir_length(view, x, static_cast<double>(y)));
  });
  return seg;
}

} // namespace focal

#include <focal/frame/renderer.h>

#include <chrono>

#include <focal/core/error.h>
#include <focal/frame/chromatic.h>

namespace focal {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

RenderResult Renderer::render(const Scene& scene, const Volume& volume, const ProgressCallback& progress) {
  RenderResult result;
  const auto t0 = std::chrono::steady_clock::now();
  FrameSetup frame = prepare_frame(scene, volume);
  if (frame.blur_levels > 0 && !draws_blur_levels(frame)) frame = without_blur_levels(frame);
  result.stats.setup_ms = ms_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  (void)take_lens_samples(); // forget the counts of a draw that threw
  result.image = frame.chromatic.any() ? draw_channels(frame, volume, progress) : draw(frame, volume, progress);
  result.stats.draw_ms = ms_since(t1);
  result.stats.renderer = std::string(name());
  result.stats.slices = frame.plan.slice_count();
  result.stats.warnings = frame.warnings;
  result.stats.lens = frame.lens;
  result.stats.lens_samples = take_lens_samples();
  return result;
}

Image Renderer::draw_channels(const FrameSetup& frame, const Volume& volume, const ProgressCallback& progress) {
  // Each channel has its own focus (axial) and scale (lateral): a frame per channel, of which
  // that channel is kept; alpha is the green channel's. Without axial CA, one drawing serves
  // all three channels unless the renderer traces the lateral scale itself.
  const bool shared = frame.chromatic.axial == 0.0 && !traces_lateral_ca();
  Image out(frame.view.width, frame.view.height), drawn;
  for (int c = 0; c < 3; ++c) {
    const FrameSetup channel = channel_frame(frame, volume, c);
    if (!shared || c == 0) {
      const ProgressCallback part =
          progress ? ProgressCallback([&, c](double f) { progress((c + f) / 3.0); }) : ProgressCallback{};
      drawn = draw(channel, volume, part);
    }
    if (traces_lateral_ca() || channel.channel.lateral_scale == 1.0) {
      for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i][c] = drawn.pixels[i][c];
    } else {
      scale_channel(drawn, out, c, channel.channel.lateral_scale, frame.view.optical_centre());
    }
    if (c == 1)
      for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i].a = drawn.pixels[i].a;
  }
  if (progress) progress(1.0);
  return out;
}

} // namespace focal

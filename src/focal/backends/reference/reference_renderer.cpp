#include <focal/backends/reference/reference_renderer.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include <focal/backends/reference/adaptive_sampling.h>
#include <focal/backends/reference/lens_tracer.h>
#include <focal/core/error.h>
#include <focal/core/parallel.h>
#include <focal/core/progress.h>
#include <focal/frame/sample_shader.h>
#include <focal/volume/occupancy_grid.h>

namespace focal::reference {

namespace {

constexpr int k_cone_rays_pinhole = 64; // cone rays per sample without a lens
constexpr int k_cone_rays_lens = 8;     // with one (each pixel averages its lens samples' estimates)

class ReferenceRenderer final : public Renderer {
public:
  std::string_view name() const override { return "reference"; }

protected:
  bool traces_lateral_ca() const override { return true; }

  Image draw(const FrameSetup& frame, const Volume& volume, const ProgressCallback& progress_callback) override {
    const ReferenceOptions& options = frame.reference; // checked by prepare_frame
    // empty-space skipping: a sample in a cell the TF makes invisible is transparent for
    // certain, so the occupancy test changes no pixel
    if (!m_minmax.computed_from(volume)) m_minmax = MinMaxGrid(volume);
    const OccupancyGrid occupancy(m_minmax, frame.lut);
    const SampleShader shader(frame, volume, nullptr, &occupancy);
    const bool lens = frame.dof && frame.lens.rate > 0.0;
    const bool adaptive = lens && options.lens_noise > 0.0;
    // occlusion: its Monte Carlo noise falls with the lens samples a pixel averages, so fewer
    // cone rays per sample with a lens
    std::optional<ConeOcclusion> occlusion;
    if (frame.shading.settings.occlusion != OcclusionModel::none)
      occlusion.emplace(frame, volume, shader, lens ? k_cone_rays_lens : k_cone_rays_pinhole);
    const LensTracer tracer(frame, volume, shader, adaptive ? LensSequence::progressive : LensSequence::fixed,
                            options.lens_samples, occlusion ? &*occlusion : nullptr);
    const int max_samples = adaptive ? options.lens_samples : tracer.fixed_count();
    const std::vector<int> rounds = sample_rounds(max_samples, adaptive);

    const int width = frame.view.width, height = frame.view.height;
    std::vector<PixelSamples> pixels(static_cast<std::size_t>(width) * height);
    std::vector<std::uint8_t> active(pixels.size(), 1);
    std::vector<std::uint32_t> sampling; // this round's pixels, row-major
    const auto segments = [](std::size_t count) {
      return static_cast<std::int64_t>((count + LensTracer::k_segment - 1) / LensTracer::k_segment);
    };
    const std::int64_t full = segments(pixels.size());
    ProgressCounter progress(progress_callback, full * static_cast<std::int64_t>(rounds.size()));
    std::int64_t reported = 0;
    int done = 0; // samples every pixel of the round has
    for (std::size_t r = 0; r < rounds.size(); ++r) {
      const int next = rounds[r];
      // the noise estimate compares a pixel's two halves: record the first half's sum at
      // next/2 (the previous round's end after the first)
      const int half_at = next / 2 >= done ? next / 2 : -1;
      sampling.clear();
      for (std::size_t i = 0; i < active.size(); ++i)
        if (active[i] != 0) sampling.push_back(static_cast<std::uint32_t>(i));
      const std::int64_t count = segments(sampling.size());
      parallel_for(count, 1, [&](std::int64_t a, std::int64_t b) {
        for (std::int64_t t = a; t < b; ++t) {
          const std::size_t first = static_cast<std::size_t>(t) * LensTracer::k_segment;
          const int n = static_cast<int>(std::min<std::size_t>(LensTracer::k_segment, sampling.size() - first));
          tracer.trace(&sampling[first], n, done, next, half_at, pixels.data());
          // progress in units of a full round's segments
          progress.advance((t + 1) * full / count - t * full / count);
        }
      });
      reported += full;
      done = next;
      if (r + 1 == rounds.size()) break;
      if (next_round(tracer, pixels, width, height, options.lens_noise, max_samples, active) == 0) break;
    }
    progress.advance(full * static_cast<std::int64_t>(rounds.size()) - reported);

    Image out(width, height);
    for (std::size_t i = 0; i < pixels.size(); ++i)
      out.pixels[i] = pixels[i].count > 0 ? pixels[i].sum / static_cast<float>(pixels[i].count) : glm::vec4(0.0f);
    for (const PixelSamples& p : pixels) m_samples += p.count;
    m_pixels += static_cast<double>(pixels.size());
    return out;
  }

  double take_lens_samples() override {
    const double mean = m_pixels > 0.0 ? m_samples / m_pixels : 0.0;
    m_samples = m_pixels = 0.0;
    return mean;
  }

private:
  MinMaxGrid m_minmax;                    // per volume; the occupancy derived from it follows the TF
  double m_samples = 0.0, m_pixels = 0.0; // lens samples and pixels drawn since take_lens_samples()
};

} // namespace

std::unique_ptr<Renderer> make_reference_renderer() { return std::make_unique<ReferenceRenderer>(); }

} // namespace focal::reference

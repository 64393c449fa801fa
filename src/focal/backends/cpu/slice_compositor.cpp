#include <focal/backends/cpu/slice_compositor.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include <focal/backends/cpu/banded_blur.h>
#include <focal/backends/cpu/grid_blur.h>
#include <focal/backends/cpu/pixel_rect.h>
#include <focal/backends/cpu/shade_span.h>
#include <focal/core/parallel.h>

namespace focal::cpu {

namespace {

constexpr int k_row_grain = 2;

// The undilated footprint's span of row y, grown by one pixel: samples outside it are
// outside the box (and shade() checks the box exactly).
bool sample_span(const SliceFootprint& fp, int y, int width, int& x0, int& x1) {
  return fp.row_span(y + 0.5, 1.0, width, x0, x1);
}

enum class Set { front, back };

// Frame-sized buffers kept between frames: allocating them afresh cost page faults every
// frame (9–15 % of a DOF frame on the 2-core machine, docs/performance.md). A pool, not
// thread_local: TBB may start another frame on a thread that waits inside this one.
struct FrameBuffers {
  Image intermediate;
  std::vector<glm::vec4> halo; ///< for_each_blurred_row's
  std::vector<float> seg;      ///< segment lengths ℓ_p
};

class FrameBufferPool {
public:
  std::unique_ptr<FrameBuffers> acquire() {
    const std::lock_guard lock(m_mutex);
    if (m_free.empty()) return std::make_unique<FrameBuffers>();
    std::unique_ptr<FrameBuffers> buffers = std::move(m_free.back());
    m_free.pop_back();
    return buffers;
  }
  void release(std::unique_ptr<FrameBuffers> buffers) {
    const std::size_t bytes = (buffers->intermediate.pixels.size() + buffers->halo.size()) * sizeof(glm::vec4) +
                              buffers->seg.size() * sizeof(float);
    const std::lock_guard lock(m_mutex);
    if (m_free.size() < k_kept && bytes <= k_max_bytes) m_free.push_back(std::move(buffers)); // else freed here
  }

private:
  static constexpr std::size_t k_kept = 2; // frames rendered at once that keep their buffers
  // larger frames (above ~2048² with DOF) allocate afresh: their page faults matter less than
  // holding a quarter gigabyte between renders
  static constexpr std::size_t k_max_bytes = std::size_t{160} << 20;
  std::mutex m_mutex;
  std::vector<std::unique_ptr<FrameBuffers>> m_free;
};

// Borrows a FrameBuffers from the pool for one frame.
class FrameBuffersLease {
public:
  FrameBuffersLease() : m_buffers(pool().acquire()) {}
  ~FrameBuffersLease() { pool().release(std::move(m_buffers)); }
  FrameBuffersLease(const FrameBuffersLease&) = delete;
  FrameBuffersLease& operator=(const FrameBuffersLease&) = delete;
  FrameBuffers& operator*() const { return *m_buffers; }

private:
  static FrameBufferPool& pool() {
    static FrameBufferPool instance;
    return instance;
  }
  std::unique_ptr<FrameBuffers> m_buffers;
};

// Sizes `image` to the view; zero: every pixel 0 (a fresh image is zero already).
void reuse(Image& image, const View& view, bool zero) {
  if (image.width != view.width || image.height != view.height) {
    image = Image(view.width, view.height);
  } else if (zero) {
    std::fill(image.pixels.begin(), image.pixels.end(), glm::vec4(0.0f));
  }
}

// ℓ_p = Δ·|dir_p| for every pixel (DESIGN §3), computed once per frame.
const std::vector<float>& segment_lengths(const FrameSetup& frame, std::vector<float>& seg) {
  const View& view = frame.view;
  seg.resize(static_cast<std::size_t>(view.width) * view.height);
  parallel_for(view.height, 16, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t y = a; y < b; ++y)
      for (int x = 0; x < view.width; ++x)
        seg[y * view.width + x] =
            static_cast<float>(frame.plan.delta * pixel_dir_length(view, x, static_cast<double>(y)));
  });
  return seg;
}

// One slice of a DOF set: D = blur(buffer) over the dilated footprint, then composite S.
// `content` bounds the buffer's non-zero pixels. Work is limited to the pixels that can
// change: those whose blur reads content, and those with a non-zero sample; every other
// pixel of the footprint has D = 0 and S = 0 and stays 0 (exact, no approximation).
void dof_slice(Image& buffer, std::vector<glm::vec4>& halo, Rect& content, const FrameSetup& frame, int k, int grid,
               Set set, const SampleShader& shader, const VolumeGeometry& geometry, const std::vector<float>& seg) {
  const View& view = frame.view;
  const double depth = frame.plan.depths[k];
  const SliceFootprint fp = slice_footprint(view, geometry, depth);
  if (fp.empty()) return;
  const double dilation = frame.filters.dilation[k];
  const double radius = frame.filters.radius[k];
  Rect footprint;
  fp.bounds(dilation, view.width, view.height, footprint.x0, footprint.y0, footprint.x1, footprint.y1);
  const bool blur = radius > 0.0 && grid > 1;
  const BlurTaps taps = make_blur_taps(radius, grid);
  // content at q reaches p = q − offset for offsets in [reach_lo, reach_hi]; without a blur
  // a pixel with no sample keeps its value, so only the samples need work
  const Rect reached{content.x0 - taps.reach_hi, content.y0 - taps.reach_hi, content.x1 - taps.reach_lo,
                     content.y1 - taps.reach_lo};
  const Rect active = blur && !content.empty() ? intersect(reached, footprint) : Rect{};
  Rect samples;
  fp.bounds(1.0, view.width, view.height, samples.x0, samples.y0, samples.x1, samples.y1);
  samples = intersect(samples, footprint);
  const Rect work = unite(active, samples);
  if (work.empty()) return;
  std::vector<Rect> visible(static_cast<std::size_t>(work.y1 - work.y0)); // non-zero samples per row
  const Over over = set == Set::back ? Over::sample_over_buffer : Over::buffer_over_sample;
  // row y: its samples first, as one span, then the y pass (tap rows: x-filtered, where the
  // row is active) composited with them
  const auto row = [&](int y, const TapRows* tap_rows) {
    int x0, x1;
    if (!fp.row_span(y + 0.5, dilation, view.width, x0, x1)) return;
    x0 = std::max(x0, work.x0), x1 = std::min(x1, work.x1);
    int s0 = 0, s1 = 0;
    const bool row_samples = y >= samples.y0 && y < samples.y1 && sample_span(fp, y, view.width, s0, s1);
    const glm::vec4* samples_row = nullptr; // indexed by x over [s0, s1)
    Rect& vis = visible[static_cast<std::size_t>(y - work.y0)];
    vis = {view.width, y, 0, y + 1};
    if (row_samples) s0 = std::max(s0, x0), s1 = std::min(s1, x1);
    bool any_sample = false;
    if (row_samples && s0 < s1) {
      thread_local std::vector<glm::vec4> span;
      span.resize(static_cast<std::size_t>(s1 - s0));
      const RowWalk walk(view, geometry, depth, y);
      const VisibleRange shaded =
          shade_span(shader, walk, s0, s1, &seg[static_cast<std::size_t>(y) * view.width + s0], {}, span.data());
      any_sample = !shaded.empty();
      if (any_sample) vis.x0 = shaded.lo, vis.x1 = shaded.hi;
      samples_row = span.data() - s0;
    }
    glm::vec4* out = &buffer.pixels[static_cast<std::size_t>(y) * view.width];
    if (!blur) { // D is the buffer itself; pixels without a sample keep their value
      if (any_sample)
        for (int x = vis.x0; x < vis.x1; ++x)
          out[x] = over == Over::sample_over_buffer ? samples_row[x] + (1.0f - samples_row[x].a) * out[x]
                                                    : out[x] + (1.0f - out[x].a) * samples_row[x];
      return;
    }
    // D is the blurred buffer over the active range and zero elsewhere (nothing reaches it)
    int a0 = tap_rows != nullptr ? std::max(x0, active.x0) : x1,
        a1 = tap_rows != nullptr ? std::min(x1, active.x1) : x1;
    if (a0 >= a1) a0 = a1 = any_sample ? s1 : x1;
    const auto blurred = [&](int p, int q, bool with_samples) {
      if (p < q) blur_y_composite(*tap_rows, p, q, taps, with_samples ? samples_row : nullptr, over, out);
    };
    const int lo = any_sample ? std::max(a0, s0) : a1, hi = any_sample ? std::min(a1, s1) : a1;
    if (lo < hi) {
      blurred(a0, lo, false), blurred(lo, hi, true), blurred(hi, a1, false);
    } else {
      blurred(a0, a1, false);
    }
    if (any_sample) { // samples outside the active range: D = 0, so the pixel becomes S
      for (int x = s0; x < std::min(s1, a0); ++x) out[x] = samples_row[x];
      for (int x = std::max(s0, a1); x < s1; ++x) out[x] = samples_row[x];
    }
  };
  if (blur && !active.empty()) {
    for_each_blurred_row(buffer, work, active, taps, halo, row);
  } else {
    parallel_for(work.y1 - work.y0, k_row_grain, [&](std::int64_t a, std::int64_t b) {
      for (std::int64_t r = a; r < b; ++r) row(work.y0 + static_cast<int>(r), nullptr);
    });
  }
  content = unite(content, active);
  for (const Rect& v : visible) content = unite(content, v);
}

} // namespace

Image composite_no_dof(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry) {
  const View& view = frame.view;
  Image out(view.width, view.height);
  const int count = frame.plan.slice_count();
  std::vector<SliceFootprint> footprints(count);
  for (int k = 0; k < count; ++k) footprints[k] = slice_footprint(view, geometry, frame.plan.depths[k]);
  const FrameBuffersLease buffers;
  const std::vector<float>& seg_all = segment_lengths(frame, (*buffers).seg);
  parallel_for(view.height, k_row_grain, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t yy = a; yy < b; ++yy) {
      const int y = static_cast<int>(yy);
      const float* seg = &seg_all[static_cast<std::size_t>(y) * view.width];
      glm::vec4* row = &out.pixels[static_cast<std::size_t>(y) * view.width];
      int open_lo = 0, open_hi = view.width; // pixels not yet terminated lie in [open_lo, open_hi)
      thread_local std::vector<glm::vec4> span;
      span.resize(static_cast<std::size_t>(view.width));
      // the row's α on its own, for the kernel's termination test (contiguous loads, no gather)
      thread_local std::vector<float> alpha;
      alpha.assign(static_cast<std::size_t>(view.width), 0.0f);
      for (int k = 0; k < count && open_lo < open_hi; ++k) {
        int x0, x1;
        if (!sample_span(footprints[k], y, view.width, x0, x1)) continue;
        x0 = std::max(x0, open_lo), x1 = std::min(x1, open_hi);
        if (x0 >= x1) continue;
        const RowWalk walk(view, geometry, frame.plan.depths[k], y);
        // terminated pixels (α ≥ 0.99) get a zero sample, so they stay as they are
        const VisibleRange shaded =
            shade_span(shader, walk, x0, x1, seg + x0,
                       {&alpha[static_cast<std::size_t>(x0)], 1, k_early_termination_alpha}, span.data());
        for (int x = shaded.lo; x < shaded.hi; ++x) {
          const glm::vec4& s = span[static_cast<std::size_t>(x - x0)];
          if (s.a > 0.0f) {
            row[x] += (1.0f - row[x].a) * s; // A ← A + (1 − A.α)·S
            alpha[static_cast<std::size_t>(x)] = row[x].a;
          }
        }
        while (open_lo < open_hi && row[open_lo].a >= k_early_termination_alpha) ++open_lo;
        while (open_hi > open_lo && row[open_hi - 1].a >= k_early_termination_alpha) --open_hi;
      }
    }
  });
  return out;
}

Image composite_dof(const FrameSetup& frame, int grid, const SampleShader& shader, const VolumeGeometry& geometry) {
  const View& view = frame.view;
  const FrameBuffersLease buffers;
  Image& intermediate = (*buffers).intermediate;
  std::vector<glm::vec4>& halo = (*buffers).halo;
  reuse(intermediate, view, true);
  Image eye(view.width, view.height);
  const int count = frame.plan.slice_count();
  const int first_back = frame.plan.first_back;
  const std::vector<float>& seg = segment_lengths(frame, (*buffers).seg);
  Rect eye_content, intermediate_content;
  for (int k = count - 1; k >= first_back; --k)
    dof_slice(eye, halo, eye_content, frame, k, grid, Set::back, shader, geometry, seg);
  for (int k = 0; k < first_back; ++k)
    dof_slice(intermediate, halo, intermediate_content, frame, k, grid, Set::front, shader, geometry, seg);
  // F = I + (1 − I.α)·E
  for (std::size_t i = 0; i < eye.pixels.size(); ++i)
    eye.pixels[i] = intermediate.pixels[i] + (1.0f - intermediate.pixels[i].a) * eye.pixels[i];
  return eye;
}

} // namespace focal::cpu

#include <focal/backends/cpu/slice_compositor.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <tuple>

#include <focal/backends/cpu/occlusion_field.h>
#include <focal/core/parallel.h>
#include <focal/frame/compositing.h>
#include <focal/frame/pixel_rect.h>
#include <focal/frame/segment_lengths.h>
#include <focal/kernels/back_set_culling.h>
#include <focal/kernels/banded_blur.h>
#include <focal/kernels/grid_blur.h>
#include <focal/kernels/shade_span.h>
#include <focal/kernels/upsample.h>

namespace focal::cpu {

namespace {

constexpr int k_row_grain = 2;
constexpr int k_serial_rows = 4; // rows between two looks at whether the other DOF set is done

// The undilated footprint's span of row y, grown by one pixel: samples outside it are
// outside the box (and shade() checks the box exactly).
bool sample_span(const SliceFootprint& fp, int y, int width, int& x0, int& x1) {
  return fp.row_span(y + 0.5, 1.0, width, x0, x1);
}

enum class Set { front, back };

// Frame-sized buffers kept between frames: allocating them afresh costs page faults every
// frame (docs/performance.md). A pool, not
// thread_local: TBB may start another frame on a thread that waits inside this one.
struct FrameBuffers {
  Image intermediate;
  std::vector<glm::vec4> back_halo, front_halo; ///< for_each_blurred_row's, one per set (they run in parallel)
  std::vector<float> seg;                       ///< segment lengths ℓ_p
  /// Levels 1 … k_max_blur_levels (index L − 1): each set's buffer and the segment lengths
  std::array<Image, k_max_blur_levels> back_levels, front_levels;
  std::array<std::vector<float>, k_max_blur_levels> level_seg;

  std::size_t bytes() const {
    std::size_t pixels = intermediate.pixels.size() + back_halo.size() + front_halo.size(), floats = seg.size();
    for (int i = 0; i < k_max_blur_levels; ++i)
      pixels += back_levels[i].pixels.size() + front_levels[i].pixels.size(), floats += level_seg[i].size();
    return pixels * sizeof(glm::vec4) + floats * sizeof(float);
  }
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
    const std::size_t bytes = buffers->bytes();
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

// A resolution level of a DOF set (SliceFilters::level): its view, segment lengths and buffer.
struct Level {
  View view;
  const std::vector<float>* seg = nullptr;
  Image* buffer = nullptr;
};

// Where one slice of a DOF set works: D = blur(buffer) over the dilated footprint, then
// composite S. Work is limited to the pixels that can change: those whose blur reads the
// buffer's content, and those with a non-zero sample; every other pixel of the footprint has
// D = 0 and S = 0 and stays 0 (exact, no approximation).
struct SliceWork {
  int index = 0;
  double depth = 0.0, dilation = 0.0;
  SliceFootprint fp;
  SliceWalk walk;         ///< at the level the samples are shaded at (sample_level())
  SliceFootprint fine_fp; ///< where that is full resolution below a coarser level: its footprint there
  bool blur = false;
  BlurTaps taps;
  PixelRect active;  ///< pixels whose blur reads content (empty without a blur)
  PixelRect samples; ///< pixels that may have a sample
  PixelRect work;    ///< both
  bool cull = false; ///< back set: skip the samples BackSetCulling masks
};

// One set's slices, in compositing order, into its buffer (the eye buffer for the back set,
// the intermediate buffer for the front set).
class SetTraversal {
public:
  // sets_running: how many of the frame's two traversals have not finished yet
  // levels[L]: level L's view, segment lengths and buffer (levels[0]: the frame's, into
  // which the set ends), as many as the set's slices use
  SetTraversal(const FrameSetup& frame, int grid, Set set, const SampleShader& shader, const VolumeGeometry& geometry,
               std::vector<Level> levels, std::vector<glm::vec4>& halo, const std::atomic<int>& sets_running,
               BackSetCulling* culling, const OcclusionField* occlusion)
      : m_frame(frame), m_grid(grid), m_over(set == Set::back ? Over::sample_over_buffer : Over::buffer_over_sample),
        m_span(shader), m_geometry(geometry), m_levels(std::move(levels)), m_halo(halo), m_sets_running(sets_running),
        m_culling(culling), m_occlusion(occlusion) {}

  // Slices first, first + step, … up to (not including) end. Consecutive slices without a
  // blur go through one row loop together, each row through all of them in order: without a
  // blur a pixel depends on nothing but itself, and the row stays in the cache.
  void run(int first, int end, int step) {
    std::vector<SliceWork> unblurred;
    if (first != end) m_level = m_frame.untilted_filters().level[first];
    for (int k = first; k != end; k += step) {
      if (const int level = m_frame.untilted_filters().level[k]; level < m_level) {
        composite(unblurred); // at the level they were planned for
        unblurred.clear();
        descend(level);
      }
      SliceWork s;
      if (m_culling != nullptr && (s.cull = m_culling->prepare(k)) && m_culling->mask_pending()) {
        // the unblurred run may read the mask this group replaces
        if (std::any_of(unblurred.begin(), unblurred.end(), [](const SliceWork& u) { return u.cull; }))
          composite(unblurred), unblurred.clear();
        m_culling->write_mask();
      }
      if (!blurs(k)) {
        if (plan(k, s)) unblurred.push_back(s);
        continue;
      }
      composite(unblurred); // a blur reads the content they leave
      unblurred.clear();
      if (!plan(k, s)) continue;
      if (s.active.empty()) {
        composite({s});
        continue;
      }
      std::vector<PixelRect> visible(static_cast<std::size_t>(s.work.y1 - s.work.y0));
      for_each_blurred_row(
          buffer(), s.work, s.active, s.taps, m_halo,
          [&](int y, const TapRows* tap_rows) {
            visible[static_cast<std::size_t>(y - s.work.y0)] = row(s, y, tap_rows);
          },
          [&](int r, int& x0, int& x1) { narrow_to_readers(s, r, x0, x1); }, k_band_rows, workers());
      m_content = unite(m_content, s.active);
      for (const PixelRect& v : visible) m_content = unite(m_content, v);
    }
    composite(unblurred);
    descend(0);
  }

private:
  const View& view() const { return m_levels[m_level].view; }
  Image& buffer() const { return *m_levels[m_level].buffer; }
  // full-resolution pixels per pixel of the current level
  double scale() const { return std::ldexp(1.0, m_level); }

  // Upsamples the buffer level by level down to `level` (the finer buffers are still zero).
  void descend(int level) {
    for (; m_level > level; --m_level)
      m_content = upsample_2x(buffer(), m_content, *m_levels[m_level - 1].buffer, workers());
  }

  bool blurs(int k) const { return m_frame.untilted_filters().radius[k] > 0.0 && m_grid > 1; }

  // The threads for one of this set's loops: a share of the pool while the other set runs
  // (on two threads: this one alone, so that neither set's loops wait on or take work from
  // the other thread), all of it once the other set is done.
  int workers() const {
    const int running = std::max(m_sets_running.load(std::memory_order_relaxed), 1);
    return (thread_count() + running - 1) / running;
  }

  // Slice k's work given the buffer's content; false: it has none.
  bool plan(int k, SliceWork& s) const {
    const View& view = this->view();
    s.index = k;
    s.depth = m_frame.plan.depths[k];
    s.fp = slice_footprint(view, m_geometry, s.depth);
    if (s.fp.empty()) return false;
    s.walk = SliceWalk(m_levels[sample_level()].view, m_geometry, s.depth);
    if (sample_level() != m_level) s.fine_fp = slice_footprint(m_levels[0].view, m_geometry, s.depth);
    s.dilation = m_frame.untilted_filters().dilation[k] / scale();
    PixelRect footprint;
    footprint = s.fp.bounds(s.dilation, view.width, view.height);
    s.blur = blurs(k);
    // content at q reaches p = q − offset for offsets in [reach_lo, reach_hi]; without a blur
    // a pixel with no sample keeps its value, so only the samples need work
    const PixelRect& c = m_content;
    if (s.blur) {
      s.taps = make_blur_taps(m_frame.untilted_filters().radius[k] / scale(), m_grid);
      const PixelRect reached{c.x0 - s.taps.reach_hi, c.y0 - s.taps.reach_hi, c.x1 - s.taps.reach_lo,
                              c.y1 - s.taps.reach_lo};
      if (!c.empty()) s.active = intersect(reached, footprint);
    }
    s.samples = s.fp.bounds(1.0, view.width, view.height);
    s.samples = intersect(s.samples, footprint);
    s.work = unite(s.active, s.samples);
    return !s.work.empty();
  }

  // Narrows [x0, x1) to the pixels of x-filtered row r that some row's y pass reads: row y
  // reads its dilated footprint's span (row()), and reads row r only within the taps' vertical
  // reach R of it; the footprint is convex with unit edge normals, so every such span lies in
  // row r's span of the footprint dilated by R more. On an oblique view the footprint is a
  // hexagon far narrower than its bounding rectangle.
  void narrow_to_readers(const SliceWork& s, int r, int& x0, int& x1) const {
    const int reach = std::max(-s.taps.reach_lo, s.taps.reach_hi);
    int a = 0, b = 0;
    if (!s.fp.row_span(r + 0.5, s.dilation + reach + 1.0, view().width, a, b)) a = b = x0;
    x0 = std::max(x0, a), x1 = std::min(x1, b);
  }

  // Slices with no blur reaching content (in order): one row loop, each row through all.
  void composite(const std::vector<SliceWork>& slices) {
    if (slices.empty()) return;
    PixelRect rows;
    for (const SliceWork& s : slices) rows = unite(rows, s.work);
    const int count = rows.y1 - rows.y0;
    std::vector<PixelRect> visible(static_cast<std::size_t>(count));
    const auto composite_row = [&](int r) {
      const int y = rows.y0 + r;
      PixelRect vis;
      for (const SliceWork& s : slices)
        if (y >= s.work.y0 && y < s.work.y1) vis = unite(vis, row(s, y, nullptr));
      visible[static_cast<std::size_t>(r)] = vis;
    };
    // Alone on this thread while the other set runs, a few rows at a time, so that whatever is
    // left when it is done goes to the whole pool (a run of unblurred slices can be most of a set)
    int r = 0;
    while (r < count && workers() == 1)
      for (const int end = std::min(r + k_serial_rows, count); r < end; ++r) composite_row(r);
    const int first = r, chunks = (count - first + k_row_grain - 1) / k_row_grain;
    parallel_for_each(
        chunks,
        [&](std::int64_t c) {
          const int r0 = first + static_cast<int>(c) * k_row_grain;
          for (int rr = r0; rr < std::min(r0 + k_row_grain, count); ++rr) composite_row(rr);
        },
        workers());
    for (const PixelRect& v : visible) m_content = unite(m_content, v);
  }

  // The level whose pixels the samples are shaded at: full resolution, unless
  // render.coarse_shading lets a coarser level shade its own (occlusion planes are read at
  // full resolution)
  int sample_level() const { return m_frame.coarse_shading && m_occlusion == nullptr ? m_level : 0; }

  // Samples [x0, x1) of row y at sample_level() into out[0 … x1 − x0) (zero where nothing is
  // seen), occlusion applied; returns the visible ones.
  VisibleRange shade(const SliceWork& s, int y, int x0, int x1, glm::vec4* out) const {
    const Level& level = m_levels[sample_level()];
    const SkipTest skip = s.cull ? m_culling->skip(y, x0) : SkipTest{};
    const VisibleRange shaded =
        m_span(s.walk.row(y), x0, x1, &(*level.seg)[static_cast<std::size_t>(y) * level.view.width + x0], skip, out);
    if (!shaded.empty() && m_occlusion != nullptr)
      m_occlusion->attenuate(s.index, y, shaded.lo, shaded.hi, out + (shaded.lo - x0));
    return shaded;
  }

  // The same for pixels [x0, x1) of row y of the current coarser level: each the mean of the
  // block of full-resolution samples it covers (docs/design.md §4, "Levels").
  VisibleRange shade_coarse(const SliceWork& s, int y, int x0, int x1, glm::vec4* out) const {
    const View& fine = m_levels[0].view;
    const int block = 1 << m_level;
    const float weight = 1.0f / static_cast<float>(block * block);
    std::fill(out, out + (x1 - x0), glm::vec4(0.0f));
    thread_local std::vector<glm::vec4> fine_span;
    fine_span.resize(static_cast<std::size_t>(x1 - x0) * block);
    int lo = x1, hi = x0;
    for (int yf = y * block; yf < std::min((y + 1) * block, fine.height); ++yf) {
      int f0 = 0, f1 = 0;
      if (!sample_span(s.fine_fp, yf, fine.width, f0, f1)) continue;
      f0 = std::max(f0, x0 * block), f1 = std::min(f1, x1 * block);
      if (f0 >= f1) continue;
      const VisibleRange v = shade(s, yf, f0, f1, fine_span.data());
      for (int x = v.lo; x < v.hi; ++x) out[x / block - x0] += weight * fine_span[static_cast<std::size_t>(x - f0)];
      if (!v.empty()) lo = std::min(lo, v.lo / block), hi = std::max(hi, (v.hi - 1) / block + 1);
    }
    return lo < hi ? VisibleRange{lo, hi} : VisibleRange{};
  }

  // Row y of slice s: its samples first, as one span, then the y pass (tap rows: x-filtered,
  // where the row is active) composited with them. Returns the row's non-zero samples.
  PixelRect row(const SliceWork& s, int y, const TapRows* tap_rows) {
    const View& view = this->view();
    PixelRect vis{view.width, y, 0, y + 1};
    int x0, x1;
    if (!s.fp.row_span(y + 0.5, s.dilation, view.width, x0, x1)) return {};
    x0 = std::max(x0, s.work.x0), x1 = std::min(x1, s.work.x1);
    int s0 = 0, s1 = 0;
    const bool row_samples = y >= s.samples.y0 && y < s.samples.y1 && sample_span(s.fp, y, view.width, s0, s1);
    const glm::vec4* samples_row = nullptr; // indexed by x over [s0, s1)
    if (row_samples) s0 = std::max(s0, x0), s1 = std::min(s1, x1);
    bool any_sample = false;
    if (row_samples && s0 < s1) {
      thread_local std::vector<glm::vec4> span;
      span.resize(static_cast<std::size_t>(s1 - s0));
      const VisibleRange shaded =
          sample_level() == m_level ? shade(s, y, s0, s1, span.data()) : shade_coarse(s, y, s0, s1, span.data());
      any_sample = !shaded.empty();
      if (any_sample) vis.x0 = shaded.lo, vis.x1 = shaded.hi;
      samples_row = span.data() - s0;
    }
    glm::vec4* out = &buffer().pixels[static_cast<std::size_t>(y) * view.width];
    if (!s.blur) { // D is the buffer itself; pixels without a sample keep their value
      if (any_sample) composite_span(samples_row + vis.x0, vis.x1 - vis.x0, m_over, out + vis.x0);
      return any_sample ? vis : PixelRect{};
    }
    // D is the blurred buffer over the active range and zero elsewhere (nothing reaches it)
    int a0 = tap_rows != nullptr ? std::max(x0, s.active.x0) : x1,
        a1 = tap_rows != nullptr ? std::min(x1, s.active.x1) : x1;
    if (a0 >= a1) a0 = a1 = any_sample ? s1 : x1;
    const auto blurred = [&](int p, int q, bool with_samples) {
      if (p < q) blur_y_composite(*tap_rows, p, q, s.taps, with_samples ? samples_row : nullptr, m_over, out);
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
    return any_sample ? vis : PixelRect{};
  }

  const FrameSetup& m_frame;
  int m_grid;
  Over m_over;
  SpanShader m_span;
  const VolumeGeometry& m_geometry;
  std::vector<Level> m_levels;
  int m_level = 0; ///< the current level (index into m_levels)
  std::vector<glm::vec4>& m_halo;
  const std::atomic<int>& m_sets_running;
  BackSetCulling* m_culling; ///< back set: what it may skip, or nullptr
  const OcclusionField* m_occlusion;
  PixelRect m_content; ///< bounds the buffer's non-zero pixels
};

} // namespace

Image composite_no_dof(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry,
                       const OcclusionField* occlusion) {
  const View& view = frame.view;
  Image out(view.width, view.height);
  const int count = frame.plan.slice_count();
  std::vector<SliceFootprint> footprints(count);
  std::vector<SliceWalk> walks(count);
  for (int k = 0; k < count; ++k) {
    footprints[k] = slice_footprint(view, geometry, frame.plan.depths[k]);
    walks[k] = SliceWalk(view, geometry, frame.plan.depths[k]);
  }
  const SpanShader span_shader(shader);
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
        // terminated pixels (α ≥ k_early_termination_alpha) get a zero sample, so they stay as they are
        const VisibleRange shaded =
            span_shader(walks[k].row(y), x0, x1, seg + x0,
                        {&alpha[static_cast<std::size_t>(x0)], 1, k_early_termination_alpha}, span.data());
        if (shaded.empty()) continue; // (then lo may lie left of x0)
        if (occlusion != nullptr)
          occlusion->attenuate(k, y, shaded.lo, shaded.hi, &span[static_cast<std::size_t>(shaded.lo - x0)]);
        // A ← A + (1 − A.α)·S (A unchanged where S = 0)
        composite_span(&span[static_cast<std::size_t>(shaded.lo - x0)], shaded.hi - shaded.lo, Over::buffer_over_sample,
                       row + shaded.lo);
        for (int x = shaded.lo; x < shaded.hi; ++x) alpha[static_cast<std::size_t>(x)] = row[x].a;
        while (open_lo < open_hi && row[open_lo].a >= k_early_termination_alpha) ++open_lo;
        while (open_hi > open_lo && row[open_hi - 1].a >= k_early_termination_alpha) --open_hi;
      }
    }
  });
  return out;
}

Image composite_dof(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry,
                    const OcclusionField* occlusion) {
  const int grid = frame.grid;
  const View& view = frame.view;
  const FrameBuffersLease buffers;
  Image& intermediate = (*buffers).intermediate;
  std::vector<glm::vec4>& back_halo = (*buffers).back_halo;
  std::vector<glm::vec4>& front_halo = (*buffers).front_halo;
  reuse(intermediate, view, true);
  Image eye(view.width, view.height);
  const int count = frame.plan.slice_count();
  const int first_back = frame.plan.first_back;
  const std::vector<float>& seg = segment_lengths(frame, (*buffers).seg);
  // The two sets write different buffers, so they run in parallel: while both run, each
  // thread sweeps its own set's slices mostly alone (no band boundary, no rows shared with
  // the other core); the one done first joins the other's loops (docs/performance.md).
  // the coarser levels the sets start at (their first slices'): views, segment lengths, buffers
  const std::vector<int>& level = frame.untilted_filters().level;
  const int back_top = first_back < count ? level[count - 1] : 0, front_top = first_back > 0 ? level[0] : 0;
  std::vector<Level> back_levels{{view, &seg, &eye}}, front_levels{{view, &seg, &intermediate}};
  View coarse = view;
  for (int l = 1; l <= std::max(back_top, front_top); ++l) {
    coarse = coarse.halved();
    const std::vector<float>* level_seg = &segment_lengths(coarse, frame.plan.delta, (*buffers).level_seg[l - 1]);
    for (auto [top, list, images] : {std::tuple{back_top, &back_levels, &(*buffers).back_levels},
                                     std::tuple{front_top, &front_levels, &(*buffers).front_levels}}) {
      if (l > top) continue;
      Image& image = (*images)[static_cast<std::size_t>(l - 1)];
      reuse(image, coarse, true);
      list->push_back({coarse, level_seg, &image});
    }
  }
  std::atomic<int> sets_running{2};
  const auto traverse = [&](Set set, std::vector<Level> levels, std::vector<glm::vec4>& halo, int first, int end,
                            int step, BackSetCulling* culling) {
    SetTraversal(frame, grid, set, shader, geometry, std::move(levels), halo, sets_running, culling, occlusion)
        .run(first, end, step);
    sets_running.fetch_sub(1, std::memory_order_relaxed);
  };
  parallel_invoke(
      [&] {
        // the pre-pass runs on the back set's share of the threads, beside the front set
        std::optional<BackSetCulling> culling;
        if (frame.cull_occluded && first_back < count) culling.emplace(frame, SpanShader(shader), geometry, seg);
        traverse(Set::back, back_levels, back_halo, count - 1, first_back - 1, -1,
                 culling && culling->enabled() ? &*culling : nullptr);
      },
      [&] { traverse(Set::front, front_levels, front_halo, 0, first_back, 1, nullptr); });
  // F = I + (1 − I.α)·E
  parallel_for(static_cast<std::int64_t>(eye.pixels.size()), 4096, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t i = a; i < b; ++i)
      eye.pixels[i] = intermediate.pixels[i] + (1.0f - intermediate.pixels[i].a) * eye.pixels[i];
  });
  return eye;
}

} // namespace focal::cpu

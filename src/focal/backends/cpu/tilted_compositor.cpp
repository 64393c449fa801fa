// The two-set DOF traversal under a tilted plane of focus (docs/design.md §4.6): every slice
// may belong to both sets, each on its own side of a line in the image, and blurs with a
// radius that varies across the image. Rows are cut into segments of 8 to 64 pixels that
// share one radius (the radius at the segment's centre), so both passes keep the SIMD
// kernels of the fronto-parallel traversal.
#include <algorithm>
#include <cmath>

#include <focal/backends/cpu/slice_compositor.h>
#include <focal/core/parallel.h>
#include <focal/frame/segment_lengths.h>
#include <focal/kernels/banded_blur.h>
#include <focal/kernels/grid_blur.h>
#include <focal/kernels/shade_span.h>

namespace focal::cpu {

namespace {

// Pixels of a row that share one blur radius (the radius at the segment's centre): as many as
// keep the radius within k_segment_tolerance of its value across the segment, 8 to 64.
constexpr int k_max_segment = 64, k_min_segment = 8;
constexpr double k_segment_tolerance = 0.01;          // pixels,
constexpr double k_segment_relative_tolerance = 0.02; // plus this fraction of the radius

// [x0, x1) ∩ {x : side·(L(x, y) − inv) ≥ 0} (> 0 where strict): an interval, since L is affine.
void clip_to_side(const InverseDepthField& l, int side, double inv, bool strict, int y, int& x0, int& x1) {
  const double c = side * (l.l00 + l.ly * y - inv), m = side * l.lx;
  if (m == 0.0) {
    if (!(c > 0.0 || (c == 0.0 && !strict))) x1 = x0;
    return;
  }
  const double root = std::clamp(-c / m, -1e9, 1e9); // g(root) = 0, g increasing where m > 0
  if (m > 0.0) {
    x0 = std::max(x0, static_cast<int>(strict ? std::floor(root) + 1.0 : std::ceil(root)));
  } else {
    x1 = std::min(x1, static_cast<int>(strict ? std::ceil(root) : std::floor(root) + 1.0));
  }
  if (x1 < x0) x1 = x0;
}

// The bounds of the pixels of `r` on the side where side·(L − inv) ≥ 0 (> 0 where strict).
PixelRect side_bounds(const InverseDepthField& l, int side, double inv, bool strict, PixelRect r) {
  PixelRect out;
  for (int y = r.y0; y < r.y1; ++y) {
    int x0 = r.x0, x1 = r.x1;
    clip_to_side(l, side, inv, strict, y, x0, x1);
    if (x0 < x1) out = unite(out, {x0, y, x1, y + 1});
  }
  return out;
}

class TiltedTraversal {
public:
  TiltedTraversal(const FrameSetup& frame, const TiltedSet& set, const SampleShader& shader,
                  const VolumeGeometry& geometry, const std::vector<float>& seg, Image& buffer)
      : m_frame(frame), m_filters(frame.tilted_filters()), m_set(set),
        m_over(set.side > 0 ? Over::sample_over_buffer : Over::buffer_over_sample), m_span(shader),
        m_geometry(geometry), m_seg(seg), m_buffer(buffer) {}

  // The set's slices in order. Consecutive slices whose blur reaches no content go through
  // one row loop together, each row through all of them in order (as in slice_compositor.cpp).
  void run() {
    std::vector<SliceWork> run;
    for (const TiltedSlice& t : m_set.slices) {
      if (t.blur) { // a blur reads the content the run leaves
        composite(run);
        run.clear();
      }
      SliceWork w;
      if (!plan(t, w)) continue;
      if (w.active.empty()) {
        run.push_back(std::move(w));
      } else {
        blur(w);
      }
    }
    composite(run);
  }

private:
  struct SliceWork {
    TiltedSlice t;
    SliceFootprint fp;
    SliceWalk walk;
    double dilation = 0.0;
    PixelRect area;    ///< the dilated footprint's bounds
    PixelRect samples; ///< rows and columns that may take a sample
    PixelRect active;  ///< where the blur reads content (empty: no blur to do)
    BlurTaps reach;    ///< the taps of the slice's largest radius: how far its blur reads
  };

  bool plan(const TiltedSlice& t, SliceWork& w) const {
    const View& view = m_frame.view;
    const double depth = m_frame.plan.depths[t.k];
    w.t = t;
    w.fp = slice_footprint(view, m_geometry, depth);
    if (w.fp.empty()) return false;
    w.walk = SliceWalk(view, m_geometry, depth);
    // the footprint dilated by the largest CoC over it (the paper's scaled proxy geometry)
    w.dilation = m_filters.dilation(m_set, t, w.fp, view.width, view.height);
    // only the pixels on this set's side of the split (the samples) or of the blur's side change
    const double blur_side_inv = m_filters.mode == DofMode::paper ? t.inv_depth : t.blur_inv_depth;
    w.area = w.fp.bounds(w.dilation, view.width, view.height);
    w.area = t.blur ? side_bounds(m_filters.field, m_set.side, blur_side_inv, false, w.area)
                    : side_bounds(m_filters.field, m_set.side, t.inv_depth, m_set.side < 0, w.area);
    w.samples = t.samples ? side_bounds(m_filters.field, m_set.side, t.inv_depth, m_set.side < 0,
                                        intersect(w.fp.bounds(1.0, view.width, view.height), w.area))
                          : PixelRect{};
    if (t.blur && !m_content.empty()) {
      set_blur_taps(w.reach, m_filters.max_radius(m_set, t, w.area), m_filters.grid);
      const BlurTaps& reach = w.reach;
      // content at q reaches p = q − offset for offsets in [reach_lo, reach_hi]
      const PixelRect& c = m_content;
      w.active = intersect({c.x0 - reach.reach_hi, c.y0 - reach.reach_hi, c.x1 - reach.reach_lo, c.y1 - reach.reach_lo},
                           w.area);
    }
    return !w.area.empty() && (!w.samples.empty() || !w.active.empty());
  }

  double radius_at(const TiltedSlice& t, double x, int y) const {
    return m_filters.radius(m_set, t, m_filters.field.at(x, y));
  }

  // The segment length for row y of slice t over [x0, x1): the radius is affine (paper) or
  // close to it (calibrated) along the row, so its slope is measured once.
  int segment_length(const TiltedSlice& t, int x0, int x1, int y) const {
    const int span = std::min(k_max_segment, std::max(x1 - x0 - 1, 1));
    const double r0 = radius_at(t, x0, y), r1 = radius_at(t, x0 + span, y);
    const double slope = std::abs(r1 - r0) / span;
    const double tolerance = k_segment_tolerance + k_segment_relative_tolerance * std::max(r0, r1);
    int length = k_max_segment;
    while (length > k_min_segment && slope * 0.5 * length > tolerance) length /= 2;
    return length;
  }

  // The samples of row y of slice w on this set's side within [x0, x1) into `span`, whose
  // first pixel is x = base; returns the pixels that may be non-zero (empty: none).
  PixelRect shade_row(const SliceWork& w, int y, int x0, int x1, std::vector<glm::vec4>& span, int& base) const {
    const int width = m_frame.view.width;
    if (w.samples.empty() || y < w.samples.y0 || y >= w.samples.y1) return {};
    int s0 = 0, s1 = 0;
    if (!w.fp.row_span(y + 0.5, 1.0, width, s0, s1)) return {};
    s0 = std::max(s0, x0), s1 = std::min(s1, x1);
    clip_to_side(m_filters.field, m_set.side, w.t.inv_depth, m_set.side < 0, y, s0, s1);
    if (s0 >= s1) return {};
    span.resize(static_cast<std::size_t>(s1 - s0));
    base = s0;
    const VisibleRange shaded =
        m_span(w.walk.row(y), s0, s1, &m_seg[static_cast<std::size_t>(y) * width + s0], {}, span.data());
    if (shaded.empty()) return {};
    return {std::max(s0, shaded.lo), y, std::min(s1, shaded.hi), y + 1};
  }

  // Slices without a blur reaching content: D is the buffer itself, so a row only takes the samples.
  void composite(const std::vector<SliceWork>& run) {
    if (run.empty()) return;
    PixelRect rows;
    for (const SliceWork& w : run) rows = unite(rows, w.samples);
    if (rows.empty()) return;
    const int width = m_frame.view.width;
    std::vector<PixelRect> visible(static_cast<std::size_t>(rows.y1 - rows.y0));
    parallel_for(rows.y1 - rows.y0, 2, [&](std::int64_t lo, std::int64_t hi) {
      thread_local std::vector<glm::vec4> span;
      for (std::int64_t r = lo; r < hi; ++r) {
        const int y = rows.y0 + static_cast<int>(r);
        glm::vec4* out = &m_buffer.pixels[static_cast<std::size_t>(y) * width];
        PixelRect vis;
        for (const SliceWork& w : run) {
          int x0 = 0, x1 = 0;
          if (!w.fp.row_span(y + 0.5, w.dilation, width, x0, x1)) continue;
          int base = 0;
          const PixelRect v = shade_row(w, y, x0, x1, span, base);
          if (v.empty()) continue;
          composite_span(span.data() + (v.x0 - base), v.x1 - v.x0, m_over, out + v.x0);
          vis = unite(vis, v);
        }
        visible[static_cast<std::size_t>(r)] = vis;
      }
    });
    for (const PixelRect& v : visible) m_content = unite(m_content, v);
  }

  // A slice whose blur reaches content: banded x and y passes over its active pixels with the
  // radius of each segment, composited with its samples.
  void blur(const SliceWork& w) {
    const View& view = m_frame.view;
    const int width = view.width, height = view.height;
    const TiltedSlice& t = w.t;
    const double blur_side_inv = m_filters.mode == DofMode::paper ? t.inv_depth : t.blur_inv_depth;
    const PixelRect active = w.active;
    const PixelRect rows = unite(active, w.samples);
    std::vector<PixelRect> visible(static_cast<std::size_t>(rows.y1 - rows.y0));
    // Row y: samples on this set's side; D from the tap rows over the active pixels on the
    // blur's side; pixels outside the dilated footprint or beyond that side keep their value.
    const auto composite_row = [&](int y, const auto* row_of) {
      int x0 = 0, x1 = 0;
      if (!w.fp.row_span(y + 0.5, w.dilation, width, x0, x1)) return;
      thread_local std::vector<glm::vec4> span;
      int base = 0;
      const PixelRect vis = shade_row(w, y, x0, x1, span, base);
      int s0 = vis.x0, s1 = vis.x1;
      if (vis.empty()) s0 = s1 = x0;
      const glm::vec4* samples = vis.empty() ? nullptr : span.data() - base; // indexed by x over [s0, s1)
      visible[static_cast<std::size_t>(y - rows.y0)] = vis;
      glm::vec4* out = &m_buffer.pixels[static_cast<std::size_t>(y) * width];
      int b0 = std::max(x0, active.x0), b1 = std::min(x1, active.x1);
      if (row_of != nullptr) clip_to_side(m_filters.field, m_set.side, blur_side_inv, false, y, b0, b1);
      if (row_of == nullptr || b0 >= b1) b0 = b1 = s1;
      // samples outside the blurred pixels: D is the buffer
      if (s0 < std::min(s1, b0)) composite_span(samples + s0, std::min(s1, b0) - s0, m_over, out + s0);
      if (std::max(s0, b1) < s1)
        composite_span(samples + std::max(s0, b1), s1 - std::max(s0, b1), m_over, out + std::max(s0, b1));
      if (b0 >= b1) return;
      thread_local BlurTaps taps;
      const int length = segment_length(t, b0, b1, y);
      for (int a = b0; a < b1; a += length) {
        const int b = std::min(a + length, b1);
        const int p = std::clamp(s0, a, b), q = std::clamp(s1, p, b); // the samples in [a, b)
        const double r = radius_at(t, a + 0.5 * (length - 1), y);
        if (r <= 0.0) {
          if (p < q) composite_span(samples + p, q - p, m_over, out + p);
          continue;
        }
        set_blur_taps(taps, r, m_filters.grid);
        const TapRows tap = tap_rows(y, height, taps, *row_of);
        blur_y_composite(tap, a, p, taps, nullptr, m_over, out);
        blur_y_composite(tap, p, q, taps, samples, m_over, out);
        blur_y_composite(tap, q, b, taps, nullptr, m_over, out);
      }
    };
    const BlurTaps& reach = w.reach;
    const auto filter = [&](int y, glm::vec4* out) {
      const glm::vec4* row = &m_buffer.pixels[static_cast<std::size_t>(y) * width];
      thread_local BlurTaps taps;
      const int length = segment_length(t, active.x0, active.x1, y);
      for (int a = active.x0; a < active.x1; a += length) {
        const int b = std::min(a + length, active.x1);
        const double r = radius_at(t, a + 0.5 * (length - 1), y);
        if (r <= 0.0) {
          std::copy(row + a, row + b, out + a);
          continue;
        }
        set_blur_taps(taps, r, m_filters.grid);
        blur_row_x(row, width, out, a, b, taps);
      }
    };
    for_each_filtered_row(m_buffer, rows, active, -reach.reach_lo, reach.reach_hi, m_halo, filter, composite_row);
    m_content = unite(m_content, active);
    for (const PixelRect& v : visible) m_content = unite(m_content, v);
  }

  const FrameSetup& m_frame;
  const TiltedFilters& m_filters;
  const TiltedSet& m_set;
  Over m_over;
  SpanShader m_span;
  const VolumeGeometry& m_geometry;
  const std::vector<float>& m_seg;
  Image& m_buffer;
  std::vector<glm::vec4> m_halo;
  PixelRect m_content; ///< bounds the buffer's non-zero pixels
};

} // namespace

Image composite_dof_tilted(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry) {
  const View& view = frame.view;
  Image eye(view.width, view.height), intermediate(view.width, view.height);
  std::vector<float> seg_storage;
  const std::vector<float>& seg = segment_lengths(frame, seg_storage);
  parallel_invoke(
      [&] { TiltedTraversal(frame, frame.tilted_filters().back, shader, geometry, seg, eye).run(); },
      [&] { TiltedTraversal(frame, frame.tilted_filters().front, shader, geometry, seg, intermediate).run(); });
  // F = I + (1 − I.α)·E
  parallel_for(static_cast<std::int64_t>(eye.pixels.size()), 4096, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t i = a; i < b; ++i)
      eye.pixels[i] = intermediate.pixels[i] + (1.0f - intermediate.pixels[i].a) * eye.pixels[i];
  });
  return eye;
}

} // namespace focal::cpu

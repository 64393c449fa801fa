// The two-set DOF traversal under a tilted plane of focus (docs/design.md §4.6): every slice
// may belong to both sets, each on its own side of a line in the image, and blurs with a
// radius that varies across the image. Rows are cut into segments of k_segment pixels that
// share one radius (the radius at the segment's centre), so both passes keep the SIMD
// kernels of the fronto-parallel traversal.
#include <algorithm>
#include <cmath>

#include <focal/backends/cpu/banded_blur.h>
#include <focal/backends/cpu/grid_blur.h>
#include <focal/backends/cpu/segment_lengths.h>
#include <focal/backends/cpu/shade_span.h>
#include <focal/backends/cpu/slice_compositor.h>
#include <focal/core/parallel.h>

namespace focal::cpu {

namespace {

// pixels of a row that share one blur radius: the radius is affine in the pixel, so it changes
// by at most 8·|∂ρ/∂x| inside a segment (under 2 % of ρ for a plane tilted 60°)
constexpr int k_segment = 16;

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

class TiltedTraversal {
public:
  TiltedTraversal(const FrameSetup& frame, const TiltedSet& set, const SampleShader& shader,
                  const VolumeGeometry& geometry, const std::vector<float>& seg, Image& buffer)
      : m_frame(frame), m_filters(frame.tilted), m_set(set),
        m_over(set.side > 0 ? Over::sample_over_buffer : Over::buffer_over_sample), m_span(shader),
        m_geometry(geometry), m_seg(seg), m_buffer(buffer) {}

  void run() {
    for (const TiltedSlice& t : m_set.slices) slice(t);
  }

private:
  double radius_at(const TiltedSlice& t, int x, int y) const {
    return m_filters.radius(m_set, t, m_filters.field.at(x + 0.5 * (k_segment - 1), y));
  }

  void slice(const TiltedSlice& t) {
    const View& view = m_frame.view;
    const int width = view.width, height = view.height;
    const double depth = m_frame.plan.depths[t.k];
    const SliceFootprint fp = slice_footprint(view, m_geometry, depth);
    if (fp.empty()) return;
    const SliceWalk walk(view, m_geometry, depth);
    // the footprint dilated by the largest CoC over it (the paper's scaled proxy geometry)
    const double dilation = m_filters.dilation(m_set, t, fp, width, height);
    const PixelRect area = fp.bounds(dilation, width, height);
    if (area.empty()) return;
    const bool strict = m_set.side < 0;
    const double blur_side_inv = m_filters.mode == DofMode::paper ? t.inv_depth : t.blur_inv_depth;
    // Row y of the slice: samples on this set's side, then, where it blurs, D from the tap
    // rows; pixels outside the dilated footprint or beyond the blur's side keep their value.
    const auto composite_row = [&](int y, const auto* row_of) {
      int x0 = 0, x1 = 0;
      if (!fp.row_span(y + 0.5, dilation, width, x0, x1)) return;
      int s0 = x0, s1 = x1;
      if (!fp.row_span(y + 0.5, 1.0, width, s0, s1)) s0 = s1 = x0;
      s0 = std::max(s0, x0), s1 = std::min(s1, x1);
      clip_to_side(m_filters.field, m_set.side, t.inv_depth, strict, y, s0, s1);
      thread_local std::vector<glm::vec4> span;
      const glm::vec4* samples = nullptr; // indexed by x over [s0, s1)
      if (s0 < s1) {
        span.resize(static_cast<std::size_t>(s1 - s0));
        const VisibleRange shaded =
            m_span(walk.row(y), s0, s1, &m_seg[static_cast<std::size_t>(y) * width + s0], {}, span.data());
        if (shaded.empty()) {
          s0 = s1 = x0;
        } else {
          samples = span.data() - s0;
          s0 = std::max(s0, shaded.lo), s1 = std::min(s1, shaded.hi);
        }
      }
      glm::vec4* out = &m_buffer.pixels[static_cast<std::size_t>(y) * width];
      if (row_of == nullptr) { // no blur: D is the buffer itself
        if (s0 < s1) composite_span(samples + s0, s1 - s0, m_over, out + s0);
        return;
      }
      clip_to_side(m_filters.field, m_set.side, blur_side_inv, false, y, x0, x1);
      x0 = std::min(x0, s0 < s1 ? s0 : x0), x1 = std::max(x1, s0 < s1 ? s1 : x1);
      thread_local BlurTaps taps;
      for (int a = x0; a < x1; a += k_segment) {
        const int b = std::min(a + k_segment, x1);
        const int p = std::clamp(s0, a, b), q = std::clamp(s1, p, b); // the samples in [a, b)
        const double r = radius_at(t, a, y);
        if (r <= 0.0) {
          if (p < q) composite_span(samples + p, q - p, m_over, out + p);
          continue;
        }
        set_blur_taps(taps, r, m_filters.grid);
        const TapRows rows = tap_rows(y, height, taps, *row_of);
        blur_y_composite(rows, a, p, taps, nullptr, m_over, out);
        blur_y_composite(rows, p, q, taps, samples, m_over, out);
        blur_y_composite(rows, q, b, taps, nullptr, m_over, out);
      }
    };
    if (!t.blur) {
      const PixelRect rows = fp.bounds(1.0, width, height);
      parallel_for(rows.y1 - rows.y0, 2, [&](std::int64_t lo, std::int64_t hi) {
        for (std::int64_t r = lo; r < hi; ++r) {
          using None = const glm::vec4* (*)(int);
          composite_row(rows.y0 + static_cast<int>(r), static_cast<const None*>(nullptr));
        }
      });
      return;
    }
    BlurTaps reach;
    set_blur_taps(reach, m_filters.max_radius(m_set, t, area), m_filters.grid);
    const auto filter = [&](int y, glm::vec4* out) {
      const glm::vec4* row = &m_buffer.pixels[static_cast<std::size_t>(y) * width];
      thread_local BlurTaps taps;
      for (int a = area.x0; a < area.x1; a += k_segment) {
        const int b = std::min(a + k_segment, area.x1);
        const double r = radius_at(t, a, y);
        if (r <= 0.0) {
          std::copy(row + a, row + b, out + a);
          continue;
        }
        set_blur_taps(taps, r, m_filters.grid);
        blur_row_x(row, width, out, a, b, taps);
      }
    };
    std::vector<glm::vec4>& halo = m_halo;
    for_each_filtered_row(m_buffer, area, area, -reach.reach_lo, reach.reach_hi, halo, filter, composite_row);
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
};

} // namespace

Image composite_dof_tilted(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry) {
  const View& view = frame.view;
  Image eye(view.width, view.height), intermediate(view.width, view.height);
  std::vector<float> seg_storage;
  const std::vector<float>& seg = segment_lengths(frame, seg_storage);
  parallel_invoke([&] { TiltedTraversal(frame, frame.tilted.back, shader, geometry, seg, eye).run(); },
                  [&] { TiltedTraversal(frame, frame.tilted.front, shader, geometry, seg, intermediate).run(); });
  // F = I + (1 − I.α)·E
  parallel_for(static_cast<std::int64_t>(eye.pixels.size()), 4096, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t i = a; i < b; ++i)
      eye.pixels[i] = intermediate.pixels[i] + (1.0f - intermediate.pixels[i].a) * eye.pixels[i];
  });
  return eye;
}

} // namespace focal::cpu

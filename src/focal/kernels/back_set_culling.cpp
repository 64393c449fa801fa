#include <focal/kernels/back_set_culling.h>

#include <algorithm>
#include <cmath>

#include <focal/core/parallel.h>
#include <focal/frame/slice_walk.h>
#include <focal/kernels/blur_taps.h>

namespace focal {

double blur_spread_variance(double radius, int grid) {
  if (radius <= 0.0 || grid <= 1) return 0.0;
  const BlurTaps taps = make_blur_taps(radius, grid);
  const double w = taps.inv_n;
  double mean = 0.0, square = 0.0;
  for (std::size_t i = 0; i < taps.offset.size(); ++i) {
    const double o = taps.offset[i], f = taps.frac[i];
    mean += w * ((1.0 - f) * o + f * (o + 1.0));
    square += w * ((1.0 - f) * o * o + f * (o + 1.0) * (o + 1.0));
  }
  return square - mean * mean;
}

namespace {

// Grids of cells, x fastest.
struct CellGrid {
  int w = 0, h = 0;
  std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * w + x; }
};

// map ← map max-filtered over 3×3 cells: a pixel lies between the samples of its cell's neighbours.
void max3(const CellGrid& g, std::vector<float>& map) {
  std::vector<float> tmp(map.size());
  for (int y = 0; y < g.h; ++y)
    for (int x = 0; x < g.w; ++x)
      tmp[g.at(x, y)] =
          std::max({map[g.at(std::max(x - 1, 0), y)], map[g.at(x, y)], map[g.at(std::min(x + 1, g.w - 1), y)]});
  for (int y = 0; y < g.h; ++y)
    for (int x = 0; x < g.w; ++x)
      map[g.at(x, y)] =
          std::max({tmp[g.at(x, std::max(y - 1, 0))], tmp[g.at(x, y)], tmp[g.at(x, std::min(y + 1, g.h - 1))]});
}

// One box pass of radius r along a line of n values `stride` apart, edges extended.
void box_line(float* v, int n, std::ptrdiff_t stride, int r, std::vector<float>& scratch) {
  scratch.resize(static_cast<std::size_t>(n + 2 * r + 1));
  // prefix sums of the extended line
  scratch[0] = 0.0f;
  for (int i = -r; i < n + r; ++i)
    scratch[static_cast<std::size_t>(i + r + 1)] =
        scratch[static_cast<std::size_t>(i + r)] + v[std::clamp(i, 0, n - 1) * stride];
  const float inv = 1.0f / static_cast<float>(2 * r + 1);
  for (int i = 0; i < n; ++i)
    v[i * stride] = (scratch[static_cast<std::size_t>(i + 2 * r + 1)] - scratch[static_cast<std::size_t>(i)]) * inv;
}

// map ← map blurred by a Gaussian of standard deviation sigma (cells): three box passes per
// axis whose variances add up to σ².
void gaussian(const CellGrid& g, std::vector<float>& map, double sigma) {
  const int r = static_cast<int>(std::lround((std::sqrt(4.0 * sigma * sigma + 1.0) - 1.0) / 2.0));
  if (r <= 0) return;
  std::vector<float> scratch;
  for (int pass = 0; pass < 3; ++pass) {
    for (int y = 0; y < g.h; ++y) box_line(&map[g.at(0, y)], g.w, 1, r, scratch);
    for (int x = 0; x < g.w; ++x) box_line(&map[g.at(x, 0)], g.h, g.w, r, scratch);
  }
}

} // namespace

// The pre-pass's shading: the shader without lighting along a row of pixels (every step-th
// pixel from x_off, on pixel row y), slice by slice.
class BackSetCulling::PrePass {
public:
  static constexpr int c = k_cull_cell, off = k_cull_cell / 2;

  /// Pixels x_off + i·step, i ∈ [0, n), of pixel row y.
  struct Columns {
    int y = 0, x_off = 0, step = 1, n = 0;
  };

  PrePass(const FrameSetup& frame, const SpanShader& span, const VolumeGeometry& geometry,
          const std::vector<float>& seg)
      : m_footprints(static_cast<std::size_t>(frame.plan.slice_count())), m_walks(m_footprints.size()),
        m_width(frame.view.width), m_seg(seg), m_unlit(span.opacity_only()),
        m_cells_x(m_width > off ? (m_width - 1 - off) / c + 1 : 0) {
    for (int k = 0; k < frame.plan.slice_count(); ++k) {
      m_footprints[static_cast<std::size_t>(k)] = slice_footprint(frame.view, geometry, frame.plan.depths[k]);
      m_walks[static_cast<std::size_t>(k)] = SliceWalk(frame.view, geometry, frame.plan.depths[k]);
    }
  }

  int width() const { return m_width; }
  /// Cells whose centre pixel is in the image, on each cell row.
  int cells_x() const { return m_cells_x; }
  /// The centre pixel of each cell of cell row cy.
  Columns centres(int cy) const { return {cy * c + off, off, c, m_cells_x}; }
  /// Every pixel of row y.
  Columns pixels(int y) const { return {y, 0, 1, m_width}; }

  /// Slices [k0, k1) at columns `cols`, each open column's transmittance t (starting at 1)
  /// multiplied by (1 − α) of its samples until it falls to `stop` (per column; a column with
  /// t ≤ stop from the start is never shaded); then done(i, k).
  template <class Done>
  void accumulate(Columns cols, int k0, int k1, std::vector<float>& t, const std::vector<float>& stop,
                  const Done& done) const {
    const int n = cols.n, y = cols.y;
    thread_local std::vector<float> seg_row, closed;
    thread_local std::vector<glm::vec4> out;
    seg_row.resize(static_cast<std::size_t>(n));
    out.resize(static_cast<std::size_t>(n));
    closed.assign(static_cast<std::size_t>(n), 0.0f);
    for (int i = 0; i < n; ++i) {
      seg_row[static_cast<std::size_t>(i)] = m_seg[static_cast<std::size_t>(y) * m_width + cols.x_off + i * cols.step];
      if (t[static_cast<std::size_t>(i)] <= stop[static_cast<std::size_t>(i)])
        closed[static_cast<std::size_t>(i)] = 1.0f;
    }
    int open_lo = 0, open_hi = n;
    for (int k = k0; k < k1; ++k) {
      while (open_lo < open_hi && closed[static_cast<std::size_t>(open_lo)] > 0.0f) ++open_lo;
      while (open_hi > open_lo && closed[static_cast<std::size_t>(open_hi - 1)] > 0.0f) --open_hi;
      if (open_lo >= open_hi) break;
      int x0, x1;
      if (!m_footprints[static_cast<std::size_t>(k)].row_span(y + 0.5, 1.0, m_width, x0, x1)) continue;
      // columns i whose pixel x_off + i·step lies in [x0, x1)
      const int i0 = std::max((std::max(x0 - cols.x_off, 0) + cols.step - 1) / cols.step, open_lo);
      const int i1 = std::min(x1 - cols.x_off > 0 ? (x1 - 1 - cols.x_off) / cols.step + 1 : 0, open_hi);
      if (i0 >= i1) continue;
      RowWalk w = m_walks[static_cast<std::size_t>(k)].row(y); // every step-th pixel from x_off
      const auto x_off = static_cast<float>(cols.x_off), step = static_cast<float>(cols.step);
      w.u0 += x_off * w.du, w.du *= step;
      w.dir0 += x_off * w.ddir, w.ddir *= step;
      const VisibleRange v = m_unlit(w, i0, i1, &seg_row[static_cast<std::size_t>(i0)],
                                     {&closed[static_cast<std::size_t>(i0)], 1, 0.5f}, out.data());
      for (int i = v.lo; i < v.hi; ++i) {
        const auto s = static_cast<std::size_t>(i);
        t[s] *= 1.0f - out[static_cast<std::size_t>(i - i0)].a;
        if (closed[s] == 0.0f && t[s] <= stop[s]) closed[s] = 1.0f, done(i, k);
      }
    }
  }

private:
  std::vector<SliceFootprint> m_footprints;
  std::vector<SliceWalk> m_walks;
  int m_width;
  const std::vector<float>& m_seg;
  SpanShader m_unlit;
  int m_cells_x;
};

BackSetCulling::BackSetCulling(const FrameSetup& frame, const SpanShader& span, const VolumeGeometry& geometry,
                               const std::vector<float>& seg) {
  constexpr int c = k_cull_cell;
  m_width = frame.view.width, m_height = frame.view.height;
  m_cells_x = (m_width + c - 1) / c, m_cells_y = (m_height + c - 1) / c;
  const int count = frame.plan.slice_count();
  m_first_back = frame.plan.first_back;
  group_back_slices(frame);

  // the pre-pass, front to back at one pixel per cell
  const PrePass pass(frame, span, geometry, seg);
  const std::size_t cells = static_cast<std::size_t>(m_cells_x) * m_cells_y;
  std::vector<float> front(cells, 1.0f); // the front set's transmittance per cell
  m_term.assign(cells, count);
  // 0. A probe of the back set alone on every k_cull_probe-th cell row: where little of the
  // image turns opaque behind the focal plane (the chest CT: 6 % of the cells) the pre-pass
  // would cost more than culling saves.
  back_phase(pass, front, k_cull_probe);
  if (!probe_pays()) {
    m_term.assign(cells, count);
    m_term_min = count;
    return;
  }
  // 1. the front set's transmittance per cell, spread as its blurs spread it (taken as 1 where
  // they spread it so wide that it could hide little): the front set's content is the nearest
  // front slice's, which all the front blurs spread
  double front_variance = 0.0;
  for (int k = 1; k < m_first_back; ++k)
    front_variance += blur_spread_variance(frame.untilted_filters().radius[k], frame.grid);
  const double front_spread = std::sqrt(front_variance);
  if (front_spread <= k_cull_max_spread) front_phase(pass, front, front_spread);
  // 2. every cell row
  m_term.assign(cells, count);
  back_phase(pass, front, 1);
  // 3. the cells' other pixels: a cell is opaque behind the latest of its pixels
  m_refined = m_term;
  refine_back_phase(pass, front);
  m_term.swap(m_refined);
  m_refined = {};
  m_term_min = m_term.empty() ? count : *std::min_element(m_term.begin(), m_term.end());
}

void BackSetCulling::group_back_slices(const FrameSetup& frame) {
  const int count = frame.plan.slice_count();
  // the spread of each back slice's light: the blurs of the back slices nearer than it
  m_spread.assign(static_cast<std::size_t>(count), 0.0);
  double variance = 0.0;
  for (int k = m_first_back; k < count; ++k) {
    m_spread[static_cast<std::size_t>(k)] = std::sqrt(variance);
    variance += blur_spread_variance(frame.untilted_filters().radius[k], frame.grid);
  }
  // groups of back slices sharing a mask
  m_group_of.assign(static_cast<std::size_t>(count), -1);
  for (int k = m_first_back; k < count; ++k) {
    const double s = m_spread[static_cast<std::size_t>(k)];
    if (m_groups.empty() || k - m_groups.back().nearest >= k_cull_group ||
        s > 1.1 * m_spread[static_cast<std::size_t>(m_groups.back().nearest)] + 0.25)
      m_groups.push_back({k, s});
    m_groups.back().spread = s;
    m_group_of[static_cast<std::size_t>(k)] = static_cast<int>(m_groups.size()) - 1;
  }
  // a group culls where the pixels turned opaque in front of its nearest slice, and none
  // whose spread is too wide: opacity behind the last that may cull decides nothing
  m_walk_end = m_first_back;
  for (const Group& g : m_groups)
    if (g.spread <= k_cull_max_spread) m_walk_end = std::max(m_walk_end, g.nearest);
}

void BackSetCulling::back_phase(const PrePass& pass, const std::vector<float>& front, int every) {
  constexpr int c = PrePass::c, off = PrePass::off;
  const CellGrid grid{m_cells_x, m_cells_y};
  const int cells_x = pass.cells_x();
  parallel_for((m_cells_y + every - 1) / every, 1, [&](std::int64_t a, std::int64_t b) {
    std::vector<float> t, stop(static_cast<std::size_t>(cells_x));
    for (std::int64_t r = a; r < b; ++r) {
      const int cy = static_cast<int>(r) * every;
      if (cy * c + off >= m_height || cells_x == 0) continue;
      const std::size_t row0 = grid.at(0, cy);
      for (int i = 0; i < cells_x; ++i) {
        const float f = front[row0 + i];
        stop[static_cast<std::size_t>(i)] = f <= k_cull_transmittance ? 1.0f : k_cull_transmittance / f;
        if (f <= k_cull_transmittance) m_term[row0 + i] = m_first_back - 1; // the front alone hides the back set
      }
      t.assign(static_cast<std::size_t>(cells_x), 1.0f);
      pass.accumulate(pass.centres(cy), m_first_back, m_walk_end, t, stop, [&](int i, int k) { m_term[row0 + i] = k; });
    }
  });
}

void BackSetCulling::refine_back_phase(const PrePass& pass, const std::vector<float>& front) {
  constexpr int c = PrePass::c;
  const CellGrid grid{m_cells_x, m_cells_y};
  const int width = pass.width(), count = static_cast<int>(m_group_of.size());
  // a cell needs its other pixels where its centre turned opaque behind the front set (where
  // the centre stays open, so does the cell; where the front alone is opaque, f bounds every
  // pixel's front transmittance)
  const auto refines = [&](std::size_t cell) { return m_term[cell] < count && front[cell] > k_cull_transmittance; };
  parallel_for(m_cells_y, 1, [&](std::int64_t a, std::int64_t b) {
    std::vector<float> t, stop(static_cast<std::size_t>(width));
    std::vector<std::int32_t> term(static_cast<std::size_t>(width));
    for (std::int64_t r = a; r < b; ++r) {
      const int cy = static_cast<int>(r);
      const std::size_t row0 = grid.at(0, cy);
      bool any = false;
      for (int x = 0; x < width; ++x) {
        const std::size_t cell = row0 + x / c;
        const bool refined = refines(cell);
        any = any || refined;
        stop[static_cast<std::size_t>(x)] = refined ? k_cull_transmittance / front[cell] : 1.0f; // 1: never shaded
      }
      if (!any) continue;
      for (int y = cy * c; y < std::min(cy * c + c, m_height); ++y) {
        t.assign(static_cast<std::size_t>(width), 1.0f);
        term.assign(static_cast<std::size_t>(width), count);
        pass.accumulate(pass.pixels(y), m_first_back, m_walk_end, t, stop, [&](int x, int k) { term[x] = k; });
        for (int x = 0; x < width; ++x)
          if (refines(row0 + x / c)) m_refined[row0 + x / c] = std::max(m_refined[row0 + x / c], term[x]);
      }
    }
  });
}

bool BackSetCulling::probe_pays() const {
  const CellGrid grid{m_cells_x, m_cells_y};
  const int count = static_cast<int>(m_group_of.size());
  std::int64_t opaque = 0;
  for (int cy = 0; cy < m_cells_y; cy += k_cull_probe)
    for (int i = 0; i < m_cells_x; ++i) opaque += m_term[grid.at(i, cy)] < count;
  const std::int64_t probed = static_cast<std::int64_t>((m_cells_y + k_cull_probe - 1) / k_cull_probe) * m_cells_x;
  return static_cast<double>(opaque) >= k_cull_min_opaque * static_cast<double>(probed);
}

void BackSetCulling::front_phase(const PrePass& pass, std::vector<float>& front, double front_spread) const {
  constexpr int c = PrePass::c, off = PrePass::off;
  const CellGrid grid{m_cells_x, m_cells_y};
  const int cells_x = pass.cells_x(), width = pass.width();
  parallel_for(m_cells_y, 1, [&](std::int64_t a, std::int64_t b) {
    std::vector<float> t, stop(static_cast<std::size_t>(std::max(cells_x, width)));
    for (std::int64_t r = a; r < b; ++r) {
      const int cy = static_cast<int>(r);
      if (cy * c + off >= m_height || cells_x == 0) continue;
      float* const row = &front[grid.at(0, cy)];
      // the cell's centre first: where the front set lets k_cull_front_refine or more of its
      // light through, the cell's value is taken as 1 (a bound) without shading its other pixels
      std::fill(stop.begin(), stop.end(), k_cull_transmittance);
      t.assign(static_cast<std::size_t>(cells_x), 1.0f);
      pass.accumulate(pass.centres(cy), 0, m_first_back, t, stop, [](int, int) {});
      for (int i = 0; i < cells_x; ++i)
        row[i] = t[static_cast<std::size_t>(i)] < k_cull_front_refine ? t[static_cast<std::size_t>(i)] : 1.0f;
      bool any = false;
      for (int x = 0; x < width; ++x) {
        const bool refined = x / c < cells_x && row[x / c] < 1.0f;
        any = any || refined;
        stop[static_cast<std::size_t>(x)] = refined ? k_cull_transmittance : 1.0f; // 1: never shaded
      }
      if (!any) continue;
      // every pixel of the others: a cell's value bounds the transmittance of all its pixels
      for (int y = cy * c; y < std::min(cy * c + c, m_height); ++y) {
        t.assign(static_cast<std::size_t>(width), 1.0f);
        pass.accumulate(pass.pixels(y), 0, m_first_back, t, stop, [](int, int) {});
        for (int x = 0; x < width; ++x)
          if (stop[static_cast<std::size_t>(x)] < 1.0f)
            row[x / c] = std::max(row[x / c], t[static_cast<std::size_t>(x)]);
      }
    }
  });
  max3(grid, front);
  gaussian(grid, front, front_spread / c);
}

bool BackSetCulling::prepare(int k) {
  const int g = group(k);
  if (g < 0) return false;
  if (g == m_group) return m_group_culls;
  m_group = g;
  const Group& group = m_groups[static_cast<std::size_t>(g)];
  m_group_culls = false, m_culled_cells = 0;
  if (m_term_min >= group.nearest || group.spread > k_cull_max_spread) return false;
  // the share of the light that lands where the layers in front of the group are not opaque
  const CellGrid grid{m_cells_x, m_cells_y};
  m_open.resize(m_term.size());
  for (std::size_t i = 0; i < m_open.size(); ++i) m_open[i] = m_term[i] >= group.nearest ? 1.0f : 0.0f;
  max3(grid, m_open);
  gaussian(grid, m_open, group.spread / k_cull_cell);
  for (const float o : m_open) m_culled_cells += o <= k_cull_leak;
  m_group_culls = m_culled_cells > 0;
  m_mask_pending = m_group_culls;
  return m_group_culls;
}

void BackSetCulling::write_mask() {
  const CellGrid grid{m_cells_x, m_cells_y};
  m_mask.resize(static_cast<std::size_t>(m_width) * m_height);
  for (int y = 0; y < m_height; ++y) {
    const float* cell_row = &m_open[grid.at(0, y / k_cull_cell)];
    float* row = &m_mask[static_cast<std::size_t>(y) * m_width];
    for (int x = 0; x < m_width; ++x) row[x] = cell_row[x / k_cull_cell] <= k_cull_leak ? 1.0f : 0.0f;
  }
  m_mask_pending = false;
}

} // namespace focal

#include <focal/backends/cpu/back_set_culling.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>

#include <focal/backends/cpu/grid_blur.h>
#include <focal/backends/cpu/slice_walk.h>
#include <focal/core/parallel.h>

namespace focal::cpu {

double blur_reach_bound(double variance, double max_step, double tail) {
  // P(|X| ≥ t) ≤ 2·exp(−t² / (2(σ² + M·t/3))) = tail, solved for t
  const double l = std::log(2.0 / tail), b = l * max_step / 3.0;
  return b + std::sqrt(b * b + 2.0 * l * variance);
}

namespace {

// The per-axis displacement of what one blur spreads: tap i of the grid moves content by
// −offset_i (weight (1 − frac_i)/n) or −offset_i − 1 (weight frac_i/n).
struct Displacement {
  double mean = 0.0, variance = 0.0, max_step = 0.0;
};

Displacement displacement(const BlurTaps& taps) {
  const double w = taps.inv_n;
  Displacement d;
  const auto each = [&](auto&& f) {
    for (std::size_t i = 0; i < taps.offset.size(); ++i) {
      f(-static_cast<double>(taps.offset[i]), w * (1.0 - taps.frac[i]));
      f(-static_cast<double>(taps.offset[i]) - 1.0, w * taps.frac[i]);
    }
  };
  each([&](double x, double p) { d.mean += p * x; });
  each([&](double x, double p) {
    d.variance += p * (x - d.mean) * (x - d.mean);
    if (p > 0.0) d.max_step = std::max(d.max_step, std::abs(x - d.mean));
  });
  return d;
}

// out = in max-filtered over a (2r + 1)-wide window along x and then along y (cells).
template <class T> void max_filter(const std::vector<T>& in, int w, int h, int r, std::vector<T>& out) {
  std::vector<T> tmp(in.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      T m = std::numeric_limits<T>::lowest();
      for (int q = std::max(x - r, 0); q <= std::min(x + r, w - 1); ++q)
        m = std::max(m, in[static_cast<std::size_t>(y) * w + q]);
      tmp[static_cast<std::size_t>(y) * w + x] = m;
    }
  out.resize(in.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      T m = std::numeric_limits<T>::lowest();
      for (int q = std::max(y - r, 0); q <= std::min(y + r, h - 1); ++q)
        m = std::max(m, tmp[static_cast<std::size_t>(q) * w + x]);
      out[static_cast<std::size_t>(y) * w + x] = m;
    }
}

} // namespace

BackSetCulling::BackSetCulling(const FrameSetup& frame, const SpanShader& span, const VolumeGeometry& geometry,
                               const std::vector<float>& seg) {
  const View& view = frame.view;
  constexpr int c = k_cull_cell, off = k_cull_cell / 2;
  const float eps = 1.0f - k_cull_alpha;
  m_width = view.width, m_height = view.height;
  m_cells_x = (m_width + c - 1) / c, m_cells_y = (m_height + c - 1) / c;
  m_count = frame.plan.slice_count();
  const int first_back = frame.plan.first_back;
  const auto blur_of = [&](int k) {
    return frame.filters.radius[k] > 0.0 && frame.grid > 1 ? displacement(make_blur_taps(frame.filters.radius[k], frame.grid))
                                                           : Displacement{};
  };

  // blur reach of each back slice's light: the blurs of the back slices nearer than it
  m_reach.assign(static_cast<std::size_t>(m_count), 0);
  double mean = 0.0, variance = 0.0, max_step = 0.0;
  for (int k = first_back; k < m_count; ++k) {
    m_reach[static_cast<std::size_t>(k)] =
        static_cast<int>(std::ceil(mean + blur_reach_bound(variance, max_step, k_cull_tail)));
    const Displacement d = blur_of(k);
    mean += std::abs(d.mean), variance += d.variance, max_step = std::max(max_step, d.max_step);
  }
  // and of the front set's content: the front slice nearest the eye is blurred by all the others
  mean = variance = max_step = 0.0;
  for (int k = 1; k < first_back; ++k) {
    const Displacement d = blur_of(k);
    mean += std::abs(d.mean), variance += d.variance, max_step = std::max(max_step, d.max_step);
  }
  const int front_reach = static_cast<int>(std::ceil(mean + blur_reach_bound(variance, max_step, k_cull_tail)));

  // the pre-pass, front to back at one pixel per cell: the front set's transmittance, then the
  // first back slice at which the back set's own transmittance falls to τ_m = ε·2^m
  std::vector<SliceFootprint> footprints(static_cast<std::size_t>(m_count));
  std::vector<SliceWalk> walks(footprints.size());
  for (int k = 0; k < m_count; ++k) {
    footprints[static_cast<std::size_t>(k)] = slice_footprint(view, geometry, frame.plan.depths[k]);
    walks[static_cast<std::size_t>(k)] = SliceWalk(view, geometry, frame.plan.depths[k]);
  }
  const std::size_t cells = static_cast<std::size_t>(m_cells_x) * m_cells_y;
  std::vector<float> front(cells, 1.0f);
  std::vector<std::vector<std::int32_t>> back(k_cull_steps, std::vector<std::int32_t>(cells, m_count));
  const int cells_x = m_width > off ? (m_width - 1 - off) / c + 1 : 0; // cells whose pixel is in the image
  parallel_for(m_cells_y, 1, [&](std::int64_t a, std::int64_t b) {
    std::vector<float> alpha, seg_row;
    std::vector<glm::vec4> out;
    for (std::int64_t cy = a; cy < b; ++cy) {
      const int y = static_cast<int>(cy) * c + off;
      if (y >= m_height || cells_x == 0) continue;
      const std::size_t row0 = static_cast<std::size_t>(cy) * m_cells_x;
      seg_row.resize(static_cast<std::size_t>(cells_x));
      out.resize(static_cast<std::size_t>(cells_x));
      for (int i = 0; i < cells_x; ++i)
        seg_row[static_cast<std::size_t>(i)] = seg[static_cast<std::size_t>(y) * m_width + i * c + off];
      // slices [k0, k1) accumulated into alpha until α ≥ k_cull_alpha; each(i, k, α) after each update
      const auto accumulate = [&](int k0, int k1, const auto& each) {
        alpha.assign(static_cast<std::size_t>(cells_x), 0.0f);
        int open_lo = 0, open_hi = cells_x;
        for (int k = k0; k < k1 && open_lo < open_hi; ++k) {
          int x0, x1;
          if (!footprints[static_cast<std::size_t>(k)].row_span(y + 0.5, 1.0, m_width, x0, x1)) continue;
          // cells i whose pixel i·c + off lies in [x0, x1)
          const int i0 = std::max((x0 - off + c - 1) / c, open_lo);
          const int i1 = std::min(x1 - off > 0 ? (x1 - 1 - off) / c + 1 : 0, open_hi);
          if (i0 >= i1) continue;
          RowWalk w = walks[static_cast<std::size_t>(k)].row(y); // every c-th pixel from off: c times the steps
          w.u0 += static_cast<float>(off) * w.du, w.du *= static_cast<float>(c);
          w.dir0 += static_cast<float>(off) * w.ddir, w.ddir *= static_cast<float>(c);
          const VisibleRange v = span(w, i0, i1, &seg_row[static_cast<std::size_t>(i0)],
                                      {&alpha[static_cast<std::size_t>(i0)], 1, k_cull_alpha}, out.data());
          for (int i = v.lo; i < v.hi; ++i) {
            float& acc = alpha[static_cast<std::size_t>(i)];
            acc += (1.0f - acc) * out[static_cast<std::size_t>(i - i0)].a;
            each(i, k, acc);
          }
          while (open_lo < open_hi && alpha[static_cast<std::size_t>(open_lo)] >= k_cull_alpha) ++open_lo;
          while (open_hi > open_lo && alpha[static_cast<std::size_t>(open_hi - 1)] >= k_cull_alpha) --open_hi;
        }
      };
      accumulate(0, first_back, [&](int, int, float) {});
      for (int i = 0; i < cells_x; ++i) front[row0 + i] = 1.0f - alpha[static_cast<std::size_t>(i)];
      accumulate(first_back, m_count, [&](int i, int k, float acc) {
        for (int m = 0; m < k_cull_steps; ++m) {
          std::int32_t& t = back[static_cast<std::size_t>(m)][row0 + i];
          if (t == m_count && 1.0f - acc <= eps * static_cast<float>(1 << m)) t = k;
        }
      });
    }
  });

  // a pixel lies between the samples of its cell's neighbours: every map max-filtered over 3×3
  // cells first. Level l (light within l cells of its pixel): the back maps over l more cells,
  // the front transmittance over l + front_reach/c more; a cell is culled behind slice
  // back_l[m](cell) where the front lets at most 2^−m through, so that their product is ≤ ε.
  std::vector<float> front_l;
  max_filter(front, m_cells_x, m_cells_y, 1 + (front_reach + c - 1) / c, front_l);
  for (auto& map : back) {
    std::vector<std::int32_t> filtered;
    max_filter(map, m_cells_x, m_cells_y, 1, filtered);
    map = std::move(filtered);
  }
  int top = 0;
  for (int k = first_back; k < m_count; ++k) top = std::max(top, level(k));
  top = std::min(top, std::max(m_cells_x, m_cells_y));
  for (int l = 0; l <= top; ++l) {
    if (l > 0) { // a window of radius l is one of radius l − 1 widened by 1
      std::vector<float> f;
      max_filter(front_l, m_cells_x, m_cells_y, 1, f);
      front_l = std::move(f);
      for (auto& map : back) {
        std::vector<std::int32_t> filtered;
        max_filter(map, m_cells_x, m_cells_y, 1, filtered);
        map = std::move(filtered);
      }
    }
    std::vector<std::int32_t> combined(cells);
    for (std::size_t i = 0; i < cells; ++i) {
      const float f = front_l[i];
      if (f <= eps) {
        combined[i] = first_back - 1; // the front alone hides the whole back set
        continue;
      }
      const int m = std::min(k_cull_steps - 1, static_cast<int>(std::floor(-std::log2(f))));
      combined[i] = back[static_cast<std::size_t>(m)][i];
    }
    const std::int32_t lowest = *std::min_element(combined.begin(), combined.end());
    m_levels.push_back(std::move(combined));
    m_levels_min.push_back(lowest);
    if (lowest >= m_count) break; // wider windows cull nothing either
  }
  if (std::getenv("FOCAL_CULL_DEBUG")) {
    std::fprintf(stderr, "cull: slices %d first_back %d front_reach %d levels %zu\n", m_count, first_back, front_reach, m_levels.size());
    for (int k = first_back; k < m_count; k += 25) {
      const int l = level(k);
      long culled = 0;
      for (auto t : m_levels[l]) culled += t < k;
      std::fprintf(stderr, "  k %d reach %d level %d culled cells %ld\n", k, m_reach[k], l, culled);
    }
  }
}

int BackSetCulling::level(int k) const {
  const int l = (m_reach[static_cast<std::size_t>(k)] + k_cull_cell - 1) / k_cull_cell;
  return m_levels.empty() ? l : std::min(l, static_cast<int>(m_levels.size()) - 1);
}

bool BackSetCulling::prepare(int k) {
  if (m_levels.empty()) return false;
  const int l = level(k);
  if (m_levels_min[static_cast<std::size_t>(l)] >= k) return false; // no cell is opaque before slice k
  if (l == m_level) return true;
  m_level = l;
  const std::vector<std::int32_t>& cells = m_levels[static_cast<std::size_t>(l)];
  m_mask.resize(static_cast<std::size_t>(m_width) * m_height);
  for (int y = 0; y < m_height; ++y) {
    const std::int32_t* cell_row = &cells[static_cast<std::size_t>(y / k_cull_cell) * m_cells_x];
    float* row = &m_mask[static_cast<std::size_t>(y) * m_width];
    for (int x = 0; x < m_width; ++x) row[x] = -static_cast<float>(cell_row[x / k_cull_cell]);
  }
  return true;
}

} // namespace focal::cpu

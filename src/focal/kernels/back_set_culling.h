#pragma once
// Occlusion culling for the back set of the DOF traversal (docs/performance.md, "Back-set
// occlusion culling"; the traversal: docs/design.md §4). The back set
// is composited far to near, so unlike the no-DOF pass it cannot stop once a pixel is opaque:
// without culling it shades everything behind an opaque surface near the focal plane.
//
// A front-to-back pre-pass (the shader without lighting) finds per k_cull_cell² cell the first
// back slice behind which at most k_cull_transmittance of the light gets through at every
// pixel of the cell: the back set's own transmittance times the front set's, the latter
// blurred as the front set's blurs spread it. A cell's centre pixel is shaded first; where it
// turns opaque every other pixel of the cell is shaded too and the cell takes the latest of
// them, so a cell's value bounds each of its pixels (a centre alone is no bound: a texture at
// the cell's scale, such as the demo's 4 mm checker relief, puts the centres of many cells on
// its near faces and the rest of their pixels on the far ones). A back-set sample of slice j is
// skipped where at most k_cull_leak of its light, spread by the blurs of the back slices
// between j and the focal plane, lands on pixels not yet opaque by then: the mask is the "not
// yet opaque" indicator blurred with that spread (a Gaussian of the blurs' summed per-axis
// variance, drawn as three box passes), thresholded at k_cull_leak. What a culled sample would
// have added to the image is thus at most k_cull_transmittance + k_cull_leak of its light.
//
// The pre-pass shades about what a no-DOF frame shades up to the opaque layer, so it rarely
// costs less than it saves (docs/performance.md, "Back-set occlusion culling"): the renderers
// run it only when asked (render.cull_occluded).
//
// Slices are taken in groups that share one mask (at most k_cull_group slices whose spread
// differs by ≤ 10 %): the group's nearest slice decides which cells are opaque (the fewest)
// and its farthest the spread (the widest).
#include <cstdint>
#include <vector>

#include <focal/frame/frame_setup.h>
#include <focal/kernels/shade_span.h>

namespace focal {

inline constexpr int k_cull_cell = 8;                ///< pixels per pre-pass cell along each axis
inline constexpr float k_cull_transmittance = 0.01f; ///< light left behind a layer counted as opaque
inline constexpr float k_cull_leak = 0.01f;          ///< share of a culled sample's spread light on open pixels
inline constexpr int k_cull_group = 8;               ///< slices sharing one mask, at most
inline constexpr double k_cull_max_spread = 32.0;    ///< σ (pixels) beyond which nothing is culled
inline constexpr int k_cull_probe = 4;               ///< the probe's cell rows: every k_cull_probe-th
inline constexpr double k_cull_min_opaque = 0.1;     ///< share of probed cells that must turn opaque
inline constexpr float k_cull_front_refine = 0.1f;   ///< front transmittance below which a cell's pixels are shaded

/// Per-axis variance (px²) of what one blur of the grid spreads content by: tap i moves it by
/// −offset_i (weight (1 − frac_i)/n) or −offset_i − 1 (weight frac_i/n).
double blur_spread_variance(double radius, int grid);

class BackSetCulling {
public:
  /// The pre-pass for `frame`'s DOF traversal. seg: the frame's segment lengths (segment_lengths.h).
  BackSetCulling(const FrameSetup& frame, const SpanShader& span, const VolumeGeometry& geometry,
                 const std::vector<float>& seg);

  /// False where the probe found too little opaque for culling to pay: nothing is culled.
  bool enabled() const { return m_term_min < static_cast<std::int32_t>(m_group_of.size()); }

  /// Makes back slice k's group current (serial: call before slice k's rows). False: no
  /// sample of slice k is culled. True with mask_pending(): write_mask() must run before its
  /// rows, once every row reading the previous mask is done.
  bool prepare(int k);
  bool mask_pending() const { return m_mask_pending; }
  /// Writes the current group's per-pixel mask, which skip() reads.
  void write_mask();

  /// The skip test of row y, pixels from x0, of a slice whose prepare() returned true: 1 where
  /// culled.
  SkipTest skip(int y, int x0) const { return {&m_mask[static_cast<std::size_t>(y) * m_width + x0], 1, 0.5f}; }

  /// The group of back slice k (slices of one group share a mask).
  int group(int k) const { return m_group_of[static_cast<std::size_t>(k)]; }
  /// The group of the current mask (−1: none yet).
  int current_group() const { return m_group; }

  /// Per-axis standard deviation (pixels) of the spread of back slice k's light.
  double spread(int k) const { return m_spread[static_cast<std::size_t>(k)]; }

  /// Cells culled in the current mask.
  std::int64_t culled_cells() const { return m_culled_cells; }

  /// Whether the current group (prepare() returned true) culls cell (cx, cy), the pixels
  /// [cx, cx + 1)·k_cull_cell × [cy, cy + 1)·k_cull_cell: the per-pixel mask at cell resolution,
  /// for a backend that culls whole tiles of cells (the GL backend).
  bool cell_culled(int cx, int cy) const {
    return m_open[static_cast<std::size_t>(cy) * m_cells_x + cx] <= k_cull_leak;
  }
  int cells_x() const { return m_cells_x; }
  int cells_y() const { return m_cells_y; }

private:
  class PrePass; // the pre-pass's shading of cell rows
  struct Group {
    int nearest = 0; ///< its nearest slice: opacity is taken there
    double spread = 0.0;
  };

  int m_width = 0, m_height = 0, m_cells_x = 0, m_cells_y = 0, m_first_back = 0;
  std::vector<double> m_spread; ///< per slice
  std::vector<int> m_group_of;  ///< per slice (−1 in the front set)
  std::vector<Group> m_groups;
  std::vector<std::int32_t> m_term; ///< per cell: first back slice behind which the pixel is opaque, else slice count
  std::vector<std::int32_t> m_refined; ///< refine_back_phase's result
  std::int32_t m_term_min = 0;
  int m_walk_end = 0;        ///< the pre-pass's back slices end here: opacity behind it culls nothing
  std::vector<float> m_open; ///< per cell: share of the current group's spread light on open pixels
  std::vector<float> m_mask; ///< per pixel: 1 culled, 0 kept (the group whose mask was written last)
  bool m_mask_pending = false;
  int m_group = -1;
  bool m_group_culls = false;
  std::int64_t m_culled_cells = 0;

  /// m_spread, m_groups and m_group_of of the back slices.
  void group_back_slices(const FrameSetup& frame);
  /// m_term: the first back slice behind which front × back transmittance ≤ k_cull_transmittance,
  /// on every `every`-th cell row (`front`: the front set's transmittance per cell).
  void back_phase(const PrePass& pass, const std::vector<float>& front, int every);
  /// m_refined (a copy of m_term from back_phase(1)): per cell, the latest of its pixels' first
  /// back slices behind which front × back transmittance ≤ k_cull_transmittance, where the
  /// cell's centre turned opaque.
  void refine_back_phase(const PrePass& pass, const std::vector<float>& front);
  /// Whether enough of the probed cells (back_phase(k_cull_probe)) turned opaque for culling to pay.
  bool probe_pays() const;
  /// front ← the front set's transmittance per cell, spread by front_spread (pixels).
  void front_phase(const PrePass& pass, std::vector<float>& front, double front_spread) const;
};

} // namespace focal

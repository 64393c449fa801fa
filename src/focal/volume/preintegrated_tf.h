#pragma once
// Pre-integrated classification (docs/design.md §2, "Pre-integration"; Engel, Kraus, Ertl
// 2001): the segment between two slices, along which the value runs linearly from its front
// value to its back value, gets the TF integrated over that run instead of the TF at one
// sample. Stored as the integral functions of the extinction and of the emission over the
// TF table's value axis (one row per gradient bin of a 2D TF), so a segment of any length
// and any pair of values is exact for the table's piecewise-linear TF: no rebuild when the
// slice distance changes.
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include <focal/volume/transfer_function.h>

namespace focal {

struct PreintegratedTf {
  int value_bins = 0, gradient_bins = 1; ///< TfLut's bins: node i lies on TF bin centre i
  /// Per node (value fastest, then gradient row): the integral from node 0 to node i of
  /// (τ, τ·r, τ·g, τ·b), τ = −ln(1 − α_tf) the extinction per reference length, the value axis
  /// in bins (the trapezoid rule: exact for τ linear between nodes).
  std::vector<glm::vec4> prefix;
  std::vector<glm::vec4> node; ///< (τ, τ·r, τ·g, τ·b) at node i
  /// Per gradient bin, the first node of the first row of its run of identical rows (a 2D TF's
  /// box is one run): where a piece's two rows are one, the kernel reads one row, not two.
  std::vector<std::int32_t> row_start;
  /// Per node (as `node`), two counts of the nodes of its row with τ > 0: those before it (low
  /// 16 bits) and those up to it (high 16 bits). A run reading nodes lo … hi (from its first
  /// bin to the node after its last) has a mean τ of exactly 0 where
  /// (visible[hi] >> 16) == (visible[lo] & 0xffff): it adds nothing.
  std::vector<std::uint32_t> visible;
  std::vector<std::uint32_t> visible_any; ///< `visible` of τ > 0 in some row, value_bins entries
  [[nodiscard]] bool empty() const { return node.empty(); }

  /// The integral functions at node coordinate x (TfLut coordinate − 0.5, clamped to
  /// [0, value_bins − 1]) of gradient row `row`: the bin i ≤ x (at most value_bins − 2), the
  /// offset x − i, the nodes i and i + 1 and the prefix at i.
  struct Point {
    int bin = 0;
    float t = 0.0f;
    glm::vec4 n0{0.0f}, n1{0.0f}, p0{0.0f};
  };
  [[nodiscard]] Point point(float x, int row) const;

  /// A segment integrated with its self-attenuation: straight colour (unlit), opacity, and
  /// where along it (0 front, 1 back) its emission is centred, where it is lit.
  struct Segment {
    glm::vec3 colour{0.0f};
    float alpha = 0.0f;
    float centroid = 0.5f;
  };

  /// One piece of a segment: its value runs linearly from TF bin coordinate `coord0` to
  /// `coord1` ((v − value_min)·value_scale) at gradient coordinate `gradient_coord`
  /// (|∇v|·gradient_scale, a 2D TF), `ratio` = ℓ/ℓ_ref reference lengths long, its colour
  /// times `diffuse` plus `specular` (1, 0: unlit), centred at `at` along the segment.
  struct Piece {
    float coord0 = 0.0f, coord1 = 0.0f, gradient_coord = 0.0f, ratio = 0.0f;
    float diffuse = 1.0f, specular = 0.0f, at = 0.5f;
  };

  /// Pieces composited front to back, each piece's mean extinction and extinction-weighted
  /// colour from the integral functions: its opacity 1 − exp(−ratio · mean τ) (exact for the
  /// table's TF, however a run is split). The result's centroid is the opacity-weighted mean
  /// of the pieces' `at`.
  [[nodiscard]] Segment composite(const Piece* pieces, int count) const;

  /// The segment of `length_ratio` reference lengths whose value runs from `coord_front`
  /// through `coord_mid` (halfway) to `coord_back`, at one gradient coordinate, unlit:
  /// composite() of the k_preint_pieces pieces of preint_pieces.
  [[nodiscard]] Segment integrate(float coord_front, float coord_mid, float coord_back, float gradient_coord,
                                  float length_ratio) const;
};

/// Pieces of a pre-integrated segment (PreintegratedTf::integrate), half on each side of its
/// middle value: with 1 piece (and no middle value) the demo at the default slice distance is
/// 39.5 dB from converged, with 4 about 56 dB.
inline constexpr int k_preint_pieces = 4;

/// The k_preint_pieces pieces of a segment of `length_ratio` reference lengths whose value runs
/// linearly from `coord_front` to `coord_mid` (halfway) and on to `coord_back`, equal in length,
/// centred at `at0 + (k + ½)·(1 − at0)/k_preint_pieces` (the segment starting at `at0` along the
/// unclipped one), unlit, at gradient coordinate 0.
void preint_pieces(float coord_front, float coord_mid, float coord_back, float length_ratio, float at0,
                   PreintegratedTf::Piece* pieces);

/// The node coordinate of a TfLut bin coordinate (clamped, NaN → 0).
float preint_node_coordinate(float coord, int bins);

/// The mean (τ, τ·rgb) over the run of node coordinates between two points (in either order):
/// the rest of the first bin, the whole bins between (prefix sums), the start of the last, each
/// term positive so that nothing cancels however short the run; within one bin the integrand is
/// linear and its mean is its value halfway.
glm::vec4 preint_run_mean(const PreintegratedTf::Point& a, const PreintegratedTf::Point& b);

/// The integral functions of `lut` (its bins, its entries: control points exact as there).
PreintegratedTf make_preintegrated_tf(const TfLut& lut);

/// Extinction per reference length of an opaque TF entry (α_tf = 1): transmittance 10⁻⁷ per
/// reference length. A larger value keeps a segment's self-attenuation out of its colour less
/// well (the colour is the extinction-weighted mean over the segment, docs/design.md §2): with
/// 1000 the demo at the default slice distance was 1.7 dB further from converged.
inline constexpr float k_opaque_extinction = 16.1f;

} // namespace focal

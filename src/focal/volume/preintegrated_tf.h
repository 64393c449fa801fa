#pragma once
// Pre-integrated classification (docs/design.md §2, "Pre-integration"; Engel, Kraus, Ertl
// 2001): the segment between two slices, along which the value runs linearly from its front
// value to its back value, gets the TF integrated over that run instead of the TF at one
// sample. Stored as the integral functions of the extinction and of the emission over the
// TF table's value axis (one row per gradient bin of a 2D TF), so a segment of any length
// and any pair of values is exact for the table's piecewise-linear TF: no rebuild when the
// slice distance changes.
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

  [[nodiscard]] bool empty() const { return node.empty(); }

  /// The mean (τ, τ·rgb) over a segment whose value runs from bin-centre coordinate xf to xb
  /// (TfLut coordinate − 0.5, clamped to [0, value_bins − 1]) in gradient row `row`.
  [[nodiscard]] glm::vec4 row_mean(float xf, float xb, int row) const;

  /// The segment as a TF entry: straight colour (the extinction-weighted mean colour) and the
  /// opacity α_eq = 1 − exp(−mean τ) of one reference length, so the usual opacity correction
  /// 1 − (1 − α_eq)^(ℓ/ℓ_ref) = 1 − exp(−ℓ/ℓ_ref · mean τ) is exact for any segment length ℓ.
  /// `coord_front`, `coord_back`: TfLut bin coordinates ((v − value_min)·value_scale); the
  /// gradient magnitude as the TF table's gradient coordinate (|∇v|·gradient_scale).
  [[nodiscard]] glm::vec4 classify(float coord_front, float coord_back, float gradient_coord = 0.0f) const;
};

/// The integral functions of `lut` (its bins, its entries: control points exact as there).
PreintegratedTf make_preintegrated_tf(const TfLut& lut);

/// Extinction per reference length of an opaque TF entry (α_tf = 1): transmittance 10⁻⁷ per
/// reference length. A larger value keeps a segment's self-attenuation out of its colour less
/// well (the colour is the extinction-weighted mean over the segment, docs/design.md §2): with
/// 1000 the demo at the default slice distance was 1.7 dB further from converged.
inline constexpr float k_opaque_extinction = 16.1f;

} // namespace focal

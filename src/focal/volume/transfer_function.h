#pragma once
// Transfer functions (docs/design.md §2): data value (and gradient magnitude) → colour, opacity.
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <focal/core/enum_labels.h>

namespace focal {

/// One control point of a 1D TF: value in data units → straight (not premultiplied) RGBA.
struct TfPoint {
  double value = 0.0;
  glm::vec4 rgba{0.0f};
};

/// Piecewise-linear 1D transfer function; constant beyond the first/last points.
struct TransferFunction1D {
  std::vector<TfPoint> points; ///< sorted by value
  glm::vec4 evaluate(double value) const;
};

enum class Tf2DShape { box, triangle, gaussian };
template <> struct EnumLabels<Tf2DShape> {
  static constexpr std::array<std::pair<Tf2DShape, std::string_view>, 3> table{
      {{Tf2DShape::box, "box"}, {Tf2DShape::triangle, "triangle"}, {Tf2DShape::gaussian, "gaussian"}}};
};

/// A primitive over (value, gradient magnitude) in data units (Kniss-style widgets).
/// box: `center` ± `half_size`, constant weight 1.
/// triangle: apex at (center.x, 0), widening to ± half_size.x at gradient = half_size.y,
///   weight falling linearly from the centre line to the edges (Kniss et al. 2002).
/// gaussian: exp(−½ Σ ((x − center)/half_size)²).
/// Weight × rgba (alpha scaled) is summed over primitives and clamped to [0,1].
struct Tf2DPrimitive {
  Tf2DShape shape = Tf2DShape::box;
  glm::dvec2 center{0.0};
  glm::dvec2 half_size{1.0};
  glm::vec4 rgba{1.0f};
  float weight(glm::dvec2 p) const;
};

struct TransferFunction2D {
  std::vector<Tf2DPrimitive> primitives;
  glm::vec4 evaluate(double value, double gradient_magnitude) const;
};

enum class TfKind { one_d, two_d };
template <> struct EnumLabels<TfKind> {
  static constexpr std::array<std::pair<TfKind, std::string_view>, 2> table{
      {{TfKind::one_d, "1d"}, {TfKind::two_d, "2d"}}};
};

struct TransferFunction {
  TfKind kind = TfKind::one_d;
  TransferFunction1D tf1d;
  TransferFunction2D tf2d;
  /// Length over which TF opacity is defined (world units); unset: the smallest spacing.
  std::optional<double> reference_length;
  /// Multiplies every opacity of the TF (clamped at 1) when it is rasterised: fades the
  /// whole TF in or out in one key (an animation track) without editing its points.
  double opacity_scale = 1.0;
};

/// The rasterised TF used by renderers: straight RGBA over [value_min, value_max] ×
/// [0, gradient_max], `value_bins` × `gradient_bins` entries (gradient_bins = 1 for 1D),
/// sampled at bin centres and looked up with linear interpolation.
struct TfLut {
  int value_bins = 0;
  int gradient_bins = 1;
  double value_min = 0.0, value_max = 1.0;
  double gradient_max = 1.0;
  std::vector<glm::vec4> table; ///< value fastest
  float value_scale = 1.0f;     ///< value_bins / (value_max − value_min)
  float gradient_scale = 1.0f;  ///< gradient_bins / gradient_max
  /// The value bins with non-zero opacity at some gradient lie in [first_visible,
  /// last_visible] (none: last_visible < first_visible); set by make_tf_lut.
  int first_visible = 0, last_visible = -1;

  bool is_2d() const { return gradient_bins > 1; }
  /// The value at the first bin's centre (bin coordinate 0.5): the data range's minimum.
  double first_centre() const { return value_min + 0.5 * (value_max - value_min) / value_bins; }
  /// Whether value bin v has non-zero opacity at some gradient.
  bool bin_visible(int v) const {
    for (int g = 0; g < gradient_bins; ++g)
      if (table[static_cast<std::size_t>(g) * value_bins + v].a > 0.0f) return true;
    return false;
  }
  /// A value whose bin coordinate (value − value_min)·value_scale lies outside [lo, hi]
  /// (NaN is not outside: it looks up the first bin) looks up zero opacity at every gradient: interpolation reads a bin
  /// and the next, so [lo, hi] is the visible bins grown by one, with a quarter bin to spare for rounding, and
  /// unbounded on a side whose edge bin (which clamps) is visible.
  void visible_coords(float& lo, float& hi) const;
  /// Linear interpolation between bin centres; values outside clamp to the edge bins
  /// (a GL texture with GL_LINEAR and clamp-to-edge at (value − min)/(max − min)).
  glm::vec4 lookup(float value, float gradient_magnitude = 0.0f) const {
    int v0, v1;
    float tv;
    axis(static_cast<float>(value - value_min) * value_scale, value_bins, v0, v1, tv);
    if (gradient_bins <= 1) return table[v0] + tv * (table[v1] - table[v0]);
    int g0, g1;
    float tg;
    axis(gradient_magnitude * gradient_scale, gradient_bins, g0, g1, tg);
    const glm::vec4* r0 = &table[static_cast<std::size_t>(g0) * value_bins];
    const glm::vec4* r1 = &table[static_cast<std::size_t>(g1) * value_bins];
    const glm::vec4 a = r0[v0] + tv * (r0[v1] - r0[v0]);
    const glm::vec4 b = r1[v0] + tv * (r1[v1] - r1[v0]);
    return a + tg * (b - a);
  }

private:
  // bin pair and weight for a coordinate in bins (bin centres at +0.5)
  static void axis(float bins_coord, int bins, int& i0, int& i1, float& t) {
    float c = bins_coord - 0.5f;
    const float hi = static_cast<float>(bins - 1);
    c = c >= 0.0f ? (c > hi ? hi : c) : 0.0f; // NaN → 0
    i0 = static_cast<int>(c);
    if (i0 > bins - 1) i0 = bins - 1;
    i1 = i0 + 1 < bins ? i0 + 1 : bins - 1;
    t = c - static_cast<float>(i0);
  }
};

/// Rasterises `tf` over the data range (and gradient range for 2D TFs).
TfLut make_tf_lut(const TransferFunction& tf, double value_min, double value_max, double gradient_max,
                  int value_bins = 1024, int gradient_bins = 256);

} // namespace focal

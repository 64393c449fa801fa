#pragma once
// Depth-of-field parameters (docs/design.md §4–5; paper eqs. 7–8).
#include <array>
#include <optional>
#include <utility>

#include <glm/vec3.hpp>

#include <focal/core/enum_labels.h>

namespace focal {

enum class DofMode { paper, calibrated };
template <> struct EnumLabels<DofMode> {
  static constexpr std::array<std::pair<DofMode, std::string_view>, 2> table{
      {{DofMode::paper, "paper"}, {DofMode::calibrated, "calibrated"}}};
};

/// The lens's aperture, which sets the shape of the blur (docs/design.md §6): `disk`, a
/// plain iris, blurs a point into a uniform disk of radius ρ; `gaussian` is an apodized
/// lens (a radially graded filter in the iris, as in "smooth trans focus" lenses) whose
/// transmission falls off as a Gaussian with the disk's variance, σ = a/2, so a point
/// blurs into a Gaussian of per-axis variance ρ²/4.
enum class Aperture { disk, gaussian };
template <> struct EnumLabels<Aperture> {
  static constexpr std::array<std::pair<Aperture, std::string_view>, 2> table{
      {{Aperture::disk, "disk"}, {Aperture::gaussian, "gaussian"}}};
};

/// Largest |axial_ca| and |lateral_ca| (DofSettings): beyond them the channels no longer
/// look like one image.
inline constexpr double k_max_axial_ca = 0.5;
inline constexpr double k_max_lateral_ca = 0.1;

struct DofSettings {
  bool enabled = false;
  DofMode mode = DofMode::paper;
  /// Focus point in world space; unset: the volume's centre. Its view depth is z_f.
  std::optional<glm::dvec3> focus;
  /// Rate of growth of the view-space circle of confusion: C = R·|z − z_f| (paper eq. 7).
  /// Ignored when f_number is set.
  double rate = 0.0;
  /// Sample grid n × n for the incremental filter (paper: 2 × 2).
  int grid = 2;
  /// The lens as a photographer gives it (docs/design.md §4): aperture diameter A = f/N, so
  /// R = A / (2·z_f) at the focus depth z_f. Unset: `rate` is the aperture.
  std::optional<double> f_number;
  /// Focal length f in mm; unset: the focal length giving the camera's vertical field of
  /// view on a 36 × 24 mm sensor.
  std::optional<double> focal_length;
  /// Millimetres per world unit (the lens is in mm, the volume in world units).
  double world_unit_mm = 1.0;
  /// Tilt of the plane of sharp focus (Scheimpflug, docs/design.md §4.6), degrees in (−90, 90):
  /// about the image's horizontal axis (positive: the plane recedes towards the top of the
  /// image) and its vertical axis (positive: it recedes towards the right). The plane passes
  /// through the focus point.
  double tilt_x = 0.0, tilt_y = 0.0;
  /// The plane of sharp focus through three world points, instead of focus and tilt.
  std::optional<std::array<glm::dvec3, 3>> focal_plane;
  /// Axial (longitudinal) chromatic aberration: the red focus lies at (1 + axial_ca) times
  /// the green focus depth, the blue at (1 − axial_ca) (docs/design.md §4.7).
  double axial_ca = 0.0;
  /// Lateral chromatic aberration: the red image is scaled by (1 + lateral_ca) about the
  /// optical centre, the blue by (1 − lateral_ca).
  double lateral_ca = 0.0;
  /// The aperture's shape: what the thin-lens reference traces. The slice renderers blur by
  /// the CoC's variance in both cases (docs/design.md §5).
  Aperture aperture = Aperture::disk;

  bool tilted() const { return tilt_x != 0.0 || tilt_y != 0.0 || focal_plane.has_value(); }
  bool chromatic() const { return axial_ca != 0.0 || lateral_ca != 0.0; }
};

} // namespace focal

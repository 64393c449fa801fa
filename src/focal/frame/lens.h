#pragma once
// The thin lens in photographers' terms (docs/design.md §4): focal length f and f-number N
// give the aperture diameter A = f/N; the paper's rate is R = A / (2·z_f), z_f the focus depth.
#include <string>

#include <focal/scene/dof_settings.h>

namespace focal {

/// Height of the sensor the default focal length refers to (a 36 × 24 mm "full frame").
inline constexpr double k_sensor_height_mm = 24.0;

/// The focal length (mm) whose vertical field of view on the 24 mm sensor is `fov_y` degrees.
double focal_length_for_fov(double fov_y_degrees);

/// R for a lens of focal length `focal_length_mm` at f/`f_number`, focused at view depth
/// `focus_depth` world units of `world_unit_mm` mm each.
double rate_from_f_number(double f_number, double focal_length_mm, double focus_depth, double world_unit_mm);
/// The inverse: the f-number whose aperture gives rate R (infinite for R = 0).
double f_number_from_rate(double rate, double focal_length_mm, double focus_depth, double world_unit_mm);

/// The lens of a frame: the rate R the renderers use and its photographic form.
struct LensDescription {
  double rate = 0.0;
  double focal_length_mm = 0.0;
  double f_number = 0.0; ///< infinite: a pinhole (R = 0)
  double focus_distance_mm = 0.0;
};
/// `dof` at focus depth `focus_depth` with vertical field of view `fov_y` (degrees). The
/// parameters must have been validated (prepare_frame).
LensDescription describe_lens(const DofSettings& dof, double focus_depth, double fov_y);
/// "R 0.012 = 45 mm f/2.8 at 900 mm".
std::string to_string(const LensDescription& lens);

} // namespace focal

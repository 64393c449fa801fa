#include <focal/frame/lens.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace focal {

double focal_length_for_fov(double fov_y_degrees) {
  return 0.5 * k_sensor_height_mm / std::tan(0.5 * fov_y_degrees * std::numbers::pi / 180.0);
}

double rate_from_f_number(double f_number, double focal_length_mm, double focus_depth, double world_unit_mm) {
  const double aperture = focal_length_mm / f_number / world_unit_mm; // A in world units
  return aperture / (2.0 * focus_depth);
}

double f_number_from_rate(double rate, double focal_length_mm, double focus_depth, double world_unit_mm) {
  if (!(rate > 0.0)) return std::numeric_limits<double>::infinity();
  return focal_length_mm / (2.0 * rate * focus_depth * world_unit_mm);
}

LensDescription describe_lens(const DofSettings& dof, double focus_depth, double fov_y) {
  LensDescription lens;
  lens.focal_length_mm = dof.focal_length.value_or(focal_length_for_fov(fov_y));
  lens.focus_distance_mm = focus_depth * dof.world_unit_mm;
  if (dof.f_number) {
    lens.f_number = *dof.f_number;
    lens.rate = rate_from_f_number(lens.f_number, lens.focal_length_mm, focus_depth, dof.world_unit_mm);
  } else {
    lens.rate = dof.rate;
    lens.f_number = f_number_from_rate(dof.rate, lens.focal_length_mm, focus_depth, dof.world_unit_mm);
  }
  return lens;
}

std::string to_string(const LensDescription& lens) {
  const std::string stop = std::isfinite(lens.f_number) ? fmt::format("f/{:.3g}", lens.f_number) : "a pinhole";
  return fmt::format("R {:.4g} = {:.3g} mm {} at {:.4g} mm", lens.rate, lens.focal_length_mm, stop,
                     lens.focus_distance_mm);
}

} // namespace focal

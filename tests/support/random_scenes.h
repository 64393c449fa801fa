#pragma once
// Random valid scenes for the property tests (tests/cpu, tests/gl random_render_property):
// small procedural volumes with random geometry and values, random transfer functions,
// shading, cameras and depth of field, all within the documented parameter ranges.
#include <random>
#include <string>

#include <focal/core/image.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal::test {

struct RandomCase {
  Volume volume;
  Scene scene;
  bool camera_inside = false; ///< the eye lies inside the volume's box
  std::string description;    ///< the parameters, printed when a case fails
};

/// One random case at 8×8 (sometimes 5–9 pixels per side) from `rng`.
RandomCase random_case(std::mt19937_64& rng);

/// Empty when every pixel is finite, α ∈ [0, 1] and 0 ≤ rgb ≤ α + 1e-4; else the first bad
/// pixel and its value.
std::string check_pixels(const Image& image);

} // namespace focal::test

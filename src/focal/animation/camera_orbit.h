#pragma once
// Camera keys move on an orbit about the target, not on straight lines through the volume
// (docs/animation.md "Camera").
#include <span>

#include <glm/vec3.hpp>

#include <focal/animation/interpolation.h>

namespace focal {

/// The eye's offset from the target at time `t`, given the offsets eye − target at the key
/// times. Each offset is taken as distance, azimuth about `pole` and elevation above the
/// plane normal to `pole`; the three are interpolated with `mode` (the azimuth along the
/// shorter way round between neighbouring keys) and turned back into an offset. So the
/// distance to the target is interpolated on its own: keys at one distance give that
/// distance at every time. `pole` need not be normalised but must not be zero.
glm::dvec3 orbit_offset(std::span<const double> times, std::span<const glm::dvec3> offsets, glm::dvec3 pole,
                        Interpolation mode, double t);

} // namespace focal

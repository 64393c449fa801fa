#pragma once
// Procedural volumes and scenes with closed-form answers, shared by tests and benchmarks.
#include <functional>

#include <focal/core/image.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal::test {

/// A float volume of `dims` voxels, `spacing` apart, origin 0, identity directions, with
/// voxel (i,j,k) = f(i,j,k).
Volume make_volume(glm::ivec3 dims, glm::dvec3 spacing, const std::function<float(int, int, int)>& f);

/// A 1D TF that is transparent below `threshold` and `rgba` from threshold + ramp up.
TransferFunction step_tf(double threshold, double ramp, glm::vec4 rgba);

/// A square image looking down −z at the volume's centre from `distance` above it (world
/// +z), up +y, emission-absorption, DOF off, black transparent background.
Scene axis_scene(const Volume& volume, double distance, int size, const TransferFunction& tf);

/// α-weighted mean and per-axis variance (pixels²) of an image's alpha, over a window.
struct Moments {
  double mass = 0.0, mean_x = 0.0, mean_y = 0.0, var_x = 0.0, var_y = 0.0;
};
Moments alpha_moments(const focal::Image& image);
/// The same for one channel (0 red, 1 green, 2 blue, 3 alpha).
Moments channel_moments(const focal::Image& image, int channel);

} // namespace focal::test

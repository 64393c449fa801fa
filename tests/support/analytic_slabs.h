#pragma once
// Analytic slabs (docs/design.md §2–3): columns of voxels seen straight down their axis by the
// centre pixel, whose opacity has the closed form 1 − (1 − α)^(L/ℓ_ref) over the path L the
// slices sample (slice count × Δ on the optical axis). Shared by the CPU, reference and GL
// tests so that every renderer meets the same oracle in both classifications.
#include <cmath>
#include <string>
#include <vector>

#include <focal/frame/frame_setup.h>

#include "support/test_volumes.h"

namespace focal::test {

struct AnalyticSlab {
  std::string name;
  Volume volume;
  Scene scene;
  double alpha_tf = 0.0; ///< the TF's opacity at the column's value (per reference length)
};

/// The column's opacity in closed form for `scene`'s slices: post-classified over the path they
/// sample (slice count × Δ), pre-integrated over the box between the first and the last voxel
/// centre, where its segments are clipped (SampleShader::shade_segment).
inline double closed_form_alpha(const AnalyticSlab& slab) {
  const FrameSetup frame = prepare_frame(slab.scene, slab.volume);
  const double length = slab.scene.render.classification == Classification::preintegrated
                            ? (slab.volume.geometry.dims.z - 1) * slab.volume.geometry.spacing.z
                            : frame.plan.slice_count() * frame.plan.delta;
  const double path = length / frame.shading.reference_length;
  return slab.alpha_tf >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - slab.alpha_tf, path);
}

/// A 5×5×depth column of `value`, the data range widened to [0, 1] by two corner voxels off the
/// centre pixel's rays, seen from 80 units above its centre at 33² pixels.
inline AnalyticSlab column(std::string name, int depth, float value, const TransferFunction& tf, double alpha_tf) {
  AnalyticSlab s{std::move(name),
                 make_volume({5, 5, depth}, glm::dvec3(1.0),
                             [&](int i, int j, int k) {
                               if (k == 0 && i == 0 && j == 0) return 0.0f;
                               if (k == 0 && i == 4 && j == 4) return 1.0f;
                               return value;
                             }),
                 {},
                 alpha_tf};
  s.scene = axis_scene(s.volume, 40.0 + depth, 33, tf);
  return s;
}

inline TransferFunction points_tf(std::vector<TfPoint> points) {
  TransferFunction tf;
  tf.tf1d.points = std::move(points);
  return tf;
}

/// Opaque white; homogeneous; at a control point (a peak of the TF between two bin centres);
/// zeros under a TF rising from α = 0 at the volume's minimum; and a column opaque well before
/// its end (early termination).
inline std::vector<AnalyticSlab> analytic_slabs() {
  const glm::vec4 white(1.0f);
  std::vector<AnalyticSlab> slabs;
  slabs.push_back(column("opaque", 21, 1.0f, step_tf(0.4, 0.1, white), 1.0));
  slabs.push_back(column("homogeneous", 21, 1.0f, step_tf(0.4, 0.1, {0.8f, 0.4f, 0.2f, 0.05f}), 0.05));
  slabs.push_back(column("control_point", 21, 0.5f,
                         points_tf({{0.4, {1, 1, 1, 0}}, {0.5, {1, 1, 1, 0.05f}}, {0.6, {1, 1, 1, 0}}}), 0.05));
  slabs.push_back(column("zeros", 64, 0.0f, points_tf({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}}), 0.0));
  slabs.push_back(column("terminated", 24, 1.0f, step_tf(0.4, 0.1, {1, 1, 1, 0.39f}), 0.39));
  return slabs;
}

} // namespace focal::test

#pragma once
// The three sample scenes the convergence and backend-agreement tests sweep (the demo, the
// chest CT and the MRI head), and rendering one at a fraction of the default slice distance.
// Header-only: a test module that includes it links focal::io.
#include <algorithm>
#include <optional>
#include <string>

#include <focal/frame/post_process.h>
#include <focal/frame/renderer.h>

#include "support/sample_scenes.h"

namespace focal::test {

struct SampleSource {
  const char* name;      ///< "demo" or a scenes/*.json stem
  const char* data_file; ///< in data/; nullptr for the demo
};

inline constexpr SampleSource k_sample_sources[] = {
    {"demo", nullptr},
    {"chest-ct", "lidc2-chest-ct.nhdr"},
    {"mri-head", "colin27-mri-head.nii.gz"},
};

/// The case of `source` at image² pixels, the demo on a demo_size³ volume (160³ is the CLI's,
/// whose 4 mm checker relief is 8 px a period at 256²); empty when its data file is absent.
inline std::optional<TestCase> source_case(const SampleSource& source, int image, int demo_size = 160) {
  return source.data_file ? real_case(source.name, source.data_file, image) : demo_case(demo_size, image);
}

/// The source's name as a gtest parameter name ('-' → '_').
inline std::string param_name(const SampleSource& source) {
  std::string name = source.name;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

/// The slice distance at `fraction` of the default, half the smallest spacing (design.md §3).
inline double slice_distance_at(const Volume& volume, double fraction) {
  const glm::dvec3 spacing = volume.geometry.spacing;
  return 0.5 * std::min({spacing.x, spacing.y, spacing.z}) * fraction;
}

/// The finished image of c by `renderer` at `fraction` of the default slice distance, with DOF
/// mode `dof` at `rate` (nullopt: no DOF).
inline Image render_at(Renderer& renderer, const TestCase& c, std::optional<DofMode> dof, double rate,
                       double fraction) {
  Scene scene = c.scene;
  scene.dof.enabled = dof.has_value();
  if (dof) scene.dof.mode = *dof, scene.dof.rate = rate;
  scene.render.slice_distance = slice_distance_at(*c.volume, fraction);
  return finish_image(renderer.render(scene, *c.volume).image, scene.render);
}

} // namespace focal::test

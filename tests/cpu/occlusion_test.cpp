// Directional occlusion in the slice renderer (docs/design.md §2.1): the slab's closed form,
// no occlusion where nothing occludes, R = 0 against no DOF, thread-count independence.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/cpu/occlusion_field.h>
#include <focal/core/parallel.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/occlusion_cone.h>
#include <focal/frame/sample_shader.h>

#include "support/image_asserts.h"
#include "support/sample_scenes.h"
#include "support/test_volumes.h"
#include "support/thread_count_guard.h"

namespace focal {

namespace {

// A homogeneous volume 65 × 65 × 21 units, seen down −z from 80 units above its centre: its
// top is a slab face, and laterally it reaches well past the cone (15 units at 45°).
struct HomogeneousSlab {
  Volume volume = test::make_volume({65, 65, 21}, glm::dvec3(1.0), [](int, int, int) { return 1.0f; });
  glm::vec4 rgba{1.0f, 1.0f, 1.0f, 0.05f};
  Scene scene = test::axis_scene(volume, 80.0, 65, test::step_tf(0.0, 0.5, rgba));
  HomogeneousSlab() {
    scene.shading.occlusion = OcclusionModel::directional;
    scene.shading.occlusion_angle = 45.0f;
    scene.render.slice_distance = 0.25;
  }
};

Scene with_occlusion(Scene scene) {
  scene.shading.occlusion = OcclusionModel::directional;
  return scene;
}

} // namespace

TEST(Occlusion, SlabGivesTheClosedFormPerSliceAndNearTheConeAverage) {
  for (const OcclusionGather gather : {OcclusionGather::disk, OcclusionGather::rays}) {
    SCOPED_TRACE(std::string(to_string(gather)));
    HomogeneousSlab slab;
    slab.scene.shading.occlusion_gather = gather;
    const FrameSetup frame = prepare_frame(slab.scene, slab.volume);
    const SampleShader shader(frame, slab.volume, nullptr, nullptr);
    cpu::OcclusionField field;
    field.compute(frame, shader, slab.volume.geometry);
    // the top face at depth 70 (the eye at z = 90, the volume's top at z = 20)
    const double top = 70.0, delta = frame.plan.delta;
    const double sigma = -std::log(1.0 - slab.rgba.a) / frame.shading.reference_length; // extinction per unit
    const OcclusionCone cone = occlusion_cone(slab.scene.shading);
    for (const double below : {4.0, 8.0, 15.0}) {
      int k = 0;
      while (frame.plan.depths[k] < top + below - 1e-9) ++k;
      // the slices in front of slice k inside the slab, each attenuating by (1 − α)^c̄
      int inside = 0;
      for (int j = 0; j < k; ++j) inside += frame.plan.depths[j] >= top - 1e-9 ? 1 : 0;
      const double o = field.at(k, 32.0, 32.0);
      EXPECT_NEAR(o, std::exp(-sigma * inside * delta * cone.path_factor), 3e-3) << below; // 8-bit planes: ±0.5/255
      // the continuous cone average over the same thickness: the slices attenuate by the
      // cone's mean path (Jensen: within a few thousandths for these depths)
      EXPECT_NEAR(o, slab_cone_transmittance(sigma * below, cone.tan_theta), 0.01) << below;
    }
  }
}

TEST(Occlusion, TransparentOccludersOrNoStrengthChangeNothing) {
  const test::TestCase c = test::demo_case(64, 48);
  auto renderer = cpu::make_cpu_renderer();
  const Image none = renderer->render(c.scene, *c.volume).image;
  Scene weak = with_occlusion(c.scene);
  weak.shading.occlusion_strength = 0.0f;
  EXPECT_EQ(renderer->render(weak, *c.volume).image.pixels, none.pixels);
  Scene transparent = with_occlusion(c.scene), transparent_none = c.scene;
  transparent.transfer_function.opacity_scale = transparent_none.transfer_function.opacity_scale = 0.0;
  EXPECT_EQ(renderer->render(transparent, *c.volume).image.pixels,
            renderer->render(transparent_none, *c.volume).image.pixels);
  // and where it is on, it only darkens: α is the same, colour no brighter
  const Image occluded = renderer->render(with_occlusion(c.scene), *c.volume).image;
  double darker = 0.0;
  for (std::size_t i = 0; i < none.pixels.size(); ++i) {
    EXPECT_FLOAT_EQ(occluded.pixels[i].a, none.pixels[i].a);
    EXPECT_LE(occluded.pixels[i].g, none.pixels[i].g + 1e-6f);
    darker += none.pixels[i].g - occluded.pixels[i].g;
  }
  EXPECT_GT(darker, 1.0);
}

TEST(Occlusion, ZeroApertureEqualsNoDof) {
  const test::TestCase c = test::demo_case(64, 64);
  auto renderer = cpu::make_cpu_renderer();
  for (const OcclusionGather gather : {OcclusionGather::disk, OcclusionGather::rays}) {
    SCOPED_TRACE(std::string(to_string(gather)));
    Scene pinhole = with_occlusion(c.scene);
    pinhole.shading.occlusion_gather = gather;
    pinhole.dof.enabled = false;
    const Image reference = renderer->render(pinhole, *c.volume).image;
    for (const DofMode mode : {DofMode::paper, DofMode::calibrated}) {
      Scene dof = pinhole;
      dof.dof.enabled = true;
      dof.dof.mode = mode;
      dof.dof.rate = 0.0;
      EXPECT_PSNR_AT_LEAST(renderer->render(dof, *c.volume).image, reference, 50.0);
      // the tilted plane's traversal and the channel frames of axial CA read the same sweep
      Scene tilted = dof;
      tilted.dof.tilt_x = 20.0, tilted.dof.tilt_y = -10.0;
      EXPECT_PSNR_AT_LEAST(renderer->render(tilted, *c.volume).image, reference, 50.0);
      // axial CA's channel frames anchor their slices on their own focus: the once-per-slice
      // self-shadowing of a surface depends on where the slices cut it, so the channels differ
      // by that (29.7 dB here; 45.6 dB without occlusion, from the slice positions alone)
      Scene axial = dof;
      axial.dof.axial_ca = 0.05;
      EXPECT_PSNR_AT_LEAST(renderer->render(axial, *c.volume).image, reference, 28.0);
    }
  }
}

TEST(Occlusion, ImagesDoNotDependOnTheThreadCount) {
  const test::ThreadCountGuard guard;
  const test::TestCase c = test::demo_case(64, 48);
  for (const bool dof : {false, true}) {
    Scene scene = with_occlusion(c.scene);
    scene.dof.enabled = dof;
    scene.shading.occlusion_gather = dof ? OcclusionGather::rays : OcclusionGather::disk;
    set_thread_count(1);
    const Image one = cpu::make_cpu_renderer()->render(scene, *c.volume).image;
    set_thread_count(3);
    const Image three = cpu::make_cpu_renderer()->render(scene, *c.volume).image;
    EXPECT_EQ(one.pixels, three.pixels) << "dof " << dof;
  }
}

TEST(Occlusion, StoredPlanesStayWithinTheirBudget) {
  const test::TestCase c = test::demo_case(64, 512);
  for (const OcclusionGather gather : {OcclusionGather::disk, OcclusionGather::rays}) {
    Scene scene = with_occlusion(c.scene);
    scene.shading.occlusion_gather = gather;
    scene.shading.occlusion_grid = k_max_occlusion_grid; // the rays gather's most buffers: 52
    // thousands of slices; the rays' 208 bytes a texel exceed the budget with fewer
    scene.render.slice_distance = gather == OcclusionGather::disk ? 0.05 : 0.25;
    const FrameSetup frame = prepare_frame(scene, *c.volume);
    const SampleShader shader(frame, *c.volume, nullptr, nullptr);
    cpu::OcclusionField field;
    field.compute(frame, shader, c.volume->geometry);
    EXPECT_LE(field.bytes(), cpu::OcclusionField::k_max_bytes) << to_string(gather);
    EXPECT_GT(field.factor(), cpu::OcclusionField::k_min_factor) << to_string(gather);
  }
}

} // namespace focal

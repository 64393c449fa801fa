// The thin-lens reference as ground truth (docs/design.md §6–7).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <focal/backends/reference/lens_sampling.h>
#include <focal/core/error.h>
#include <focal/core/parallel.h>
#include <focal/frame/compositing.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/metrics.h>
#include <focal/frame/post_process.h>
#include <focal/frame/renderer.h>
#include <focal/frame/sample_shader.h>
#include <focal/io/scene_file.h>
#include <focal/io/volume_reader.h>

#include "support/image_asserts.h"
#include "support/test_data.h"
#include "support/thread_count_guard.h"

namespace focal {

namespace {

const Volume& demo_volume() {
  static const Volume v = make_demo_volume(96);
  return v;
}

Scene demo_scene(int size) {
  Scene s = make_demo_scene();
  s.render.width = s.render.height = size;
  s.dof.focus = demo_volume().geometry.world_center();
  s.dof.rate = 0.06;
  return s;
}

Image finished(Renderer& r, const Scene& s, const Volume& v) { return finish_image(r.render(s, v).image, s.render); }

struct ModeMetrics {
  ImageMetrics paper, calibrated;
};

// paper and calibrated against the reference, the lens as the scene gives it
ModeMetrics against_reference(Scene scene, const Volume& volume, int lens_samples) {
  auto cpu = make_renderer("cpu");
  auto ref = make_renderer("reference");
  scene.dof.enabled = true;
  scene.render.lens_samples = lens_samples;
  const Image truth = finished(*ref, scene, volume);
  ModeMetrics m;
  scene.dof.mode = DofMode::paper;
  m.paper = compare_images(finished(*cpu, scene, volume), truth);
  scene.dof.mode = DofMode::calibrated;
  m.calibrated = compare_images(finished(*cpu, scene, volume), truth);
  return m;
}

// paper and calibrated against a converged reference; prints the figures
void expect_calibrated_closer(const char* name, Scene scene, const Volume& volume, int lens_samples) {
  auto cpu = make_renderer("cpu");
  auto ref = make_renderer("reference");
  scene.dof.enabled = true;
  scene.render.lens_samples = lens_samples;
  const Image truth = finished(*ref, scene, volume);
  scene.dof.mode = DofMode::paper;
  const ImageMetrics paper = compare_images(finished(*cpu, scene, volume), truth);
  scene.dof.mode = DofMode::calibrated;
  const ImageMetrics calibrated = compare_images(finished(*cpu, scene, volume), truth);
  std::printf("%s vs reference (K=%d, %dx%d, R=%g): paper %.2f dB / SSIM %.4f, calibrated %.2f dB / SSIM %.4f\n", name,
              lens_samples, scene.render.width, scene.render.height, scene.dof.rate, paper.psnr_db, paper.ssim,
              calibrated.psnr_db, calibrated.ssim);
  EXPECT_GT(calibrated.psnr_db, paper.psnr_db) << name;
}

// The reference as it was first written: each pixel's rays one at a time through SampleShader,
// clipped to the whole volume, no empty-space skipping (docs/design.md §6).
Image per_ray_reference(const Scene& scene, const Volume& volume) {
  const FrameSetup frame = prepare_frame(scene, volume);
  const SampleShader shader(frame, volume, nullptr, nullptr);
  const View& view = frame.view;
  const double zf = frame.plan.focus_depth;
  const double aperture = frame.dof ? frame.lens.rate * zf : 0.0;
  const reference::LensGrid grid(aperture > 0.0 ? scene.render.lens_samples : 1);
  const glm::dvec3 hi = glm::dvec3(volume.geometry.dims - 1);
  Image out(view.width, view.height);
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      const glm::dvec3 dir = view.pixel_dir(x, y);
      const double zp = frame.plane.tilted() ? frame.plane.depth_along(dir) : zf;
      const std::uint64_t pixel = static_cast<std::uint64_t>(y) * view.width + x;
      glm::vec4 sum(0.0f);
      for (int s = 0; s < grid.count(); ++s) {
        const reference::LensRay ray(zp * dir, zp, grid.sample(scene.render.seed, pixel, s) * aperture);
        const glm::dvec3 ua = volume.geometry.world_to_index(view.to_world(ray.at(0.0)));
        const glm::dvec3 ub = volume.geometry.world_to_index(view.to_world(ray.at(1.0))) - ua;
        glm::vec4 acc(0.0f);
        for (const double depth : frame.plan.depths) {
          const glm::dvec3 u = ua + depth * ub;
          if (glm::any(glm::lessThan(u, glm::dvec3(0.0))) || glm::any(glm::greaterThan(u, hi))) continue;
          const glm::vec3 light = -glm::normalize(glm::vec3(view.to_world(ray.at(depth)) - view.eye));
          acc += (1.0f - acc.a) *
                 shader.shade(glm::vec3(u), light, static_cast<float>(frame.plan.delta * glm::length(ray.step)));
          if (acc.a >= k_early_termination_alpha) break;
        }
        sum += acc;
      }
      out.at(x, y) = sum / static_cast<float>(grid.count());
    }
  return out;
}

} // namespace

// The segmented SIMD tracer, clipped to the occupied cells, gives the per-ray march's image up
// to float rounding: without DOF, with the plain lens and with a tilted plane.
TEST(ReferenceRenderer, MatchesThePerRayMarch) {
  auto ref = make_renderer("reference");
  Scene plain = demo_scene(32);
  plain.render.lens_samples = 4;
  plain.render.classification = Classification::post; // per_ray_reference classifies one sample
  Scene sharp = plain, lens = plain, tilted = plain;
  sharp.dof.enabled = false;
  lens.dof.enabled = tilted.dof.enabled = true;
  tilted.dof.tilt_x = 25.0, tilted.dof.tilt_y = -20.0;
  for (const auto& [name, scene] : {std::pair{"no DOF", sharp}, {"lens", lens}, {"tilted", tilted}}) {
    const Image traced = ref->render(scene, demo_volume()).image;
    const Image marched = per_ray_reference(scene, demo_volume());
    int visible = 0;
    for (std::size_t i = 0; i < traced.pixels.size(); ++i) {
      visible += marched.pixels[i].a > 0.01f;
      ASSERT_LT(glm::length(traced.pixels[i] - marched.pixels[i]), 2e-4f) << name << ", pixel " << i;
    }
    EXPECT_GT(visible, 200) << name;
  }
}

// docs/design.md §4.6–4.7: under a tilted plane and with axial CA the slice modes stay as close
// to the reference as with the plain lens (within 2 dB), calibrated closer than paper.
TEST(ReferenceRenderer, TiltAndAxialCaKeepTheSliceModesAsClose) {
  const Scene plain = demo_scene(64);
  const ModeMetrics base = against_reference(plain, demo_volume(), 64);
  Scene tilted = plain;
  tilted.dof.tilt_x = 25.0, tilted.dof.tilt_y = -20.0;
  Scene axial = plain;
  axial.dof.axial_ca = 0.04;
  for (const auto& [name, scene] : {std::pair{"tilted", tilted}, {"axial CA", axial}}) {
    const ModeMetrics m = against_reference(scene, demo_volume(), 64);
    std::printf("%s vs reference: paper %.2f dB, calibrated %.2f dB (plain lens: %.2f, %.2f)\n", name, m.paper.psnr_db,
                m.calibrated.psnr_db, base.paper.psnr_db, base.calibrated.psnr_db);
    EXPECT_GT(m.calibrated.psnr_db, base.calibrated.psnr_db - 2.0) << name;
    EXPECT_GT(m.calibrated.psnr_db, m.paper.psnr_db) << name;
  }
}

// R = 0 is a pinhole: one sample per pixel whether sampling is fixed or adaptive.
TEST(ReferenceRenderer, ZeroRateEqualsNoDof) {
  Scene scene = demo_scene(64);
  auto cpu = make_renderer("cpu");
  auto ref = make_renderer("reference");
  scene.dof.enabled = false;
  const Image sharp = finished(*cpu, scene, demo_volume());
  scene.dof.enabled = true;
  scene.dof.rate = 0.0;
  for (const double noise : {0.0, 0.01}) {
    scene.render.lens_noise = noise;
    const RenderResult r = ref->render(scene, demo_volume());
    EXPECT_EQ(r.stats.lens_samples, 1.0) << "lens noise " << noise;
    EXPECT_PSNR_AT_LEAST(finish_image(r.image, scene.render), sharp, 60.0);
  }
}

TEST(ReferenceRenderer, ErrorFallsAsLensSamplesGrow) {
  Scene scene = demo_scene(48);
  scene.dof.enabled = true;
  auto ref = make_renderer("reference");
  scene.render.lens_samples = 256;
  const Image truth = finished(*ref, scene, demo_volume());
  double previous = 0.0;
  for (int k : {4, 16, 64}) {
    scene.render.lens_samples = k;
    scene.render.seed = 99; // independent of the truth's samples
    const double db = psnr_db(finished(*ref, scene, demo_volume()), truth);
    std::printf("K=%d vs K=256: %.2f dB\n", k, db);
    EXPECT_GT(db, previous + 2.0) << "K=" << k;
    previous = db;
  }
}

// Fixed and adaptive sampling alike: each pixel's samples hash (seed, pixel, sample).
TEST(ReferenceRenderer, OutputDoesNotDependOnThreadCount) {
  Scene scene = demo_scene(32);
  scene.dof.enabled = true;
  auto ref = make_renderer("reference");
  const test::ThreadCountGuard guard;
  for (const auto& [samples, noise] : {std::pair{9, 0.0}, {64, 0.003}}) {
    scene.render.lens_samples = samples, scene.render.lens_noise = noise;
    set_thread_count(1);
    const Image one = ref->render(scene, demo_volume()).image;
    set_thread_count(0);
    const Image all = ref->render(scene, demo_volume()).image;
    for (std::size_t i = 0; i < one.pixels.size(); ++i)
      ASSERT_EQ(one.pixels[i], all.pixels[i]) << "pixel " << i << ", lens noise " << noise;
  }
}

TEST(ReferenceRenderer, RejectsZeroLensSamples) {
  Scene scene = demo_scene(8);
  scene.dof.enabled = true;
  scene.render.lens_samples = 0;
  EXPECT_THROW(make_renderer("reference")->render(scene, demo_volume()).image, InputError);
}

// Adaptive sampling (docs/design.md §6) against a K = 256 image: the quality of K = 64 from
// fewer samples per pixel on average, since in-focus and empty pixels stop after the first
// round. Measured (AVX-512): fixed 52.5 dB, adaptive 53.7 dB from 24.2 samples per pixel.
TEST(ReferenceRenderer, AdaptiveSamplingReachesFixedQualityWithFewerSamples) {
  Scene scene = demo_scene(64);
  scene.dof.enabled = true;
  auto ref = make_renderer("reference");
  scene.render.lens_samples = 256;
  const Image truth = finished(*ref, scene, demo_volume());
  scene.render.seed = 99; // independent of the truth's samples
  scene.render.lens_samples = 64;
  const RenderResult fixed = ref->render(scene, demo_volume());
  EXPECT_EQ(fixed.stats.lens_samples, 64.0);
  scene.render.lens_noise = 0.016; // at most 64 too
  const RenderResult adaptive = ref->render(scene, demo_volume());
  const double fixed_db = psnr_db(finish_image(fixed.image, scene.render), truth);
  const double adaptive_db = psnr_db(finish_image(adaptive.image, scene.render), truth);
  std::printf("vs K=256: fixed K=64 %.2f dB, adaptive %.2f dB with %.1f samples per pixel\n", fixed_db, adaptive_db,
              adaptive.stats.lens_samples);
  EXPECT_GT(adaptive_db, fixed_db - 0.5);
  EXPECT_LT(adaptive.stats.lens_samples, 0.75 * 64.0);
  EXPECT_GE(adaptive.stats.lens_samples, 8.0) << "every pixel takes the first round";
}

// The CoC drives the count: the same scene with a wider aperture takes more samples.
// Measured (AVX-512): 11.0 samples per pixel at R = 0.005, 25.0 at R = 0.06.
TEST(ReferenceRenderer, AdaptiveSamplingSpendsMoreWhereTheCocIsLarger) {
  Scene scene = demo_scene(48);
  scene.dof.enabled = true;
  scene.render.lens_samples = 64, scene.render.lens_noise = 0.016;
  auto ref = make_renderer("reference");
  scene.dof.rate = 0.005;
  const double narrow = ref->render(scene, demo_volume()).stats.lens_samples;
  scene.dof.rate = 0.06;
  const double wide = ref->render(scene, demo_volume()).stats.lens_samples;
  std::printf("mean lens samples: R=0.005 %.1f, R=0.06 %.1f\n", narrow, wide);
  EXPECT_GT(wide, 1.5 * narrow);
}

TEST(ReferenceRenderer, RejectsANegativeLensNoise) {
  Scene scene = demo_scene(8);
  scene.dof.enabled = true;
  scene.render.lens_noise = -0.5;
  try {
    (void)make_renderer("reference")->render(scene, demo_volume());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("render.lens_noise"), std::string::npos) << e.what();
  }
}

TEST(ReferenceQuality, CalibratedIsCloserThanPaperOnTheDemo) {
  expect_calibrated_closer("demo", demo_scene(96), demo_volume(), 64);
}

class RealScene : public ::testing::TestWithParam<const char*> {};

TEST_P(RealScene, CalibratedIsCloserThanPaper) {
  const std::string scene_file = std::string(FOCAL_SOURCE_DIR) + "/scenes/" + GetParam();
  Scene scene = load_scene_file(scene_file);
  ASSERT_TRUE(std::filesystem::exists(scene.volume.path)) << scene.volume.path << " is missing (data/)";
  const Volume volume = read_volume(scene.volume.path);
  scene.render.width = scene.render.height = 72;
  expect_calibrated_closer(GetParam(), scene, volume, 36);
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, RealScene, ::testing::Values("chest-ct.json", "mri-head.json"),
                         [](const auto& scene) {
                           std::string n = scene.param;
                           return n.substr(0, n.find('-'));
                         });

} // namespace focal

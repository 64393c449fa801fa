// GL renderer properties that need no CPU image: analytic slabs, image orientation,
// invariants of docs/design.md §7, caching across frames.
#include <algorithm>
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include <focal/backends/gl/gl_renderer.h>
#include <focal/frame/frame_setup.h>

#include "gl_test_scenes.h"
#include "gl_test_support.h"
#include "support/blob_frames.h"

namespace focal::test {
namespace {

// Alpha of the centre pixel of a homogeneous slab: every slice whose sample lies in the box
// contributes α = 1 − (1 − α_tf)^(Δ·|dir|/ℓ_ref) (docs/design.md §2–3).
double slab_alpha(const Scene& scene, const Volume& volume, int x, int y, double alpha_tf) {
  const FrameSetup f = prepare_frame(scene, volume);
  const glm::dvec3 dir = f.view.pixel_dir(x, y);
  const glm::dvec3 hi = glm::dvec3(volume.geometry.dims - 1);
  int inside = 0;
  for (double z : f.plan.depths) {
    const glm::dvec3 u = volume.geometry.world_to_index(f.view.to_world(z * dir));
    if (glm::all(glm::greaterThanEqual(u, glm::dvec3(0.0))) && glm::all(glm::lessThanEqual(u, hi))) ++inside;
  }
  const double exponent = f.plan.delta * glm::length(dir) / f.shading.reference_length;
  return 1.0 - std::pow(1.0 - alpha_tf, inside * exponent);
}

class GlRendererTest : public ::testing::Test {
protected:
  void SetUp() override {
    FOCAL_REQUIRE_GL();
    renderer = gl::make_gl_renderer();
  }
  std::unique_ptr<Renderer> renderer;
};

TEST_F(GlRendererTest, HomogeneousSlabMatchesAnalyticTransmittance) {
  const Volume slab = procedural_volume(24, [](int, int, int) { return 1.0f; });
  const glm::vec4 rgba(1.0f, 0.5f, 0.25f, 0.05f);
  for (bool dof : {false, true}) {
    Scene scene = analytic_scene(rgba, 64);
    scene.render.slice_distance = 0.3; // no slice on a face of the box: the count is exact
    scene.dof.enabled = dof;
    scene.dof.rate = 0.01; // uniform interior: blur must not change it
    const Image image = renderer->render(scene, slab).image;
    const double expected = slab_alpha(scene, slab, 32, 32, rgba.a);
    const glm::vec4 p = image.at(32, 32);
    EXPECT_NEAR(p.a, expected, 2e-4) << (dof ? "dof" : "no dof");
    EXPECT_NEAR(p.r, expected * rgba.r, 2e-4);
    EXPECT_NEAR(p.g, expected * rgba.g, 2e-4);
    EXPECT_NEAR(p.b, expected * rgba.b, 2e-4);
    EXPECT_EQ(image.at(0, 0).a, 0.0f) << "outside the box is transparent";
  }
}

TEST_F(GlRendererTest, ImageIsTopRowFirst) {
  // opaque only in the upper half of the box (world +z is up in the anterior view)
  const Volume top = procedural_volume(24, [](int, int, int k) { return k >= 12 ? 1.0f : 0.0f; });
  const Scene scene = analytic_scene({1.0f, 1.0f, 1.0f, 1.0f}, 48);
  const Image image = renderer->render(scene, top).image;
  EXPECT_GT(image.at(24, 16).a, 0.9f);
  EXPECT_LT(image.at(24, 31).a, 0.1f);
}

TEST_F(GlRendererTest, ZeroRateEqualsNoDof) {
  TestCase c = demo_case(48, 96);
  c.scene.dof.enabled = false;
  const Image reference = renderer->render(c.scene, *c.volume).image;
  for (DofMode mode : {DofMode::paper, DofMode::calibrated}) {
    Scene s = c.scene;
    s.dof.enabled = true;
    s.dof.mode = mode;
    s.dof.rate = 0.0;
    const double psnr = finished_psnr(renderer->render(s, *c.volume).image, reference, s.render);
    std::printf("R = 0 %s vs no DOF: %.1f dB\n", mode == DofMode::paper ? "paper" : "calibrated", psnr);
    EXPECT_GE(psnr, 60.0);
  }
}

TEST_F(GlRendererTest, PrecomputedGradientsMatchOnTheFly) {
  TestCase c = demo_case(48, 96);
  c.scene.dof.enabled = false;
  const Image on_the_fly = renderer->render(c.scene, *c.volume).image;
  c.scene.shading.gradients = GradientMode::precomputed;
  const Image precomputed = renderer->render(c.scene, *c.volume).image;
  float largest = 0.0f;
  for (std::size_t i = 0; i < precomputed.pixels.size(); ++i)
    for (int ch = 0; ch < 4; ++ch)
      largest = std::max(largest, std::abs(precomputed.pixels[i][ch] - on_the_fly.pixels[i][ch]));
  EXPECT_GT(largest, 0.0f) << "the two gradient modes sample differently";
  const double psnr = finished_psnr(precomputed, on_the_fly, c.scene.render);
  std::printf("precomputed vs on-the-fly gradients: %.1f dB (largest difference %.2g)\n", psnr, largest);
  EXPECT_GE(psnr, 40.0);
}

// The demo with one render.gl_* key switched on against the default: a different image (the key
// reaches the renderer) within `min_db` of it.
void with_gl_key(Renderer& renderer, bool RenderSettings::*key, const char* what, double min_db) {
  TestCase c = demo_case(48, 96);
  const Image base = renderer.render(c.scene, *c.volume).image;
  c.scene.render.*key = !(c.scene.render.*key);
  const Image changed = renderer.render(c.scene, *c.volume).image;
  EXPECT_NE(changed.pixels, base.pixels) << what << " changes the image";
  const double psnr = finished_psnr(changed, base, c.scene.render);
  std::printf("%s: %.1f dB\n", what, psnr);
  EXPECT_GE(psnr, min_db) << what;
}

TEST_F(GlRendererTest, HalfFloatBuffersStayClose) {
  with_gl_key(*renderer, &RenderSettings::gl_half_float, "RGBA16F vs RGBA32F buffers (render.gl_half_float)", 35.0);
}

TEST_F(GlRendererTest, HardwareFilteringStaysClose) {
  with_gl_key(*renderer, &RenderSettings::gl_hardware_filter,
              "hardware vs exact bilinear taps (render.gl_hardware_filter)", 35.0);
}

TEST_F(GlRendererTest, ReusedAcrossFramesAndNoticesEditedVolumes) {
  Volume volume = procedural_volume(20, [](int i, int j, int k) { return (i + j + k) / 57.0f; });
  Scene scene = analytic_scene({1.0f, 0.8f, 0.6f, 0.2f}, 40);
  scene.shading.model = ShadingModel::phong;
  scene.shading.gradients = GradientMode::precomputed;
  const Image first = renderer->render(scene, volume).image;
  const Image again = renderer->render(scene, volume).image;
  EXPECT_EQ(first.pixels, again.pixels);
  float* voxels = volume.voxels.data<float>();
  for (std::size_t i = 0; i < volume.voxels.size(); ++i)
    voxels[i] = 1.0f - voxels[i]; // edited in place: same pointer, new contents
  const Image edited = renderer->render(scene, volume).image;
  EXPECT_NE(first.pixels, edited.pixels);
  scene.transfer_function.tf1d.points.back().rgba.a = 0.6f; // new TF, same volume
  const Image denser = renderer->render(scene, volume).image;
  EXPECT_GT(denser.at(20, 20).a, edited.at(20, 20).a);
}

// The textures key on Volume::key(): a second frame written into the first one's buffer (same
// address, same size) is uploaded, even where a sampled hash of the voxels would not change.
TEST_F(GlRendererTest, ASecondFrameInTheFirstOnesBufferIsUploaded) {
  Volume frame = blob_frame(k_blob_left);
  const Scene scene = blob_scene(frame);
  const Image first = renderer->render(scene, frame).image;
  ASSERT_GT(alpha_in_columns(first, 0, 16), 10.0);
  const std::byte* address = std::as_const(frame).voxels.bytes();
  write_blob_frame(frame, k_blob_right);
  ASSERT_EQ(std::as_const(frame).voxels.bytes(), address);
  const Image second = renderer->render(scene, frame).image;
  EXPECT_GT(alpha_in_columns(second, 16, 32), 10.0) << "rendered the first frame's texture";
  EXPECT_LT(alpha_in_columns(second, 0, 16), 1e-3);
}

} // namespace
} // namespace focal::test

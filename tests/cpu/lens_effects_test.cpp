// Tilt, shift and chromatic aberration in the slice renderer (docs/design.md §1, §4.6–4.7):
// known answers on procedural targets.
#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

#include <gtest/gtest.h>

#include <focal/frame/demo_scene.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/metrics.h>
#include <focal/frame/post_process.h>
#include <focal/frame/renderer.h>

#include "support/image_asserts.h"
#include "support/test_volumes.h"

namespace focal {

namespace {

const Volume& demo_volume() {
  static const Volume v = make_demo_volume(96);
  return v;
}

Scene demo_scene(int size, DofMode mode) {
  Scene s = make_demo_scene();
  s.render.width = s.render.height = size;
  s.dof.focus = demo_volume().geometry.world_center();
  s.dof.mode = mode;
  return s;
}

Image finished(const Scene& s, const Volume& v) {
  return finish_image(make_renderer("cpu")->render(s, v).image, s.render);
}

// A plate rising towards the camera at the top of the image (z = 32 + (y − 48)/2), with a
// 4-voxel checker of two opaque greys, seen down −z from 150 above the volume's centre.
struct SlantedPlate {
  Volume volume = test::make_volume({96, 96, 64}, glm::dvec3(1.0), [](int i, int j, int k) {
    const double plate = 32.0 + (j - 48) * 0.5;
    if (std::abs(k - plate) > 1.5) return 0.0f;
    return ((i / 4 + j / 4) % 2) != 0 ? 1.0f : 0.5f;
  });
  Scene scene;
  SlantedPlate() {
    TransferFunction tf;
    tf.tf1d.points = {{0.0, {0, 0, 0, 0}}, {0.3, {0, 0, 0, 0}}, {0.45, {0.2f, 0.2f, 0.2f, 1}}, {1.0, {1, 1, 1, 1}}};
    scene = test::axis_scene(volume, 150.0, 96, tf);
    scene.dof.enabled = true;
    scene.dof.mode = DofMode::calibrated;
    scene.dof.rate = 0.12;
    scene.dof.focus = volume.geometry.world_center();
  }
};

// Gradient energy of the image's luminance over rows [y0, y1), columns 12 to 84.
double sharpness(const Image& image, int y0, int y1) {
  const auto lum = [&](int x, int y) {
    const glm::vec4 p = image.at(x, y);
    return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
  };
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = 12; x < 84; ++x) {
      const double gx = lum(x + 1, y) - lum(x, y), gy = lum(x, y + 1) - lum(x, y);
      sum += gx * gx + gy * gy;
    }
  return sum;
}

// A block of opaque white voxels (one voxel by default) at view depth 60, the focus at
// depth 70 (as in dof_test.cpp).
struct Dot {
  Volume volume;
  Scene scene;
  explicit Dot(glm::ivec3 at = {32, 32, 30}, int half = 0)
      : volume(test::make_volume({65, 65, 41}, glm::dvec3(1.0), [at, half](int i, int j, int k) {
          return (std::abs(i - at.x) <= half && std::abs(j - at.y) <= half && k == at.z) ? 1.0f : 0.0f;
        })) {
    scene = test::axis_scene(volume, 70.0, 129, test::step_tf(0.9, 0.01, {1, 1, 1, 1}));
    scene.dof.enabled = true;
    scene.dof.mode = DofMode::calibrated;
    scene.render.coarse_shading = false; // a level's samples average the dot's, which it is narrower than
    // a one-voxel layer: post-classified, it is one slice's sample (pre-integrated, the segments
    // on both sides of the voxel take its peak), which the blur's moments assume
    scene.render.classification = Classification::post;
  }
};

} // namespace

class TiltModes : public ::testing::TestWithParam<DofMode> {};

TEST_P(TiltModes, AnAlmostUntiltedPlaneGivesTheUntiltedImage) {
  Scene scene = demo_scene(96, GetParam());
  const Image untilted = finished(scene, demo_volume());
  scene.dof.tilt_x = 1e-4;
  EXPECT_TRUE(tilted_dof(prepare_frame(scene, demo_volume()))) << "the per-pixel split traversal runs";
  EXPECT_PSNR_AT_LEAST(finished(scene, demo_volume()), untilted, 50.0);
}

INSTANTIATE_TEST_SUITE_P(BothModes, TiltModes, ::testing::Values(DofMode::paper, DofMode::calibrated),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(Tilt, APlaneTiltedOntoASlantedPlateKeepsItSharpAlongItsLength) {
  SlantedPlate plate;
  const Image flat = finish_image(make_renderer("cpu")->render(plate.scene, plate.volume).image, plate.scene.render);
  plate.scene.dof.tilt_x = std::atan(-0.5) * 180.0 / std::numbers::pi; // depth falls 0.5 per unit up
  const Image tilted = finish_image(make_renderer("cpu")->render(plate.scene, plate.volume).image, plate.scene.render);
  const double flat_top = sharpness(flat, 8, 24), flat_mid = sharpness(flat, 40, 56),
               flat_bottom = sharpness(flat, 72, 88);
  const double top = sharpness(tilted, 8, 24), mid = sharpness(tilted, 40, 56), bottom = sharpness(tilted, 72, 88);
  std::printf("gradient energy top / middle / bottom: untilted %.3f %.3f %.3f, tilted %.3f %.3f %.3f\n", flat_top,
              flat_mid, flat_bottom, top, mid, bottom);
  EXPECT_LT(flat_top, 0.5 * flat_mid) << "untilted: sharp only near the focus row";
  EXPECT_LT(flat_bottom, 0.5 * flat_mid);
  EXPECT_GT(top, 0.7 * mid) << "tilted onto the plate: sharp along its whole length";
  EXPECT_GT(bottom, 0.7 * mid);
  EXPECT_GT(top, 2.0 * flat_top);
  EXPECT_GT(bottom, 2.0 * flat_bottom);
}

// The shifted window shows the unshifted view's pixel (x + shift_x·W, y − shift_y·H): with
// and without DOF, since the CoC follows the depth along the optical axis, not the image centre.
TEST(Shift, MovesTheWindowOverTheSameImage) {
  for (const bool dof : {false, true}) {
    Scene scene = demo_scene(96, DofMode::calibrated);
    scene.dof.enabled = dof;
    const Image centred = finished(scene, demo_volume());
    scene.camera.shift_x = 0.125;
    scene.camera.shift_y = -0.0625;
    const Image shifted = finished(scene, demo_volume());
    Image a(60, 60), b(60, 60);
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 60; ++x) a.at(x, y) = shifted.at(x + 12, y + 12), b.at(x, y) = centred.at(x + 24, y + 18);
    EXPECT_PSNR_AT_LEAST(a, b, 45.0) << (dof ? "with DOF" : "without DOF");
  }
}

TEST(AxialCa, EachChannelBlursWithItsOwnCircleOfConfusion) {
  Dot dot;
  const double rate = 0.15, d = 0.05, z = 60.0, zf = 70.0;
  dot.scene.dof.rate = rate;
  dot.scene.dof.axial_ca = d;
  const FrameSetup frame = prepare_frame(dot.scene, dot.volume);
  const double aperture = rate * zf, s = frame.view.pixels_per_unit;
  Scene sharp = dot.scene;
  sharp.dof.enabled = false;
  const Image pinhole = make_renderer("cpu")->render(sharp, dot.volume).image;
  dot.scene.render.lens_samples = 256;
  for (const char* name : {"cpu", "reference"}) {
    const Image blurred = make_renderer(name)->render(dot.scene, dot.volume).image;
    std::array<double, 3> variance{}, rho{};
    for (int c = 0; c < 3; ++c) {
      const double zc = zf * (1.0 + (1 - c) * d);
      rho[c] = aperture * std::abs(z - zc) / zc * s / z;
      const test::Moments m0 = test::channel_moments(pinhole, c), m1 = test::channel_moments(blurred, c);
      variance[c] = 0.5 * ((m1.var_x - m0.var_x) + (m1.var_y - m0.var_y));
      std::printf("%s channel %d: rho %.3f px, variance %.3f, rho^2/4 %.3f\n", name, c, rho[c], variance[c],
                  rho[c] * rho[c] / 4.0);
    }
    for (int c = 0; c < 3; ++c) {
      if (std::string_view(name) == "cpu") { // calibrated: the disk's variance itself
        EXPECT_NEAR(variance[c], rho[c] * rho[c] / 4.0, 0.05 * rho[c] * rho[c] / 4.0) << name << " channel " << c;
      } else { // the reference's point target shows ~10 % less in every channel: each relative to green
        const double want = rho[c] * rho[c] / (rho[1] * rho[1]);
        EXPECT_NEAR(variance[c] / variance[1], want, 0.05 * want) << name << " channel " << c;
      }
    }
  }
}

TEST(LateralCa, ScalesEachChannelAboutTheOpticalCentre) {
  // a smooth blob off the axis (so that centroids are not rounded to pixels), at the pinhole
  Dot dot;
  dot.volume = test::make_volume({65, 65, 41}, glm::dvec3(1.0), [](int i, int j, int k) {
    return k == 20 ? static_cast<float>(std::exp(-((i - 44) * (i - 44) + (j - 26) * (j - 26)) / 8.0)) : 0.0f;
  });
  dot.scene.transfer_function = test::step_tf(0.02, 0.9, {1, 1, 1, 1});
  dot.scene.dof.rate = 0.0;
  const double l = 0.02;
  const Image plain = make_renderer("cpu")->render(dot.scene, dot.volume).image;
  dot.scene.dof.lateral_ca = l;
  const FrameSetup frame = prepare_frame(dot.scene, dot.volume);
  const glm::dvec2 centre = frame.view.optical_centre();
  for (const char* name : {"cpu", "reference"}) {
    const Image scaled = make_renderer(name)->render(dot.scene, dot.volume).image;
    for (int c = 0; c < 3; ++c) {
      const double scale = 1.0 + (1 - c) * l;
      const test::Moments m0 = test::channel_moments(plain, c), m1 = test::channel_moments(scaled, c);
      // pixel centres at +0.5 in the moments' frame of pixel indices
      EXPECT_NEAR(m1.mean_x + 0.5, centre.x + scale * (m0.mean_x + 0.5 - centre.x), 0.1) << name << " channel " << c;
      EXPECT_NEAR(m1.mean_y + 0.5, centre.y + scale * (m0.mean_y + 0.5 - centre.y), 0.1) << name << " channel " << c;
    }
  }
}

} // namespace focal

// The aperture's shape (docs/design.md §6) and the point-spread functions of the calibrated
// slice renderer and of the reference (docs/depth-of-field.md, "Where the error comes from").
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <focal/backends/reference/lens_sampling.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/renderer.h>

#include "support/test_volumes.h"

namespace focal {

namespace {

// Per-axis variance and fourth cumulant (mean of x and y) of a weighted point set.
struct Cumulants {
  double k2 = 0.0, k4 = 0.0;
};

template <class Weight> Cumulants cumulants(int w, int h, const Weight& weight) {
  double mass = 0.0, mx = 0.0, my = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) mass += weight(x, y), mx += weight(x, y) * x, my += weight(x, y) * y;
  mx /= mass, my /= mass;
  double m2[2] = {}, m4[2] = {};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double a = weight(x, y), dx = x - mx, dy = y - my;
      m2[0] += a * dx * dx, m2[1] += a * dy * dy, m4[0] += a * dx * dx * dx * dx, m4[1] += a * dy * dy * dy * dy;
    }
  Cumulants c;
  for (int i = 0; i < 2; ++i) {
    const double v = m2[i] / mass;
    c.k2 += 0.5 * v, c.k4 += 0.5 * (m4[i] / mass - 3.0 * v * v);
  }
  return c;
}

Cumulants alpha_cumulants(const Image& image) {
  return cumulants(image.width, image.height, [&](int x, int y) { return static_cast<double>(image.at(x, y).a); });
}

// One dim voxel (peak opacity ~0.1, so that compositing is close to linear) at view depth 70,
// seen down −z; the focus 12 behind it, so it lies in the front set.
struct DimDot {
  Volume volume = test::make_volume({49, 49, 41}, glm::dvec3(1.0),
                                    [](int i, int j, int k) { return i == 24 && j == 24 && k == 20 ? 1.0f : 0.0f; });
  Scene scene;
  DimDot() {
    TransferFunction tf;
    tf.tf1d.points = {{0.0, {1, 1, 1, 0}}, {0.05, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0.1f}}};
    scene = test::axis_scene(volume, 70.0, 65, tf);
    scene.render.slice_distance = 0.5;
    scene.render.lens_samples = 196;
    scene.dof.mode = DofMode::calibrated;
    scene.dof.focus = volume.geometry.world_center() - glm::dvec3(0.0, 0.0, 12.0);
  }
  // the rate giving the dot a CoC of rho pixels
  void set_coc(double rho) {
    const double z = 70.0, zf = 82.0;
    const double s = prepare_frame(scene, volume).view.pixels_per_unit;
    scene.dof.rate = rho * z / ((zf - z) * s);
  }
};

} // namespace

// The Gaussian aperture has the disk's per-axis variance, 1/4 of the radius squared, and a
// Gaussian's zero fourth cumulant; the disk's is −(1/4)²  (κ4/κ2² = −1).
TEST(Aperture, GaussianHasTheDisksVarianceAndNoFourthCumulant) {
  const reference::LensGrid grid(4096);
  for (const bool gaussian : {false, true}) {
    double m2 = 0.0, m4 = 0.0, mean = 0.0;
    for (int s = 0; s < grid.count(); ++s) {
      const glm::dvec2 p = grid.sample(11, 5, s, gaussian);
      mean += p.x + p.y;
      m2 += p.x * p.x + p.y * p.y;
      m4 += p.x * p.x * p.x * p.x + p.y * p.y * p.y * p.y;
    }
    const double n = 2.0 * grid.count(), v = m2 / n;
    EXPECT_NEAR(mean / n, 0.0, 0.005);
    EXPECT_NEAR(v, 0.25, 0.005) << (gaussian ? "gaussian" : "disk");
    EXPECT_NEAR((m4 / n - 3.0 * v * v) / (v * v), gaussian ? 0.0 : -1.0, 0.06) << (gaussian ? "gaussian" : "disk");
  }
}

// Kernel shape: a point blurs by ρ²/4 in every renderer; its shape is a disk's in the
// reference with a disk aperture (κ4/κ2² = −1) and a Gaussian's (0) with a Gaussian
// aperture and in the calibrated slice renderer, whose many small blurs add up to one.
TEST(PointSpreadFunction, CalibratedHasTheVarianceOfTheDiskAndTheShapeOfAGaussian) {
  DimDot dot;
  Scene sharp = dot.scene;
  const Cumulants pinhole = alpha_cumulants(make_renderer("cpu")->render(sharp, dot.volume).image);
  for (const double rho : {4.0, 6.0}) {
    dot.set_coc(rho);
    dot.scene.dof.enabled = true;
    struct Case {
      const char* renderer;
      Aperture aperture;
      double k4;
    };
    for (const Case c : {Case{"cpu", Aperture::disk, 0.0}, Case{"reference", Aperture::disk, -1.0},
                         Case{"reference", Aperture::gaussian, 0.0}}) {
      Scene scene = dot.scene;
      scene.dof.aperture = c.aperture;
      const Cumulants blurred = alpha_cumulants(make_renderer(c.renderer)->render(scene, dot.volume).image);
      const double k2 = blurred.k2 - pinhole.k2, k4 = (blurred.k4 - pinhole.k4) / (k2 * k2);
      std::printf("rho %.0f px, %s %s: variance / (rho^2/4) %.3f, k4/k2^2 %+.3f\n", rho, c.renderer,
                  std::string(to_string(c.aperture)).c_str(), k2 / (rho * rho / 4.0), k4);
      EXPECT_NEAR(k2, rho * rho / 4.0, 0.05 * rho * rho / 4.0) << c.renderer << " " << to_string(c.aperture);
      EXPECT_NEAR(k4, c.k4, 0.3) << c.renderer << " " << to_string(c.aperture);
    }
  }
}

// The slice renderers blur by the CoC's variance whatever the aperture: the aperture is
// what the reference traces.
TEST(Aperture, DoesNotChangeTheSliceRenderersImage) {
  DimDot dot;
  dot.set_coc(5.0);
  dot.scene.dof.enabled = true;
  const Image disk = make_renderer("cpu")->render(dot.scene, dot.volume).image;
  dot.scene.dof.aperture = Aperture::gaussian;
  const Image gaussian = make_renderer("cpu")->render(dot.scene, dot.volume).image;
  ASSERT_EQ(disk.pixels.size(), gaussian.pixels.size());
  for (std::size_t i = 0; i < disk.pixels.size(); ++i) ASSERT_EQ(disk.pixels[i], gaussian.pixels[i]) << i;
}

} // namespace focal

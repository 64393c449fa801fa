// The photographic lens (docs/design.md §4): A = f/N, R = A / (2·z_f), the default focal
// length from the field of view on a 24 mm sensor, and the errors of bad lens parameters.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/lens.h>

namespace focal {
namespace {

TEST(Lens, DefaultFocalLengthGivesTheFieldOfViewOnTheSensor) {
  // a 50 mm lens sees 2·atan(12/50) = 26.99° vertically on a 24 mm high sensor
  const double fov = 2.0 * std::atan(12.0 / 50.0) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(focal_length_for_fov(fov), 50.0, 1e-9);
  EXPECT_NEAR(focal_length_for_fov(90.0), 12.0, 1e-9);
}

TEST(Lens, FNumberAndRateConvertBothWays) {
  // f = 50 mm at f/2: A = 25 mm; focused at 1 m: R = 25 / 2000
  EXPECT_DOUBLE_EQ(rate_from_f_number(2.0, 50.0, 1000.0, 1.0), 0.0125);
  EXPECT_DOUBLE_EQ(f_number_from_rate(0.0125, 50.0, 1000.0, 1.0), 2.0);
  // the same scene in centimetres: R is a ratio of lengths and does not change
  EXPECT_DOUBLE_EQ(rate_from_f_number(2.0, 50.0, 100.0, 10.0), 0.0125);
  for (double n : {1.4, 2.8, 5.6, 11.0, 22.0})
    EXPECT_NEAR(f_number_from_rate(rate_from_f_number(n, 85.0, 640.0, 1.0), 85.0, 640.0, 1.0), n, 1e-12);
  EXPECT_TRUE(std::isinf(f_number_from_rate(0.0, 50.0, 1000.0, 1.0))) << "R = 0 is a pinhole";
}

TEST(Lens, DescribesEitherFormInTheOther) {
  DofSettings dof;
  dof.rate = 0.0125;
  dof.focal_length = 50.0;
  LensDescription lens = describe_lens(dof, 1000.0, 30.0);
  EXPECT_DOUBLE_EQ(lens.rate, 0.0125);
  EXPECT_DOUBLE_EQ(lens.f_number, 2.0);
  EXPECT_EQ(to_string(lens), "R 0.0125 = 50 mm f/2 at 1000 mm");
  dof.f_number = 4.0; // wins over the rate
  lens = describe_lens(dof, 1000.0, 30.0);
  EXPECT_DOUBLE_EQ(lens.rate, 0.00625);
  dof = DofSettings{};
  EXPECT_NE(to_string(describe_lens(dof, 500.0, 30.0)).find("a pinhole"), std::string::npos);
}

TEST(Lens, AnFNumberSceneDrawsTheFrameOfItsRate) {
  const Volume volume = make_demo_volume(32);
  Scene scene = make_demo_scene();
  scene.render.width = scene.render.height = 32;
  scene.dof.f_number = 2.8;
  scene.dof.focal_length = 85.0;
  const FrameSetup by_stop = prepare_frame(scene, volume);
  const double rate = rate_from_f_number(2.8, 85.0, by_stop.plan.focus_depth, 1.0);
  EXPECT_DOUBLE_EQ(by_stop.lens.rate, rate);
  scene.dof.f_number.reset();
  scene.dof.rate = rate;
  const FrameSetup by_rate = prepare_frame(scene, volume);
  EXPECT_EQ(by_stop.untilted_filters().radius, by_rate.untilted_filters().radius);
  EXPECT_EQ(by_stop.untilted_filters().dilation, by_rate.untilted_filters().dilation);
}

TEST(Lens, BadParametersNameThemselves) {
  const Volume volume = make_demo_volume(16);
  const auto error_at = [&](auto&& edit) {
    Scene scene = make_demo_scene();
    edit(scene.dof);
    try {
      prepare_frame(scene, volume);
    } catch (const InputError& e) {
      return e.location();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_at([](DofSettings& d) { d.f_number = 0.0; }), "dof.f_number");
  EXPECT_EQ(error_at([](DofSettings& d) { d.f_number = -1.4; }), "dof.f_number");
  EXPECT_EQ(error_at([](DofSettings& d) { d.f_number = std::numeric_limits<double>::infinity(); }), "dof.f_number");
  EXPECT_EQ(error_at([](DofSettings& d) { d.focal_length = 0.0; }), "dof.focal_length");
  EXPECT_EQ(error_at([](DofSettings& d) { d.world_unit_mm = -1.0; }), "dof.world_unit_mm");
}

} // namespace
} // namespace focal

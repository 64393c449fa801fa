// `focal render VOLUME`: a bare volume renders as a depth-of-field picture (frame/volume_scene.h),
// and the options given on the command line win over its defaults.
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <focal/frame/metrics.h>
#include <focal/frame/pick_focus.h>
#include <focal/frame/volume_scene.h>
#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>
#include <focal/io/volume_reader.h>

#include "support/cli_runner.h"
#include "support/test_data.h"

namespace focal {

namespace {

using test::focal_cli;
using test::shell_quote;

struct Rendered {
  Scene scene;
  Image image;
};

// `focal render <volume> --size 96 <options>`, with the scene it used (--save-scene).
Rendered render_bare(const std::filesystem::path& volume, const std::string& name, const std::string& options) {
  const auto dir = test::temp_dir("bare");
  const auto scene = dir / (name + ".json"), image = dir / (name + ".png");
  const auto run = focal_cli("render " + shell_quote(volume) + " --size 96 -q " + options + " --save-scene " +
                             shell_quote(scene) + " -o " + shell_quote(image));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  return {load_scene_file(scene.string()), read_image(image.string())};
}

} // namespace

TEST(BareVolumeCli, RendersWithCalibratedDofFocusedAtTheImageCentre) {
  FOCAL_REQUIRE_DATA(path, "colin27-mri-head.nii.gz");
  const Rendered r = render_bare(path, "dof", "");
  EXPECT_TRUE(r.scene.dof.enabled);
  EXPECT_EQ(r.scene.dof.mode, DofMode::calibrated);
  EXPECT_GT(r.scene.dof.rate, 0.0);
  ASSERT_TRUE(r.scene.dof.focus.has_value());
  // the focus is the --focus-pixel point of the centre pixel, and R blurs the far corner by
  // the default fraction of the image height
  const Volume volume = read_volume(path.string());
  Scene probe = r.scene;
  probe.dof.focus.reset();
  const auto centre = pick_focus(probe, volume, 48, 48);
  ASSERT_TRUE(centre.has_value());
  EXPECT_EQ(*r.scene.dof.focus, *centre);
  EXPECT_EQ(r.scene.dof.rate, default_rate(r.scene, volume));
  // and the picture is blurred: it differs from the one without depth of field (about 3x dB here)
  const Rendered sharp = render_bare(path, "sharp", "--no-dof");
  EXPECT_FALSE(sharp.scene.dof.enabled);
  EXPECT_LT(psnr_db(r.image, sharp.image), 40.0) << "the default DOF must be visible";
  EXPECT_GT(psnr_db(r.image, sharp.image), 20.0) << "and moderate";
}

TEST(BareVolumeCli, OptionsOverrideTheDefaults) {
  FOCAL_REQUIRE_DATA(path, "colin27-mri-head.nii.gz");
  const Rendered r = render_bare(path, "given", "-R 0.01 --focus 90,100,80 --dof-mode paper");
  EXPECT_EQ(r.scene.dof.rate, 0.01);
  EXPECT_EQ(r.scene.dof.focus, glm::dvec3(90, 100, 80));
  EXPECT_EQ(r.scene.dof.mode, DofMode::paper);
  const Rendered tf = render_bare(
      path, "tf", R"(--set 'transfer_function.points=[{"value": 10, "alpha": 0}, {"value": 90, "alpha": 1}]')");
  ASSERT_EQ(tf.scene.transfer_function.tf1d.points.size(), 2u);
  EXPECT_EQ(tf.scene.transfer_function.tf1d.points[1].value, 90.0);
  // a TF key other than its points keeps the default ramp
  const Rendered scaled = render_bare(path, "scaled", "--set transfer_function.opacity_scale=0.5");
  EXPECT_EQ(scaled.scene.transfer_function.opacity_scale, 0.5);
  const auto ramp = default_tf_points(read_volume(path.string()).range);
  ASSERT_EQ(scaled.scene.transfer_function.tf1d.points.size(), ramp.size());
  EXPECT_EQ(scaled.scene.transfer_function.tf1d.points[1].value, ramp[1].value);
  const Rendered fnum = render_bare(path, "fnumber", "--f-number 4");
  EXPECT_EQ(fnum.scene.dof.f_number, 4.0);
}

TEST(BareVolumeCli, ItsSavedSceneRendersTheSameImage) {
  FOCAL_REQUIRE_DATA(path, "colin27-mri-head.nii.gz");
  const auto dir = test::temp_dir("bare");
  ASSERT_EQ(focal_cli("render " + shell_quote(path) + " --size 64 -q --save-scene " + shell_quote(dir / "s.json") +
                      " -o " + shell_quote(dir / "a.png"))
                .exit_code,
            0);
  // every default is written out explicitly; the file then renders without the volume's defaults
  ASSERT_EQ(focal_cli("render " + shell_quote(dir / "s.json") + " -q -o " + shell_quote(dir / "b.png")).exit_code, 0);
  EXPECT_EQ(psnr_db(read_image((dir / "a.png").string()), read_image((dir / "b.png").string())),
            std::numeric_limits<double>::infinity());
}

} // namespace focal

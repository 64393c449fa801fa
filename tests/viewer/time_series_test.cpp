// Time series in the viewer: a numbered file sequence is detected, frames
// are shown on request and while playing, and the file names come from the sequence.
#include <fstream>

#include <gtest/gtest.h>

#include <focal/frame/metrics.h>
#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>

#include "support/test_data.h"
#include "viewer_runner.h"

namespace focal {

using test::run_viewer_script;
using test::shell_quote;

namespace {

// A 24³ float NRRD with a ball of value 1 whose centre moves along x with the frame.
void write_ball_nrrd(const std::filesystem::path& path, int frame) {
  const int n = 24;
  std::ofstream out(path, std::ios::binary);
  out << "NRRD0004\ntype: float\ndimension: 3\nsizes: " << n << " " << n << " " << n
      << "\nspacings: 1 1 1\nencoding: raw\nendian: little\n\n";
  const double cx = 6.0 + 5.0 * frame;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double r2 = (i - cx) * (i - cx) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5);
        const float v = r2 < 25.0 ? 1.0f : 0.0f;
        out.write(reinterpret_cast<const char*>(&v), sizeof v);
      }
}

// The same balls as one 4D MetaImage (NDims = 4): frames through ReadOptions::frame.
std::filesystem::path make_4d_metaimage(const std::filesystem::path& dir) {
  const int n = 24;
  std::ofstream(dir / "balls.mhd") << "ObjectType = Image\nNDims = 4\nDimSize = " << n << " " << n << " " << n
                                   << " 3\nElementSpacing = 1 1 1 1\nElementType = MET_FLOAT\n"
                                      "ElementByteOrderMSB = False\nElementDataFile = balls.raw\n";
  std::ofstream raw(dir / "balls.raw", std::ios::binary);
  for (int frame = 0; frame < 3; ++frame) {
    const double cx = 6.0 + 5.0 * frame;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double r2 = (i - cx) * (i - cx) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5);
          const float v = r2 < 25.0 ? 1.0f : 0.0f;
          raw.write(reinterpret_cast<const char*>(&v), sizeof v);
        }
  }
  return dir / "balls.mhd";
}

std::filesystem::path make_sequence(const std::filesystem::path& dir) {
  for (int f = 0; f < 3; ++f) write_ball_nrrd(dir / ("ball_00" + std::to_string(f) + ".nrrd"), f);
  return dir / "ball_000.nrrd";
}

} // namespace

TEST(ViewerTimeSeries, NumberedSequenceStepsAndWrapsAround) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_series");
  const auto first = make_sequence(dir);
  const auto p = [&](const char* name) { return (dir / name).string(); };
  const auto script =
      test::write_script(dir, std::string("expect-frame 0\nscreenshot ") + p("f0.png") +
                                  "\nframe 2\nexpect-frame 2\nscreenshot " + p("f2.png") + "\nsave-scene " +
                                  p("s2.json") + "\nstep\nexpect-frame 0\nscreenshot " + p("again.png") + "\n");
  const auto run = run_viewer_script(shell_quote(first) + " --size 48 --window 440x300", script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image f0 = read_image(p("f0.png"));
  EXPECT_LT(psnr_db(f0, read_image(p("f2.png"))), 30.0) << "the ball moved between frames";
  EXPECT_GE(psnr_db(f0, read_image(p("again.png"))), 60.0) << "step from the last frame wraps to the first";
  EXPECT_EQ(std::filesystem::path(load_scene_file(p("s2.json")).volume.path).filename(), "ball_002.nrrd");
}

TEST(ViewerTimeSeries, PlayGoesThroughEveryFrameAndWraps) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_series");
  const auto first = make_sequence(dir);
  // each wait-frame times out (non-zero exit) unless playback reaches that frame
  const auto script = test::write_script(dir, "play\nwait-frame 1\nwait-frame 2\nwait-frame 0\nwait-frame 1\npause\n"
                                              "expect-frame 1\nsave-scene " +
                                                  (dir / "s.json").string() + "\n");
  const auto run = run_viewer_script(shell_quote(first) + " --size 32 --window 440x300", script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(std::filesystem::path(load_scene_file((dir / "s.json").string()).volume.path).filename(), "ball_001.nrrd");
}

TEST(ViewerTimeSeries, FourDimensionalFileShowsItsFrames) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_series");
  const auto file = make_4d_metaimage(dir);
  const auto p = [&](const char* name) { return (dir / name).string(); };
  const auto script = test::write_script(dir, std::string("screenshot ") + p("f0.png") + "\nframe 2\nexpect-frame 2\n" +
                                                  "screenshot " + p("f2.png") + "\nsave-scene " + p("s.json") + "\n");
  const auto run = run_viewer_script(shell_quote(file) + " --size 48 --window 440x300", script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_LT(psnr_db(read_image(p("f0.png")), read_image(p("f2.png"))), 30.0);
  const Scene saved = load_scene_file(p("s.json"));
  EXPECT_EQ(saved.volume.frame, 2);
  EXPECT_EQ(std::filesystem::path(saved.volume.path).filename(), "balls.mhd");
}

} // namespace focal

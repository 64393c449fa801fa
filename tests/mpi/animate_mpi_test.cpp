// `mpirun -n N focal animate`: frame-parallel output equals the single process byte for byte.
// Every test skips, saying why, where mpirun is absent or focal was built without MPI.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_data.h"

namespace focal {

namespace {

namespace fs = std::filesystem;
using test::files_in;
using test::focal_cli;
using test::shell_quote;

bool on_path(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

// Why the MPI tests cannot run here, or empty.
std::string why_skip() {
#ifndef FOCAL_HAS_MPI
  return "focal was built without MPI (install libopenmpi-dev and reconfigure)";
#else
  if (!on_path("mpirun")) return "mpirun not found (install openmpi-bin to run the MPI tests)";
  return {};
#endif
}

struct Run {
  int exit_code = -1;
  std::string output;
};

// `mpirun -n ranks focal ARGS`: oversubscribed (more ranks than cores), allowed as root,
// without the shared-memory single-copy path that containers forbid.
Run mpirun_focal(int ranks, const std::string& args) {
  const std::string command =
      "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none "
      "mpirun --oversubscribe -n " +
      std::to_string(ranks) + " '" + FOCAL_BINARY + "' " + args + " 2>&1";
  Run run;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
    const int status = ::pclose(pipe);
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  return run;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A focus pull with a growing aperture on the demo, `frames` frames (frames differ in cost);
// rendered at 40×40 with k_small.
fs::path write_animation(const fs::path& dir, int frames) {
  std::ofstream(dir / "anim.json") << R"({"scene": ")" << FOCAL_SOURCE_DIR << R"(/scenes/demo.json",
    "fps": 4, "frames": )" << frames
                                   << R"(,
    "tracks": [{"key": "dof.focus", "interpolation": "smooth",
                "keys": [{"time": 0, "value": "auto"}, {"time": 1, "value": [88, 60, 86]}]},
               {"key": "dof.R", "keys": [{"time": 0, "value": 0.0}, {"time": 1.5, "value": 0.08}]},
               {"key": "dof.grid", "interpolation": "step", "keys": [{"time": 0, "value": 1}, {"time": 1, "value": 3}]}]})";
  return dir / "anim.json";
}

// Renders the animation with one plain process and with `ranks` MPI ranks to `pattern` and
// expects the same files, byte for byte.
const std::string k_small = " --set render.width=40 --set render.height=40 ";

void expect_same_as_one_process(int ranks, int frames, const std::string& pattern) {
  const auto dir = test::temp_dir("mpi");
  const auto anim = write_animation(dir, frames);
  const auto one = focal_cli("animate " + shell_quote(anim) + k_small + " -q -o " + shell_quote(dir / "one" / pattern));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto many =
      mpirun_focal(ranks, "animate " + shell_quote(anim) + k_small + " -o " + shell_quote(dir / "many" / pattern));
  ASSERT_EQ(many.exit_code, 0) << many.output;
  EXPECT_NE(many.output.find(std::to_string(ranks) + (ranks == 1 ? " rank," : " ranks,")), std::string::npos)
      << many.output;
  const auto names = files_in(dir / "one");
  ASSERT_EQ(static_cast<int>(names.size()), frames);
  EXPECT_EQ(files_in(dir / "many"), names);
  for (const auto& name : names)
    EXPECT_TRUE(read_bytes(dir / "one" / name) == read_bytes(dir / "many" / name)) << name << " differs";
}

} // namespace

TEST(AnimateMpi, TwoRanksWriteTheSamePngsAsOneProcess) {
  if (const auto why = why_skip(); !why.empty()) GTEST_SKIP() << why;
  expect_same_as_one_process(2, 6, "%04d.png");
}

TEST(AnimateMpi, ThreeRanksWithAnUnevenSplitWriteTheSameExrs) {
  if (const auto why = why_skip(); !why.empty()) GTEST_SKIP() << why;
  expect_same_as_one_process(3, 7, "%04d.exr");
}

TEST(AnimateMpi, OneRankUnderMpirunEqualsThePlainRun) {
  if (const auto why = why_skip(); !why.empty()) GTEST_SKIP() << why;
  expect_same_as_one_process(1, 3, "%d.png");
}

TEST(AnimateMpi, VideoFromTwoRanksEqualsOneProcess) {
  if (const auto why = why_skip(); !why.empty()) GTEST_SKIP() << why;
  if (!on_path("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
  const auto dir = test::temp_dir("mpi");
  const auto anim = write_animation(dir, 5);
  ASSERT_EQ(focal_cli("animate " + shell_quote(anim) + k_small + " -q -o " + shell_quote(dir / "one.mp4")).exit_code,
            0);
  const auto many =
      mpirun_focal(2, "animate " + shell_quote(anim) + k_small + " -q -o " + shell_quote(dir / "many.mp4"));
  ASSERT_EQ(many.exit_code, 0) << many.output;
  // mpirun binds each of 2 ranks to a core: the encoder must not take its thread count from that
  EXPECT_TRUE(read_bytes(dir / "one.mp4") == read_bytes(dir / "many.mp4")) << "rank 0 pipes the same frames in order";
}

TEST(AnimateMpi, FailingFrameStopsEveryRankAndLeavesNoVideo) {
  if (const auto why = why_skip(); !why.empty()) GTEST_SKIP() << why;
  if (!on_path("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
  const auto dir = test::temp_dir("mpi");
  {
    std::ofstream raw(dir / "series_8x8x8_uint8.raw", std::ios::binary);
    raw << std::string(8 * 8 * 8 * 2, '\x80'); // 2 frames
  }
  std::ofstream(dir / "anim.json") << R"({"scene": {"volume": {"path": "series_8x8x8_uint8.raw"},
      "camera": {"view": "anterior"}, "render": {"width": 16, "height": 16}},
    "fps": 1, "tracks": [{"key": "volume.frame", "keys": [{"time": 0, "value": 0}, {"time": 5, "value": 5}]}]})";
  fs::create_directories(dir / "v");
  const auto run =
      mpirun_focal(2, "animate " + shell_quote(dir / "anim.json") + " -o " + shell_quote(dir / "v/out.mp4"));
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("is out of range (the file has 2 frames"), std::string::npos) << run.output;
  EXPECT_TRUE(files_in(dir / "v").empty()) << "no video, no temporary file";
}

} // namespace focal

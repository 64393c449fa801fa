// `focal animate` end to end: image sequences, frame ranges, resume, video, errors.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <focal/frame/demo_scene.h>
#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>

#include "support/cli_runner.h"
#include "support/test_data.h"

namespace focal {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::files_in;
using test::focal_cli;
using test::shell_quote;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// The demo at 48×48 as scene.json, and a 5-frame focus pull on it as anim.json (4 fps, 1 s).
fs::path write_focus_pull(const fs::path& dir) {
  json scene = scene_to_json(make_demo_scene());
  scene["render"]["width"] = 48;
  scene["render"]["height"] = 48;
  write_text(dir / "scene.json", scene.dump(2));
  const json anim = {
      {"scene", "scene.json"},
      {"fps", 4},
      {"duration", 1},
      {"tracks",
       {{{"key", "dof.focus"},
         {"interpolation", "smooth"},
         {"keys", {{{"time", 0}, {"value", {{"pixel", {32, 28}}}}}, {{"time", 1}, {"value", {{"pixel", {34, 14}}}}}}}},
        {{"key", "dof.R"}, {"keys", {{{"time", 0}, {"value", 0.03}}, {{"time", 1}, {"value", 0.06}}}}}}}};
  write_text(dir / "anim.json", anim.dump(2));
  return dir / "anim.json";
}

bool on_path(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

// "nb_read_frames,width,height" of the first video stream, from ffprobe.
std::string probe(const fs::path& video) {
  const std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=codec_name,nb_read_frames,width,height,pix_fmt -of compact=p=0 " +
                              shell_quote(video) + " 2>&1";
  std::string out;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    ::pclose(pipe);
  }
  return out;
}

} // namespace

TEST(AnimateCli, WritesEveryFrameAsAPngOfTheSceneSize) {
  const auto dir = test::temp_dir("animate");
  const auto run =
      focal_cli("animate " + shell_quote(write_focus_pull(dir)) + " -o " + shell_quote(dir / "f/%04d.png"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("wrote"), std::string::npos);
  EXPECT_EQ(files_in(dir / "f"),
            (std::vector<std::string>{"0000.png", "0001.png", "0002.png", "0003.png", "0004.png"}));
  const Image image = read_image((dir / "f/0004.png").string());
  EXPECT_EQ(image.width, 48);
  EXPECT_EQ(image.height, 48);
  EXPECT_NE(read_bytes(dir / "f/0000.png"), read_bytes(dir / "f/0004.png")) << "the focus moves";
}

TEST(AnimateCli, FirstFrameOfAPullByPixelEqualsRenderWithThatFocusPixel) {
  const auto dir = test::temp_dir("animate");
  const auto anim = write_focus_pull(dir);
  ASSERT_EQ(focal_cli("animate " + shell_quote(anim) + " -q --frames 0 -o " + shell_quote(dir / "%d.png")).exit_code,
            0);
  const auto run = focal_cli("render " + shell_quote(dir / "scene.json") + " -q -R 0.03 --focus-pixel 32,28 -o " +
                             shell_quote(dir / "render.png"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(read_bytes(dir / "0.png"), read_bytes(dir / "render.png"));
}

TEST(AnimateCli, FrameRangeWritesExactlyThoseFrames) {
  const auto dir = test::temp_dir("animate");
  const auto run = focal_cli("animate " + shell_quote(write_focus_pull(dir)) + " -q --frames 1:3 -o " +
                             shell_quote(dir / "f/%04d.exr"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(files_in(dir / "f"), (std::vector<std::string>{"0001.exr", "0002.exr", "0003.exr"}));
  ASSERT_EQ(
      focal_cli("animate " + shell_quote(dir / "anim.json") + " -q --frames 4: -o " + shell_quote(dir / "g/%d.png"))
          .exit_code,
      0);
  EXPECT_EQ(files_in(dir / "g"), std::vector<std::string>{"4.png"});
}

TEST(AnimateCli, ResumeKeepsWrittenFramesAndEqualsAFullRun) {
  const auto dir = test::temp_dir("animate");
  const auto anim = write_focus_pull(dir);
  ASSERT_EQ(focal_cli("animate " + shell_quote(anim) + " -q -o " + shell_quote(dir / "full/%04d.png")).exit_code, 0);
  ASSERT_EQ(
      focal_cli("animate " + shell_quote(anim) + " -q --frames 0:1 -o " + shell_quote(dir / "part/%04d.png")).exit_code,
      0);
  write_text(dir / "part/0001.png", "kept"); // a frame already there is not rendered again
  const auto run = focal_cli("animate " + shell_quote(anim) + " --resume -o " + shell_quote(dir / "part/%04d.png"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("3 frames, 2 kept from before"), std::string::npos) << run.output;
  EXPECT_EQ(read_bytes(dir / "part/0001.png"), "kept");
  for (const char* name : {"0000.png", "0002.png", "0003.png", "0004.png"})
    EXPECT_EQ(read_bytes(dir / "part" / name), read_bytes(dir / "full" / name)) << name;
}

TEST(AnimateCli, NextRunRemovesPartialFilesOfAKilledRun) {
  // a rank 0 killed while writing leaves hidden partial files; the next run into the folder
  // removes those whose process is gone and says so, and keeps a running writer's
  const auto dir = test::temp_dir("animate");
  const auto anim = write_focus_pull(dir);
  fs::create_directories(dir / "f");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0); // reaped: no process has this id now
  const std::string stale = ".0002.png.tmp-" + std::to_string(child) + "-0";
  const std::string live = ".0003.png.tmp-" + std::to_string(::getpid()) + "-0";
  write_text(dir / "f" / stale, "half a png");
  write_text(dir / "f" / live, "being written");
  const auto run = focal_cli("animate " + shell_quote(anim) + " --resume -o " + shell_quote(dir / "f/%04d.png"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("removed " + (dir / "f" / stale).string() + ", left by an interrupted run"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(files_in(dir / "f"),
            (std::vector<std::string>{live, "0000.png", "0001.png", "0002.png", "0003.png", "0004.png"}));
}

TEST(AnimateCli, Mp4DecodesWithTheFrameCountAndSize) {
  if (!on_path("ffmpeg") || !on_path("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const auto dir = test::temp_dir("animate");
  const auto run = focal_cli("animate " + shell_quote(write_focus_pull(dir)) + " -o " + shell_quote(dir / "v/out.mp4"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string info = probe(dir / "v/out.mp4");
  EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
  EXPECT_NE(info.find("width=48|height=48"), std::string::npos) << info;
  EXPECT_NE(info.find("pix_fmt=yuv420p"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=5"), std::string::npos) << info;
  EXPECT_EQ(files_in(dir / "v"), std::vector<std::string>{"out.mp4"}) << "no temporary files left";
}

TEST(AnimateCli, WebmIsVp9AndOddSizesArePadded) {
  if (!on_path("ffmpeg") || !on_path("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const auto dir = test::temp_dir("animate");
  const auto run = focal_cli("animate " + shell_quote(write_focus_pull(dir)) +
                             " --set render.width=49 --frames 0:2 -o " + shell_quote(dir / "out.webm"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string info = probe(dir / "out.webm");
  EXPECT_NE(info.find("codec_name=vp9"), std::string::npos) << info;
  EXPECT_NE(info.find("width=50|height=48"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=3"), std::string::npos) << info;
}

TEST(AnimateCli, MissingFfmpegIsAClearErrorAndImagesStillWork) {
  const auto dir = test::temp_dir("animate");
  const auto anim = write_focus_pull(dir);
  const std::string no_ffmpeg = "env PATH=/nonexistent FOCAL_FFMPEG= ";
  const std::string command = std::string("'") + FOCAL_BINARY + "' animate " + shell_quote(anim);
  const auto video = test::focal_cli("--version"); // the binary runs
  ASSERT_EQ(video.exit_code, 0);
  FILE* pipe = ::popen((no_ffmpeg + command + " -o " + shell_quote(dir / "out.mp4") + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[1024];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = ::pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_NE(output.find("needs the ffmpeg program"), std::string::npos) << output;
  EXPECT_NE(output.find("frames/%04d.png"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(dir / "out.mp4"));
  EXPECT_EQ(std::system((no_ffmpeg + command + " -q -o " + shell_quote(dir / "f/%d.png")).c_str()), 0);
  EXPECT_TRUE(fs::exists(dir / "f/4.png"));
}

TEST(AnimateCli, FailingFfmpegLeavesNoVideo) {
  const auto dir = test::temp_dir("animate");
  const auto anim = write_focus_pull(dir);
  fs::create_directories(dir / "v");
  const std::string command = std::string("env FOCAL_FFMPEG=/bin/false '") + FOCAL_BINARY + "' animate " +
                              shell_quote(anim) + " -q -o " + shell_quote(dir / "v/out.mp4") + " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_TRUE(files_in(dir / "v").empty()) << "no video and no temporary file";
}

TEST(AnimateCli, ResumeOfAVideoIsAnError) {
  const auto dir = test::temp_dir("animate");
  const auto run =
      focal_cli("animate " + shell_quote(write_focus_pull(dir)) + " --resume -o " + shell_quote(dir / "o.mp4"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("command line:--resume:"), std::string::npos) << run.output;
}

TEST(AnimateCli, FrameRangeOutsideTheAnimationIsAnError) {
  const auto dir = test::temp_dir("animate");
  const auto anim = write_focus_pull(dir);
  for (const char* range : {"3:9", "2:1", "-1:2", "x", "1:2:3"}) {
    const auto run =
        focal_cli("animate " + shell_quote(anim) + " --frames " + range + " -o " + shell_quote(dir / "%d.png"));
    EXPECT_EQ(run.exit_code, 2) << range << ": " << run.output;
    EXPECT_NE(run.output.find("command line:--frames:"), std::string::npos) << run.output;
  }
  EXPECT_TRUE(files_in(dir).size() == 2) << "nothing rendered";
}

TEST(AnimateCli, OutputWithoutAFrameFieldIsAnError) {
  const auto dir = test::temp_dir("animate");
  const auto run = focal_cli("animate " + shell_quote(write_focus_pull(dir)) + " -o " + shell_quote(dir / "one.png"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("frames/%04d.png"), std::string::npos) << run.output;
}

TEST(AnimateCli, UnknownOutputFormatIsAnErrorBeforeRendering) {
  const auto dir = test::temp_dir("animate");
  const auto run =
      focal_cli("animate " + shell_quote(write_focus_pull(dir)) + " -o " + shell_quote(dir / "f/%04d.jpg"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("command line:-o:"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "f"));
}

TEST(AnimateCli, AnimationFileErrorsNameTheFileAndThePath) {
  const auto dir = test::temp_dir("animate");
  write_text(dir / "bad.json", R"({"scene": {"volume": {"demo": true}},
    "tracks": [{"key": "dof.R", "keys": [{"time": 0, "value": 0.1}]},
               {"key": "dof.radius", "keys": [{"time": 0, "value": 1}]}]})");
  const auto run = focal_cli("animate " + shell_quote(dir / "bad.json") + " -o " + shell_quote(dir / "%d.png"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("bad.json:tracks[1].key: \"dof.radius\" is not a scene key"), std::string::npos)
      << run.output;
}

TEST(AnimateCli, FrameBeyondTheTimeSeriesNamesTheFrame) {
  const auto dir = test::temp_dir("animate");
  // a raw time series of 2 frames, 8³ uint8 each
  {
    std::ofstream raw(dir / "series_8x8x8_uint8.raw", std::ios::binary);
    const std::string frame(8 * 8 * 8, '\x80');
    raw << frame << frame;
  }
  write_text(dir / "anim.json",
             R"({"scene": {"volume": {"path": "series_8x8x8_uint8.raw"}, "camera": {"view": "anterior"},
              "render": {"width": 16, "height": 16}},
    "fps": 1,
    "tracks": [{"key": "volume.frame", "keys": [{"time": 0, "value": 0}, {"time": 2, "value": 2}]}]})");
  const auto run = focal_cli("animate " + shell_quote(dir / "anim.json") + " -o " + shell_quote(dir / "f/%d.png"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("frame 2 is out of range (the file has 2 frames"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(animation frame 2)"), std::string::npos) << run.output;
  EXPECT_EQ(files_in(dir / "f"), (std::vector<std::string>{"0.png", "1.png"}))
      << "frames before the bad one are written";
}

} // namespace focal

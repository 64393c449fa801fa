// Every file in scenes/ works from a fresh clone as a small preview: animation files through
// `focal animate --size`, scenes through `focal render --size`.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <focal/io/image_io.h>
#include <focal/io/json_document.h>

#include "support/cli_runner.h"
#include "support/test_data.h"

namespace focal {

namespace {

namespace fs = std::filesystem;
using test::files_in;
using test::focal_cli;
using test::shell_quote;

constexpr int k_preview = 48;

fs::path scenes_dir() { return fs::path(FOCAL_SOURCE_DIR) / "scenes"; }

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(scenes_dir()))
    if (e.is_regular_file() && e.path().extension() == ".json") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// An animation file has a base "scene"; a scene file has none.
bool is_animation_file(const fs::path& path) {
  return detail::read_json_file(path.string(), "scene file").contains("scene");
}

void expect_preview_size(const fs::path& image_path) {
  const Image image = read_image(image_path.string());
  EXPECT_EQ(image.width, k_preview) << image_path;
  EXPECT_EQ(image.height, k_preview) << image_path;
}

class ShippedScene : public testing::TestWithParam<std::string> {};

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).stem().string();
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

} // namespace

TEST_P(ShippedScene, RendersAsASmallPreview) {
  const fs::path file = scenes_dir() / GetParam();
  const fs::path dir = test::temp_dir("preview");
  const std::string size = " --size " + std::to_string(k_preview);
  if (is_animation_file(file)) {
    // pixel focus keys are points of the base scene's image, whatever the preview size
    const auto run = focal_cli("animate " + shell_quote(file) + size + " -q --frames 0:1 -o " +
                               shell_quote(dir / "frames/%04d.png"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    ASSERT_EQ(files_in(dir / "frames"), (std::vector<std::string>{"0000.png", "0001.png"}));
    for (const char* name : {"0000.png", "0001.png"}) expect_preview_size(dir / "frames" / name);
  } else {
    const auto run = focal_cli("render " + shell_quote(file) + size + " -q -o " + shell_quote(dir / "scene.png"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    expect_preview_size(dir / "scene.png");
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene, testing::ValuesIn(shipped_scenes()), test_name);

TEST(ShippedScenes, IncludeAnimationFilesAndScenes) {
  // the listing the parameterised test runs over is the folder itself
  int animations = 0, scenes = 0;
  for (const std::string& name : shipped_scenes()) (is_animation_file(scenes_dir() / name) ? animations : scenes)++;
  EXPECT_GE(animations, 4);
  EXPECT_GE(scenes, 3);
}

TEST(ShippedScenes, TimeSeriesAnimationPlaysItsLastVolumeFrame) {
  // blobs-4d.json reads data/blobs-4d.mha, which ships with the repository: 12 frames
  FOCAL_REQUIRE_DATA(volume, "blobs-4d.mha");
  const fs::path dir = test::temp_dir("preview");
  const auto run = focal_cli("animate " + shell_quote(scenes_dir() / "blobs-4d.json") +
                             " --size 32 -q --frames 11 -o " + shell_quote(dir / "%d.png"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"11.png"});
}

} // namespace focal

// `focal info` end to end: text and JSON on the shared volumes and on small raw files,
// and the exit codes of bad input (2) and the memory cap (3) with their messages.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_data.h"

namespace focal {
namespace {

using test::focal_cli;
using test::shell_quote;

std::filesystem::path write_raw(const std::string& name, std::size_t bytes) {
  const auto path = test::temp_dir("info") / name;
  std::ofstream out(path, std::ios::binary);
  for (std::size_t n = 0; n < bytes; ++n) out.put(static_cast<char>(n % 10));
  return path;
}

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

TEST(InfoCli, PrintsChestCtSummary) {
  FOCAL_REQUIRE_DATA(path, "lidc2-chest-ct.nhdr");
  const auto run = focal_cli("info " + shell_quote(path));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "NRRD (compression: gzip)")) << run.output;
  EXPECT_TRUE(contains(run.output, "256 x 256 x 133 voxels"));
  EXPECT_TRUE(contains(run.output, "uint8 (stored)"));
  EXPECT_TRUE(contains(run.output, "1.40625 x 1.40625 x 2.5"));
  EXPECT_TRUE(contains(run.output, "range        0 .. 255"));
  EXPECT_TRUE(contains(run.output, "percentiles"));
  EXPECT_TRUE(contains(run.output, "histogram"));
}

TEST(InfoCli, PrintsMriHeadAsJson) {
  FOCAL_REQUIRE_DATA(path, "colin27-mri-head.nii.gz");
  const auto run = focal_cli("info --json " + shell_quote(path) + " 2>/dev/null");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["format"], "NIfTI-1");
  EXPECT_EQ(j["dims"], nlohmann::json::array({181, 217, 181}));
  EXPECT_EQ(j["voxel_type"], "uint8");
  EXPECT_EQ(j["spacing"], nlohmann::json::array({1.0, 1.0, 1.0}));
  EXPECT_EQ(j["histogram"]["counts"].size(), 16u);
  EXPECT_LE(j["percentiles"]["p1"].get<double>(), j["percentiles"]["p99"].get<double>());
}

// A scene file: the frame `focal render` would draw (its slices as design.md §3 plans them),
// then its volume.
TEST(InfoCli, DescribesASceneFileAndItsVolume) {
  FOCAL_REQUIRE_DATA(path, "lidc2-chest-ct.nhdr");
  const std::string scene = (std::filesystem::path(FOCAL_SOURCE_DIR) / "scenes" / "chest-ct.json").string();
  const auto json = focal_cli("info --json " + shell_quote(scene) + " 2>/dev/null");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto j = nlohmann::json::parse(json.output);
  EXPECT_EQ(j["scene"]["slice_distance"].get<double>(), 0.703125) << "half of the CT's 1.40625 mm spacing";
  const int slices = j["scene"]["slices"].get<int>();
  EXPECT_GT(slices, 133 * 2.5 / 0.703125) << "at least the box's depth along z over Δ";
  EXPECT_LT(j["scene"]["front_set_slices"].get<int>(), slices);
  EXPECT_EQ(j["scene"]["dof"], "calibrated");
  EXPECT_EQ(j["volume"]["dims"], nlohmann::json::array({256, 256, 133}));
  const auto text = focal_cli("info " + shell_quote(scene));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_TRUE(contains(text.output, "slices       " + std::to_string(slices) + ", 0.703125 apart")) << text.output;
  EXPECT_TRUE(contains(text.output, "256 x 256 x 133 voxels")) << text.output;
  const auto demo =
      focal_cli("info " + shell_quote((std::filesystem::path(FOCAL_SOURCE_DIR) / "scenes" / "demo.json").string()));
  ASSERT_EQ(demo.exit_code, 0) << demo.output;
  EXPECT_TRUE(contains(demo.output, "(the built-in demo volume)")) << demo.output;
}

TEST(InfoCli, ReadsRawWithLayoutOptions) {
  const auto path = write_raw("plain.bin", 4 * 3 * 2 * 2);
  const auto run =
      focal_cli("info " + shell_quote(path) + " --dims 4x3x2 --type uint16 --endian big --spacing 1,2,3 --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(run.output);
  EXPECT_EQ(j["format"], "raw");
  EXPECT_EQ(j["spacing"], nlohmann::json::array({1.0, 2.0, 3.0}));
}

TEST(InfoCli, ReadsRawLayoutFromFileName) {
  const auto run = focal_cli("info " + shell_quote(write_raw("head_8x4x2_uint8.raw", 64)));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "8 x 4 x 2 voxels"));
  EXPECT_TRUE(contains(run.output, "range        0 .. 9"));
}

TEST(InfoCli, MemoryLimitExitsWithCode3AndSaysHowToRaiseIt) {
  const auto path = write_raw("big_64x64x64_uint8.raw", 64 * 64 * 64);
  const auto run = focal_cli("info " + shell_quote(path) + " --max-memory 100k");
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_TRUE(contains(run.output, "memory limit of 100.0 KB")) << run.output;
  EXPECT_TRUE(contains(run.output, "--max-memory")) << run.output;
  EXPECT_EQ(focal_cli("info " + shell_quote(path) + " --max-memory 2M").exit_code, 0);
}

} // namespace
} // namespace focal

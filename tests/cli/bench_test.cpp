// `focal bench` end to end: the load's phases, first and steady frame and peak memory beside
// the modes' frame times, in the table and in --json (which scripts/bench and bench/ parse).
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli_runner.h"

namespace focal {

using test::focal_cli;

TEST(BenchCli, JsonGivesThePhasesAndTheModes) {
  const auto run = focal_cli("bench --demo --size 24 --frames 1 --json --set shading.gradients=\"precomputed\"");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto doc = nlohmann::json::parse(run.output);
  for (const char* key : {"total_ms", "read_ms", "range_ms", "minmax_grid_ms"}) {
    ASSERT_TRUE(doc["load"][key].is_number()) << key << "\n" << run.output;
    EXPECT_GE(doc["load"][key].get<double>(), 0.0) << key;
  }
  EXPECT_TRUE(doc["load"]["gradients_ms"].is_number()) << "the CPU renderer precomputes them here";
  EXPECT_GT(doc["first_frame_ms"].get<double>(), 0.0);
  EXPECT_EQ(doc["steady_frame_ms"].get<double>(), doc["modes"][0]["median_ms"].get<double>());
  EXPECT_GT(doc["peak_rss_bytes"].get<double>(), 1e6);
  ASSERT_EQ(doc["modes"].size(), 3u);
  for (const auto& m : doc["modes"])
    for (const char* key : {"mode", "median_ms", "min_ms", "first_ms", "fps", "ratio_to_no_dof", "slices"})
      EXPECT_TRUE(m.contains(key)) << key;
}

TEST(BenchCli, TableGivesThePhases) {
  const auto run = focal_cli("bench --demo --size 24 --frames 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* text :
       {"load ", "read ", "range ", "min-max grid", "first frame", "steady", "peak RSS", "calibrated"})
    EXPECT_NE(run.output.find(text), std::string::npos) << text << "\n" << run.output;
}

} // namespace focal

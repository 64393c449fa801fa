// Limits of the JSON inputs (docs/volume-io.md "Limits"): scene files and ParaView presets
// are regular files of at most 64 MiB; transfer-function lists are capped at
// k_max_tf_points points and k_max_tf_primitives 2D primitives.
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/io/json_document.h>
#include <focal/io/json_scene_schema.h>
#include <focal/io/scene_file.h>

#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {

namespace {

nlohmann::json tf_with_points(std::size_t n) {
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) points.push_back({{"value", static_cast<double>(i)}});
  return {{"transfer_function", {{"points", points}}}};
}

nlohmann::json tf_with_primitives(std::size_t n) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) list.push_back({{"center", {1.0 * i, 1.0}}, {"half_size", {1.0, 1.0}}});
  return {{"transfer_function", {{"type", "2d"}, {"primitives", list}}}};
}

/// A sparse file of `size` bytes (zeros): no disk space, no time.
std::string sparse_file(const std::filesystem::path& path, std::uintmax_t size) {
  test::write_file(path, std::string());
  std::filesystem::resize_file(path, size);
  return path.string();
}

} // namespace

TEST(SceneLimits, PointsUpToTheLimitAreAccepted) {
  EXPECT_EQ(parse_scene(tf_with_points(detail::k_max_tf_points), "s.json").transfer_function.tf1d.points.size(),
            detail::k_max_tf_points);
  test::expect_error<ResourceLimitError>(
      [&] { parse_scene(tf_with_points(detail::k_max_tf_points + 1), "s.json"); },
      "s.json:transfer_function.points: 65537 entries, more than the limit of 65536");
}

TEST(SceneLimits, PrimitivesUpToTheLimitAreAccepted) {
  EXPECT_EQ(
      parse_scene(tf_with_primitives(detail::k_max_tf_primitives), "s.json").transfer_function.tf2d.primitives.size(),
      detail::k_max_tf_primitives);
  test::expect_error<ResourceLimitError>(
      [&] { parse_scene(tf_with_primitives(detail::k_max_tf_primitives + 1), "s.json"); },
      "transfer_function.primitives: 257 entries");
}

TEST(SceneLimits, PresetPointsUpToTheLimitAreAccepted) {
  const auto dir = test::temp_dir("scene_limits_preset");
  const auto write_preset = [&](std::size_t n) {
    nlohmann::json rgb = nlohmann::json::array();
    for (std::size_t i = 0; i < n; ++i) rgb.insert(rgb.end(), {1.0 * i, 0.5, 0.5, 0.5});
    const auto path = dir / fmt::format("p{}.json", n);
    test::write_file(path, nlohmann::json::array({{{"Name", "p"}, {"RGBPoints", rgb}}}).dump());
    return path.string();
  };
  EXPECT_EQ(import_paraview_preset(write_preset(detail::k_max_tf_points)).tf1d.points.size(), detail::k_max_tf_points);
  test::expect_error<ResourceLimitError>([&] { import_paraview_preset(write_preset(detail::k_max_tf_points + 1)); },
                                         "RGBPoints: 65537 points, more than the limit");
}

TEST(SceneLimits, JsonFileAtTheSizeLimitIsParsedAndOneByteMoreIsRefused) {
  const auto dir = test::temp_dir("scene_limits_size");
  // At the limit the file is read (and is not JSON: zeros); one byte over, it is not read.
  test::expect_error([&] { load_scene_file(sparse_file(dir / "at.json", detail::k_max_json_bytes)); }, "invalid JSON");
  test::expect_error<ResourceLimitError>(
      [&] { load_scene_file(sparse_file(dir / "over.json", detail::k_max_json_bytes + 1)); }, "exceeds the limit");
}

TEST(SceneLimits, PresetThatIsNotARegularFileIsRefused) {
  const auto dir = test::temp_dir("scene_limits_fifo");
  const auto fifo = dir / "preset.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Reading a FIFO would block forever; /dev/zero would never end.
  test::expect_error([&] { import_paraview_preset(fifo.string()); }, "not a regular file");
  test::expect_error([&] { import_paraview_preset("/dev/zero"); }, "not a regular file");
  test::expect_error([&] { import_paraview_preset(dir.string()); }, "not a regular file");
}

} // namespace focal

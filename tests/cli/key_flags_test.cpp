// A key is one table row: a throwaway key, added to a copy of the key table here, is read
// from a scene file, written back, validated (reader and render time), set by its own
// command-line flag and documented, with no other code. And the built-in table's flags:
// every flagged key has its flag, and shared flags take comma-separated values.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>

#include <focal/core/error.h>
#include <focal/io/scene_file.h>
#include <focal/scene/key_builder.h>
#include <focal/scene/scene.h>

#include "key_flags.h"

namespace focal {
namespace {

using nlohmann::json;

/// Parses `args` with the flags of `keys`; the scene gets their assignments.
Scene scene_from_flags(const SceneKeys& keys, std::vector<std::string> args) {
  CLI::App app;
  std::vector<app::KeyFlag> flags;
  app::add_key_flags(app, keys, flags);
  std::reverse(args.begin(), args.end()); // CLI11 takes the arguments last first
  app.parse(args);
  app::check_exclusive_flags(flags, keys);
  Scene scene;
  for (const std::string& a : app::flag_assignments(flags)) apply_override(scene, a, keys);
  return scene;
}

struct Throwaway { // the storage a real key would have in its settings struct
  double strength = 0.5;
};
Throwaway g_throwaway;

SceneKeys table_with_throwaway() {
  SceneKeys keys = SceneKeys::builtin();
  SceneKey row;
  row.path = "shading.throwaway";
  row.help = "a key that exists only in this test";
  row.range = NumberRange::closed(0.0, 1.0);
  row.flag = "--throwaway";
  row.get = [](const Scene&) { return KeyValue{g_throwaway.strength}; };
  row.set = [](Scene&, const KeyValue& v) { g_throwaway.strength = std::get<double>(v); };
  keys.add(row);
  return keys;
}

TEST(KeyTable, AThrowawayKeyNeedsOneRow) {
  const SceneKeys keys = table_with_throwaway();
  g_throwaway = {};
  // read
  parse_scene(json::parse(R"({"shading": {"throwaway": 0.75}})"), "t.json", {}, keys);
  EXPECT_EQ(g_throwaway.strength, 0.75);
  // written
  EXPECT_EQ(scene_to_json(Scene{}, keys)["shading"]["throwaway"], 0.75);
  // validated, in the reader and at render time
  try {
    parse_scene(json::parse(R"({"shading": {"throwaway": 2}})"), "t.json", {}, keys);
    ADD_FAILURE() << "out of range was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.json:shading.throwaway: must be in [0, 1], got 2");
  }
  g_throwaway.strength = -1.0;
  EXPECT_THROW(keys.validate(Scene{}, "render"), InputError);
  g_throwaway = {};
  // set from the command line, by its flag and by --set's path
  scene_from_flags(keys, {"--throwaway", "0.25"});
  EXPECT_EQ(g_throwaway.strength, 0.25);
  Scene s;
  apply_override(s, "shading.throwaway=0.125", keys);
  EXPECT_EQ(g_throwaway.strength, 0.125);
  // documented
  EXPECT_NE(keys.markdown().find("| `throwaway` | number | `0.125` | in [0, 1] | `--throwaway` | a key that exists"),
            std::string::npos)
      << keys.markdown();
  // and unknown to the built-in table
  EXPECT_THROW(parse_scene(json::parse(R"({"shading": {"throwaway": 0.5}})"), "t.json"), InputError);
}

TEST(KeyFlags, EveryFlaggedKeyIsSetByItsFlag) {
  const Scene s = scene_from_flags(
      SceneKeys::builtin(), {"--dof", "--dof-mode", "calibrated", "-R",      "0.03",  "--grid",     "3",    "--tilt",
                             "10,-5", "--shift",    "0.1,0.2",    "--focus", "1,2,3", "--axial-ca", "0.02", "--tonemap",
                             "aces",  "--width",    "64",         "--view",  "left",  "--renderer", "gl"});
  EXPECT_TRUE(s.dof.enabled);
  EXPECT_EQ(s.dof.mode, DofMode::calibrated);
  EXPECT_EQ(s.dof.rate, 0.03);
  EXPECT_EQ(s.dof.grid, 3);
  EXPECT_EQ(s.dof.tilt_x, 10.0);
  EXPECT_EQ(s.dof.tilt_y, -5.0);
  EXPECT_EQ(s.camera.shift_y, 0.2);
  EXPECT_EQ(*s.dof.focus, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.dof.axial_ca, 0.02);
  EXPECT_EQ(s.render.tonemap, Tonemap::aces);
  EXPECT_EQ(s.render.width, 64);
  EXPECT_EQ(s.camera_fit, NamedView::left);
  EXPECT_EQ(s.render.renderer, "gl");
  EXPECT_FALSE(scene_from_flags(SceneKeys::builtin(), {"--dof", "--no-dof"}).dof.enabled) << "the last one wins";
}

TEST(KeyFlags, ErrorsNameTheFlagOrTheKey) {
  const auto message = [](std::vector<std::string> args) {
    try {
      scene_from_flags(SceneKeys::builtin(), std::move(args));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"--tilt", "10"}), "command line:--tilt: expected 2 comma-separated numbers, got \"10\"");
  EXPECT_EQ(message({"--focus", "1,2"}), "command line:--focus: expected 3 comma-separated numbers, got \"1,2\"");
  EXPECT_EQ(message({"--grid", "x"}), "command line:dof.grid: expected an integer, got \"x\"");
  EXPECT_EQ(message({"--dof-mode", "fast"}), "command line:dof.mode: expected one of paper, calibrated, got \"fast\"");
  EXPECT_EQ(message({"-R", "0.1", "--f-number", "4"}),
            "command line:--f-number: not allowed together with --rate (dof.f_number and dof.R exclude each other)");
}

} // namespace
} // namespace focal

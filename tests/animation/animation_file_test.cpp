// Animation files: what they hold, and every error with its JSON path.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <focal/animation/animation_file.h>
#include <focal/core/error.h>

namespace focal {

namespace {

using nlohmann::json;

json demo_animation(json tracks) {
  return {{"scene", {{"volume", {{"demo", true}}}, {"render", {{"width", 32}, {"height", 32}}}}},
          {"fps", 10},
          {"tracks", std::move(tracks)}};
}

json r_track(json keys) { return json::array({{{"key", "dof.R"}, {"keys", std::move(keys)}}}); }

// The InputError parse_animation throws, as "location: message".
std::string error_of(const json& doc) {
  try {
    parse_animation(doc, "anim.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "anim.json");
    return e.location() + ": " + e.message();
  }
  ADD_FAILURE() << "no error for " << doc.dump();
  return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

TEST(AnimationFile, ReadsTracksKeysAndInterpolation) {
  const json doc =
      demo_animation(json::array({{{"key", "dof.R"},
                                   {"interpolation", "catmull_rom"},
                                   {"keys", {{{"time", 0}, {"value", 0.01}}, {{"time", 2}, {"value", 0.05}}}}},
                                  {{"key", "camera.eye"}, {"keys", {{{"time", 1}, {"value", {0, 0, 300}}}}}}}));
  const Animation anim = parse_animation(doc, "anim.json");
  ASSERT_EQ(anim.tracks.size(), 2u);
  EXPECT_EQ(anim.tracks[0].interpolation, Interpolation::catmull_rom);
  EXPECT_FALSE(anim.tracks[0].array);
  EXPECT_EQ(anim.tracks[0].keys[1].value, std::vector<double>{0.05});
  EXPECT_EQ(anim.tracks[1].interpolation, Interpolation::linear);
  EXPECT_TRUE(anim.tracks[1].array);
  EXPECT_TRUE(anim.tracks[1].integer);
  EXPECT_EQ(anim.fps, 10.0);
  EXPECT_EQ(anim.frame_count, 21) << "2 s at 10 fps, both ends on a frame";
}

TEST(AnimationFile, LengthFromDurationOrFrames) {
  json doc = demo_animation(r_track({{{"time", 0}, {"value", 0.01}}}));
  doc["duration"] = 1.5;
  EXPECT_EQ(parse_animation(doc, "a").frame_count, 16);
  doc.erase("duration");
  doc["frames"] = 7;
  EXPECT_EQ(parse_animation(doc, "a").frame_count, 7);
  doc["duration"] = 1;
  EXPECT_TRUE(contains(error_of(doc), "frames: give the length once"));
}

TEST(AnimationFile, FocusKeysArePointsPixelsOrAuto) {
  const json doc = demo_animation(json::array({{{"key", "dof.focus"},
                                                {"keys",
                                                 {{{"time", 0}, {"value", {1, 2, 3}}},
                                                  {{"time", 1}, {"value", {{"pixel", {10, 12}}}}},
                                                  {{"time", 2}, {"value", "auto"}}}}}}));
  const Animation anim = parse_animation(doc, "a");
  const auto& keys = anim.tracks[0].keys;
  EXPECT_EQ(keys[0].focus.kind, FocusTarget::Kind::point);
  EXPECT_EQ(keys[0].focus.point, glm::dvec3(1, 2, 3));
  EXPECT_EQ(keys[1].focus.kind, FocusTarget::Kind::pixel);
  EXPECT_EQ(keys[1].focus.pixel, glm::dvec2(10, 12));
  EXPECT_EQ(keys[2].focus.kind, FocusTarget::Kind::autofocus);
}

TEST(AnimationFile, UnknownTrackKeyNamesTheTrack) {
  const json doc = demo_animation(json::array({{{"key", "dof.iris"}, {"keys", {{{"time", 0}, {"value", 1.0}}}}}}));
  const std::string e = error_of(doc);
  EXPECT_TRUE(contains(e, "tracks[0].key: \"dof.iris\" is not a scene key")) << e;
  EXPECT_TRUE(contains(e, "unknown key")) << e;
}

TEST(AnimationFile, InvalidKeyPathNamesTheTrack) {
  const json doc = demo_animation(json::array({{{"key", "camera..eye"}, {"keys", {{{"time", 0}, {"value", 1.0}}}}}}));
  EXPECT_TRUE(contains(error_of(doc), "tracks[0].key:"));
}

TEST(AnimationFile, UnsortedTimesAreAnError) {
  const std::string e =
      error_of(demo_animation(r_track({{{"time", 1}, {"value", 0.01}}, {{"time", 0.5}, {"value", 0.02}}})));
  EXPECT_TRUE(contains(e, "tracks[0].keys[1].time: must be greater than the previous key's time 1, got 0.5")) << e;
}

TEST(AnimationFile, DuplicateTimesAreAnError) {
  const std::string e =
      error_of(demo_animation(r_track({{{"time", 1}, {"value", 0.01}}, {{"time", 1}, {"value", 0.02}}})));
  EXPECT_TRUE(contains(e, "tracks[0].keys[1].time: must be greater than the previous key's time 1, got 1")) << e;
}

TEST(AnimationFile, NegativeTimeIsAnError) {
  EXPECT_TRUE(
      contains(error_of(demo_animation(r_track({{{"time", -1}, {"value", 0.01}}}))), "tracks[0].keys[0].time:"));
}

TEST(AnimationFile, ValueTheSceneReaderRejectsNamesTheKeyAndTheSceneKey) {
  const std::string e =
      error_of(demo_animation(r_track({{{"time", 0}, {"value", 0.01}}, {{"time", 1}, {"value", -1}}})));
  EXPECT_TRUE(contains(e, "tracks[0].keys[1].value: dof.R: must be >= 0, got -1")) << e;
}

TEST(AnimationFile, ValuesOfOneTrackHaveOneShape) {
  const json doc = demo_animation(json::array(
      {{{"key", "camera.eye"}, {"keys", {{{"time", 0}, {"value", {0, -300, 0}}}, {{"time", 1}, {"value", 5}}}}}}));
  EXPECT_TRUE(
      contains(error_of(doc), "tracks[0].keys[1].value: expected an array of 3 numbers like the track's first key"));
}

TEST(AnimationFile, NonNumericValuesAreAnError) {
  EXPECT_TRUE(
      contains(error_of(demo_animation(r_track({{{"time", 0}, {"value", "wide"}}}))), "tracks[0].keys[0].value:"));
}

TEST(AnimationFile, SecondTrackForOneKeyIsAnError) {
  const json doc = demo_animation(json::array({{{"key", "dof.R"}, {"keys", {{{"time", 0}, {"value", 0.01}}}}},
                                               {{"key", "dof.R"}, {"keys", {{{"time", 0}, {"value", 0.02}}}}}}));
  EXPECT_TRUE(contains(error_of(doc), "tracks[1].key: a second track for \"dof.R\""));
}

TEST(AnimationFile, EmptyKeysAreAnError) {
  EXPECT_TRUE(contains(error_of(demo_animation(r_track(json::array()))), "tracks[0].keys: expected at least one key"));
}

TEST(AnimationFile, UnknownInterpolationListsTheLabels) {
  const json doc = demo_animation(
      json::array({{{"key", "dof.R"}, {"interpolation", "bezier"}, {"keys", {{{"time", 0}, {"value", 0.01}}}}}}));
  EXPECT_TRUE(contains(error_of(doc), "tracks[0].interpolation: expected one of step, linear, smooth, catmull_rom"));
}

TEST(AnimationFile, UnknownKeysAreErrors) {
  json doc = demo_animation(r_track({{{"time", 0}, {"value", 0.01}}}));
  doc["speed"] = 2;
  EXPECT_TRUE(contains(error_of(doc), "unknown key"));
  json key = demo_animation(r_track({{{"time", 0}, {"value", 0.01}, {"ease", true}}}));
  EXPECT_TRUE(contains(error_of(key), "tracks[0].keys[0]"));
}

TEST(AnimationFile, BadFocusValueSaysWhatIsAccepted) {
  const json doc =
      demo_animation(json::array({{{"key", "dof.focus"}, {"keys", {{{"time", 0}, {"value", "centre"}}}}}}));
  EXPECT_TRUE(contains(error_of(doc), "tracks[0].keys[0].value: expected [x, y, z], {\"pixel\": [x, y]} or \"auto\""));
}

TEST(AnimationFile, MissingSceneIsAnError) {
  EXPECT_TRUE(contains(error_of(json{{"tracks", json::array()}}), "scene"));
}

TEST(AnimationFile, InlineSceneErrorsArePrefixedWithScene) {
  const json doc = {{"scene", {{"volume", {{"demo", true}}}, {"dof", {{"R", -2}}}}}};
  EXPECT_TRUE(contains(error_of(doc), "scene.dof.R: must be >= 0"));
}

TEST(AnimationFile, BadFpsIsAnError) {
  json doc = demo_animation(r_track({{{"time", 0}, {"value", 0.01}}}));
  doc["fps"] = 0;
  EXPECT_TRUE(contains(error_of(doc), "fps:"));
}

} // namespace focal

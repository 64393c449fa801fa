// The viewer's keyframes: kept in time order, one per time, and turned into the animation
// file `focal animate` reads (docs/animation.md).
#include <filesystem>

#include <gtest/gtest.h>

#include <focal/animation/animation_file.h>

#include "view/keyframes.h"

namespace focal::view {

namespace {

ViewerKeyframe key_at(double time, double eye_x = 0.0) {
  ViewerKeyframe k;
  k.time = time;
  k.camera.eye = {eye_x, 0.0, 10.0};
  k.focus = {0.0, 0.0, time};
  k.rate = 0.01 * (1.0 + time);
  k.frame = static_cast<int>(time);
  return k;
}

Scene demo_scene() {
  Scene s;
  s.volume.demo = true;
  return s;
}

const nlohmann::json* track(const nlohmann::json& doc, const std::string& key) {
  for (const auto& t : doc["tracks"])
    if (t["key"] == key) return &t;
  return nullptr;
}

} // namespace

TEST(Keyframes, AreKeptInTimeOrder) {
  std::vector<ViewerKeyframe> keys;
  for (const double t : {2.0, 0.0, 1.0, 3.0}) insert_keyframe(keys, key_at(t));
  ASSERT_EQ(keys.size(), 4u);
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_DOUBLE_EQ(keys[i].time, static_cast<double>(i));
}

TEST(Keyframes, AKeyAtTheSameTimeReplacesTheOldOne) {
  std::vector<ViewerKeyframe> keys;
  insert_keyframe(keys, key_at(1.0, 5.0));
  insert_keyframe(keys, key_at(1.0005, 7.0)); // within 1 ms
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_DOUBLE_EQ(keys[0].camera.eye.x, 7.0);
  insert_keyframe(keys, key_at(1.01, 9.0));
  EXPECT_EQ(keys.size(), 2u);
}

TEST(Keyframes, TwoKeysMakeSmoothCameraTracksAndThreeCatmullRom) {
  std::vector<ViewerKeyframe> keys{key_at(0.0), key_at(2.0, 4.0)};
  nlohmann::json doc = keyframes_to_animation(demo_scene(), keys, 24.0, false);
  ASSERT_NE(track(doc, "camera.eye"), nullptr);
  EXPECT_EQ((*track(doc, "camera.eye"))["interpolation"], "smooth");
  EXPECT_EQ((*track(doc, "dof.focus"))["interpolation"], "smooth");
  EXPECT_DOUBLE_EQ(doc["duration"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(doc["fps"].get<double>(), 24.0);
  EXPECT_EQ((*track(doc, "camera.eye"))["keys"][1]["value"], nlohmann::json::array({4.0, 0.0, 10.0}));
  keys.push_back(key_at(3.0));
  doc = keyframes_to_animation(demo_scene(), keys, 24.0, false);
  EXPECT_EQ((*track(doc, "camera.target"))["interpolation"], "catmull_rom");
}

TEST(Keyframes, TheApertureIsATrackUnlessTheSceneGivesAnFNumber) {
  const std::vector<ViewerKeyframe> keys{key_at(0.0), key_at(1.0)};
  Scene scene = demo_scene();
  const auto doc = keyframes_to_animation(scene, keys, 24.0, false);
  ASSERT_NE(track(doc, "dof.R"), nullptr);
  EXPECT_DOUBLE_EQ((*track(doc, "dof.R"))["keys"][1]["value"].get<double>(), 0.02);
  scene.dof.f_number = 2.8;
  EXPECT_EQ(track(keyframes_to_animation(scene, keys, 24.0, false), "dof.R"), nullptr);
}

TEST(Keyframes, ATimeSeriesGetsAFrameTrack) {
  const std::vector<ViewerKeyframe> keys{key_at(0.0), key_at(2.0)};
  EXPECT_EQ(track(keyframes_to_animation(demo_scene(), keys, 24.0, false), "volume.frame"), nullptr);
  const auto doc = keyframes_to_animation(demo_scene(), keys, 24.0, true);
  ASSERT_NE(track(doc, "volume.frame"), nullptr);
  EXPECT_EQ((*track(doc, "volume.frame"))["interpolation"], "linear");
  EXPECT_EQ((*track(doc, "volume.frame"))["keys"][1]["value"], 2);
}

TEST(Keyframes, TheVolumePathIsMadeAbsoluteSoTheFileWorksFromAnyFolder) {
  Scene scene;
  scene.volume.path = "data/chest.nhdr";
  const auto doc = keyframes_to_animation(scene, {key_at(0.0)}, 24.0, false);
  const std::string path = doc["scene"]["volume"]["path"];
  EXPECT_TRUE(std::filesystem::path(path).is_absolute()) << path;
  EXPECT_EQ(std::filesystem::path(path).filename(), "chest.nhdr");
}

TEST(Keyframes, TheAnimationFileParsesAsFocalAnimateReadsIt) {
  const std::vector<ViewerKeyframe> keys{key_at(0.0), key_at(1.0, 3.0), key_at(2.5, -3.0)};
  Scene scene; // a 4D file: volume.frame needs a path
  scene.volume.path = "frames.nrrd";
  const auto doc = keyframes_to_animation(scene, keys, 30.0, true);
  const Animation anim = parse_animation(doc, "viewer animation");
  EXPECT_DOUBLE_EQ(anim.fps, 30.0);
  EXPECT_EQ(anim.frame_count, 76); // 2.5 s at 30 fps, both ends
  for (const char* key : {"camera.eye", "camera.target", "camera.up", "dof.focus", "dof.R", "volume.frame"})
    EXPECT_NE(anim.find(key), nullptr) << key;
}

} // namespace focal::view

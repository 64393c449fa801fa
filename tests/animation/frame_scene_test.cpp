// The scene of each frame: tracks set at their key paths, focus pulls, orbits.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <focal/animation/animation_file.h>
#include <focal/animation/frame_scene.h>
#include <focal/camera/camera.h>
#include <focal/core/error.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/pick_focus.h>
#include <focal/io/scene_file.h>
#include <focal/volume/procedural.h>

namespace focal {

namespace {

using nlohmann::json;

constexpr int k_size = 64;

const Volume& demo_volume() {
  static const Volume volume = make_demo_volume(64);
  return volume;
}

VolumeProvider demo_provider() {
  return [](const Scene& scene) -> const Volume& {
    EXPECT_TRUE(scene.volume.demo);
    return demo_volume();
  };
}

// The demo scene at 64×64 with `tracks`, resolved.
Animation demo_animation(json tracks, double fps = 4.0) {
  json scene = scene_to_json(make_demo_scene());
  scene["render"]["width"] = k_size;
  scene["render"]["height"] = k_size;
  Animation anim = parse_animation({{"scene", scene}, {"fps", fps}, {"tracks", std::move(tracks)}}, "anim.json");
  resolve_animation(anim, demo_provider());
  return anim;
}

json track(const std::string& key, json keys, const std::string& interpolation = "linear") {
  return {{"key", key}, {"interpolation", interpolation}, {"keys", std::move(keys)}};
}

} // namespace

TEST(FrameScene, LinearTrackSetsTheMidpoint) {
  const Animation anim =
      demo_animation(json::array({track("dof.R", {{{"time", 0}, {"value", 0.02}}, {{"time", 1}, {"value", 0.06}}})}));
  EXPECT_EQ(anim.frame_count, 5);
  EXPECT_DOUBLE_EQ(frame_scene(anim, 0).dof.rate, 0.02);
  EXPECT_NEAR(frame_scene(anim, 2).dof.rate, 0.04, 1e-15);
  EXPECT_DOUBLE_EQ(frame_scene(anim, 4).dof.rate, 0.06);
}

TEST(FrameScene, AnySceneKeyPathIsAnimatable) {
  const Animation anim = demo_animation(json::array(
      {track("transfer_function.points[5].alpha", {{{"time", 0}, {"value", 1.0}}, {{"time", 1}, {"value", 0.5}}}),
       track("render.exposure", {{{"time", 0}, {"value", 1.0}}, {{"time", 1}, {"value", 2.0}}}, "step")}));
  const Scene mid = frame_scene(anim, 2);
  EXPECT_NEAR(mid.transfer_function.tf1d.points[5].rgba.a, 0.75f, 1e-6f);
  EXPECT_EQ(mid.render.exposure, 1.0) << "step holds the first key";
  EXPECT_EQ(frame_scene(anim, 4).render.exposure, 2.0);
}

TEST(FrameScene, OpacityScaleFadesTheTransferFunction) {
  const Animation anim = demo_animation(json::array(
      {track("transfer_function.opacity_scale", {{{"time", 0}, {"value", 0.0}}, {{"time", 1}, {"value", 1.0}}})}));
  EXPECT_EQ(frame_scene(anim, 0).transfer_function.opacity_scale, 0.0);
  EXPECT_DOUBLE_EQ(frame_scene(anim, 1).transfer_function.opacity_scale, 0.25);
  EXPECT_EQ(frame_scene(anim, 4).transfer_function.opacity_scale, 1.0);
}

TEST(FrameScene, IntegerKeysGiveIntegerValues) {
  const Animation anim =
      demo_animation(json::array({track("dof.grid", {{{"time", 0}, {"value", 1}}, {{"time", 1}, {"value", 4}}})}));
  EXPECT_EQ(frame_scene(anim, 1).dof.grid, 2) << "1.75 rounds to 2";
  EXPECT_EQ(frame_scene(anim, 2).dof.grid, 3) << "2.5 rounds away from zero";
}

TEST(FrameScene, FocusPullByPixelResolvesToThePickedPointAtEachKey) {
  const glm::dvec2 from{42, 37}, to{45, 19}; // the sphere in front, then the plate at the back
  const Animation anim = demo_animation(json::array({track(
      "dof.focus",
      {{{"time", 0}, {"value", {{"pixel", {from.x, from.y}}}}}, {{"time", 2}, {"value", {{"pixel", {to.x, to.y}}}}}},
      "smooth")}));
  ASSERT_EQ(anim.frame_count, 9);
  const Scene first = frame_scene(anim, 0), last = frame_scene(anim, 8);
  const auto picked_first = pick_focus(first, demo_volume(), from.x, from.y);
  const auto picked_last = pick_focus(last, demo_volume(), to.x, to.y);
  ASSERT_TRUE(picked_first && picked_last);
  EXPECT_EQ(*first.dof.focus, *picked_first);
  EXPECT_EQ(*last.dof.focus, *picked_last);
  // between the keys the focus depth moves monotonically from the near pick to the far one
  const View view = View::make(first.camera_fit ? resolve_camera(first, demo_volume()) : first.camera, k_size, k_size);
  const double z0 = view.depth(*picked_first), z1 = view.depth(*picked_last);
  ASSERT_GT(z1, z0 + 1.0) << "the example pulls from near to far";
  double previous = z0;
  for (int f = 1; f < anim.frame_count; ++f) {
    const double z = view.depth(*frame_scene(anim, f).dof.focus);
    EXPECT_GT(z, previous) << "frame " << f;
    EXPECT_LE(z, z1 + 1e-9) << "frame " << f;
    previous = z;
  }
}

TEST(FrameScene, AutoFocusPicksTheImageCentre) {
  const Animation anim = demo_animation(json::array({track("dof.focus", {{{"time", 0}, {"value", "auto"}}})}));
  const Scene scene = frame_scene(anim, 0);
  EXPECT_EQ(*scene.dof.focus, *pick_focus(scene, demo_volume(), k_size / 2.0, k_size / 2.0));
}

TEST(FrameScene, FocusPixelAfterACameraMoveUsesThatMomentsCamera) {
  const Scene base = make_demo_scene();
  const Camera fitted = resolve_camera(base, demo_volume());
  const glm::dvec3 side = fitted.target + glm::dvec3(glm::length(fitted.eye - fitted.target), 0, 0);
  const Animation anim = demo_animation(
      json::array({track("camera.eye", {{{"time", 0}, {"value", {fitted.eye.x, fitted.eye.y, fitted.eye.z}}},
                                        {{"time", 1}, {"value", {side.x, side.y, side.z}}}}),
                   track("dof.focus", {{{"time", 1}, {"value", "auto"}}})}));
  const Scene end = frame_scene(anim, 4);
  EXPECT_EQ(*end.dof.focus, *pick_focus(end, demo_volume(), k_size / 2.0, k_size / 2.0));
}

TEST(FrameScene, CameraTrackOrbitsAboutTheFittedTarget) {
  const Scene base = make_demo_scene();
  ASSERT_TRUE(base.camera_fit) << "the demo names a view: the animation resolves it";
  const Camera fitted = resolve_camera(base, demo_volume());
  const double r = glm::length(fitted.eye - fitted.target);
  const glm::dvec3 t = fitted.target;
  const Animation anim =
      demo_animation(json::array({track("camera.eye",
                                        {{{"time", 0}, {"value", {fitted.eye.x, fitted.eye.y, fitted.eye.z}}},
                                         {{"time", 1}, {"value", {t.x + r, t.y, t.z}}},
                                         {{"time", 2}, {"value", {t.x, t.y + r, t.z}}}},
                                        "catmull_rom")}));
  for (int f = 0; f < anim.frame_count; ++f) {
    const Scene s = frame_scene(anim, f);
    EXPECT_FALSE(s.camera_fit);
    EXPECT_NEAR(glm::length(s.camera.eye - s.camera.target), r, 1e-9 * r) << "frame " << f;
    EXPECT_NEAR(glm::length(s.camera.target - t), 0.0, 1e-12);
  }
}

TEST(FrameScene, PixelThatHitsNothingNamesTheKey) {
  json scene = scene_to_json(make_demo_scene());
  scene["render"]["width"] = k_size;
  scene["render"]["height"] = k_size;
  Animation anim =
      parse_animation({{"scene", scene},
                       {"tracks", json::array({track("dof.focus", {{{"time", 0}, {"value", {{"pixel", {0, 0}}}}}})})}},
                      "anim.json");
  try {
    resolve_animation(anim, demo_provider());
    FAIL() << "pixel 0,0 sees only the background";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), "tracks[0].keys[0].value");
    EXPECT_NE(e.message().find("never reaches opacity 0.5"), std::string::npos) << e.what();
  }
}

TEST(FrameScene, PixelOutsideTheImageNamesTheKey) {
  json scene = scene_to_json(make_demo_scene());
  scene["render"]["width"] = k_size;
  scene["render"]["height"] = k_size;
  Animation anim =
      parse_animation({{"scene", scene},
                       {"tracks", json::array({track("dof.focus", {{{"time", 0}, {"value", {{"pixel", {64, 3}}}}}})})}},
                      "anim.json");
  EXPECT_THROW(resolve_animation(anim, demo_provider()), InputError);
}

} // namespace focal

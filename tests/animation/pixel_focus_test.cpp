// Pixel focus keys are points of the base scene's image: at another image size (`--size`,
// `--set render.width=…`) they are picked at the same relative image point.
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <focal/animation/animation_file.h>
#include <focal/animation/frame_scene.h>
#include <focal/camera/camera.h>
#include <focal/core/error.h>
#include <focal/frame/demo_scene.h>
#include <focal/io/scene_file.h>
#include <focal/volume/procedural.h>

namespace focal {

namespace {

using nlohmann::json;

constexpr int k_base = 64;
const glm::dvec2 k_key(34.0, 29.0); // on the demo's sphere at 64×64

const Volume& demo_volume() {
  static const Volume volume = make_demo_volume(64);
  return volume;
}

const Volume& demo_of(const Scene&) { return demo_volume(); }

// The demo scene at 64×64 with a pixel focus key at `k_key`, then rendered at `width`×`height`
// (what `focal animate --size` and `--set` do to the base scene).
Animation pixel_key_animation(int width, int height, glm::dvec2 pixel = k_key) {
  json scene = scene_to_json(make_demo_scene());
  scene["render"]["width"] = k_base;
  scene["render"]["height"] = k_base;
  const json track = {{"key", "dof.focus"}, {"keys", {{{"time", 0}, {"value", {{"pixel", {pixel.x, pixel.y}}}}}}}};
  Animation anim = parse_animation({{"scene", scene}, {"tracks", json::array({track})}}, "anim.json");
  set_scene_key(anim.base_scene, "render.width", width, "command line");
  set_scene_key(anim.base_scene, "render.height", height, "command line");
  resolve_animation(anim, demo_of);
  return anim;
}

// Where the resolved focus point of frame 0 lies in that frame's image, as fractions of its
// width and height.
glm::dvec2 focus_in_image(const Animation& anim) {
  const Scene scene = frame_scene(anim, 0);
  const View view = View::make(resolve_camera(scene, demo_volume()), scene.render.width, scene.render.height);
  const glm::dvec2 at = view.project(view.to_view(*scene.dof.focus));
  return at / glm::dvec2(scene.render.width, scene.render.height);
}

} // namespace

TEST(PixelFocus, ScalePixelKeepsTheRelativeImagePoint) {
  const glm::dvec2 from(512, 512);
  for (const glm::dvec2 to : {glm::dvec2(128, 128), glm::dvec2(48, 48), glm::dvec2(1024, 256)}) {
    const glm::dvec2 p = scale_pixel({340, 300}, from, to);
    EXPECT_NEAR((p.x + 0.5) / to.x, 340.5 / 512.0, 1e-15);
    EXPECT_NEAR((p.y + 0.5) / to.y, 300.5 / 512.0, 1e-15);
  }
  EXPECT_EQ(scale_pixel({340, 300}, from, from), glm::dvec2(340, 300));
}

TEST(PixelFocus, KeyAtTheBaseSizeLandsOnTheSameImagePointAtOtherSizes) {
  const glm::dvec2 expected = (k_key + 0.5) / double(k_base);
  const std::pair<int, int> sizes[] = {{64, 64}, {128, 128}, {48, 48}, {96, 48}, {40, 80}};
  for (const auto& [w, h] : sizes) {
    const glm::dvec2 at = focus_in_image(pixel_key_animation(w, h));
    EXPECT_NEAR(at.x, expected.x, 1e-9) << w << "x" << h;
    EXPECT_NEAR(at.y, expected.y, 1e-9) << w << "x" << h;
  }
}

TEST(PixelFocus, KeyPicksTheSameSurfaceAtAPreviewSize) {
  // a square preview keeps the view, so the key's ray is the same ray: the same surface point
  const glm::dvec3 full = *frame_scene(pixel_key_animation(k_base, k_base), 0).dof.focus;
  for (const int n : {32, 48, 128}) {
    const glm::dvec3 preview = *frame_scene(pixel_key_animation(n, n), 0).dof.focus;
    EXPECT_LT(glm::length(preview - full), 1e-6 * glm::length(full)) << n << "x" << n;
  }
}

TEST(PixelFocus, WithoutAKeyImageSizeKeysAreInTheFramesPixels) {
  // an Animation not read from a file (key_image_size 0): no scaling
  json scene = scene_to_json(make_demo_scene());
  scene["render"]["width"] = 2 * k_base;
  scene["render"]["height"] = 2 * k_base;
  const json track = {{"key", "dof.focus"}, {"keys", {{{"time", 0}, {"value", {{"pixel", {68, 58}}}}}}}};
  Animation anim = parse_animation({{"scene", scene}, {"tracks", json::array({track})}}, "anim.json");
  anim.key_image_size = glm::dvec2(0.0);
  resolve_animation(anim, demo_of);
  const glm::dvec2 at = focus_in_image(anim);
  EXPECT_NEAR(at.x, 68.5 / (2 * k_base), 1e-9);
  EXPECT_NEAR(at.y, 58.5 / (2 * k_base), 1e-9);
}

TEST(PixelFocus, KeyOutsideTheBaseImageIsAnErrorAtAnySize) {
  // pixel 64 is past the 64-pixel base image even when the frames are 128 pixels wide
  try {
    pixel_key_animation(128, 128, {64, 3});
    FAIL() << "pixel 64,3 is outside the 64x64 base image";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), "tracks[0].keys[0].value");
    EXPECT_NE(e.message().find("outside the base scene's 64x64 image"), std::string::npos) << e.what();
  }
}

TEST(PixelFocus, SliceLimitOfTheKeysSceneNamesTheKey) {
  // the pick walks the scene's slices: too many is the scene's resource limit, at this key
  json scene = scene_to_json(make_demo_scene());
  scene["render"]["slice_distance"] = 1e-9;
  const json track = {{"key", "dof.focus"}, {"keys", {{{"time", 0}, {"value", "auto"}}}}};
  Animation anim = parse_animation({{"scene", scene}, {"tracks", json::array({track})}}, "anim.json");
  try {
    resolve_animation(anim, demo_of);
    FAIL() << "1e-9 slices are more than the limit";
  } catch (const ResourceLimitError& e) {
    EXPECT_EQ(e.source(), "anim.json");
    EXPECT_EQ(e.location(), "tracks[0].keys[0].value");
    EXPECT_NE(e.message().find("slice_distance"), std::string::npos) << e.what();
  }
}

} // namespace focal

// The renderer interface: made by name, render() returns the image with what the frame did,
// progress reaches the caller's callback.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/renderer.h>

namespace focal {
namespace {

Scene small_demo() {
  Scene s = make_demo_scene();
  s.render.width = s.render.height = 24;
  return s;
}

TEST(RendererApi, MakesEachRendererByItsName) {
  for (const char* name : {"cpu", "reference"}) EXPECT_EQ(make_renderer(name)->name(), name);
  try {
    make_renderer("vulkan");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), "render.renderer");
    EXPECT_NE(e.message().find("expected one of cpu, gl, reference"), std::string::npos) << e.what();
  }
}

// The registry (backends/make_renderer.cpp) is the one list of renderers: names, --help's
// descriptions and the factories make_renderer calls.
TEST(RendererApi, TheRegistryListsEachRendererOnceWithItsFactory) {
  std::vector<std::string> names;
  for (const RendererInfo& r : renderer_infos()) {
    names.emplace_back(r.name);
    EXPECT_FALSE(r.description.empty()) << r.name;
    ASSERT_NE(r.make, nullptr) << r.name;
    if (r.name != "gl") { // gl needs a context (tests/gl)
      EXPECT_EQ(r.make()->name(), r.name);
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"cpu", "gl", "reference"}));
  EXPECT_EQ(renderer_name_list(), "cpu, gl, reference");
  EXPECT_THROW(check_renderer_name("slice", "test", "renderer"), InputError) << "the older spelling is not a name";
  EXPECT_THROW(make_renderer("slice"), InputError);
}

TEST(RendererApi, ResultCarriesTheImageAndWhatTheFrameDid) {
  const Volume volume = make_demo_volume(32);
  Scene scene = small_demo();
  const FrameSetup frame = prepare_frame(scene, volume);
  const RenderResult result = make_renderer("cpu")->render(scene, volume);
  EXPECT_EQ(result.image.width, 24);
  EXPECT_EQ(result.image.height, 24);
  EXPECT_EQ(result.stats.renderer, "cpu");
  EXPECT_EQ(result.stats.slices, frame.plan.slice_count());
  EXPECT_TRUE(result.stats.warnings.empty());
  EXPECT_GE(result.stats.draw_ms, 0.0);

  scene.dof.rate = 1e6; // a circle of confusion wider than the image: clamped, with a warning
  const RenderResult clamped = make_renderer("cpu")->render(scene, volume);
  ASSERT_EQ(clamped.stats.warnings.size(), 1u);
  EXPECT_NE(clamped.stats.warnings[0].find("dof.R"), std::string::npos) << clamped.stats.warnings[0];
}

TEST(RendererApi, TheReferenceReportsIncreasingProgressEndingAtOne) {
  const Volume volume = make_demo_volume(32);
  Scene scene = small_demo();
  scene.render.lens_samples = 2;
  std::vector<double> heard;
  const RenderResult result = make_renderer("reference")->render(scene, volume, [&](double f) { heard.push_back(f); });
  ASSERT_GE(heard.size(), 2u) << "a report per row or so";
  for (std::size_t i = 1; i < heard.size(); ++i) EXPECT_GT(heard[i], heard[i - 1]);
  EXPECT_EQ(heard.back(), 1.0);
  EXPECT_EQ(result.stats.renderer, "reference");
}

TEST(RendererApi, InvalidParametersThrowBeforeDrawingAndNameTheParameter) {
  Scene scene = small_demo();
  scene.render.width = 0;
  try {
    make_renderer("cpu")->render(scene, make_demo_volume(16));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), "render.width");
  }
}

} // namespace
} // namespace focal

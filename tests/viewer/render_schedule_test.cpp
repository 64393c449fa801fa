// Render scheduling: one render per state, reduced (and pre-integrated) while the camera moves, finished renders
// shown newest first, and a failed render keeping the last image.
#include <gtest/gtest.h>

#include "support/test_volumes.h"
#include "view/render_schedule.h"

namespace focal::view {

namespace {

std::shared_ptr<const Volume> small_volume() {
  return std::make_shared<const Volume>(
      test::make_volume({8, 8, 8}, {2.0, 2.0, 2.0}, [](int i, int, int) { return static_cast<float>(i); }));
}

Scene scene_of_size(int w, int h) {
  Scene s;
  s.render.width = w;
  s.render.height = h;
  s.render.lens_samples = 64;
  return s;
}

RenderOutput output_of(const RenderJob& job, std::string error = "") {
  RenderOutput out;
  out.id = job.id;
  out.backend = "cpu";
  out.seconds = 0.25;
  out.error = std::move(error);
  if (out.error.empty()) out.finished = Image(job.scene.render.width, job.scene.render.height);
  return out;
}

} // namespace

TEST(RenderScene, ScalesTheImageAndCoarsensOnlyWhileInteractive) {
  const auto volume = small_volume();
  const RenderQuality quality{0.5, 0.5, 3.0};
  const Scene full = render_scene(scene_of_size(200, 101), volume.get(), quality, false);
  EXPECT_EQ(full.render.width, 100);
  EXPECT_EQ(full.render.height, 51); // rounded: 50.5 → 51
  EXPECT_EQ(full.render.lens_samples, 64);
  EXPECT_EQ(full.render.slice_distance, scene_of_size(1, 1).render.slice_distance);
  const Scene moving = render_scene(scene_of_size(200, 101), volume.get(), quality, true);
  EXPECT_EQ(moving.render.width, 50);
  EXPECT_EQ(moving.render.lens_samples, 8);
  EXPECT_DOUBLE_EQ(moving.render.slice_distance, 0.5 * 2.0 * 3.0); // half the spacing, times 3
  EXPECT_EQ(full.render.classification, Classification::post);     // the scene's
  EXPECT_EQ(moving.render.classification, Classification::preintegrated);
  EXPECT_EQ(render_scene(scene_of_size(1, 1), nullptr, {0.1, 0.5, 2.0}, false).render.width, 1); // at least 1
}

TEST(RenderScene, KeepsTheScenesClassificationWhileMovingWhenNotPreintegrating) {
  const auto volume = small_volume();
  RenderQuality quality;
  quality.interactive_preintegrated = false;
  EXPECT_EQ(render_scene(scene_of_size(64, 64), volume.get(), quality, true).render.classification,
            Classification::post);
  Scene preintegrated = scene_of_size(64, 64);
  preintegrated.render.classification = Classification::preintegrated;
  EXPECT_EQ(render_scene(preintegrated, volume.get(), quality, true).render.classification,
            Classification::preintegrated);
  EXPECT_EQ(render_scene(preintegrated, volume.get(), RenderQuality{}, false).render.classification,
            Classification::preintegrated);
}

TEST(RenderScene, AppliesTheMovingReductionOnlyWhileInteractive) {
  const auto volume = small_volume();
  RenderQuality quality{1.0, 0.5, 2.0};
  quality.moving = {3.0, 0.5};
  const Scene moving = render_scene(scene_of_size(200, 100), volume.get(), quality, true);
  EXPECT_EQ(moving.render.width, 50); // 200 · 0.5 · 0.5
  EXPECT_EQ(moving.render.height, 25);
  EXPECT_DOUBLE_EQ(moving.render.slice_distance, 1.0 * 2.0 * 3.0); // half the spacing, × 2, × 3
  const Scene full = render_scene(scene_of_size(200, 100), volume.get(), quality, false);
  EXPECT_EQ(full.render.width, 200);
  EXPECT_EQ(full.render.slice_distance, scene_of_size(1, 1).render.slice_distance);
}

TEST(AdaptMoving, KeepsAFrameWithinItsBudgetAndStepsAtMostTwofold) {
  const MovingReduction r{2.0, 1.0};
  for (const double seconds : {0.05, 0.07, 0.1}) { // 0.5–1 × the budget: kept
    const MovingReduction kept = adapt_moving(r, seconds, 0.1);
    EXPECT_EQ(kept.slices, 2.0) << seconds;
    EXPECT_EQ(kept.scale, 1.0) << seconds;
  }
  EXPECT_DOUBLE_EQ(adapt_moving(r, 0.12, 0.1).factor(), 2.0 * 0.12 / 0.08);
  EXPECT_DOUBLE_EQ(adapt_moving(r, 10.0, 0.1).factor(), 4.0); // at most 2× per frame
  EXPECT_DOUBLE_EQ(adapt_moving(r, 0.001, 0.1).factor(), 1.0);
  EXPECT_DOUBLE_EQ(adapt_moving({1.0, 1.0}, 0.001, 0.1).factor(), 1.0); // never finer than the fixed factors
  const MovingReduction none = adapt_moving({4.0, 0.5}, 1.0, 0.0);      // no budget: no reduction
  EXPECT_EQ(none.slices, 1.0);
  EXPECT_EQ(none.scale, 1.0);
}

TEST(AdaptMoving, ConvergesOnFramesWhoseTimeFollowsTheReduction) {
  // a frame costs `base` seconds unreduced and base / factor reduced; the budget 0.1 s
  for (const double base : {0.03, 0.2, 0.7, 1.5, 30.0}) {
    MovingReduction r;
    double seconds = base;
    for (int frame = 0; frame < 12; ++frame) {
      r = adapt_moving(r, seconds, 0.1);
      EXPECT_GE(r.slices, 1.0);
      EXPECT_LE(r.slices, k_max_moving_slices);
      EXPECT_GE(r.scale, k_min_moving_scale);
      EXPECT_LE(r.scale, 1.0);
      if (r.scale < 1.0) EXPECT_EQ(r.slices, k_max_moving_slices) << "slices before resolution";
      seconds = base / r.factor();
    }
    const double max_factor = k_max_moving_slices / (k_min_moving_scale * k_min_moving_scale);
    if (base <= 0.1) {
      EXPECT_EQ(r.factor(), 1.0) << base; // already fast: nothing reduced
    } else if (base / max_factor <= 0.1) {
      EXPECT_GE(seconds, 0.05) << base;
      EXPECT_LE(seconds, 0.1) << base;
    } else {
      EXPECT_DOUBLE_EQ(r.factor(), max_factor) << base; // as far as it goes
    }
  }
}

TEST(RenderKey, TellsScenesRenderersAndVolumesApart) {
  const auto a = small_volume(), b = small_volume();
  const Scene s = scene_of_size(64, 64);
  EXPECT_EQ(render_key(s, false, a.get()), render_key(s, false, a.get()));
  EXPECT_NE(render_key(s, false, a.get()), render_key(s, true, a.get()));
  EXPECT_NE(render_key(s, false, a.get()), render_key(s, false, b.get()));
  Scene t = s;
  t.dof.rate = 0.07;
  EXPECT_NE(render_key(s, false, a.get()), render_key(t, false, a.get()));
}

TEST(RenderSchedule, SubmitsEachStateOnce) {
  const auto volume = small_volume();
  RenderSchedule schedule;
  const Scene s = scene_of_size(64, 64);
  const auto first = schedule.next(s, std::nullopt, volume, false);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->id, 1u);
  EXPECT_EQ(first->volume, volume);
  EXPECT_FALSE(schedule.next(s, std::nullopt, volume, false).has_value());
  const auto gl = schedule.next(s, std::nullopt, volume, true);
  ASSERT_TRUE(gl.has_value());
  EXPECT_TRUE(gl->use_gl);
  EXPECT_EQ(gl->id, 2u);
}

TEST(RenderSchedule, WhileMovingRendersTheReducedSceneThenTheFullOne) {
  const auto volume = small_volume();
  RenderSchedule schedule;
  const Scene full = scene_of_size(64, 64), reduced = scene_of_size(32, 32);
  const auto moving = schedule.next(full, reduced, volume, false);
  ASSERT_TRUE(moving.has_value());
  EXPECT_EQ(moving->scene.render.width, 32);
  EXPECT_TRUE(schedule.receive(output_of(*moving)));
  EXPECT_FALSE(schedule.shows_full()); // refining
  const auto settled = schedule.next(full, std::nullopt, volume, false);
  ASSERT_TRUE(settled.has_value());
  EXPECT_EQ(settled->scene.render.width, 64);
  EXPECT_TRUE(schedule.receive(output_of(*settled)));
  EXPECT_TRUE(schedule.shows_full());
  EXPECT_TRUE(schedule.shows(render_key(full, false, volume.get())));
  EXPECT_EQ(schedule.shown().width, 64);
}

TEST(RenderSchedule, AnOlderRenderArrivingLateIsDropped) {
  const auto volume = small_volume();
  RenderSchedule schedule;
  const auto a = schedule.next(scene_of_size(10, 10), std::nullopt, volume, false);
  const auto b = schedule.next(scene_of_size(20, 20), std::nullopt, volume, false);
  EXPECT_FALSE(schedule.any_received());
  EXPECT_TRUE(schedule.receive(output_of(*b)));
  EXPECT_FALSE(schedule.receive(output_of(*a)));
  EXPECT_EQ(schedule.shown().width, 20);
  EXPECT_TRUE(schedule.any_received());
  EXPECT_EQ(schedule.render_backend(), "cpu");
  EXPECT_DOUBLE_EQ(schedule.render_seconds(), 0.25);
}

TEST(RenderSchedule, AFailedRenderKeepsTheLastImageAndReportsItsError) {
  const auto volume = small_volume();
  RenderSchedule schedule;
  const auto good = schedule.next(scene_of_size(10, 10), std::nullopt, volume, false);
  EXPECT_TRUE(schedule.receive(output_of(*good)));
  const auto bad = schedule.next(scene_of_size(20, 20), std::nullopt, volume, false);
  EXPECT_FALSE(schedule.receive(output_of(*bad, "dof.R: must be >= 0")));
  EXPECT_EQ(schedule.render_error(), "dof.R: must be >= 0");
  EXPECT_EQ(schedule.shown().width, 10);
  EXPECT_TRUE(schedule.shows_full()); // the failed render is of the current state
  const auto again = schedule.next(scene_of_size(30, 30), std::nullopt, volume, false);
  EXPECT_TRUE(schedule.receive(output_of(*again)));
  EXPECT_EQ(schedule.render_error(), "");
}

} // namespace focal::view

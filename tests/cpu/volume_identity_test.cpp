// The CPU renderer's caches (min/max grid, gradient field) key on Volume::key(), the voxels'
// id, never on where the buffer lives: a new frame in the same buffer is a new volume.
#include <utility>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>

#include "support/blob_frames.h"

namespace focal {

TEST(VolumeIdentity, ASecondFrameInTheFirstOnesBufferIsNotRenderedWithItsGrid) {
  Volume frame = test::blob_frame(test::k_blob_left);
  const Scene scene = test::blob_scene(frame);
  auto renderer = cpu::make_cpu_renderer();
  const Image first = renderer->render(scene, frame).image; // caches built: the right half empty
  ASSERT_GT(test::alpha_in_columns(first, 0, 16), 10.0);
  ASSERT_EQ(test::alpha_in_columns(first, 16, 32), 0.0);

  const std::byte* address = std::as_const(frame).voxels.bytes();
  const std::uint64_t first_id = frame.id();
  test::write_blob_frame(frame, test::k_blob_right);
  ASSERT_EQ(std::as_const(frame).voxels.bytes(), address) << "the second frame must reuse the buffer";
  EXPECT_NE(frame.id(), first_id);

  const Image second = renderer->render(scene, frame).image;
  const Image fresh = cpu::make_cpu_renderer()->render(scene, frame).image;
  EXPECT_EQ(second.pixels, fresh.pixels) << "rendered with the first frame's caches";
  EXPECT_GT(test::alpha_in_columns(second, 16, 32), 10.0) << "the ball on the right is missing";
  EXPECT_EQ(test::alpha_in_columns(second, 0, 16), 0.0);
}

TEST(VolumeIdentity, TheSameVolumeRendersFromItsCachesBitIdentically) {
  const Volume frame = test::blob_frame(test::k_blob_left);
  const Scene scene = test::blob_scene(frame);
  auto renderer = cpu::make_cpu_renderer();
  const std::uint64_t id = frame.id();
  const Image a = renderer->render(scene, frame).image;
  const Image b = renderer->render(scene, frame).image;
  EXPECT_EQ(frame.id(), id) << "rendering must not touch the voxels";
  EXPECT_EQ(a.pixels, b.pixels);
}

} // namespace focal

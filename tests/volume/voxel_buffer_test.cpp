// Voxels kept as stored: types, the map to data units, padding, and the range over them.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <focal/volume/volume.h>

namespace focal {

TEST(VoxelBuffer, KeepsNarrowTypesAndWidensTheRestToFloat) {
  for (VoxelType t : {VoxelType::uint8, VoxelType::int8, VoxelType::uint16, VoxelType::int16, VoxelType::float32})
    EXPECT_EQ(VoxelBuffer::storage_type(t), t);
  for (VoxelType t : {VoxelType::uint32, VoxelType::int32, VoxelType::float64})
    EXPECT_EQ(VoxelBuffer::storage_type(t), VoxelType::float32);
  const VoxelBuffer b(VoxelType::uint16, 10);
  EXPECT_EQ(b.type(), VoxelType::uint16);
  EXPECT_EQ(b.size(), 10u);
  EXPECT_EQ(b.byte_size(), 20u);
  for (std::size_t i = 0; i < b.byte_size() + VoxelBuffer::k_padding; ++i)
    ASSERT_EQ(b.bytes()[i], std::byte{0}) << "allocated, zeroed and padded";
}

TEST(VoxelBuffer, MapsStoredValuesToDataUnits) {
  VoxelBuffer b(VoxelType::int16, 3);
  std::int16_t* v = b.data<std::int16_t>();
  v[0] = -1024, v[1] = 0, v[2] = 3071;
  b.set_mapping(0.5f, -10.0f); // e.g. a rescale slope and intercept
  EXPECT_FLOAT_EQ(b.value(0), -522.0f);
  EXPECT_FLOAT_EQ(b.value(1), -10.0f);
  EXPECT_FLOAT_EQ(b.value(2), 1525.5f);
  std::vector<float> seen;
  b.for_each_value([&](float x) { seen.push_back(x); });
  EXPECT_EQ(seen, (std::vector<float>{-522.0f, -10.0f, 1525.5f}));
}

TEST(VoxelBuffer, RangeIsInDataUnitsAndIgnoresNonFinite) {
  Volume vol;
  vol.geometry.dims = {2, 2, 1};
  vol.voxels = VoxelBuffer(VoxelType::uint8, 4);
  std::uint8_t* v = vol.voxels.data<std::uint8_t>();
  v[0] = 0, v[1] = 10, v[2] = 200, v[3] = 255;
  vol.voxels.set_mapping(-2.0f, 1.0f); // a negative slope swaps the ends
  vol.update_range();
  EXPECT_DOUBLE_EQ(vol.range.min, -509.0);
  EXPECT_DOUBLE_EQ(vol.range.max, 1.0);
  EXPECT_FLOAT_EQ(vol.at(1, 1, 0), -509.0f);

  vol.voxels = VoxelBuffer(
      std::vector<float>{1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), -3.0f});
  vol.update_range();
  EXPECT_DOUBLE_EQ(vol.range.min, -3.0);
  EXPECT_DOUBLE_EQ(vol.range.max, 1.0);
}

} // namespace focal

namespace focal {

// VoxelBuffer::id identifies the contents for caches: new wherever the voxels can change.
TEST(VoxelBufferId, IsNewOnEveryMutableAccessAndCopyAndMovesWithTheVoxels) {
  VoxelBuffer a(VoxelType::uint8, 8);
  const VoxelBuffer b(VoxelType::uint8, 8);
  EXPECT_NE(a.id(), b.id()) << "two buffers, even of the same size and contents";

  std::uint64_t id = a.id();
  (void)std::as_const(a).bytes();
  (void)std::as_const(a).value(3);
  (void)std::as_const(a).data<std::uint8_t>();
  EXPECT_EQ(a.id(), id) << "reading leaves it";
  for (const auto& write : std::initializer_list<std::function<void(VoxelBuffer&)>>{
           [](VoxelBuffer& v) { v.bytes()[0] = std::byte{1}; },
           [](VoxelBuffer& v) { v.data<std::uint8_t>()[1] = 2; },
           [](VoxelBuffer& v) { v.set_mapping(2.0f, 1.0f); },
       }) {
    write(a);
    EXPECT_NE(a.id(), id) << "a mutable access may change the voxels";
    id = a.id();
  }

  const VoxelBuffer copy = a;
  EXPECT_NE(copy.id(), a.id()) << "a copy can be edited apart from its original";
  VoxelBuffer assigned;
  assigned = a;
  EXPECT_NE(assigned.id(), a.id());

  const std::uint64_t moved_id = a.id();
  VoxelBuffer moved = std::move(a);
  EXPECT_EQ(moved.id(), moved_id) << "moving keeps the same voxels";
  EXPECT_NE(a.id(), moved_id); // NOLINT(bugprone-use-after-move): the moved-from buffer is another one
  VoxelBuffer target;
  target = std::move(moved);
  EXPECT_EQ(target.id(), moved_id);
}

TEST(VoxelBufferId, VolumeKeyFollowsTheVoxelsAndTheGeometry) {
  Volume v;
  v.geometry.dims = {2, 2, 2};
  v.voxels = VoxelBuffer(VoxelType::float32, 8);
  const VolumeKey key = v.key();
  EXPECT_EQ(v.key(), key);
  EXPECT_EQ(key.voxels, v.id());
  v.geometry.spacing.x = 2.0;
  EXPECT_NE(v.key(), key) << "gradients depend on the spacing";
}

TEST(VoxelBufferView, ReadsExternalMemoryWithoutACopyAndKeepsItsOwnerAlive) {
  auto owner = std::make_shared<std::vector<std::int16_t>>(std::vector<std::int16_t>{-3, 0, 7, 100});
  const std::weak_ptr<std::vector<std::int16_t>> alive = owner;
  const auto* data = reinterpret_cast<const std::byte*>(owner->data());
  VoxelBuffer view = VoxelBuffer::view(VoxelType::int16, 4, data, owner);
  owner.reset();
  EXPECT_FALSE(alive.expired()) << "the view holds its owner";
  EXPECT_TRUE(view.is_view());
  EXPECT_EQ(std::as_const(view).bytes(), data) << "no copy";
  EXPECT_EQ(view.value(0), -3.0f);
  EXPECT_EQ(view.value(3), 100.0f);
  const std::uint64_t id = view.id();
  view.mark_changed();
  EXPECT_NE(view.id(), id) << "a write through the owner gives a new id";
  view = VoxelBuffer();
  EXPECT_TRUE(alive.expired()) << "released with the view";
}

TEST(VoxelBufferView, CopyingAViewMakesAnOwnedPaddedBuffer) {
  const std::vector<float> values{1.0f, 2.0f, 3.0f};
  const VoxelBuffer view =
      VoxelBuffer::view(VoxelType::float32, 3, reinterpret_cast<const std::byte*>(values.data()), nullptr);
  const VoxelBuffer copy = view; // NOLINT(performance-unnecessary-copy-initialization): the copy is the test
  EXPECT_FALSE(copy.is_view());
  EXPECT_NE(copy.bytes(), view.bytes());
  EXPECT_NE(copy.id(), view.id());
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(copy.value(i), values[i]);
  for (std::size_t i = copy.byte_size(); i < copy.byte_size() + VoxelBuffer::k_padding; ++i)
    ASSERT_EQ(copy.bytes()[i], std::byte{0}) << "padded";
  VoxelBuffer moved = VoxelBuffer::view(VoxelType::float32, 3, view.bytes(), nullptr);
  const VoxelBuffer target = std::move(moved);
  EXPECT_TRUE(target.is_view()) << "moving keeps the view";
}

} // namespace focal

// Voxels kept as stored: types, the map to data units, padding, and the range over them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

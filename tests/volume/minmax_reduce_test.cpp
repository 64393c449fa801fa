// The range and the min/max grid against the plain per-voxel loops they replace, bit for
// bit: odd sizes, every type a VoxelBuffer keeps, maps to data units of either sign and with
// zero, non-finite values, and zeros of both signs.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <focal/volume/occupancy_grid.h>
#include <focal/volume/volume.h>

namespace focal {

namespace {

// The loops as written before they ran in parallel and vectorised.
ValueRange reference_range(const Volume& volume) {
  float lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < volume.voxels.size(); ++i) {
    const float v = volume.voxels.value(i);
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return lo <= hi ? ValueRange{lo, hi} : ValueRange{0.0, 0.0};
}

void reference_grid(const Volume& volume, std::vector<float>& mins, std::vector<float>& maxs) {
  constexpr int k = MinMaxGrid::k_cell;
  const glm::ivec3 d = volume.geometry.dims;
  const glm::ivec3 cells = glm::max((d - 1 + (k - 1)) / k, glm::ivec3(1));
  mins.assign(static_cast<std::size_t>(cells.x) * cells.y * cells.z, INFINITY);
  maxs.assign(mins.size(), -INFINITY);
  for (int cz = 0; cz < cells.z; ++cz)
    for (int cy = 0; cy < cells.y; ++cy)
      for (int cx = 0; cx < cells.x; ++cx) {
        float lo = INFINITY, hi = -INFINITY;
        for (int z = cz * k; z <= std::min(cz * k + k, d.z - 1); ++z)
          for (int y = cy * k; y <= std::min(cy * k + k, d.y - 1); ++y)
            for (int x = cx * k; x <= std::min(cx * k + k, d.x - 1); ++x) {
              const float v = volume.at(x, y, z);
              if (!std::isfinite(v)) continue;
              lo = std::min(lo, v);
              hi = std::max(hi, v);
            }
        const std::size_t i = (static_cast<std::size_t>(cz) * cells.y + cy) * cells.x + cx;
        mins[i] = lo, maxs[i] = hi;
      }
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

// Random stored values of T: mostly a narrow band (so cells have equal extremes), with the
// type's extremes, zeros and, for float, ±0, NaN, ±Inf, denormals.
template <class T> void fill(Volume& volume, std::mt19937& rng, int flavour) {
  T* v = volume.voxels.data<T>();
  const std::size_t n = volume.voxels.size();
  std::uniform_int_distribution<int> pick(0, 99);
  for (std::size_t i = 0; i < n; ++i) {
    const int p = pick(rng);
    if constexpr (std::is_floating_point_v<T>) {
      constexpr T special[] = {0.0f,
                               -0.0f,
                               std::numeric_limits<T>::quiet_NaN(),
                               INFINITY,
                               -INFINITY,
                               std::numeric_limits<T>::denorm_min(),
                               -std::numeric_limits<T>::denorm_min(),
                               std::numeric_limits<T>::max(),
                               std::numeric_limits<T>::lowest()};
      if (flavour == 1) // zeros of both signs only, with a few NaN: every extreme is a zero
        v[i] = p < 45 ? 0.0f : p < 90 ? -0.0f : std::numeric_limits<T>::quiet_NaN();
      else if (flavour == 2) // non-finite only
        v[i] = p < 50 ? std::numeric_limits<T>::quiet_NaN() : p < 75 ? INFINITY : -INFINITY;
      else
        v[i] = p < 10 ? special[p % 9] : static_cast<T>(std::uniform_real_distribution<float>(-3.0f, 3.0f)(rng));
    } else {
      using L = std::numeric_limits<T>;
      if (flavour == 1)
        v[i] = static_cast<T>(p % 2);
      else
        v[i] = p < 2    ? L::lowest()
               : p < 4  ? L::max()
               : p < 10 ? T(0)
                        : static_cast<T>(std::uniform_int_distribution<int>(std::max<int>(L::lowest(), -5),
                                                                            std::min<int>(L::max(), 5))(rng));
    }
  }
}

template <class T> void check_type(VoxelType type) {
  std::mt19937 rng(7);
  const glm::ivec3 sizes[] = {{1, 1, 1}, {2, 3, 1}, {9, 9, 9}, {8, 8, 8}, {37, 23, 19}, {17, 1, 10}, {65, 18, 3}};
  // maps to data units: identity, a CT's rescale, negative, zero, -0 offsets, and ones whose
  // values overflow float (those fall back to the per-value path)
  const std::pair<float, float> maps[] = {{1.0f, 0.0f},   {0.5f, -1024.0f}, {-2.0f, 3.0f}, {0.0f, 0.0f},
                                          {-0.0f, -0.0f}, {1.0f, -0.0f},    {-1.0f, 0.0f}, {1e38f, 0.0f},
                                          {3e-39f, 0.0f}, {2.0f, -4.0f}};
  for (const glm::ivec3 d : sizes)
    for (int flavour = 0; flavour < 3; ++flavour)
      for (const auto& [scale, offset] : maps) {
        Volume volume;
        volume.geometry.dims = d;
        volume.voxels = VoxelBuffer(type, volume.geometry.voxel_count());
        fill<T>(volume, rng, flavour);
        volume.voxels.set_mapping(scale, offset);
        const std::string what =
            fmt::format("{} {}x{}x{} flavour {} map {}·s+{}", to_string(type), d.x, d.y, d.z, flavour, scale, offset);
        volume.update_range();
        const ValueRange want = reference_range(volume);
        ASSERT_EQ(bits(volume.range.min), bits(want.min)) << what << ": " << volume.range.min << " vs " << want.min;
        ASSERT_EQ(bits(volume.range.max), bits(want.max)) << what << ": " << volume.range.max << " vs " << want.max;
        const MinMaxGrid grid(volume);
        std::vector<float> mins, maxs;
        reference_grid(volume, mins, maxs);
        ASSERT_EQ(grid.min().size(), mins.size()) << what;
        for (std::size_t i = 0; i < mins.size(); ++i) {
          ASSERT_EQ(bits(grid.min()[i]), bits(mins[i])) << what << " cell " << i << ": " << grid.min()[i];
          ASSERT_EQ(bits(grid.max()[i]), bits(maxs[i])) << what << " cell " << i << ": " << grid.max()[i];
        }
      }
}

} // namespace

TEST(MinMaxReduce, Uint8MatchesThePlainLoops) { check_type<std::uint8_t>(VoxelType::uint8); }
TEST(MinMaxReduce, Int8MatchesThePlainLoops) { check_type<std::int8_t>(VoxelType::int8); }
TEST(MinMaxReduce, Uint16MatchesThePlainLoops) { check_type<std::uint16_t>(VoxelType::uint16); }
TEST(MinMaxReduce, Int16MatchesThePlainLoops) { check_type<std::int16_t>(VoxelType::int16); }
TEST(MinMaxReduce, Float32MatchesThePlainLoops) { check_type<float>(VoxelType::float32); }

TEST(MinMaxReduce, RangeOverManyChunksMatches) {
  // more voxels than update_range's chunk, the extremes and the first zero in late chunks
  Volume volume;
  volume.geometry.dims = {1031, 1029, 11};
  volume.voxels = VoxelBuffer(VoxelType::float32, volume.geometry.voxel_count());
  float* v = volume.voxels.data<float>();
  const std::size_t n = volume.voxels.size();
  for (std::size_t i = 0; i < n; ++i) v[i] = 1.0f + static_cast<float>(i % 1000) * 1e-3f;
  v[n - 5] = -0.0f, v[n - 3] = 0.0f, v[n / 2] = std::numeric_limits<float>::quiet_NaN(), v[n - 1] = 7.0f;
  volume.voxels.set_mapping(1.0f, -0.0f); // keeps -0 (with +0, -0 + 0 = +0)
  volume.update_range();
  const ValueRange want = reference_range(volume);
  EXPECT_EQ(bits(volume.range.min), bits(want.min));
  EXPECT_EQ(bits(volume.range.max), bits(want.max));
  EXPECT_TRUE(std::signbit(volume.range.min)) << "the first zero is -0";
}

} // namespace focal

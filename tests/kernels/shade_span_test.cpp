// The SIMD shading kernel against the scalar SampleShader it replaces: the same samples
// up to float rounding, for every TF kind, shading model and gradient source, with NaN/Inf
// voxels, rows leaving the box, spans of every length (batch tails) and early termination.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <fmt/format.h>

#include <focal/kernels/shade_span.h>
#include <focal/kernels/simd.h>
#include <focal/volume/occupancy_grid.h>

#include "support/random_scenes.h"
#include "support/simd_guard.h"
#include "support/test_volumes.h"

namespace focal {

namespace {

using test::samples_close;
using test::SimdGuard;

// Pixels [0, count) of `walk` through the SIMD kernel and through the scalar shader (segment
// length `seg` everywhere, no termination).
struct BothPaths {
  std::vector<glm::vec4> simd, scalar;
};
BothPaths shade_both(const SampleShader& shader, const RowWalk& walk, int count, float seg) {
  const std::vector<float> segments(static_cast<std::size_t>(count), seg);
  BothPaths out{std::vector<glm::vec4>(segments.size()), std::vector<glm::vec4>(segments.size())};
  set_simd_enabled(true);
  shade_span(shader, walk, 0, count, segments.data(), {}, out.simd.data());
  set_simd_enabled(false);
  shade_span(shader, walk, 0, count, segments.data(), {}, out.scalar.data());
  return out;
}

} // namespace

TEST(ShadeSpan, SimdTakesVolumesWhoseByteOffsetsFit32Bits) {
  EXPECT_TRUE(simd_offsets_fit({1024, 1024, 1024}, VoxelType::uint8)) << "2³⁰ byte offsets";
  EXPECT_TRUE(simd_offsets_fit({1024, 1024, 1023}, VoxelType::int16));
  EXPECT_FALSE(simd_offsets_fit({1024, 1024, 1024}, VoxelType::uint16)) << "2³¹ bytes";
  EXPECT_TRUE(simd_offsets_fit({1024, 1024, 511}, VoxelType::float32));
  EXPECT_FALSE(simd_offsets_fit({1024, 1024, 512}, VoxelType::float32));
  EXPECT_FALSE(simd_offsets_fit({1291, 1291, 1291}, VoxelType::uint8)) << "more voxels than 2³¹";
}

TEST(ShadeSpan, SimdTargetIsNamed) {
  SimdGuard guard;
  set_simd_enabled(true);
  EXPECT_NE(simd_target(), "scalar");
  set_simd_enabled(false);
  EXPECT_EQ(simd_target(), "scalar");
}

namespace {

// The random case's float volume re-stored as 8/16-bit integers with a map to data units
// (every 3rd case kept as float): the SIMD kernel fetches each stored type its own way.
void restore_as_integers(Volume& v, int c) {
  static constexpr VoxelType k_types[] = {VoxelType::uint8, VoxelType::int8, VoxelType::uint16, VoxelType::int16};
  if (c % 3 == 0) return;
  const VoxelType type = k_types[c % 4];
  VoxelBuffer out(type, v.voxels.size());
  const double lo = v.range.min, span = std::max(v.range.max - v.range.min, 1e-6);
  visit_voxel_type(type, [&](auto tag) {
    using T = typename decltype(tag)::type;
    const double tmin = std::numeric_limits<T>::min(), tmax = std::numeric_limits<T>::max();
    T* dst = out.data<T>();
    for (std::size_t i = 0; i < v.voxels.size(); ++i) {
      const double x = v.voxels.value(i);
      dst[i] = static_cast<T>(std::isfinite(x) ? std::round(tmin + (x - lo) / span * (tmax - tmin)) : tmin);
    }
    out.set_mapping(static_cast<float>(span / (tmax - tmin)), static_cast<float>(lo - tmin * span / (tmax - tmin)));
  });
  v.voxels = std::move(out);
  v.update_range();
}

} // namespace

// Samples given one by one (the reference's lens rays): a row's positions in reverse order,
// through the SIMD kernel and the scalar shader, equal the walk's samples of the same pixels.
TEST(ShadeSpan, SamplePointsMatchTheWalk) {
  SimdGuard guard;
  std::mt19937_64 rng(20261223);
  int visible = 0;
  for (int c = 0; c < 200; ++c) {
    test::RandomCase rc = test::random_case(rng);
    restore_as_integers(rc.volume, c);
    rc.scene.render.width = 1 + static_cast<int>(rng() % 41);
    rc.scene.render.height = 3;
    rc.scene.dof.enabled = false;
    const FrameSetup frame = prepare_frame(rc.scene, rc.volume);
    const MinMaxGrid minmax(rc.volume);
    const OccupancyGrid occupancy(minmax, frame.lut);
    const SampleShader shader(frame, rc.volume, nullptr, c % 2 == 0 ? &occupancy : nullptr);
    const int width = frame.view.width;
    const std::size_t padded = static_cast<std::size_t>(width) + SamplePoints::k_lanes_max;
    std::vector<float> u[3], w[3], f[3];
    for (int k = 0; k < 3; ++k) u[k].assign(padded, 0.0f), w[k].assign(padded, 0.0f), f[k].assign(padded, 0.0f);
    std::vector<float> seg(padded), seg_reversed(padded), stop(padded), stop_reversed(padded);
    std::vector<glm::vec4> walked(padded), simd(padded), scalar(padded);
    for (int k = 0; k < frame.plan.slice_count(); k += 2) {
      const int y = static_cast<int>(rng() % 3U);
      const RowWalk walk = SliceWalk(frame.view, rc.volume.geometry, frame.plan.depths[k]).row(y);
      for (int x = 0; x < width; ++x) {
        const int i = width - 1 - x;
        const glm::vec3 p = walk.index(x), d = walk.dir0 + static_cast<float>(x) * walk.ddir;
        for (int a = 0; a < 3; ++a) u[a][i] = p[a], w[a][i] = d[a];
        seg[x] = seg_reversed[i] = static_cast<float>(frame.plan.delta * pixel_dir_length(frame.view, x, y));
        // the segment's front end: the same ray on the previous slice (as the walk derives it)
        const glm::vec3 eye = shader.eye_index();
        const float s = 1.0f - seg[0] / glm::length(walk.dir0);
        const glm::vec3 front = eye + s * (walk.u0 - eye) + static_cast<float>(x) * (s * walk.du);
        for (int a = 0; a < 3; ++a) f[a][i] = front[a];
        stop[x] = stop_reversed[i] = rng() % 5 == 0 ? 1.0f : 0.0f;
      }
      const SamplePoints points{{u[0].data(), u[1].data(), u[2].data()},
                                {w[0].data(), w[1].data(), w[2].data()},
                                {f[0].data(), f[1].data(), f[2].data()}};
      const SkipTest skip{stop.data(), 1, 0.5f}, skip_reversed{stop_reversed.data(), 1, 0.5f};
      set_simd_enabled(false);
      shade_span(shader, walk, 0, width, seg.data(), skip, walked.data());
      const SpanShader span(shader);
      const VisibleRange range_scalar = span(points, width, seg_reversed.data(), skip_reversed, scalar.data());
      set_simd_enabled(true);
      const VisibleRange range_simd = span(points, width, seg_reversed.data(), skip_reversed, simd.data());
      for (int x = 0; x < width; ++x) {
        const int i = width - 1 - x;
        visible += walked[x].a > 0.0f;
        for (const auto& [out, range] : {std::pair{&simd, range_simd}, {&scalar, range_scalar}}) {
          ASSERT_TRUE(samples_close((*out)[i], walked[x]))
              << fmt::format("case {} slice {} pixel {}", c, k, x) << rc.description;
          if ((*out)[i].a > 0.0f) {
            ASSERT_TRUE(range.lo <= i && i < range.hi) << "case " << c;
          }
        }
      }
    }
  }
  EXPECT_GT(visible, 300);
}

TEST(ShadeSpan, SimdMatchesScalarOnRandomScenes) {
  SimdGuard guard;
  std::mt19937_64 rng(20261213);
  int visible = 0, compared = 0;
  for (int c = 0; c < 300; ++c) {
    test::RandomCase rc = test::random_case(rng);
    restore_as_integers(rc.volume, c);
    rc.scene.render.width = 1 + static_cast<int>(rng() % 41); // every tail length of 4-, 8- and 16-lane batches
    rc.scene.render.height = 5;
    rc.scene.dof.enabled = false;
    const FrameSetup frame = prepare_frame(rc.scene, rc.volume);
    const GradientField field(rc.volume);
    const MinMaxGrid minmax(rc.volume);
    const OccupancyGrid occupancy(minmax, frame.lut);
    const bool precomputed = rc.scene.shading.gradients == GradientMode::precomputed;
    const bool skipping = c % 2 == 0;
    const SampleShader shader(frame, rc.volume, precomputed ? &field : nullptr, skipping ? &occupancy : nullptr);
    const View& view = frame.view;
    const int width = view.width;
    std::vector<float> seg(static_cast<std::size_t>(width));
    std::vector<glm::vec4> acc(static_cast<std::size_t>(width));
    std::vector<glm::vec4> simd(static_cast<std::size_t>(width)), scalar(simd.size());
    std::vector<float> acc_alpha(simd.size());
    for (int k = 0; k < frame.plan.slice_count(); k += 3) {
      const int y = static_cast<int>(rng() % static_cast<unsigned>(view.height));
      const RowWalk walk = SliceWalk(view, rc.volume.geometry, frame.plan.depths[k]).row(y);
      for (int x = 0; x < width; ++x) {
        seg[x] = static_cast<float>(frame.plan.delta * pixel_dir_length(view, x, y));
        acc[x].a = (rng() % 4 == 0) ? 0.995f : 0.5f;
        acc_alpha[x] = acc[x].a;
      }
      const int x0 = static_cast<int>(rng() % static_cast<unsigned>(width));
      const int x1 = x0 + 1 + static_cast<int>(rng() % static_cast<unsigned>(width - x0));
      // termination test on an RGBA row (stride 4, gathered) or an α row (stride 1, loaded)
      const SkipTest skip = k % 2 != 0   ? SkipTest{}
                            : k % 4 == 0 ? SkipTest{&acc[x0].a, 4, 0.99f}
                                         : SkipTest{&acc_alpha[x0], 1, 0.99f};
      set_simd_enabled(true);
      const VisibleRange range_simd = shade_span(shader, walk, x0, x1, &seg[x0], skip, simd.data());
      set_simd_enabled(false);
      const VisibleRange range_scalar = shade_span(shader, walk, x0, x1, &seg[x0], skip, scalar.data());
      for (const VisibleRange& r : {range_simd, range_scalar}) {
        if (!r.empty()) {
          ASSERT_TRUE(x0 <= r.lo && r.hi <= x1) << "case " << c << ": range outside the span";
        }
      }
      for (int i = 0; i < x1 - x0; ++i) {
        ++compared;
        // every non-zero sample lies in the returned range
        if (simd[i].a > 0.0f) {
          ASSERT_TRUE(range_simd.lo <= x0 + i && x0 + i < range_simd.hi) << "case " << c;
        }
        if (scalar[i].a > 0.0f) {
          ASSERT_TRUE(range_scalar.lo <= x0 + i && x0 + i < range_scalar.hi) << "case " << c;
        }
        visible += scalar[i].a > 0.0f;
        ASSERT_TRUE(std::isfinite(simd[i].r + simd[i].g + simd[i].b + simd[i].a));
        ASSERT_TRUE(samples_close(simd[i], scalar[i]))
            << fmt::format("case {} slice {} pixel {}: simd ({},{},{},{}) scalar ({},{},{},{})\n", c, k, x0 + i,
                           simd[i].r, simd[i].g, simd[i].b, simd[i].a, scalar[i].r, scalar[i].g, scalar[i].b,
                           scalar[i].a)
            << rc.description;
      }
      if (!range_scalar.empty()) {
        EXPECT_FALSE(range_simd.empty()) << "case " << c;
      }
    }
  }
  // the comparison must have covered real samples, not only transparent ones
  EXPECT_GT(compared, 20000);
  EXPECT_GT(visible, 500);
}

// Rows whose samples sit on the box's x borders (u.x = 0, nx − 2, just below nx − 1 and
// nx − 1 exactly, for rows 1 to 5 voxels long): the kernel reads voxel pairs and quads from
// one 32-bit word there and must clamp to the row exactly as the scalar shader does.
TEST(ShadeSpan, SimdMatchesScalarOnRowBorders) {
  SimdGuard guard;
  std::mt19937_64 rng(20261214);
  int compared = 0, visible = 0;
  for (int nx = 1; nx <= 5; ++nx) {
    for (const int c : {0, 1, 2, 4, 7}) { // float32, int8, uint16, uint8, int16 (restore_as_integers)
      Volume volume = test::make_volume({nx, 6, 5}, {1.0, 0.8, 1.3},
                                        [&](int, int, int) { return static_cast<float>(rng() % 1000) / 10.0f; });
      restore_as_integers(volume, c);
      Scene scene = test::axis_scene(volume, 50.0, 16, test::step_tf(-1.0, 1.0, {0.8f, 0.6f, 0.4f, 0.5f}));
      scene.shading.model = ShadingModel::phong;
      scene.shading.gradients = GradientMode::on_the_fly;
      const FrameSetup frame = prepare_frame(scene, volume);
      const SampleShader shader(frame, volume, nullptr, nullptr);
      const float last = static_cast<float>(nx - 1);
      for (const float ux : {0.0f, std::max(last - 1.0f, 0.0f), std::nextafter(last, 0.0f), last, 0.5f * last}) {
        RowWalk walk;
        walk.u0 = {std::max(ux, 0.0f), 0.1f, 0.2f};
        walk.du = {0.0f, 0.29f, 0.19f}; // along the border: x stays put
        walk.dir0 = {0.3f, -0.2f, -1.0f}, walk.ddir = {0.01f, 0.02f, 0.0f};
        const int count = 18; // a full 16-lane batch and a tail
        const auto [simd, scalar] = shade_both(shader, walk, count, 0.4f);
        for (int i = 0; i < count; ++i, ++compared) {
          visible += scalar[i].a > 0.0f;
          ASSERT_TRUE(samples_close(simd[i], scalar[i]))
              << fmt::format("nx {} type {} u.x {} pixel {}: simd ({},{},{},{}) scalar ({},{},{},{})", nx,
                             to_string(volume.voxels.type()), ux, i, simd[i].r, simd[i].g, simd[i].b, simd[i].a,
                             scalar[i].r, scalar[i].g, scalar[i].b, scalar[i].a);
        }
      }
    }
  }
  EXPECT_EQ(compared, 5 * 5 * 5 * 18);
  EXPECT_GT(visible, compared * 3 / 4); // the TF is opaque everywhere: most samples are inside the box
}

// Rows along the volume's x axis, as in the axis-aligned views: 8- and 16-bit voxels then
// come from one or two 16-byte loads per cell row and a byte shuffle instead of gathers
// (RowRun) wherever a batch stays in one row — for the value, the x neighbours and the
// gradient's other rows — forwards and backwards, at sub-voxel and whole-voxel steps, on the
// first and last rows and planes (clamped neighbours), across the row's ends, and drifting
// across rows (some batches not in one).
TEST(ShadeSpan, SimdMatchesScalarOnRowsAlongTheXAxis) {
  SimdGuard guard;
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int compared = 0, visible = 0;
  for (int c = 0; c < 640; ++c) {
    const int nx = std::array{3, 17, 40, 70}[c % 4];
    Volume volume = test::make_volume({nx, 5, 4}, {0.9, 1.1, 1.3},
                                      [&](int, int, int) { return static_cast<float>(rng() % 1000) / 10.0f; });
    restore_as_integers(volume, std::array{1, 4, 2, 7}[c / 160]); // int8, uint8, uint16, int16
    Scene scene = test::axis_scene(volume, 50.0, 16, test::step_tf(-1.0, 1.0, {0.8f, 0.6f, 0.4f, 0.5f}));
    scene.shading.model = ShadingModel::phong;
    scene.shading.gradients = GradientMode::on_the_fly;
    const FrameSetup frame = prepare_frame(scene, volume);
    const SampleShader shader(frame, volume, nullptr, nullptr);
    const float step = std::array{0.3f, 0.7f, 0.93f, 1.0f}[(c / 4) % 4] * (c % 8 < 4 ? 1.0f : -1.0f);
    const float drift = (c / 16) % 3 == 0 ? 0.004f : 0.0f; // across rows every ~250 pixels
    const float y = std::array{0.0f, 4.0f, 2.0f, 1.5f}[(c / 2) % 4], z = std::array{0.0f, 3.0f, 1.2f}[c % 3];
    const int count = static_cast<int>(std::ceil((static_cast<float>(nx) + 6.0f) / std::abs(step)));
    RowWalk walk;
    walk.u0 = {step > 0.0f ? -3.0f + unit(rng) : static_cast<float>(nx) + 2.0f - unit(rng), y, z};
    walk.du = {step, drift * (y > 2.0f ? -1.0f : 1.0f), 0.0f};
    walk.dir0 = {0.1f, -0.3f, -1.0f}, walk.ddir = {0.01f, 0.0f, 0.002f};
    const auto [simd, scalar] = shade_both(shader, walk, count, 0.4f);
    for (int i = 0; i < count; ++i, ++compared) {
      visible += scalar[i].a > 0.0f;
      ASSERT_TRUE(samples_close(simd[i], scalar[i])) << fmt::format(
          "case {}: nx {} {} step {} drift {} row y {} z {}, pixel {} (u {}, {}, {}): simd ({},{},{},{}) "
          "scalar ({},{},{},{})",
          c, nx, to_string(volume.voxels.type()), step, drift, y, z, i, walk.index(i).x, walk.index(i).y,
          walk.index(i).z, simd[i].r, simd[i].g, simd[i].b, simd[i].a, scalar[i].r, scalar[i].g, scalar[i].b,
          scalar[i].a);
    }
  }
  EXPECT_GT(visible, compared / 2); // the TF is opaque everywhere: most samples are inside the box
}

// The kernel skips the TF lookup outside the TF's visible value range (TfLut::visible_coords):
// a ramp volume walked in sub-voxel steps puts samples on every bin edge of TFs with one
// opaque window next to transparent bins, on 2 to 1024 bins, over LUT ranges narrower or
// wider than the data (values beyond clamp to an edge bin) and windows reaching past either edge.
TEST(ShadeSpan, SimdMatchesScalarAtTheTfVisibleRangeEdges) {
  SimdGuard guard;
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Volume volume =
      test::make_volume({48, 3, 3}, glm::dvec3(1.0), [](int i, int, int) { return static_cast<float>(i) / 47.0f; });
  Scene scene = test::axis_scene(volume, 50.0, 16, test::step_tf(-1.0, 1.0, {0.8f, 0.6f, 0.4f, 0.5f}));
  int compared = 0, visible = 0, transparent = 0;
  for (int trial = 0; trial < 300; ++trial) {
    static constexpr int k_bins[] = {2, 3, 4, 5, 7, 16, 1024};
    const int bins = k_bins[trial % 7];
    const double a = -0.3 + 1.4 * unit(rng), b = a + 0.02 + 0.5 * unit(rng); // the opaque window
    TransferFunction tf;
    tf.tf1d.points = {
        {a, {1, 1, 1, 0}}, {a + 1e-6, {1, 0.5f, 0.2f, 1}}, {b, {1, 0.5f, 0.2f, 1}}, {b + 1e-6, {1, 1, 1, 0}}};
    const double lo = -0.2 + 0.7 * unit(rng), hi = lo + 0.05 + unit(rng);
    FrameSetup frame = prepare_frame(scene, volume);
    frame.lut = make_tf_lut(tf, lo, hi, 1.0, bins);
    frame.preint = make_preintegrated_tf(frame.lut);
    const SampleShader shader(frame, volume, nullptr, nullptr);
    RowWalk walk;
    walk.u0 = {static_cast<float>(0.05 * unit(rng)), 1.0f, 1.0f};
    walk.du = {0.037f, 0.0f, 0.0f}; // 27 samples per voxel: every bin edge of a 1024-bin LUT gets a few
    walk.dir0 = {0.0f, 0.0f, -1.0f}, walk.ddir = {0.001f, 0.0f, 0.0f};
    const int count = 1270; // the whole ramp
    const auto [simd, scalar] = shade_both(shader, walk, count, 0.5f);
    for (int i = 0; i < count; ++i, ++compared) {
      (scalar[i].a > 0.0f ? visible : transparent) += 1;
      // the window's edges are one bin wide: α rises by up to 1 per bin, so the value's last-ulp
      // differences (FMA in the SIMD lerps) show as up to ~1e-3 there; a lane the range test drops
      // wrongly is off by a quarter of its α or more
      for (int ch = 0; ch < 4; ++ch)
        ASSERT_LE(std::abs(simd[i][ch] - scalar[i][ch]), 2e-3f) << fmt::format(
            "trial {}: {} bins over [{}, {}], window [{}, {}], pixel {} (u.x {}), channel {}: simd {} scalar {}", trial,
            bins, lo, hi, a, b, i, walk.index(i).x, ch, simd[i][ch], scalar[i][ch]);
    }
  }
  EXPECT_GT(visible, compared / 10);
  EXPECT_GT(transparent, compared / 10);
}

// A data range so narrow that the LUT's value scale overflows to infinity: the value at
// value_min has a NaN bin coordinate, which both paths send to the first bin.
TEST(ShadeSpan, SimdMatchesScalarOnAnInfiniteValueScale) {
  SimdGuard guard;
  const Volume volume =
      test::make_volume({4, 4, 4}, glm::dvec3(1.0), [](int i, int, int) { return i % 2 == 0 ? 0.0f : 1e-38f; });
  Scene scene = test::axis_scene(volume, 50.0, 16, test::step_tf(-1.0, 1.0, {0.8f, 0.6f, 0.4f, 0.5f}));
  TransferFunction tf;
  tf.tf1d.points = {{0.0, {1, 1, 1, 1}}};
  FrameSetup frame = prepare_frame(scene, volume);
  frame.lut = make_tf_lut(tf, 0.0, 1e-37, 1.0, 1024);
  frame.preint = make_preintegrated_tf(frame.lut);
  ASSERT_TRUE(std::isinf(frame.lut.value_scale));
  const SampleShader shader(frame, volume, nullptr, nullptr);
  RowWalk walk;
  walk.u0 = {0.0f, 1.0f, 1.0f}, walk.du = {1.0f, 0.0f, 0.0f}; // voxel centres: x = 0 and 2 hold value_min
  walk.dir0 = {0.0f, 0.0f, -1.0f};
  const auto [simd, scalar] = shade_both(shader, walk, 4, 0.5f);
  EXPECT_GT(scalar[0].a, 0.0f) << "the first bin is opaque";
  for (int i = 0; i < 4; ++i) EXPECT_EQ(simd[i].a, scalar[i].a) << "pixel " << i;
}

} // namespace focal

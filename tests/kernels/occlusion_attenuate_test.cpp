// The occlusion factor applied to a row of samples against its definition: each sample with
// opacity scaled by 1 − s·(1 − O), O the plane's bilinear read at the pixel's texel
// coordinates; α and samples without opacity untouched; the SIMD and scalar paths agree.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <focal/kernels/occlusion_attenuate.h>
#include <focal/kernels/occlusion_gather.h>
#include <focal/kernels/simd.h>

namespace focal {

namespace {

struct SimdGuard {
  bool saved = simd_enabled();
  ~SimdGuard() { set_simd_enabled(saved); }
};

struct Case {
  int factor; // pixels per texel along each axis
  int width;  // pixels
};

class AttenuateRow : public ::testing::TestWithParam<Case> {};

TEST_P(AttenuateRow, ScalesColourByTheBilinearFactorAndKeepsAlpha) {
  SimdGuard guard;
  const auto [f, width] = GetParam();
  const int tw = (width + f - 1) / f, th = 7;
  std::mt19937_64 rng(static_cast<unsigned>(17 * f + width));
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(tw * th));
  for (auto& t : texels) t = static_cast<std::uint8_t>(byte(rng));
  const OcclusionPlane plane{texels.data(), tw, th, 0.5f * static_cast<float>(f - 1), 1.0f / static_cast<float>(f)};
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float strength = 0.7f;
  for (const bool simd : {true, false}) {
    set_simd_enabled(simd);
    for (const int y : {0, 3, th * f - 1}) {
      for (const auto [x0, x1] : {std::pair{0, width}, std::pair{1, width - 2}, std::pair{width / 3, width / 3 + 5}}) {
        std::vector<glm::vec4> samples(static_cast<std::size_t>(x1 - x0));
        for (glm::vec4& s : samples) {
          s.a = u(rng) < 0.3f ? 0.0f : u(rng);
          s.r = s.a * u(rng), s.g = s.a * u(rng), s.b = s.a * u(rng);
        }
        std::vector<glm::vec4> out = samples;
        attenuate_row(plane, y, x0, x1 - x0, strength, out.data());
        for (int x = x0; x < x1; ++x) {
          const glm::vec4 s = samples[static_cast<std::size_t>(x - x0)], o = out[static_cast<std::size_t>(x - x0)];
          const float occ = bilinear_u8(texels.data(), tw, th, (static_cast<float>(x) - plane.origin) * plane.inv,
                                        (static_cast<float>(y) - plane.origin) * plane.inv);
          const float factor = 1.0f - strength * (1.0f - occ);
          EXPECT_EQ(o.a, s.a);
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(o[c], s[c] * factor, 2e-6f) << "simd " << simd << ", pixel " << x << ", row " << y;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Factors, AttenuateRow,
                         ::testing::Values(Case{1, 53}, Case{1, 8}, Case{2, 61}, Case{2, 64}, Case{3, 47},
                                           Case{4, 129}),
                         [](const auto& info) {
                           return "f" + std::to_string(info.param.factor) + "_w" + std::to_string(info.param.width);
                         });

TEST(AttenuateRow, LeavesSamplesWithoutOpacityAsTheyAre) {
  SimdGuard guard;
  std::vector<std::uint8_t> texels(32 * 4, 0); // no light at all: factor 1 − strength
  const OcclusionPlane plane{texels.data(), 32, 4, 0.0f, 1.0f};
  for (const bool simd : {true, false}) {
    set_simd_enabled(simd);
    std::vector<glm::vec4> out(32, glm::vec4(0.0f));
    out[5] = glm::vec4(0.2f, 0.4f, 0.6f, 0.8f);
    attenuate_row(plane, 2, 0, 32, 1.0f, out.data());
    for (int x = 0; x < 32; ++x)
      EXPECT_EQ(out[static_cast<std::size_t>(x)], x == 5 ? glm::vec4(0.0f, 0.0f, 0.0f, 0.8f) : glm::vec4(0.0f));
  }
}

} // namespace

} // namespace focal

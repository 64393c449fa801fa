#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include <focal/frame/metrics.h>
#include <focal/io/image_io.h>

#include "support/cli_runner.h"
#include "support/image_asserts.h"
#include "support/test_data.h"

namespace focal {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::focal_cli;

std::string q(const fs::path& p) { return test::shell_quote(p); }

Image pattern(int shift) {
  return test::image_from_srgb8(32, 24,
                                [shift](int x, int y, int c) { return (x * 5 + y * 9 + c * 30 + shift) % 250; });
}

class CompareCli : public ::testing::Test {
protected:
  void SetUp() override {
    m_dir = test::temp_dir("compare");
    m_a = m_dir / "a.png";
    m_b = m_dir / "b.png";
    write_png(m_a.string(), pattern(0));
    write_png(m_b.string(), pattern(3));
  }
  fs::path m_dir, m_a, m_b;
};

TEST_F(CompareCli, IdenticalImagesHaveInfinitePsnr) {
  const CliRun run = focal_cli("compare " + q(m_a) + " " + q(m_a));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("PSNR: inf"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("SSIM: 1.000000"), std::string::npos) << run.output;
}

TEST_F(CompareCli, JsonMatchesLibraryFigures) {
  const CliRun run = focal_cli("compare " + q(m_a) + " " + q(m_b) + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto json = nlohmann::json::parse(run.output);
  const Image a = read_image(m_a.string()), b = read_image(m_b.string());
  EXPECT_NEAR(json.at("psnr_db").get<double>(), psnr_db(a, b), 1e-9);
  EXPECT_NEAR(json.at("ssim").get<double>(), ssim(a, b), 1e-12);
  EXPECT_FALSE(json.at("identical").get<bool>());

  const auto same = nlohmann::json::parse(focal_cli("compare " + q(m_a) + " " + q(m_a) + " --json").output);
  EXPECT_TRUE(same.at("psnr_db").is_null());
  EXPECT_TRUE(same.at("identical").get<bool>());
}

TEST_F(CompareCli, WritesAmplifiedDifferenceImage) {
  const fs::path diff = m_dir / "diff.png";
  const CliRun run = focal_cli("compare " + q(m_a) + " " + q(m_b) + " --diff " + q(diff) + " --scale 4");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image expected = difference_image(read_image(m_a.string()), read_image(m_b.string()), 4.0f);
  EXPECT_PSNR_AT_LEAST(read_image(diff.string()), expected, std::numeric_limits<double>::infinity());
}

TEST_F(CompareCli, MinPsnrExitsOneWhenBelow) {
  const double psnr = psnr_db(pattern(0), pattern(3));
  EXPECT_EQ(focal_cli("compare " + q(m_a) + " " + q(m_b) + " --min-psnr " + std::to_string(psnr + 1)).exit_code, 1);
  EXPECT_EQ(focal_cli("compare " + q(m_a) + " " + q(m_b) + " --min-psnr " + std::to_string(psnr - 1)).exit_code, 0);
  EXPECT_EQ(focal_cli("compare " + q(m_a) + " " + q(m_a) + " --min-psnr 1000").exit_code, 0);
}

TEST_F(CompareCli, ExrWithAlphaIsComparedOverBlack) {
  Image translucent = pattern(0);
  for (auto& p : translucent.pixels) p *= 0.5f; // premultiplied, alpha 0.5
  const fs::path exr = m_dir / "t.exr", png = m_dir / "t.png";
  write_exr(exr.string(), translucent);
  write_png(png.string(), composite_over(translucent, {0, 0, 0, 1}));
  const CliRun run = focal_cli("compare " + q(exr) + " " + q(png));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("PSNR: inf"), std::string::npos) << run.output;
}

TEST_F(CompareCli, BadInputExitsTwoWithMessage) {
  CliRun run = focal_cli("compare " + q(m_a) + " " + q(m_dir / "missing.png"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("missing.png: file does not exist"), std::string::npos) << run.output;

  write_png((m_dir / "small.png").string(), Image(4, 4, glm::vec4(1.0f)));
  run = focal_cli("compare " + q(m_a) + " " + q(m_dir / "small.png"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("differs"), std::string::npos) << run.output;

  EXPECT_EQ(focal_cli("compare " + q(m_a) + " " + q(m_dir / "x.bmp")).exit_code, 2);
  EXPECT_EQ(focal_cli("compare " + q(m_a)).exit_code, 2);
  EXPECT_EQ(focal_cli("compare " + q(m_a) + " " + q(m_b) + " --scale -1").exit_code, 2);
}

} // namespace
} // namespace focal

// focal compare A B: PSNR and SSIM of two images (docs/design.md §7), optionally a difference image.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/frame/metrics.h>
#include <focal/io/image_io.h>

#include "commands.h"

namespace focal::app {
namespace {

struct CompareOptions {
  std::string a, b;
  std::string diff;
  float scale = 8.0f;
  bool json = false;
  std::optional<double> min_psnr;
};

/// Reads a finished image; EXR (or PNG) pixels with alpha < 1 are taken over black.
Image read_finished(const std::string& path) {
  return composite_over(read_image(path), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

int run_compare(const CompareOptions& opt) {
  const Image a = read_finished(opt.a);
  const Image b = read_finished(opt.b);
  if (a.width != b.width || a.height != b.height)
    throw InputError(opt.b,
                     fmt::format("size {}x{} differs from {}x{} of {}", b.width, b.height, a.width, a.height, opt.a));
  const ImageMetrics m = compare_images(a, b);
  if (!opt.diff.empty()) write_image(opt.diff, difference_image(a, b, opt.scale));

  const bool identical = std::isinf(m.psnr_db);
  if (opt.json) {
    nlohmann::json out = {
        {"a", opt.a},    {"b", opt.b}, {"width", a.width}, {"height", a.height}, {"identical", identical},
        {"ssim", m.ssim}};
    out["psnr_db"] = identical ? nlohmann::json(nullptr) : nlohmann::json(m.psnr_db); // JSON has no infinity
    if (!opt.diff.empty()) out["diff"] = opt.diff;
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("PSNR: %s\nSSIM: %.6f\n",
                identical ? "inf dB (identical)" : fmt::format("{:.3f} dB", m.psnr_db).c_str(), m.ssim);
  }
  if (opt.min_psnr && m.psnr_db < *opt.min_psnr) {
    std::fprintf(stderr, "focal: PSNR %.3f dB is below --min-psnr %g\n", m.psnr_db, *opt.min_psnr);
    return static_cast<int>(ExitCode::failure);
  }
  return static_cast<int>(ExitCode::ok);
}

} // namespace

Action add_compare_command(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "PSNR and SSIM of two PNG/EXR images (8-bit sRGB, docs/design.md §7)");
  cmd->add_option("A", opt->a, "first image (.png or .exr)")->required();
  cmd->add_option("B", opt->b, "second image, same size")->required();
  cmd->add_option("--diff", opt->diff, "write |A−B| × scale of the 8-bit sRGB values to this .png/.exr");
  cmd->add_option("--scale", opt->scale, "amplification of the difference image")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "print the figures as JSON (psnr_db is null when identical)");
  cmd->add_option("--min-psnr", opt->min_psnr, "exit with 1 if PSNR (dB) is below this");
  return [opt] { return run_compare(*opt); };
}

} // namespace focal::app

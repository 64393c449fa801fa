// The command line's errors, one table: each bad input exits with its code (2 bad input or
// usage, 3 a resource limit) and a message naming the file, field or parameter.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_data.h"

namespace focal {
namespace {

namespace fs = std::filesystem;
using test::focal_cli;
using test::shell_quote;

/// A raw file of `bytes` bytes in `dir`, for the readers' checks.
std::string raw(const fs::path& dir, const std::string& name, std::size_t bytes) {
  const fs::path path = dir / name;
  std::ofstream out(path, std::ios::binary);
  for (std::size_t n = 0; n < bytes; ++n) out.put(static_cast<char>(n % 10));
  return shell_quote(path);
}

/// A text file in `dir` (a scene file, say).
std::string text_file(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return shell_quote(path);
}

struct CliError {
  const char* name;
  std::function<std::string(const fs::path& dir)> args; ///< the command line, given a folder of the test's own
  int exit_code;
  const char* message; ///< a part of the output
};

std::string never(const fs::path& dir) { return " -o " + shell_quote(dir / "focal_never.png"); }

const std::vector<CliError> k_errors = {
    {"NoInput", [](const fs::path& d) { return "render" + never(d); }, 2,
     "command line:input: give a scene file or a volume, or --demo"},
    {"MissingVolume", [](const fs::path& d) { return "render /nonexistent/head.nii.gz" + never(d); }, 2,
     "/nonexistent/head.nii.gz"},
    {"OutOfRangeOverride", [](const fs::path& d) { return "render --demo --set dof.R=-1" + never(d); }, 2,
     "dof.R: must be >= 0, got -1"},
    {"UnknownKey", [](const fs::path& d) { return "render --demo --set dof.iris=2" + never(d); }, 2, "dof.iris"},
    {"OcclusionAngleOutOfRange",
     [](const fs::path& d) { return "render --demo --size 16 --set shading.occlusion_angle=95" + never(d); }, 2,
     "shading.occlusion_angle: must be in (0, 90), got 95"},
    {"OcclusionGridOutOfRange",
     [](const fs::path& d) { return "render --demo --size 16 --set shading.occlusion_grid=0" + never(d); }, 2,
     "shading.occlusion_grid: must be in [1, 8], got 0"},
    {"OcclusionLightAwayFromTheViewer",
     [](const fs::path& d) { return "render --demo --size 16 --occlusion-light 1,0,-1" + never(d); }, 2,
     "shading.occlusion_light: must point toward the viewer (z > 0), got [1, 0, -1]"},
    {"OcclusionConeReachesTheImagePlane",
     [](const fs::path& d) {
       return "render --demo --size 16 --occlusion directional --occlusion-angle 45 --occlusion-light 1,0,0.5" +
              never(d);
     },
     2, "shading.occlusion_light: is 63.43° from the view axis: with shading.occlusion_angle 45°"},
    {"UnknownOcclusionModel",
     [](const fs::path& d) { return "render --demo --size 16 --set shading.occlusion=ambient" + never(d); }, 2,
     "shading.occlusion"},
    {"UnknownRenderer", [](const fs::path& d) { return "render --demo --renderer vulkan" + never(d); }, 2,
     "--renderer: unknown renderer \"vulkan\" (expected one of cpu, gl, reference)"},
    // the older spellings (--backend cpu|gl, --renderer slice) are errors that name today's
    {"OldBackendOption", [](const fs::path& d) { return "render --demo --size 16 --backend gl" + never(d); }, 2,
     "--backend is gone: name the renderer with --renderer (one of cpu, gl, reference)"},
    {"OldSliceRenderer", [](const fs::path& d) { return "render --demo --size 16 --renderer slice" + never(d); }, 2,
     "--renderer: unknown renderer \"slice\" (expected one of cpu, gl, reference)"},
    {"SceneFileUnknownRenderer",
     [](const fs::path& d) {
       return "render " + text_file(d, "bad.json", R"({"render": {"renderer": "vulkan"}})") + never(d);
     },
     2, "bad.json:render.renderer: unknown renderer \"vulkan\" (expected one of cpu, gl, reference)"},
    {"SceneFileReferenceOnGl",
     [](const fs::path& d) {
       return "render " + text_file(d, "old.json", R"({"render": {"backend": "gl", "renderer": "reference"}})") +
              never(d);
     },
     2, "render.backend: the reference renderer runs on the CPU only"},
    {"FocusPixelOnEmptyBackground",
     [](const fs::path& d) { return "render --demo --size 64 --focus-pixel 0,0" + never(d); }, 2,
     "--focus-pixel: the ray of pixel 0,0 never reaches opacity 0.5"},
    {"FocusPixelOutsideTheImage",
     [](const fs::path& d) { return "render --demo --size 64 --focus-pixel 64,3" + never(d); }, 2,
     "--focus-pixel: 64,3 is outside the 64x64 image"},
    {"FocusPixelNotTwoNumbers", [](const fs::path& d) { return "render --demo --size 64 --focus-pixel 3" + never(d); },
     2, "--focus-pixel: expected 2 comma-separated numbers"},
    {"ApertureGivenTwice", [](const fs::path& d) { return "render --demo -R 0.1 --f-number 2.8" + never(d); }, 2,
     "--f-number: not allowed together with --rate (dof.f_number and dof.R exclude each other)"},
    {"NegativeFNumber", [](const fs::path& d) { return "render --demo --f-number -2" + never(d); }, 2,
     "dof.f_number: must be > 0, got -2"},
    {"TiltOneNumber", [](const fs::path& d) { return "render --demo --tilt 10" + never(d); }, 2,
     "--tilt: expected 2 comma-separated numbers, got \"10\""},
    {"TiltNinety", [](const fs::path& d) { return "render --demo --tilt 0,90" + never(d); }, 2,
     "dof.tilt_y: must be in (-90, 90), got 90"},
    {"TiltThroughTheEye", [](const fs::path& d) { return "render --demo --tilt 89,0" + never(d); }, 2,
     "dof.tilt_x: the tilted plane of focus does not meet every pixel's ray in front of the camera"},
    {"CollinearFocalPlane",
     [](const fs::path& d) { return "render --demo --focal-plane 0,0,0,1,1,1,2,2,2" + never(d); }, 2,
     "dof.focal_plane: the three points are collinear"},
    {"ShiftTooFar", [](const fs::path& d) { return "render --demo --shift 2,0" + never(d); }, 2,
     "camera.shift_x: must be in [-1, 1], got 2"},
    {"AxialCaTooStrong", [](const fs::path& d) { return "render --demo --axial-ca 0.9" + never(d); }, 2,
     "dof.axial_ca: must be in [-0.5, 0.5], got 0.9"},
    {"TooManySlices", [](const fs::path& d) { return "render --demo --size 16 --slice-distance 0.0001" + never(d); }, 3,
     "slice_distance"},
    {"InfoSceneWithAnUnknownRenderer",
     [](const fs::path& d) { return "info " + text_file(d, "info.json", R"({"render": {"renderer": "vulkan"}})"); }, 2,
     "info.json:render.renderer: unknown renderer \"vulkan\""},
    {"InfoSceneWithAMissingVolume",
     [](const fs::path& d) { return "info " + text_file(d, "gone.json", R"({"volume": {"path": "gone.nrrd"}})"); }, 2,
     "gone.nrrd: file not found"},
    {"InfoMissingFile", [](const fs::path&) { return std::string("info /nonexistent/head.nrrd"); }, 2,
     "/nonexistent/head.nrrd: file not found"},
    {"InfoTruncatedFile", [](const fs::path& d) { return "info " + raw(d, "cut_8x8x8_uint8.raw", 100); }, 2,
     "truncated data"},
    {"InfoBadDims", [](const fs::path& d) { return "info " + raw(d, "x.bin", 8) + " --dims 2x2 --type uint8"; }, 2,
     "command line:--dims"},
    {"InfoFrameOutOfRange", [](const fs::path& d) { return "info " + raw(d, "f_2x2x2_uint8.raw", 16) + " --frame 2"; },
     2, "frame 2 is out of range (the file has 2 frames: 0..1)"},
};

class CliErrors : public ::testing::TestWithParam<CliError> {};

TEST_P(CliErrors, ExitWithTheirCodeAndNameTheProblem) {
  const CliError& e = GetParam();
  const fs::path dir = test::temp_dir(std::string("cli_error_") + e.name);
  const auto run = focal_cli(e.args(dir));
  EXPECT_EQ(run.exit_code, e.exit_code) << run.output;
  EXPECT_NE(run.output.find("focal: error:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(e.message), std::string::npos) << "expected \"" << e.message << "\" in:\n" << run.output;
  EXPECT_FALSE(fs::exists(dir / "focal_never.png")) << "no image is written on an error";
}

INSTANTIATE_TEST_SUITE_P(Cli, CliErrors, ::testing::ValuesIn(k_errors),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

} // namespace
} // namespace focal

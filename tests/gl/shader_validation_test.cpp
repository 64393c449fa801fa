// Every shader, in every variant the renderer compiles, passes glslangValidator as the
// exact text the driver gets (shader_shared.h inserted, the files it is joined with) —
// docs/conventions.md "Shaders".
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <focal/backends/gl/shader_program.h>
#include <focal/backends/gl/shader_programs.h>
#include <focal/backends/gl/shader_shared.h>

#include "support/test_data.h"

namespace focal::gl {
namespace {

bool have_glslang() { return std::system("command -v glslangValidator > /dev/null 2>&1") == 0; }

// The texts of `file` the renderer compiles: its defines and the files it is joined with.
struct Variant {
  std::string defines, body;
};

std::vector<Variant> variants(const ShaderFile& file) {
  const std::string name(file.name);
  // occlusion.frag and occlusion_sweep.frag are only compiled joined to slice.frag (below)
  if (name == "occlusion.frag") return {};
  if (name == "occlusion_sweep.frag") {
    const std::string_view files[] = {"slice.frag", "occlusion_sweep.frag"};
    std::vector<Variant> out;
    for (int stage : {FOCAL_SWEEP_GATHER, FOCAL_SWEEP_STORE, FOCAL_SWEEP_SAMPLE, FOCAL_SWEEP_STORE_RAYS})
      for (int classify : {FOCAL_SWEEP_POST_1D, FOCAL_SWEEP_POST_2D, FOCAL_SWEEP_PREINTEGRATED})
        out.push_back({sweep_defines({stage, classify}), joined_bodies(files)});
    for (int targets = 1; targets <= FOCAL_MAX_RAY_TARGETS; ++targets) // the rays gather's passes
      for (int stage : {FOCAL_SWEEP_RAYS, FOCAL_SWEEP_APPLY})
        out.push_back({sweep_defines({stage, FOCAL_SWEEP_POST_1D, targets}), joined_bodies(files)});
    return out;
  }
  if (name != "slice.frag") return {{"", std::string(file.body)}};
  std::vector<Variant> out;
  const std::string_view with_occlusion[] = {"occlusion.frag", "slice.frag"};
  for (int composite : {FOCAL_COMPOSITE_SOURCE, FOCAL_COMPOSITE_BACK, FOCAL_COMPOSITE_FRONT})
    for (bool hardware : {false, true})
      for (bool no_sample : {false, true})
        for (bool separable : {false, true})
          for (bool occlusion : {false, true}) {
            if ((no_sample || separable) && composite == FOCAL_COMPOSITE_SOURCE) continue;
            if (separable && hardware) continue;  // the renderer never combines them
            if (occlusion && no_sample) continue; // blur-only tiles have no sample to occlude
            std::string d = "#define FOCAL_COMPOSITE " + std::to_string(composite) + "\n";
            if (hardware) d += "#define FOCAL_HARDWARE_FILTER 1\n";
            if (no_sample) d += "#define FOCAL_NO_SAMPLE 1\n"; // blur-only tiles (occupied_tiles.h)
            if (separable) d += "#define FOCAL_SEPARABLE 1\n"; // a separable blur's y pass (blur_x.frag)
            if (occlusion) d += "#define FOCAL_OCCLUSION 1\n"; // occlusion.frag first
            out.push_back({d, occlusion ? joined_bodies(with_occlusion) : std::string(file.body)});
          }
  return out;
}

TEST(Shaders, PassGlslangValidator) {
  if (!have_glslang()) GTEST_SKIP() << "glslangValidator is not installed (Debian: glslang-tools): skipping";
  const auto dir = test::temp_dir("shader_validation");
  ASSERT_FALSE(shader_files().empty());
  for (const ShaderFile& f : shader_files()) {
    int n = 0;
    for (const auto& [defines, body] : variants(f)) {
      // the stage comes from the extension, so keep it last
      const auto path = dir / (std::to_string(n++) + "_" + std::string(f.name));
      std::ofstream(path) << assemble_shader(body, defines);
      const std::string log = (dir / "log.txt").string();
      const int rc = std::system(("glslangValidator '" + path.string() + "' > '" + log + "' 2>&1").c_str());
      std::ifstream in(log);
      const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_EQ(rc, 0) << f.name << " with\n" << defines << output;
    }
  }
}

TEST(Shaders, AreAsciiOnly) { // GLSL 330 admits no other characters, not even in comments
  for (const ShaderFile& f : shader_files())
    for (char ch : f.body) ASSERT_GE(static_cast<signed char>(ch), 0) << f.name;
  for (char ch : assemble_shader("")) ASSERT_GE(static_cast<signed char>(ch), 0) << "shader_shared.h";
}

} // namespace
} // namespace focal::gl

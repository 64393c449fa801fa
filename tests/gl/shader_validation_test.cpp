// Every shader, in every variant the renderer compiles, passes glslangValidator as the
// exact text the driver gets (shader_shared.h inserted) — docs/conventions.md "Shaders".
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <focal/backends/gl/shader_program.h>
#include <focal/backends/gl/shader_shared.h>

#include "support/test_data.h"

namespace focal::gl {
namespace {

bool have_glslang() { return std::system("command -v glslangValidator > /dev/null 2>&1") == 0; }

std::vector<std::string> variants(std::string_view file) {
  if (file != "slice.frag") return {""};
  std::vector<std::string> out;
  for (int composite : {FOCAL_COMPOSITE_SOURCE, FOCAL_COMPOSITE_BACK, FOCAL_COMPOSITE_FRONT})
    for (bool hardware : {false, true})
      for (bool no_sample : {false, true})
        for (bool separable : {false, true}) {
          if ((no_sample || separable) && composite == FOCAL_COMPOSITE_SOURCE) continue;
          if (separable && hardware) continue; // the renderer never combines them
          std::string d = "#define FOCAL_COMPOSITE " + std::to_string(composite) + "\n";
          if (hardware) d += "#define FOCAL_HARDWARE_FILTER 1\n";
          if (no_sample) d += "#define FOCAL_NO_SAMPLE 1\n"; // blur-only tiles (occupied_tiles.h)
          if (separable) d += "#define FOCAL_SEPARABLE 1\n"; // a separable blur's y pass (blur_x.frag)
          out.push_back(d);
        }
  return out;
}

TEST(Shaders, PassGlslangValidator) {
  if (!have_glslang()) GTEST_SKIP() << "glslangValidator is not installed (Debian: glslang-tools): skipping";
  const auto dir = test::temp_dir("shader_validation");
  ASSERT_FALSE(shader_files().empty());
  for (const ShaderFile& f : shader_files()) {
    int n = 0;
    for (const std::string& defines : variants(f.name)) {
      // the stage comes from the extension, so keep it last
      const auto path = dir / (std::to_string(n++) + "_" + std::string(f.name));
      std::ofstream(path) << assemble_shader(f.body, defines);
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

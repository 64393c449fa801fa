// The GL upsample pass (backends/gl/upsample_pass.h, upsample.frag) is kernels/upsample.h's
// upsample_2x: on a random image, even and odd sizes, with content in part of the coarse
// level, the same fine pixels within float rounding, written over the same rectangle.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <focal/backends/gl/egl_context.h>
#include <focal/backends/gl/render_targets.h>
#include <focal/backends/gl/shader_programs.h>
#include <focal/backends/gl/upsample_pass.h>
#include <focal/kernels/upsample.h>

#include "gl_test_support.h"

namespace focal::gl {
namespace {

struct Case {
  int width, height; // the fine level's
  PixelRect content; // the coarse level's non-zero pixels
};

TEST(UpsamplePass, MatchesTheCpuUpsample) {
  FOCAL_REQUIRE_GL();
  const std::unique_ptr<GlContext> context = make_egl_context();
  context->make_current();
  ShaderPrograms programs;
  const VertexArray vertex_array = VertexArray::create();
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (const Case& c : {Case{97, 97, {0, 0, 49, 49}}, Case{161, 127, {5, 3, 60, 64}}, Case{8, 5, {1, 1, 3, 2}},
                        Case{64, 32, {0, 10, 32, 16}}}) {
    SCOPED_TRACE(testing::Message() << c.width << "×" << c.height);
    const int cw = (c.width + 1) / 2, ch = (c.height + 1) / 2;
    Image coarse(cw, ch);
    for (int y = c.content.y0; y < c.content.y1; ++y)
      for (int x = c.content.x0; x < c.content.x1; ++x)
        coarse.pixels[static_cast<std::size_t>(y) * cw + x] = {unit(random), unit(random), unit(random), unit(random)};
    RenderTargets coarse_targets, fine_targets;
    coarse_targets.resize(cw, ch, false);
    fine_targets.resize(c.width, c.height, false);
    glBindTexture(GL_TEXTURE_2D, coarse_targets.texture(0)); // image row 0 is GL row 0
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, cw, ch, GL_RGBA, GL_FLOAT, &coarse.pixels[0].x);
    fine_targets.clear(0);
    const PixelRect rect = upsampled_rect(c.content, c.width, c.height);
    draw_upsample(programs, vertex_array.id(), coarse_targets.texture(0), fine_targets.framebuffer(0), c.width,
                  c.height, rect);
    Image gpu(c.width, c.height), cpu_image(c.width, c.height);
    fine_targets.read(0, &gpu.pixels[0].x);
    const PixelRect written = cpu::upsample_2x(coarse, c.content, cpu_image);
    EXPECT_EQ(written.x0, rect.x0);
    EXPECT_EQ(written.y0, rect.y0);
    EXPECT_EQ(written.x1, rect.x1);
    EXPECT_EQ(written.y1, rect.y1);
    float worst = 0.0f;
    for (std::size_t i = 0; i < gpu.pixels.size(); ++i)
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(gpu.pixels[i][k] - cpu_image.pixels[i][k]));
    EXPECT_LE(worst, 1e-6f) << "the same sum up to float rounding";
  }
}

} // namespace
} // namespace focal::gl

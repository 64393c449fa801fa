#include <focal/backends/gl/upsample_pass.h>

#include <focal/backends/gl/gl_check.h>
#include <focal/backends/gl/shader_shared.h>

namespace focal::gl {

PixelRect upsampled_rect(PixelRect coarse_content, int width, int height) {
  if (coarse_content.empty()) return {};
  const PixelRect& c = coarse_content;
  return intersect({2 * c.x0 - 1, 2 * c.y0 - 1, 2 * c.x1 + 1, 2 * c.y1 + 1}, {0, 0, width, height});
}

void draw_upsample(ShaderPrograms& programs, GLuint vertex_array, GLuint coarse, GLuint fine, int width, int height,
                   PixelRect rect) {
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
  glBindTexture(GL_TEXTURE_2D, coarse);
  glViewport(0, 0, width, height);
  programs.set_target_size(width, height);
  if (rect.empty()) return;
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, fine);
  const ShaderProgram& upsample = programs.pass(Pass::upsample);
  upsample.use();
  glUniform4f(upsample.uniform("u_rect"), static_cast<float>(rect.x0), static_cast<float>(rect.y0),
              static_cast<float>(rect.x1), static_cast<float>(rect.y1));
  glUniform1f(upsample.uniform("u_depth"), 0.0f);
  glBindVertexArray(vertex_array);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  FOCAL_GL_DCHECK("DOF upsample");
}

} // namespace focal::gl

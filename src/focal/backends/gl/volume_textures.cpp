#include <focal/backends/gl/volume_textures.h>

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include <focal/backends/gl/gl_check.h>
#include <focal/backends/gl/shader_shared.h>
#include <focal/core/check.h>
#include <focal/core/error.h>

namespace focal::gl {

namespace {

Texture make_3d_texture(GLint internal_format, glm::ivec3 dims, GLenum format, const void* data) {
  Texture t = Texture::create();
  glBindTexture(GL_TEXTURE_3D, t.id());
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage3D(GL_TEXTURE_3D, 0, internal_format, dims.x, dims.y, dims.z, 0, format, GL_FLOAT, data);
  return t;
}

} // namespace

void VolumeTextures::update(const Volume& volume) {
  const VolumeKey key = volume.key();
  if (m_values && key == m_key) return;
  const glm::ivec3 dims = volume.geometry.dims;
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  if (dims.x > max_size || dims.y > max_size || dims.z > max_size)
    throw InputError(
        "gl", "volume",
        fmt::format("{}×{}×{} voxels exceed the GPU's 3D texture limit of {} per axis (use --renderer cpu)", dims.x,
                    dims.y, dims.z, max_size));
  FOCAL_CHECK_EQ(volume.voxels.size(), volume.geometry.voxel_count());
  m_values.reset();
  m_gradients.reset();
  m_bytes = 0;
  m_key = {};
  check_gl_allocation("before the volume upload");
  const VoxelBuffer& voxels = volume.voxels;
  const bool as_is = voxels.type() == VoxelType::float32 && voxels.scale() == 1.0f && voxels.offset() == 0.0f;
  m_values = make_3d_texture(GL_R32F, dims, GL_RED, as_is ? voxels.bytes() : nullptr);
  if (!as_is) { // data units, converted a slab of z-planes at a time (no float copy of the volume)
    const std::size_t plane = static_cast<std::size_t>(dims.x) * dims.y;
    const int planes =
        static_cast<int>(std::max<std::size_t>(1, (std::size_t{4} << 20) / std::max<std::size_t>(plane, 1)));
    std::vector<float> slab;
    for (int z = 0; z < dims.z; z += planes) {
      const int n = std::min(planes, dims.z - z);
      slab.resize(plane * n);
      for (std::size_t i = 0; i < slab.size(); ++i) slab[i] = voxels.value(z * plane + i);
      glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, z, dims.x, dims.y, n, GL_RED, GL_FLOAT, slab.data());
    }
  }
  check_gl_allocation("volume upload");
  m_bytes = volume.voxels.size() * sizeof(float);
  m_dims = dims;
  m_key = key;
}

GLuint VolumeTextures::gradients(const ShaderProgram& program, GLuint vertex_array) {
  if (m_gradients) return m_gradients.id();
  m_gradients = make_3d_texture(GL_RGBA32F, m_dims, GL_RGBA, nullptr);
  check_gl_allocation("gradient texture");
  Framebuffer fbo = Framebuffer::create();
  GLint previous_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  glViewport(0, 0, m_dims.x, m_dims.y);
  glDisable(GL_BLEND);
  program.use();
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_VOLUME);
  glBindTexture(GL_TEXTURE_3D, m_values.id());
  glUniform4f(program.uniform("u_rect"), 0.0f, 0.0f, static_cast<float>(m_dims.x), static_cast<float>(m_dims.y));
  glUniform2f(program.uniform("u_target_size"), static_cast<float>(m_dims.x), static_cast<float>(m_dims.y));
  glBindVertexArray(vertex_array);
  const GLint layer_location = program.uniform("u_layer");
  for (int z = 0; z < m_dims.z; ++z) { // one draw per z layer of the 3D texture
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, m_gradients.id(), 0, z);
    FOCAL_DCHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
    glUniform1i(layer_location, z);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  FOCAL_GL_DCHECK("gradient precomputation");
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo));
  m_bytes += static_cast<std::size_t>(m_dims.x) * m_dims.y * m_dims.z * 4 * sizeof(float);
  return m_gradients.id();
}

} // namespace focal::gl

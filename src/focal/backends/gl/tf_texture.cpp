#include <focal/backends/gl/tf_texture.h>

#include <cstring>

#include <focal/backends/gl/gl_check.h>

namespace focal::gl {

void TfTexture::update(const TfLut& lut, const PreintegratedTf& preint) {
  std::vector<glm::vec4> texels = lut.table;
  texels.insert(texels.end(), preint.prefix.begin(), preint.prefix.end());
  texels.insert(texels.end(), preint.node.begin(), preint.node.end());
  if (m_texture && m_width == lut.value_bins && texels.size() == m_resident.size() &&
      std::memcmp(texels.data(), m_resident.data(), texels.size() * sizeof(glm::vec4)) == 0)
    return;
  if (!m_texture) m_texture = Texture::create();
  glBindTexture(GL_TEXTURE_2D, m_texture.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const auto rows = static_cast<GLsizei>(texels.size() / static_cast<std::size_t>(lut.value_bins));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, lut.value_bins, rows, 0, GL_RGBA, GL_FLOAT, texels.data());
  check_gl_allocation("transfer function upload");
  m_resident = std::move(texels);
  m_width = lut.value_bins;
  ++m_uploads;
}

} // namespace focal::gl

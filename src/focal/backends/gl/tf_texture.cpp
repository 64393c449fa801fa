#include <focal/backends/gl/tf_texture.h>

#include <cstring>

#include <focal/backends/gl/gl_check.h>

namespace focal::gl {

namespace {
bool same_table(const TfLut& a, const TfLut& b) {
  return a.value_bins == b.value_bins && a.gradient_bins == b.gradient_bins && a.table.size() == b.table.size() &&
         std::memcmp(a.table.data(), b.table.data(), a.table.size() * sizeof(glm::vec4)) == 0;
}
} // namespace

void TfTexture::update(const TfLut& lut) {
  if (m_texture && same_table(lut, m_resident)) return;
  if (!m_texture) m_texture = Texture::create();
  glBindTexture(GL_TEXTURE_2D, m_texture.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, lut.value_bins, lut.gradient_bins, 0, GL_RGBA, GL_FLOAT, lut.table.data());
  check_gl_allocation("transfer function upload");
  m_resident = lut;
  ++m_uploads;
}

} // namespace focal::gl

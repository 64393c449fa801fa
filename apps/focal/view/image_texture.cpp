#include "image_texture.h"

#include <epoxy/gl.h>

namespace focal::view {

ImageTexture::~ImageTexture() {
  if (m_id) glDeleteTextures(1, &m_id);
}

void ImageTexture::upload(const Image& finished) {
  const Image8 rgb = to_srgb8_rgb(finished); // the bytes the PNG writer stores
  if (!m_id) glGenTextures(1, &m_id);
  glBindTexture(GL_TEXTURE_2D, m_id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (rgb.width != m_width || rgb.height != m_height) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, rgb.width, rgb.height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data.data());
    m_width = rgb.width;
    m_height = rgb.height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, rgb.width, rgb.height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data.data());
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

} // namespace focal::view

#pragma once
// A rendered frame as a GL texture for ImGui to draw (8-bit sRGB, as the PNG stores it).
#include <cstdint>

#include <focal/core/image.h>

namespace focal::view {

class ImageTexture {
public:
  ImageTexture() = default;
  ~ImageTexture();
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  /// Uploads a finished (opaque) image; reallocates only when the size changes.
  void upload(const Image& finished);
  /// The texture for ImGui::Image / AddImage; 0 before the first upload.
  void* imgui_id() const { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(m_id)); }
  int width() const { return m_width; }
  int height() const { return m_height; }

private:
  unsigned m_id = 0;
  int m_width = 0, m_height = 0;
};

} // namespace focal::view

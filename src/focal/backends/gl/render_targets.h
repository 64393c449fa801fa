#pragma once
// The colour buffers of one frame: four RGBA32F (or RGBA16F, as in the paper) textures with
// framebuffers (the eye buffer, the intermediate buffer's ping-pong pair, the x pass of a
// separable blur) and one depth-stencil buffer shared by all: the stencil marks the pixels
// early ray termination has finished (no DOF), the depth the pixels a DOF slice wrote.
#include <array>

#include <focal/backends/gl/gl_objects.h>
#include <focal/frame/pixel_rect.h>

namespace focal::gl {

class RenderTargets {
public:
  static constexpr int k_count = 4; ///< the eye buffer, the intermediate ping-pong pair, a separable blur's x pass

  /// (Re)allocates when the size or format changes. Throws ResourceLimitError when the GPU
  /// is out of memory, InputError when the size exceeds the GPU's limits.
  void resize(int width, int height, bool half_float);
  int width() const { return m_width; }
  int height() const { return m_height; }

  GLuint texture(int i) const { return m_targets[i].texture.id(); }
  GLuint framebuffer(int i) const { return m_targets[i].framebuffer.id(); }
  /// A framebuffer with the depth-stencil buffer and no colour buffer, so a pass can read
  /// target 0 as a texture while it marks pixels in the stencil.
  GLuint stencil_framebuffer() const { return m_stencil_framebuffer.id(); }
  /// Clears target i to transparent black.
  void clear(int i) const;
  /// Clears the depth to 1 and the stencil to 0.
  void clear_depth_stencil() const;
  /// Reads target i back as float RGBA, GL row 0 first (== image top row first).
  void read(int i, float* rgba) const;

private:
  struct Target {
    Texture texture;
    Framebuffer framebuffer;
  };
  std::array<Target, k_count> m_targets;
  Renderbuffer m_stencil;
  Framebuffer m_stencil_framebuffer;
  int m_width = 0, m_height = 0;
  bool m_half_float = false;
};

} // namespace focal::gl

#pragma once
// The uniform blocks of shader_shared.h filled from the shared frame setup (the same
// FrameSetup the CPU backend uses), and the buffer that holds one block per slice.
#include <vector>

#include <focal/backends/gl/gl_objects.h>
#include <focal/backends/gl/shader_shared.h>
#include <focal/frame/frame_setup.h>

namespace focal::gl {

/// Per-render constants: gradient frame, ray directions, TF mapping, opacity, shading (all
/// from FrameSetup, the description the CPU kernels and the reference read too).
shared::FrameUniforms make_frame_uniforms(const FrameSetup& frame, const VolumeGeometry& geometry);

/// Slice k drawn at resolution level `level` (0: the frame's), whose view `view` is: index
/// coordinates as an affine function of the level's pixel coordinate, the grid radius and the
/// dilation in its pixels, and `footprint`'s half-planes (at `view`).
shared::SliceUniforms make_slice_uniforms(const FrameSetup& frame, const View& view, int level,
                                          const VolumeGeometry& geometry, int k, const SliceFootprint& footprint);

/// One uniform buffer with a block per slice at the GL's offset alignment; each draw binds
/// its slice's range, so a frame uploads its slices once.
class SliceBlockBuffer {
public:
  void upload(const std::vector<shared::SliceUniforms>& slices);
  /// Binds slice i's block to FOCAL_BINDING_SLICE.
  void bind(int i) const;

private:
  Buffer m_buffer;
  GLsizeiptr m_stride = 0;
  GLsizeiptr m_capacity = 0;
  std::vector<unsigned char> m_staging;
};

/// One uniform buffer holding FrameUniforms, bound to FOCAL_BINDING_FRAME.
class FrameBlockBuffer {
public:
  void upload(const shared::FrameUniforms& frame);

private:
  Buffer m_buffer;
};

} // namespace focal::gl

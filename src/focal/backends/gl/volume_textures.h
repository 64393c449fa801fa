#pragma once
// The volume's GPU resources (docs/design.md §2): the data as an R32F 3D texture and, on first
// use, the precomputed gradients as an RGBA32F 3D texture. Kept across render() calls for
// the same volume, so a renderer reused frame after frame uploads once.
#include <cstddef>

#include <glm/vec3.hpp>

#include <focal/backends/gl/gl_objects.h>
#include <focal/backends/gl/shader_program.h>
#include <focal/volume/volume.h>

namespace focal::gl {

class VolumeTextures {
public:
  /// Uploads `volume` unless it is already resident (Volume::key: the voxels' id and the
  /// geometry; the gradients are dropped on upload).
  /// Throws InputError when a dimension exceeds GL_MAX_3D_TEXTURE_SIZE and
  /// ResourceLimitError when the GPU is out of memory.
  void update(const Volume& volume);
  /// The data texture: data units, GL_LINEAR, clamp to edge.
  GLuint values() const { return m_values.id(); }
  /// The gradient texture: central differences / (2·spacing) at voxel centres in index
  /// space, trilinearly filtered; computed on the GPU by `program` (gradient.frag) the
  /// first time it is asked for. The FrameUniforms buffer must be bound.
  GLuint gradients(const ShaderProgram& program, GLuint vertex_array);
  /// Resident bytes on the GPU.
  std::size_t bytes() const { return m_bytes; }

private:
  VolumeKey m_key;
  glm::ivec3 m_dims{0};
  Texture m_values, m_gradients;
  std::size_t m_bytes = 0;
};

} // namespace focal::gl

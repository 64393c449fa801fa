#include <focal/backends/gl/occlusion_layers.h>

#include <algorithm>

#include <focal/backends/gl/frame_uniforms.h>
#include <focal/backends/gl/gl_check.h>
#include <focal/backends/gl/shader_programs.h>
#include <focal/core/check.h>
#include <focal/frame/occlusion_cone.h>
#include <focal/frame/slicing.h>
#include <focal/kernels/occlusion_gather.h>

namespace focal::gl {

namespace {

void make_plane(Texture& t, GLenum target, GLint format, int width, int height, int layers) {
  t = Texture::create();
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_TRANSMIT); // not a unit the frame's resources are bound to
  glBindTexture(target, t.id());
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST); // read with texelFetch; complete without mipmaps
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const GLenum type = format == GL_R8 ? GL_UNSIGNED_BYTE : GL_FLOAT;
  if (target == GL_TEXTURE_2D_ARRAY)
    glTexImage3D(target, 0, format, width, height, layers, 0, GL_RED, type, nullptr);
  else
    glTexImage2D(target, 0, format, width, height, 0, GL_RED, type, nullptr);
  check_gl_allocation("occlusion planes");
}

// The stencil as the sweep's uniform array: (dx, dy, weight, 0) per entry.
std::vector<float> stencil_uniforms(const GatherStencil& s) {
  std::vector<float> out;
  out.reserve(4 * s.entries.size());
  for (const GatherStencil::Entry& e : s.entries)
    out.insert(out.end(), {static_cast<float>(e.dx), static_cast<float>(e.dy), e.weight, 0.0f});
  return out;
}

} // namespace

std::size_t OcclusionLayers::working_bytes() const {
  const std::size_t plane = m_planes.texels * sizeof(float);
  return plane * (m_partial[0] ? 4 : 2);
}

void OcclusionLayers::allocate(const OcclusionPlanes& planes, int stored) {
  const bool same_planes = planes.width == m_planes.width && planes.height == m_planes.height && m_transmittance[0];
  if (!same_planes) {
    for (Texture& t : m_transmittance) make_plane(t, GL_TEXTURE_2D, GL_R32F, planes.width, planes.height, 1);
    for (Texture& t : m_partial) t.reset();
    m_arrays.clear();
  }
  GLint max_layers = 256;
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
  const int per_array = std::max(1, static_cast<int>(max_layers));
  const auto arrays = static_cast<std::size_t>((stored + per_array - 1) / per_array);
  if (!same_planes || stored != m_stored || per_array != m_per_array) {
    m_arrays.clear();
    m_arrays.resize(arrays);
    for (std::size_t a = 0; a < arrays; ++a) {
      const int layers = std::min(per_array, stored - static_cast<int>(a) * per_array);
      make_plane(m_arrays[a], GL_TEXTURE_2D_ARRAY, GL_R8, planes.width, planes.height, layers);
    }
  }
  if (!m_framebuffer) m_framebuffer = Framebuffer::create();
  m_planes = planes;
  m_stored = stored;
  m_per_array = per_array;
}

// The entries of `stencil` before its last FOCAL_MAX_STENCIL, summed in passes of that many
// into the partial planes (each pass adds to the one before); the last holds the sum.
void OcclusionLayers::gather_partials(const ShaderProgram& program, const std::vector<float>& stencil, int entries,
                                      int src) {
  if (!m_partial[0])
    for (Texture& t : m_partial) make_plane(t, GL_TEXTURE_2D, GL_R32F, m_planes.width, m_planes.height, 1);
  const GLenum one[] = {GL_COLOR_ATTACHMENT0};
  glDrawBuffers(1, one);
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, 0, 0, 0);
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_TRANSMIT);
  glBindTexture(GL_TEXTURE_2D, m_transmittance[src].id());
  const int last = (entries - 1) / FOCAL_MAX_STENCIL * FOCAL_MAX_STENCIL; // the last pass's first entry
  for (int e0 = 0, i = 0; e0 < last; e0 += FOCAL_MAX_STENCIL, ++i) {
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_PARTIAL);
    glBindTexture(GL_TEXTURE_2D, m_partial[1 - i % 2].id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_partial[i % 2].id(), 0);
    glUniform4fv(program.uniform("u_stencil"), FOCAL_MAX_STENCIL, &stencil[static_cast<std::size_t>(4 * e0)]);
    glUniform4i(program.uniform("u_sweep"), FOCAL_MAX_STENCIL, e0 > 0 ? 1 : 0, 0, 1);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_PARTIAL);
  glBindTexture(GL_TEXTURE_2D, m_partial[(last / FOCAL_MAX_STENCIL - 1) % 2].id());
  FOCAL_GL_DCHECK("occlusion gather partials");
}

void OcclusionLayers::compute(const FrameSetup& frame, const VolumeGeometry& geometry, const SliceBlockBuffer& blocks,
                              ShaderPrograms& programs, GLuint vertex_array) {
  const View& view = frame.view;
  const int count = frame.plan.slice_count();
  const OcclusionCone cone = occlusion_cone(frame.shading.settings);
  FOCAL_CHECK(cone.enabled);
  m_strength = cone.strength;
  // slices before the first one that meets the box see O = 1 (the CPU's first visible slice
  // is at or after it; between the two the gather of O = 1 is 1 within float rounding)
  std::vector<char> inside(static_cast<std::size_t>(count));
  int first = count;
  for (int k = 0; k < count; ++k) {
    inside[k] = slice_footprint(view, geometry, frame.plan.depths[k]).empty() ? 0 : 1;
    if (inside[k] && first == count) first = k;
  }
  const OcclusionPlanes planes = occlusion_planes(view.width, view.height, count);
  allocate(planes, std::max(0, count - first - 1));
  m_first = first;
  if (m_stored == 0) return;

  glViewport(0, 0, planes.width, planes.height);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.id());
  glBindVertexArray(vertex_array);
  const ShaderProgram& program = programs.pass(Pass::occlusion_sweep);
  program.use();
  glUniform2f(program.uniform("u_target_size"), static_cast<float>(planes.width), static_cast<float>(planes.height));
  glUniform4f(program.uniform("u_rect"), 0.0f, 0.0f, static_cast<float>(planes.width),
              static_cast<float>(planes.height));
  glUniform2f(program.uniform("u_sweep_map"), static_cast<float>(planes.factor), static_cast<float>(cone.path_factor));
  const GLint stencil_location = program.uniform("u_stencil"), sweep_location = program.uniform("u_sweep");
  int src = 0; // m_transmittance[src] holds T of the slice before
  for (int k = first; k < count; ++k) {
    // O_k: the mean of T_(k−1) over the disk of radius Δ·tan θ around p in slice k − 1 (in texels)
    int entries = 0;
    if (k > first) {
      const double radius =
          frame.plan.delta * cone.tan_theta * view.pixels_per_unit / frame.plan.depths[k - 1] / planes.factor;
      const std::vector<float> stencil = stencil_uniforms(gather_stencil(static_cast<float>(radius), cone.taps));
      entries = static_cast<int>(stencil.size() / 4);
      if (entries > FOCAL_MAX_STENCIL) gather_partials(program, stencil, entries, src);
      const int e0 = (entries - 1) / FOCAL_MAX_STENCIL * FOCAL_MAX_STENCIL;
      entries -= e0;
      glUniform4fv(stencil_location, entries, &stencil[static_cast<std::size_t>(4 * e0)]);
      const int layer = k - first - 1;
      glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, m_arrays[layer / m_per_array].id(), 0,
                                layer % m_per_array);
      glUniform4i(sweep_location, entries, e0 > 0 ? 1 : 0, inside[k] && k + 1 < count ? 1 : 0, 0);
    } else { // no layer: a stale attachment of another size would clip the pass to it
      glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, 0, 0, 0);
      glUniform4i(sweep_location, 0, 0, inside[k], 0);
    }
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_transmittance[1 - src].id(), 0);
    const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    const GLenum first_only[] = {GL_COLOR_ATTACHMENT0, GL_NONE};
    glDrawBuffers(2, k > first ? both : first_only);
    FOCAL_DCHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_TRANSMIT);
    glBindTexture(GL_TEXTURE_2D, m_transmittance[src].id());
    blocks.bind(k);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    src = 1 - src;
  }
  const GLenum one[] = {GL_COLOR_ATTACHMENT0};
  glDrawBuffers(1, one);
  FOCAL_GL_DCHECK("occlusion sweep");
}

void OcclusionLayers::bind(const ShaderProgram& program, int k) const {
  const int layer = k - m_first - 1;
  const bool stored = layer >= 0 && layer < m_stored;
  glUniform1i(program.uniform("u_occlusion_layer"), stored ? layer % m_per_array : -1);
  glUniform2f(program.uniform("u_occlusion_map"), static_cast<float>(m_planes.factor), m_strength);
  if (!stored) return;
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_OCCLUSION);
  glBindTexture(GL_TEXTURE_2D_ARRAY, m_arrays[static_cast<std::size_t>(layer / m_per_array)].id());
}

} // namespace focal::gl

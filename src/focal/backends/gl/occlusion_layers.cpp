#include <focal/backends/gl/occlusion_layers.h>

#include <algorithm>

#include <focal/backends/gl/frame_uniforms.h>
#include <focal/backends/gl/gl_check.h>
#include <focal/backends/gl/occupied_tiles.h>
#include <focal/backends/gl/shader_programs.h>
#include <focal/backends/gl/slice_draw.h>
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

// Rays the rays gather advances per pass: one draw buffer and colour attachment each.
int ray_targets() {
  GLint buffers = FOCAL_MAX_RAY_TARGETS, attachments = FOCAL_MAX_RAY_TARGETS;
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &buffers);
  glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &attachments);
  return std::clamp(std::min<int>(buffers, attachments), 1, FOCAL_MAX_RAY_TARGETS);
}

} // namespace

std::size_t OcclusionLayers::working_bytes() const {
  const std::size_t plane = m_planes.texels * sizeof(float);
  return plane * ((m_partial[0] ? 4 : 2) + 2 * static_cast<std::size_t>(m_ray_count));
}

void OcclusionLayers::allocate(const OcclusionPlanes& planes, int stored, int rays) {
  const bool same_planes = planes.width == m_planes.width && planes.height == m_planes.height && m_transmittance[0];
  if (!m_framebuffer) m_framebuffer = Framebuffer::create();
  if (!same_planes || rays != m_ray_count) {
    for (Texture& t : m_rays) {
      t.reset();
      if (rays > 0) make_plane(t, GL_TEXTURE_2D_ARRAY, GL_R32F, planes.width, planes.height, rays);
    }
    m_ray_count = rays;
  }
  if (!same_planes) {
    for (Texture& t : m_transmittance) make_plane(t, GL_TEXTURE_2D, GL_R32F, planes.width, planes.height, 1);
    for (Texture& t : m_partial) t.reset();
    m_arrays.clear();
    m_dark = Renderbuffer::create();
    glBindRenderbuffer(GL_RENDERBUFFER, m_dark.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, planes.width, planes.height);
    check_gl_allocation("occlusion planes");
    glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_dark.id());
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
  m_planes = planes;
  m_stored = stored;
  m_per_array = per_array;
}

namespace {

// The sample path of the sweep's sampling stage for `frame`.
int classify_path(const FrameSetup& frame) {
  if (frame.shading.preintegrated) return FOCAL_SWEEP_PREINTEGRATED;
  return frame.lut.gradient_bins > 1 ? FOCAL_SWEEP_POST_2D : FOCAL_SWEEP_POST_1D;
}

// Program `v` in use, drawing into the planes: the whole-plane stages one quad over them,
// the sampling stage pixel rectangles (a target f times the plane's size in pixels).
const ShaderProgram& use_sweep(ShaderPrograms& programs, const SweepVariant& v, const OcclusionPlanes& planes,
                               float path_factor) {
  const ShaderProgram& program = programs.sweep(v);
  program.use();
  const auto w = static_cast<float>(planes.width), h = static_cast<float>(planes.height);
  const bool tiles = v.stage == FOCAL_SWEEP_SAMPLE || v.stage == FOCAL_SWEEP_APPLY;
  const float scale = tiles ? static_cast<float>(planes.factor) : 1.0f;
  glUniform2f(program.uniform("u_target_size"), scale * w, scale * h);
  glUniform4f(program.uniform("u_rect"), 0.0f, 0.0f, w, h);
  glUniform2f(program.uniform("u_sweep_map"), static_cast<float>(planes.factor), path_factor);
  return program;
}

void draw_plane() { glDrawArrays(GL_TRIANGLE_STRIP, 0, 4); }

} // namespace

int OcclusionLayers::gather_partials(ShaderPrograms& programs, const std::vector<float>& stencil, int src) {
  const int entries = static_cast<int>(stencil.size() / 4);
  const int last = entries > 0 ? (entries - 1) / FOCAL_MAX_STENCIL * FOCAL_MAX_STENCIL : 0;
  if (last == 0) return 0;
  if (!m_partial[0])
    for (Texture& t : m_partial) make_plane(t, GL_TEXTURE_2D, GL_R32F, m_planes.width, m_planes.height, 1);
  const ShaderProgram& program = use_sweep(programs, {FOCAL_SWEEP_GATHER, FOCAL_SWEEP_POST_1D}, m_planes, 1.0f);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  const GLenum one[] = {GL_COLOR_ATTACHMENT0};
  glDrawBuffers(1, one);
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, 0, 0, 0);
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_TRANSMIT);
  glBindTexture(GL_TEXTURE_2D, m_transmittance[src].id());
  int i = 0;
  for (int e0 = 0; e0 < last; e0 += FOCAL_MAX_STENCIL, ++i) { // each pass adds to the one before
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_PARTIAL);
    glBindTexture(GL_TEXTURE_2D, m_partial[1 - i % 2].id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_partial[i % 2].id(), 0);
    glUniform4fv(program.uniform("u_stencil"), FOCAL_MAX_STENCIL, &stencil[static_cast<std::size_t>(4 * e0)]);
    glUniform2i(program.uniform("u_sweep"), FOCAL_MAX_STENCIL, e0 > 0 ? 1 : 0);
    draw_plane();
  }
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_PARTIAL);
  glBindTexture(GL_TEXTURE_2D, m_partial[(i - 1) % 2].id());
  FOCAL_GL_DCHECK("occlusion gather partials");
  return last;
}

void OcclusionLayers::compute(const FrameSetup& frame, const VolumeGeometry& geometry,
                              const std::vector<shared::SliceUniforms>& slices, const OccupiedTiles& occupied,
                              const SliceBlockBuffer& blocks, ShaderPrograms& programs) {
  const View& view = frame.view;
  const int count = frame.plan.slice_count();
  const OcclusionCone cone = occlusion_cone(frame.shading.settings);
  FOCAL_CHECK(cone.enabled);
  m_strength = cone.strength;
  // each slice's occupied tiles (where its sample may be non-zero); slices before the first
  // one that meets the box see O = 1 (the CPU's first visible slice is at or after it, and
  // between the two the gather of O = 1 is 1 within float rounding)
  m_tiles.clear();
  std::vector<VertexRange> tiles(static_cast<std::size_t>(count));
  std::vector<PixelRect> rects;
  int first = count;
  for (int k = 0; k < count; ++k) {
    const SliceFootprint fp = slice_footprint(view, geometry, frame.plan.depths[k]);
    if (fp.empty()) continue;
    first = std::min(first, k);
    rects.clear();
    occupied.classify(affine_of(slices[k]), fp.bounds(0.0, view.width, view.height), fp.edges, 0.0, rects);
    tiles[k] = m_tiles.add(rects.data(), rects.size());
  }
  m_tiles.upload();
  // under the rays gather two float buffers per ray count against the planes' budget, as on the CPU
  const int rays = cone.rays ? static_cast<int>(cone.taps.size()) : 0;
  const OcclusionPlanes planes =
      occlusion_planes(view.width, view.height, count, 1, 2 * static_cast<std::size_t>(rays) * sizeof(float));
  allocate(planes, std::max(0, count - first - 1), rays);
  m_first = first;
  m_ray_targets = ray_targets();
  if (m_stored == 0) return;

  glViewport(0, 0, planes.width, planes.height);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, m_framebuffer.id());
  m_tiles.bind();
  const auto path_factor = static_cast<float>(cone.path_factor);
  const SweepVariant sample{FOCAL_SWEEP_SAMPLE, classify_path(frame)};
  std::vector<float> stencil;
  int src = 0; // m_transmittance[src] holds T (rays: the factor F) of the slice before
  for (int k = first; k < count; ++k) {
    // O_k: from slice k − 1 over the disk of radius Δ·tan θ around p (in texels), or along the rays
    const double radius =
        k > first ? frame.plan.delta * cone.tan_theta * view.pixels_per_unit / frame.plan.depths[k - 1] / planes.factor
                  : 0.0;
    stencil.clear();
    int e0 = 0;
    if (rays > 0 && k == first)
      clear_rays();
    else if (rays > 0)
      advance_rays(programs, cone.taps, static_cast<float>(radius));
    else if (k > first) {
      for (const GatherStencil::Entry& e : gather_stencil(static_cast<float>(radius), cone.taps).entries)
        stencil.insert(stencil.end(), {static_cast<float>(e.dx), static_cast<float>(e.dy), e.weight, 0.0f});
      e0 = gather_partials(programs, stencil, src);
    }
    blocks.bind(k);
    store(programs, stencil, e0, k - first - 1, src, path_factor);
    // the occupied tiles: T_k = O_k · (1 − α_k)^c̄ (rays: F_k = (1 − α_k)^c̄), the factor
    // multiplied in by blending, and under the rays gather into each ray's buffer (the last
    // slice's is not needed)
    if (k + 1 < count && !tiles[k].empty()) {
      const GLenum one[] = {GL_COLOR_ATTACHMENT0};
      glDrawBuffers(1, one);
      glDepthFunc(GL_LESS); // its fragments at depth ½ pass where the plane is not dark (1)
      glDepthMask(GL_FALSE);
      glEnable(GL_BLEND);
      glBlendFunc(GL_ZERO, GL_SRC_COLOR);
      use_sweep(programs, sample, planes, path_factor);
      GeometryBatch::draw(tiles[k]);
      if (rays > 0) apply_rays(programs, tiles[k], 1 - src);
      glDisable(GL_BLEND);
    }
    src = 1 - src;
  }
  const GLenum one[] = {GL_COLOR_ATTACHMENT0};
  glDrawBuffers(1, one);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  FOCAL_GL_DCHECK("occlusion sweep");
}

void OcclusionLayers::store(ShaderPrograms& programs, const std::vector<float>& stencil, int e0, int layer, int src,
                            float path_factor) {
  const bool rays = m_ray_count > 0 && layer >= 0;
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_TRANSMIT);
  glBindTexture(GL_TEXTURE_2D, m_transmittance[src].id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_transmittance[1 - src].id(), 0);
  if (layer >= 0)
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, m_arrays[layer / m_per_array].id(), 0,
                              layer % m_per_array);
  else // none for the first slice (O = 1); a stale attachment of another size would clip the pass to it
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, 0, 0, 0);
  const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(layer >= 0 ? 2 : 1, both);
  FOCAL_DCHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
  // (its depth marks where O_k < 1/1024: the CPU takes no sample there, and the sampling
  // pass's depth test leaves those texels unshaded)
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  const ShaderProgram& whole = use_sweep(
      programs, {rays ? FOCAL_SWEEP_STORE_RAYS : FOCAL_SWEEP_STORE, FOCAL_SWEEP_POST_1D}, m_planes, path_factor);
  if (rays) {
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_RAYS);
    glBindTexture(GL_TEXTURE_2D_ARRAY, m_rays[m_ray_half].id());
    glUniform2f(whole.uniform("u_ray_mean"), static_cast<float>(m_ray_count), 1.0f / static_cast<float>(m_ray_count));
  } else {
    const int entries = static_cast<int>(stencil.size() / 4) - e0;
    if (entries > 0) glUniform4fv(whole.uniform("u_stencil"), entries, &stencil[static_cast<std::size_t>(4 * e0)]);
    glUniform2i(whole.uniform("u_sweep"), entries, e0 > 0 ? 1 : 0);
  }
  draw_plane();
}

void OcclusionLayers::clear_rays() {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  const GLenum one[] = {GL_COLOR_ATTACHMENT0};
  glDrawBuffers(1, one);
  const GLfloat light[] = {1.0f, 0.0f, 0.0f, 0.0f};
  for (int i = 0; i < m_ray_count; ++i) {
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, m_rays[m_ray_half].id(), 0, i);
    glClearBufferfv(GL_COLOR, 0, light);
  }
}

void OcclusionLayers::advance_rays(ShaderPrograms& programs, const std::vector<glm::vec2>& taps, float radius) {
  // ray i's buffer B_i = C_i of the slice before read where ray i crosses this slice (a
  // bilinear shift by its tap, the CPU's RayShift), into the other array
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_RAYS);
  glBindTexture(GL_TEXTURE_2D_ARRAY, m_rays[m_ray_half].id());
  const GLuint dst = m_rays[1 - m_ray_half].id();
  std::vector<GLint> tap;
  std::vector<GLfloat> weight;
  for (int r0 = 0; r0 < m_ray_count; r0 += m_ray_targets) {
    const int n = attach_rays(dst, r0);
    tap.clear(), weight.clear();
    for (int j = 0; j < n; ++j) {
      const glm::vec2 t = taps[static_cast<std::size_t>(r0 + j)];
      const RayShift s = ray_shift(radius * t.x, radius * t.y);
      tap.insert(tap.end(), {s.dx, s.dy, r0 + j, 0});
      weight.insert(weight.end(), {s.w00, s.w10, s.w01, s.w11});
    }
    const ShaderProgram& program = use_sweep(programs, {FOCAL_SWEEP_RAYS, FOCAL_SWEEP_POST_1D, n}, m_planes, 1.0f);
    glUniform4iv(program.uniform("u_ray_tap"), n, tap.data());
    glUniform4fv(program.uniform("u_ray_weight"), n, weight.data());
    draw_plane();
    detach_rays(n);
  }
  m_ray_half = 1 - m_ray_half;
  FOCAL_GL_DCHECK("occlusion rays");
}

void OcclusionLayers::apply_rays(ShaderPrograms& programs, const VertexRange& tiles, int factor) {
  // C_i = B_i · F: F to every ray's layer, multiplied in by the blending of the sampling pass
  // (its depth test leaves the dark texels out: F is 1 there)
  glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_TRANSMIT);
  glBindTexture(GL_TEXTURE_2D, m_transmittance[factor].id());
  for (int r0 = 0; r0 < m_ray_count; r0 += m_ray_targets) {
    const int n = attach_rays(m_rays[m_ray_half].id(), r0);
    use_sweep(programs, {FOCAL_SWEEP_APPLY, FOCAL_SWEEP_POST_1D, n}, m_planes, 1.0f);
    GeometryBatch::draw(tiles);
    detach_rays(n);
  }
  FOCAL_GL_DCHECK("occlusion rays' factor");
}

int OcclusionLayers::attach_rays(GLuint array, int r0) {
  const int n = std::min(m_ray_targets, m_ray_count - r0);
  GLenum buffers[FOCAL_MAX_RAY_TARGETS];
  for (int j = 0; j < n; ++j) {
    buffers[j] = GL_COLOR_ATTACHMENT0 + j;
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + j, array, 0, r0 + j);
  }
  glDrawBuffers(n, buffers);
  FOCAL_DCHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
  return n;
}

void OcclusionLayers::detach_rays(int n) {
  // the other passes draw to attachments 0 and 1 (1 set or cleared by each)
  for (int j = 1; j < n; ++j) glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + j, 0, 0, 0);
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

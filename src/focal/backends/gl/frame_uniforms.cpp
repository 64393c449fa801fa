#include <focal/backends/gl/frame_uniforms.h>

#include <cmath>
#include <cstring>
#include <variant>

#include <glm/mat3x3.hpp>

#include <focal/backends/gl/gl_check.h>
#include <focal/core/check.h>

namespace focal::gl {

static_assert(sizeof(shared::FrameUniforms) % 16 == 0 && sizeof(shared::SliceUniforms) % 16 == 0,
              "std140 blocks are made of vec4s");

namespace {
glm::vec4 v4(glm::dvec3 v, double w = 0.0) { return glm::vec4(glm::dvec4(v, w)); }
} // namespace

shared::FrameUniforms make_frame_uniforms(const FrameSetup& frame, const VolumeGeometry& g) {
  const View& view = frame.view;
  const SampleShading& sh = frame.shading;
  shared::FrameUniforms u{};
  // index-space gradient → world (inverse(transpose(D))) → view (rotation; lengths kept)
  u.gradient_to_view = glm::mat4(glm::mat3(view.world_to_view_rot * sh.gradient_to_world));
  u.volume_dims = v4(glm::dvec3(g.dims));
  u.volume_hi = v4(glm::dvec3(glm::max(g.dims - 1, glm::ivec3(0))));
  u.volume_inv_2h = v4(0.5 / g.spacing);
  // dir_p with p = (x + 0.5, y + 0.5): ndc = (2p.x/W − 1 + 2 shift_x, 1 − 2p.y/H + 2 shift_y)
  // (docs/design.md §1)
  const double sx = view.tan_half_fov * view.aspect, sy = view.tan_half_fov;
  u.ray = glm::vec4(glm::dvec4(2.0 * sx / view.width, sx * (2.0 * view.shift_x - 1.0), -2.0 * sy / view.height,
                               sy * (1.0 + 2.0 * view.shift_y)));
  const TfLut& lut = frame.lut;
  u.tf_map = glm::vec4(glm::dvec4(lut.first_centre(), lut.value_bins / (lut.value_max - lut.value_min),
                                  lut.gradient_bins / lut.gradient_max, 0.0));
  u.tf_size = glm::ivec4(lut.value_bins, lut.gradient_bins, sh.preintegrated ? 1 : 0, 0);
  u.opacity = glm::vec4(glm::dvec4(frame.plan.delta / sh.reference_length, sh.min_gradient, 0.0, 0.0));
  const ShadingSettings& s = sh.settings;
  u.phong = glm::vec4(s.ambient, s.diffuse, s.specular, s.shininess);
  u.modes =
      glm::ivec4(sh.phong ? FOCAL_SHADING_PHONG : FOCAL_SHADING_EMISSION_ABSORPTION,
                 s.gradients == GradientMode::precomputed ? FOCAL_GRADIENTS_PRECOMPUTED : FOCAL_GRADIENTS_ON_THE_FLY,
                 sh.needs_gradient ? 1 : 0, frame.grid);
  if (tilted_dof(frame)) {
    // L(x, y) over pixel indices; gl_FragCoord p = (x, y) + 0.5
    const InverseDepthField& l = frame.tilted_filters().field;
    u.focal_plane = glm::vec4(glm::dvec4(l.lx, l.ly, l.l00 - 0.5 * (l.lx + l.ly), frame.tilted_filters().rate_pixels));
    u.lens_modes = glm::ivec4(1, frame.tilted_filters().mode == DofMode::calibrated ? 1 : 0, 0, 0);
  }
  return u;
}

shared::SliceUniforms make_slice_uniforms(const FrameSetup& frame, const View& view, int level,
                                          const VolumeGeometry& geometry, int k, const SliceFootprint& footprint) {
  const double depth = frame.plan.depths[k];
  // index coordinates of the sample at continuous pixel coordinate p (pixel_dir takes the
  // pixel index, whose centre is p − 0.5)
  const auto index_at = [&](double px, double py) {
    return geometry.world_to_index(view.to_world(depth * view.pixel_dir(px - 0.5, py - 0.5)));
  };
  const glm::dvec3 o = index_at(0.0, 0.0);
  shared::SliceUniforms u{};
  u.index_origin = v4(o);
  u.index_dx = v4(index_at(1.0, 0.0) - o);
  u.index_dy = v4(index_at(0.0, 1.0) - o);
  // the previous slice on the same rays: eye + s·(u − eye), s = 1 − Δ/z_k (docs/design.md §2)
  const double s = 1.0 - frame.plan.delta / depth;
  const glm::dvec3 eye = geometry.world_to_index(view.eye);
  u.front_origin = v4(eye + s * (o - eye), frame.shading.preintegrated ? s : 0.0);
  const SliceFilters* filters = std::get_if<SliceFilters>(&frame.filters);
  const int edges = static_cast<int>(footprint.edges.size());
  FOCAL_CHECK(edges <= FOCAL_MAX_EDGES);
  const double scale = std::ldexp(1.0, level); // full-resolution pixels per pixel of the level
  u.taps = glm::vec4(glm::dvec4(filters ? filters->radius[k] / scale : 0.0,
                                filters ? filters->dilation[k] / scale : 0.0, static_cast<double>(edges), scale));
  for (int e = 0; e < edges; ++e) u.edges[e] = v4(footprint.edges[e]);
  return u;
}

void SliceBlockBuffer::upload(const std::vector<shared::SliceUniforms>& slices) {
  if (m_stride == 0) {
    GLint alignment = 256;
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
    const auto size = static_cast<GLsizeiptr>(sizeof(shared::SliceUniforms));
    m_stride = (size + alignment - 1) / alignment * alignment;
    m_buffer = Buffer::create();
  }
  const GLsizeiptr bytes = std::max<GLsizeiptr>(m_stride * static_cast<GLsizeiptr>(slices.size()), m_stride);
  m_staging.assign(static_cast<std::size_t>(bytes), 0);
  for (std::size_t i = 0; i < slices.size(); ++i)
    std::memcpy(m_staging.data() + i * static_cast<std::size_t>(m_stride), &slices[i], sizeof(shared::SliceUniforms));
  glBindBuffer(GL_UNIFORM_BUFFER, m_buffer.id());
  if (bytes > m_capacity) {
    glBufferData(GL_UNIFORM_BUFFER, bytes, m_staging.data(), GL_STREAM_DRAW);
    m_capacity = bytes;
  } else {
    glBufferSubData(GL_UNIFORM_BUFFER, 0, bytes, m_staging.data());
  }
  check_gl_allocation("slice uniforms");
}

void SliceBlockBuffer::bind(int i) const {
  glBindBufferRange(GL_UNIFORM_BUFFER, FOCAL_BINDING_SLICE, m_buffer.id(), m_stride * i,
                    static_cast<GLsizeiptr>(sizeof(shared::SliceUniforms)));
}

void FrameBlockBuffer::upload(const shared::FrameUniforms& frame) {
  if (!m_buffer) m_buffer = Buffer::create();
  glBindBuffer(GL_UNIFORM_BUFFER, m_buffer.id());
  glBufferData(GL_UNIFORM_BUFFER, sizeof frame, &frame, GL_STREAM_DRAW);
  glBindBufferBase(GL_UNIFORM_BUFFER, FOCAL_BINDING_FRAME, m_buffer.id());
}

} // namespace focal::gl

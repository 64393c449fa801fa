#include <focal/backends/reference/cone_occlusion.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <focal/core/rng.h>

namespace focal::reference {

namespace {

// The distance t ≥ 0 at which u + t·d leaves the box [lo, hi] (0: already outside).
double exit_distance(glm::dvec3 u, glm::dvec3 d, glm::dvec3 lo, glm::dvec3 hi) {
  double t1 = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (u[a] < lo[a] - 1e-9 || u[a] > hi[a] + 1e-9) return 0.0;
    if (std::abs(d[a]) < 1e-15) continue;
    t1 = std::min(t1, ((d[a] > 0.0 ? hi[a] : lo[a]) - u[a]) / d[a]);
  }
  return std::max(t1, 0.0);
}

constexpr int k_padded = ConeOcclusion::k_max_rays + SamplePoints::k_lanes_max;

} // namespace

ConeOcclusion::ConeOcclusion(const FrameSetup& frame, const Volume& volume, const SampleShader& shader, int rays)
    : m_geometry(volume.geometry), m_unlit(SpanShader(shader).opacity_only()),
      m_cone(occlusion_cone(frame.shading.settings)), m_rays(std::clamp(rays, 1, k_max_rays)),
      m_seed(frame.reference.seed), m_step(frame.plan.delta), m_world_to_view(frame.view.world_to_view_rot) {
  const glm::dvec3 last(glm::max(m_geometry.dims - 1, glm::ivec3(0)));
  m_visible = shader.occupancy() == nullptr ? (m_lo = glm::dvec3(0.0), m_hi = last, true)
                                            : shader.occupancy()->occupied_box(last, m_lo, m_hi);
  const glm::dvec3 o = m_geometry.world_to_index(glm::dvec3(0.0));
  for (int c = 0; c < 3; ++c) {
    glm::dvec3 e(0.0);
    e[c] = 1.0;
    m_to_index[c] = m_geometry.world_to_index(e) - o;
  }
}

glm::dvec3 ConeOcclusion::light_axis(glm::vec3 to_sample) const {
  const glm::dvec3 v = m_world_to_view * glm::dvec3(to_sample);
  const double depth = -v.z;
  const glm::dvec3 axis_view = -v / depth + glm::dvec3(m_cone.shear, 0.0); // z component 1
  return glm::normalize(glm::transpose(m_world_to_view) * axis_view);
}

float ConeOcclusion::operator()(glm::vec3 index, glm::vec3 to_sample, std::uint64_t key) const {
  if (!m_visible) return 1.0f;
  // toward the eye, or sheared toward the light (OcclusionCone::shear)
  const glm::dvec3 axis =
      m_cone.shear == glm::dvec2(0.0) ? -glm::normalize(glm::dvec3(to_sample)) : light_axis(to_sample);
  const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 e1 = glm::normalize(glm::cross(axis, helper)), e2 = glm::cross(axis, e1);
  alignas(64) float px[k_padded] = {}, py[k_padded] = {}, pz[k_padded] = {};
  alignas(64) float dx[k_padded] = {}, dy[k_padded] = {}, dz[k_padded] = {};
  alignas(64) float seg[k_padded] = {}, stop[k_padded] = {};
  float exit[k_max_rays], trans[k_max_rays];
  glm::vec3 step[k_max_rays];
  glm::vec4 out[k_padded];
  const glm::dvec3 u0(index);
  double longest = 0.0;
  const float rotation = hash_to_unit(m_seed, key, 0x0cc1);
  for (int r = 0; r < m_rays; ++r) {
    // stratified in radius² (equal areas of the disk), golden-angle turns, one random offset
    const double jitter = hash_to_unit(m_seed, key, static_cast<std::uint64_t>(r) + 1);
    const double rho = m_cone.tan_theta * std::sqrt((r + jitter) / m_rays);
    const double phi = 2.0 * 3.14159265358979323846 * (rotation + 0.6180339887498949 * r);
    const glm::dvec3 dir = glm::normalize(axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2));
    const glm::dvec3 d_index = m_to_index * (m_step * dir); // one step, index space
    step[r] = glm::vec3(d_index);
    const double t_exit = exit_distance(u0, d_index, m_lo, m_hi);
    exit[r] = static_cast<float>(t_exit), trans[r] = 1.0f;
    longest = std::max(longest, t_exit);
    seg[r] = static_cast<float>(m_step);
    dx[r] = static_cast<float>(dir.x), dy[r] = static_cast<float>(dir.y), dz[r] = static_cast<float>(dir.z);
  }
  // the samples at 1, 2, … steps from the sample (its own slice does not shadow it)
  for (int n = 1; n <= static_cast<int>(longest) + 1; ++n) {
    bool any = false;
    for (int r = 0; r < m_rays; ++r) {
      const glm::vec3 u = glm::vec3(u0) + static_cast<float>(n) * step[r];
      px[r] = u.x, py[r] = u.y, pz[r] = u.z;
      const bool live = static_cast<float>(n) <= exit[r] && trans[r] > 1e-5f;
      stop[r] = live ? 0.0f : 1.0f;
      any = any || live;
    }
    if (!any) break;
    const SamplePoints points{{px, py, pz}, {dx, dy, dz}};
    const VisibleRange v = m_unlit(points, m_rays, seg, {stop, 1, 0.5f}, out);
    for (int r = v.lo; r < v.hi; ++r) trans[r] *= 1.0f - out[r].a;
  }
  float sum = 0.0f;
  for (int r = 0; r < m_rays; ++r) sum += trans[r];
  return sum / static_cast<float>(m_rays);
}

} // namespace focal::reference

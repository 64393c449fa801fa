#include <focal/backends/reference/lens_tracer.h>

#include <algorithm>
#include <cmath>

#include <focal/core/rng.h>
#include <focal/frame/circle_of_confusion.h>
#include <focal/frame/compositing.h>

namespace focal::reference {

namespace {

// Range of view depths over which the ray u(z) = a + z·b (index space) is inside the box [lo, hi].
bool clip_to_box(glm::dvec3 a, glm::dvec3 b, glm::dvec3 lo, glm::dvec3 hi, double& z0, double& z1) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(b[axis]) < 1e-15) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double t0 = (lo[axis] - a[axis]) / b[axis], t1 = (hi[axis] - a[axis]) / b[axis];
    if (t0 > t1) std::swap(t0, t1);
    z0 = std::max(z0, t0);
    z1 = std::min(z1, t1);
  }
  return z0 <= z1;
}

constexpr int k_padded = LensTracer::k_segment + SamplePoints::k_lanes_max;

} // namespace

// One lens sample of a segment's rays: positions and light vectors are affine in the depth,
// u(z) = base + (z − z_ref)·step, kept in float relative to the first depth marched.
struct LensTracer::Segment {
  float base[3][LensTracer::k_segment], step[3][LensTracer::k_segment];
  float wbase[3][LensTracer::k_segment], wstep[3][LensTracer::k_segment];
  float exit[LensTracer::k_segment]; ///< z − z_ref where the ray leaves the box
  alignas(64) float index[3][k_padded];
  alignas(64) float to_sample[3][k_padded];
  alignas(64) float front[3][k_padded]; ///< the ray on the previous slice (pre-integrated segments)
  alignas(64) float seg[k_padded];
  alignas(64) float stop[k_padded]; ///< ≥ k_early_termination_alpha: no more samples (opaque, or out of the box)
  glm::vec4 out[k_padded];
  glm::vec4 acc[LensTracer::k_segment];
  float near[LensTracer::k_segment], far[LensTracer::k_segment];
};

LensTracer::LensTracer(const FrameSetup& frame, const Volume& volume, const SampleShader& shader, LensSequence sequence,
                       int samples, const ConeOcclusion* occlusion)
    : m_frame(frame), m_occlusion(occlusion), m_view(frame.view), m_geometry(volume.geometry), m_span(shader),
      m_sequence(sequence), m_seed(frame.reference.seed), m_gaussian(frame.reference.aperture == Aperture::gaussian),
      m_span_preintegrated(shader.preint() != nullptr) {
  // thin lens: aperture radius a = R·z_f (paper eq. 8 gives the diameter); without DOF a pinhole
  m_aperture = frame.dof ? frame.lens.rate * frame.plan.focus_depth : 0.0;
  m_grid = LensGrid(m_aperture > 0.0 ? samples : 1);
  // rays are marched only through the box of occupied cells: outside it every sample is
  // transparent for certain (the kernel's own box test still uses the whole volume)
  const glm::dvec3 last(glm::max(m_geometry.dims - 1, glm::ivec3(0)));
  m_visible = shader.occupancy() == nullptr ? (m_lo = glm::dvec3(0.0), m_hi = last, true)
                                            : shader.occupancy()->occupied_box(last, m_lo, m_hi);
  // a channel frame's image is scaled about the optical centre: pixel p shows the ray of
  // the point centre + (p − centre)/scale (continuous coordinates, centres at +0.5)
  m_centre = m_view.optical_centre();
  m_inv_scale = 1.0 / frame.channel.lateral_scale;
}

double LensTracer::focus_depth(int x, int y) const {
  if (!m_frame.plane.tilted()) return m_frame.plan.focus_depth;
  return m_frame.plane.depth_along(m_view.pixel_dir(x, y));
}

double LensTracer::coc_pixels(int x, int y, double z) const {
  return focal::coc_pixels(z, focus_depth(x, y), m_frame.dof ? m_frame.lens.rate : 0.0, m_view.pixels_per_unit);
}

void LensTracer::trace(const std::uint32_t* index, int n, int s0, int s1, int half_at, PixelSamples* pixels) const {
  Segment seg{}; // zeroed: the kernel loads whole vectors, lanes past the rays included
  for (int s = s0; s < s1; ++s) {
    if (s == half_at)
      for (int i = 0; i < n; ++i) {
        PixelSamples& p = pixels[index[i]];
        p.half = p.sum, p.half_count = p.count;
      }
    trace_sample(index, n, s, seg, pixels);
  }
}

void LensTracer::trace_sample(const std::uint32_t* index, int n, int s, Segment& g, PixelSamples* pixels) const {
  const auto& depths = m_frame.plan.depths;
  double z_lo = INFINITY, z_hi = -INFINITY;
  int lo = n, hi = 0;
  glm::dvec3 ua[k_segment], ub[k_segment], wa[k_segment], wb[k_segment];
  double exit[k_segment];
  for (int i = 0; i < n; ++i) {
    g.stop[i] = 1.0f, g.acc[i] = glm::vec4(0.0f), g.near[i] = INFINITY, g.far[i] = 0.0f;
    const std::uint32_t pixel = index[i];
    const int x = static_cast<int>(pixel % static_cast<std::uint32_t>(m_view.width));
    const int y = static_cast<int>(pixel / static_cast<std::uint32_t>(m_view.width));
    ++pixels[pixel].count;
    const glm::dvec2 at = m_frame.channel.lateral_scale == 1.0
                              ? glm::dvec2(x, y)
                              : m_centre + (glm::dvec2(x + 0.5, y + 0.5) - m_centre) * m_inv_scale - 0.5;
    const glm::dvec3 dir = m_view.pixel_dir(at.x, at.y);
    // the pixel's point on the plane of focus (docs/design.md §4.6), view space
    const double zp = m_frame.plane.tilted() ? m_frame.plane.depth_along(dir) : m_frame.plan.focus_depth;
    const glm::dvec2 unit = m_sequence == LensSequence::fixed ? m_grid.sample(m_seed, pixel, s, m_gaussian)
                                                              : ProgressiveLens::sample(m_seed, pixel, s, m_gaussian);
    const LensRay ray(zp * dir, zp, unit * m_aperture);
    // in index space the ray is affine in the view depth z: u(z) = ua + z·ub; in world space
    // the vector from the eye (the light) likewise
    const glm::dvec3 w0 = m_view.to_world(ray.at(0.0)), w1 = m_view.to_world(ray.at(1.0));
    ua[i] = m_geometry.world_to_index(w0), ub[i] = m_geometry.world_to_index(w1) - ua[i];
    wa[i] = w0 - m_view.eye, wb[i] = w1 - w0;
    double z0 = 0.0, z1 = INFINITY;
    if (!m_visible || !clip_to_box(ua[i], ub[i], m_lo, m_hi, z0, z1)) continue;
    exit[i] = z1;
    g.seg[i] = static_cast<float>(m_frame.plan.delta * glm::length(ray.step));
    g.stop[i] = 0.0f;
    z_lo = std::min(z_lo, z0), z_hi = std::max(z_hi, z1);
    lo = std::min(lo, i), hi = i + 1;
  }
  if (lo >= hi) return;
  auto k = std::lower_bound(depths.begin(), depths.end(), z_lo - 1e-9);
  if (k == depths.end()) return;
  const double z_ref = *k;
  const double margin = 0.5 * m_frame.plan.delta;
  for (int i = lo; i < hi; ++i) {
    for (int c = 0; c < 3; ++c) {
      g.base[c][i] = static_cast<float>(ua[i][c] + z_ref * ub[i][c]), g.step[c][i] = static_cast<float>(ub[i][c]);
      g.wbase[c][i] = static_cast<float>(wa[i][c] + z_ref * wb[i][c]), g.wstep[c][i] = static_cast<float>(wb[i][c]);
    }
    // past its exit a ray's samples are transparent (the kernel's box test and the occupancy
    // say so too): the margin only keeps float rounding from costing a sample
    g.exit[i] = g.stop[i] < 1.0f ? static_cast<float>(exit[i] - z_ref + margin) : -1.0f;
  }
  const bool preint = m_span_preintegrated;
  const auto delta = static_cast<float>(m_frame.plan.delta);
  for (int step = 0; k != depths.end() && *k <= z_hi + 1e-9; ++k, ++step) {
    const double depth = *k;
    const auto dz = static_cast<float>(depth - z_ref);
    // plain loops over the arrays, which the compiler vectorises
    for (int i = lo; i < hi; ++i) g.stop[i] = dz > g.exit[i] ? 1.0f : g.stop[i];
    for (int c = 0; c < 3; ++c) {
      float* index = g.index[c];
      float* to_sample = g.to_sample[c];
      const float *base = g.base[c], *step_u = g.step[c], *wbase = g.wbase[c], *wstep = g.wstep[c];
      for (int i = lo; i < hi; ++i) index[i] = base[i] + dz * step_u[i], to_sample[i] = wbase[i] + dz * wstep[i];
      if (preint) {
        float* front = g.front[c];
        for (int i = lo; i < hi; ++i) front[i] = base[i] + (dz - delta) * step_u[i];
      }
    }
    SamplePoints points{{g.index[0] + lo, g.index[1] + lo, g.index[2] + lo},
                        {g.to_sample[0] + lo, g.to_sample[1] + lo, g.to_sample[2] + lo}};
    if (preint) points.front[0] = g.front[0] + lo, points.front[1] = g.front[1] + lo, points.front[2] = g.front[2] + lo;
    const VisibleRange visible =
        m_span(points, hi - lo, g.seg + lo, {g.stop + lo, 1, k_early_termination_alpha}, g.out);
    for (int j = visible.lo; j < visible.hi; ++j) {
      const int i = lo + j;
      if (g.out[j].a <= 0.0f) continue;
      if (m_occlusion != nullptr) {
        const std::uint64_t key = mix64(index[i]) ^ mix64((static_cast<std::uint64_t>(s) << 20) + step);
        const float o = (*m_occlusion)(glm::vec3(g.index[0][i], g.index[1][i], g.index[2][i]),
                                       glm::vec3(g.to_sample[0][i], g.to_sample[1][i], g.to_sample[2][i]), key);
        const float factor = occlusion_factor(o, m_occlusion->cone().strength);
        g.out[j].r *= factor, g.out[j].g *= factor, g.out[j].b *= factor;
      }
      g.acc[i] += (1.0f - g.acc[i].a) * g.out[j];
      g.stop[i] = std::max(g.stop[i], g.acc[i].a);
      g.near[i] = std::min(g.near[i], static_cast<float>(depth)), g.far[i] = static_cast<float>(depth);
    }
    if ((step & 7) == 7) { // drop finished rays at the ends of the range
      while (lo < hi && g.stop[lo] >= k_early_termination_alpha) ++lo;
      while (hi > lo && g.stop[hi - 1] >= k_early_termination_alpha) --hi;
      if (lo >= hi) break;
    }
  }
  for (int i = 0; i < n; ++i) {
    PixelSamples& p = pixels[index[i]];
    p.sum += g.acc[i];
    p.near = std::min(p.near, g.near[i]), p.far = std::max(p.far, g.far[i]);
  }
}

} // namespace focal::reference

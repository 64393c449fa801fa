#include <focal/backends/cpu/occlusion_field.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include <focal/core/parallel.h>
#include <focal/frame/slice_walk.h>
#include <focal/frame/slicing.h>
#include <focal/kernels/occlusion_attenuate.h>
#include <focal/kernels/occlusion_gather.h>
#include <focal/kernels/shade_span.h>

namespace focal::cpu {

namespace {

constexpr int k_row_grain = 4;
constexpr float k_dark = 1.0f / 1024.0f; // O below this: the sweep takes no more samples there

// O to 8 bits (255 = 1), rounded; clamped as an integer, which vectorises (a float clamp's
// compares do not)
void store_u8(const float* __restrict o, std::uint8_t* __restrict out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    out[i] = static_cast<std::uint8_t>(std::clamp(static_cast<int>(o[i] * 255.0f + 0.5f), 0, 255));
}

} // namespace

void OcclusionField::compute(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry) {
  const View& view = frame.view;
  const int count = frame.plan.slice_count();
  m_cone = occlusion_cone(frame.shading.settings);
  // the finest resolution the budget allows: count planes of ⌈W/f⌉·⌈H/f⌉ 8-bit texels, and
  // under the rays gather two float buffers per tap
  const std::size_t ray_count = m_cone.rays ? m_cone.taps.size() : 0;
  const OcclusionPlanes planes =
      occlusion_planes(view.width, view.height, count, k_min_factor, 2 * ray_count * sizeof(float));
  const int f = m_factor = planes.factor;
  m_width = planes.width, m_height = planes.height;
  m_texels = planes.texels;
  m_origin = planes.origin;
  m_first = count, m_stored = 0;
  // each texel's segment length ℓ_p along its eye ray, times the cone's mean path c̄: the
  // opacity correction then gives the sample's transmittance along the cone's rays,
  // 1 − α' = (1 − α)^c̄, where α is the sample's own over ℓ_p
  std::vector<float> seg(m_texels + SamplePoints::k_lanes_max, 0.0f);
  for (int j = 0; j < m_height; ++j)
    for (int i = 0; i < m_width; ++i)
      seg[static_cast<std::size_t>(j) * m_width + i] =
          static_cast<float>(frame.plan.delta * m_cone.path_factor *
                             pixel_dir_length(view, f * i + m_origin, f * j + static_cast<double>(m_origin)));
  std::vector<float> cur(m_texels, 1.0f), trans(m_texels, 1.0f);
  const SpanShader unlit = SpanShader(shader).opacity_only();
  const double x0 = m_origin;
  for (int k = 0; k < count; ++k) {
    const double depth = frame.plan.depths[k];
    const SliceFootprint fp = slice_footprint(view, geometry, depth);
    std::atomic<bool> any{false};
    if (!fp.empty()) {
      const SliceWalk walk(view, geometry, depth);
      parallel_for(m_height, k_row_grain, [&](std::int64_t a, std::int64_t b) {
        thread_local std::vector<glm::vec4> span;
        span.resize(static_cast<std::size_t>(m_width));
        for (int j = static_cast<int>(a); j < b; ++j) {
          float* t_row = &trans[static_cast<std::size_t>(j) * m_width];
          const float* o_row = &cur[static_cast<std::size_t>(j) * m_width];
          // disk: T = O·(1 − α)^c̄; rays: the factor alone, each ray's buffer takes it
          if (ray_count == 0)
            std::copy_n(o_row, m_width, t_row);
          else
            std::fill_n(t_row, m_width, 1.0f);
          const double yy = f * j + x0;
          int p0 = 0, p1 = 0;
          if (!fp.row_span(yy + 0.5, f, m_width * f, p0, p1)) continue;
          const int i0 = std::max(0, static_cast<int>(std::floor((p0 - 1 - x0) / f)));
          const int i1 = std::min(m_width, static_cast<int>(std::floor((p1 - x0) / f)) + 1);
          if (i0 >= i1) continue;
          const RowWalk rw{glm::vec3(walk.u00 + yy * walk.dv + x0 * walk.du),
                           glm::vec3(static_cast<double>(f) * walk.du),
                           glm::vec3(walk.dir00 + yy * walk.ddir_y + x0 * walk.ddir_x),
                           glm::vec3(static_cast<double>(f) * walk.ddir_x)};
          // texels the light no longer reaches (O < 1/1024, under the planes' 8-bit step) need
          // no sample: whatever lies there, O behind them stays as dark
          thread_local std::vector<float> dark;
          dark.resize(static_cast<std::size_t>(m_width));
          for (int i = i0; i < i1; ++i) dark[static_cast<std::size_t>(i)] = 1.0f - o_row[i];
          const SkipTest skip{&dark[static_cast<std::size_t>(i0)], 1, 1.0f - k_dark};
          const VisibleRange v = unlit(rw, i0, i1, &seg[static_cast<std::size_t>(j) * m_width + i0], skip, span.data());
          if (v.empty()) continue;
          any.store(true, std::memory_order_relaxed);
          for (int i = v.lo; i < v.hi; ++i) t_row[i] *= 1.0f - span[static_cast<std::size_t>(i - i0)].a;
        }
      });
    }
    if (m_first == count) {
      if (!any.load()) continue; // nothing visible yet: O stays 1
      m_first = k;
      m_rays.assign(2 * ray_count * m_texels, 1.0f), m_ray_half = 0;
    }
    if (fp.empty()) { // nothing to attenuate: T is O (disk) or the factor 1 (rays)
      if (ray_count == 0)
        trans = cur;
      else
        std::fill(trans.begin(), trans.end(), 1.0f);
    }
    // O_{k+1}(p): the mean of (1 − α_k)·O_k over the disk of radius Δ·tan θ around p in slice k,
    // stored as the plane of slice k + 1 row by row as it is gathered (the last slice's is not
    // needed: no slice lies behind it)
    std::uint8_t* next = nullptr;
    if (k + 1 < count) {
      m_stored = k + 1 - m_first;
      if (m_planes.size() < static_cast<std::size_t>(m_stored) * m_texels)
        m_planes.resize(static_cast<std::size_t>(m_stored) * m_texels);
      next = m_planes.data() + static_cast<std::size_t>(m_stored - 1) * m_texels;
    }
    const auto store = [&](std::int64_t a, std::int64_t b) {
      if (next == nullptr) return;
      const auto t0 = static_cast<std::size_t>(a) * m_width, t1 = static_cast<std::size_t>(b) * m_width;
      store_u8(cur.data() + t0, next + t0, t1 - t0);
    };
    const double radius = frame.plan.delta * m_cone.tan_theta * view.pixels_per_unit / depth / f;
    if (ray_count > 0) {
      advance_rays(static_cast<float>(radius), trans, cur, store);
      continue;
    }
    const GatherStencil stencil = gather_stencil(static_cast<float>(radius), m_cone.taps);
    parallel_for(m_height, k_row_grain, [&](std::int64_t a, std::int64_t b) {
      gather_rows(stencil, trans.data(), cur.data(), m_width, m_height, static_cast<int>(a), static_cast<int>(b));
      store(a, b);
    });
  }
}

void OcclusionField::advance_rays(float radius, const std::vector<float>& factor, std::vector<float>& o,
                                  const std::function<void(std::int64_t, std::int64_t)>& store) {
  // ray i's buffer B_i: B_i ← B_i·(1 − α)^c̄ read where ray i crosses this slice (a bilinear
  // shift by its tap), into the other half of the pool; O of the next slice is their mean
  const std::size_t count = m_cone.taps.size();
  std::vector<RayShift> shifts;
  std::vector<const float*> src(count);
  std::vector<float*> dst(count);
  for (std::size_t i = 0; i < count; ++i) {
    shifts.push_back(ray_shift(radius * m_cone.taps[i].x, radius * m_cone.taps[i].y));
    src[i] = m_rays.data() + (m_ray_half * count + i) * m_texels;
    dst[i] = m_rays.data() + ((1 - m_ray_half) * count + i) * m_texels;
  }
  parallel_for(m_height, k_row_grain, [&](std::int64_t y0, std::int64_t y1) {
    advance_ray_rows(shifts, src.data(), dst.data(), factor.data(), o.data(), m_width, m_height, static_cast<int>(y0),
                     static_cast<int>(y1));
    store(y0, y1);
  });
  m_ray_half = 1 - m_ray_half;
}

float OcclusionField::at(int k, double x, double y) const {
  if (k <= m_first || k > m_first + m_stored) return 1.0f;
  const auto inv = 1.0f / static_cast<float>(m_factor);
  return bilinear_u8(plane(k), m_width, m_height, (static_cast<float>(x) - m_origin) * inv,
                     (static_cast<float>(y) - m_origin) * inv);
}

void OcclusionField::attenuate(int k, int y, int x0, int x1, glm::vec4* out) const {
  if (k <= m_first || k > m_first + m_stored) return; // O = 1
  const OcclusionPlane p{plane(k), m_width, m_height, m_origin, 1.0f / static_cast<float>(m_factor)};
  attenuate_row(p, y, x0, x1 - x0, m_cone.strength, out);
}

} // namespace focal::cpu

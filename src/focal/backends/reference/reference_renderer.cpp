#include <focal/backends/reference/reference_renderer.h>

#include <algorithm>
#include <cmath>

#include <focal/backends/reference/lens_sampling.h>
#include <focal/core/error.h>
#include <focal/core/parallel.h>
#include <focal/core/progress.h>
#include <focal/render/compositing.h>
#include <focal/render/sample_shader.h>
#include <focal/volume/occupancy_grid.h>

namespace focal::reference {

namespace {

// Range of view depths over which the ray u(z) = a + z·b (index space) is inside the box.
bool clip_to_box(glm::dvec3 a, glm::dvec3 b, glm::dvec3 hi, double& z0, double& z1) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(b[axis]) < 1e-15) {
      if (a[axis] < 0.0 || a[axis] > hi[axis]) return false;
      continue;
    }
    double t0 = (0.0 - a[axis]) / b[axis], t1 = (hi[axis] - a[axis]) / b[axis];
    if (t0 > t1) std::swap(t0, t1);
    z0 = std::max(z0, t0);
    z1 = std::min(z1, t1);
  }
  return z0 <= z1;
}

class ReferenceRenderer final : public Renderer {
public:
  std::string_view name() const override { return "reference"; }

protected:
  bool traces_lateral_ca() const override { return true; }

  Image draw(const FrameSetup& frame, const Scene& scene, const Volume& volume,
             const ProgressCallback& progress_callback) override {
    if (scene.render.lens_samples < 1) throw InputError("render", "render.lens_samples", "must be >= 1");
    // empty-space skipping: a sample in a cell the TF makes invisible is transparent for
    // certain, so the occupancy test changes no pixel
    if (!m_minmax.computed_from(volume)) m_minmax = MinMaxGrid(volume);
    const OccupancyGrid occupancy(m_minmax, frame.lut);
    const SampleShader shader(frame, volume, nullptr, &occupancy);
    const View& view = frame.view;
    const VolumeGeometry& geometry = volume.geometry;
    const double zf = frame.plan.focus_depth;
    // thin lens: aperture radius a = R·z_f (paper eq. 8 gives the diameter); without DOF a pinhole
    const double aperture = frame.dof ? frame.lens.rate * zf : 0.0;
    const LensGrid grid(aperture > 0.0 ? scene.render.lens_samples : 1);
    const bool gaussian = scene.dof.aperture == Aperture::gaussian;
    const glm::dvec3 hi = glm::dvec3(glm::max(geometry.dims - 1, glm::ivec3(0)));
    // a channel frame's image is scaled about the optical centre: pixel p shows the ray of
    // the point centre + (p − centre)/scale (continuous coordinates, centres at +0.5)
    const glm::dvec2 centre = view.optical_centre();
    const double inv_scale = 1.0 / frame.lateral_scale;
    const auto& depths = frame.plan.depths;
    Image out(view.width, view.height);
    ProgressCounter progress(progress_callback, view.height);
    parallel_for(view.height, 1, [&](std::int64_t a, std::int64_t b) {
      for (std::int64_t yy = a; yy < b; ++yy) {
        const int y = static_cast<int>(yy);
        for (int x = 0; x < view.width; ++x) {
          const glm::dvec2 at = frame.lateral_scale == 1.0
                                    ? glm::dvec2(x, y)
                                    : centre + (glm::dvec2(x + 0.5, y + 0.5) - centre) * inv_scale - 0.5;
          const glm::dvec3 dir = view.pixel_dir(at.x, at.y);
          // the pixel's point on the plane of focus (docs/design.md §4.6), view space
          const double zp = frame.plane.tilted() ? frame.plane.depth_along(dir) : zf;
          const glm::dvec3 q = zp * dir;
          const std::uint64_t pixel = static_cast<std::uint64_t>(y) * view.width + x;
          glm::vec4 sum(0.0f);
          for (int s = 0; s < grid.count(); ++s) {
            const glm::dvec2 d = grid.sample(scene.render.seed, pixel, s, gaussian) * aperture;
            const LensRay ray(q, zp, d);
            // in index space the ray is affine in the view depth z: u(z) = ua + z·ub
            const glm::dvec3 ua = geometry.world_to_index(view.to_world(ray.at(0.0)));
            const glm::dvec3 ub = geometry.world_to_index(view.to_world(ray.at(1.0))) - ua;
            double z0 = 0.0, z1 = INFINITY;
            if (!clip_to_box(ua, ub, hi, z0, z1)) continue;
            const float segment = static_cast<float>(frame.plan.delta * glm::length(ray.step));
            auto k = std::lower_bound(depths.begin(), depths.end(), z0 - 1e-9);
            glm::vec4 acc(0.0f);
            for (; k != depths.end() && *k <= z1 + 1e-9; ++k) {
              const double depth = *k;
              const auto to_light = [&] { return glm::vec3(-glm::normalize(view.to_world(ray.at(depth)) - view.eye)); };
              const glm::vec4 smp = shader.shade_lazy(glm::vec3(ua + depth * ub), to_light, segment);
              acc += (1.0f - acc.a) * smp;
              if (acc.a >= k_early_termination_alpha) break;
            }
            sum += acc;
          }
          out.at(x, y) = sum / static_cast<float>(grid.count());
        }
        progress.advance();
      }
    });
    return out;
  }

private:
  MinMaxGrid m_minmax; // per volume; the occupancy derived from it follows the TF
};

} // namespace

std::unique_ptr<Renderer> make_reference_renderer() { return std::make_unique<ReferenceRenderer>(); }

} // namespace focal::reference

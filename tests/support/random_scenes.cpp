#include "support/random_scenes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>
#include <glm/vector_relational.hpp>

namespace focal::test {

namespace {

struct Draw {
  std::mt19937_64& rng;
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  glm::dvec3 unit() {
    for (;;) {
      const glm::dvec3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
      const double l = glm::length(v);
      if (l > 0.1 && l <= 1.0) return v / l;
    }
  }
  glm::vec3 colour() { return {float(uniform(0, 1)), float(uniform(0, 1)), float(uniform(0, 1))}; }
};

Volume random_volume(Draw& d, std::string& text) {
  Volume v;
  VolumeGeometry& g = v.geometry;
  g.dims = {d.integer(4, 12), d.integer(4, 12), d.integer(4, 12)};
  g.spacing = {d.uniform(0.3, 2.0), d.uniform(0.3, 2.0), d.uniform(0.3, 2.0)};
  g.origin = {d.uniform(-5, 5), d.uniform(-5, 5), d.uniform(-5, 5)};
  // A random rotation, sometimes mirrored (direction columns unit, determinant ±1).
  const glm::dquat q =
      glm::normalize(glm::dquat(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1)));
  g.direction = glm::mat3_cast(q);
  if (d.chance(0.2)) g.direction[0] = -g.direction[0];
  const int kind = d.integer(0, 3);
  const double scale = std::pow(10.0, d.integer(-3, 3)), offset = d.uniform(-1, 1) * scale;
  const glm::dvec3 c = glm::dvec3(g.dims) * 0.5;
  const bool holes = d.chance(0.2);
  v.voxels = VoxelBuffer(VoxelType::float32, g.voxel_count());
  float* out = v.voxels.data<float>();
  std::size_t n = 0;
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        const glm::dvec3 p(i, j, k);
        double value = kind == 0   ? glm::length(c) - glm::length(p - c) // sphere
                       : kind == 1 ? p.x + 2 * p.y - p.z                 // ramp
                       : kind == 2 ? d.uniform(0, 1)                     // noise
                                   : 1.0;                                // constant
        value = value * scale + offset;
        if (holes && d.chance(0.05))
          value = d.chance(0.5) ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
        out[n++] = static_cast<float>(value);
      }
  v.format = "procedural";
  v.update_range();
  text += fmt::format("volume: dims {}x{}x{} spacing ({:.3g},{:.3g},{:.3g}) kind {} scale {:g} holes {}\n", g.dims.x,
                      g.dims.y, g.dims.z, g.spacing.x, g.spacing.y, g.spacing.z, kind, scale, holes);
  return v;
}

TransferFunction random_tf(Draw& d, const Volume& v, std::string& text) {
  TransferFunction tf;
  const double lo = v.range.min, span = std::max(v.range.max - v.range.min, 1e-3);
  if (d.chance(0.8)) {
    const int count = d.integer(1, 5);
    for (int i = 0; i < count; ++i)
      tf.tf1d.points.push_back({lo + d.uniform(-0.2, 1.2) * span, glm::vec4(d.colour(), float(d.uniform(0, 1)))});
    std::sort(tf.tf1d.points.begin(), tf.tf1d.points.end(),
              [](const TfPoint& a, const TfPoint& b) { return a.value < b.value; });
    text += fmt::format("tf: 1d, {} points\n", count);
  } else {
    tf.kind = TfKind::two_d;
    const int count = d.integer(1, 3);
    for (int i = 0; i < count; ++i) {
      Tf2DPrimitive p;
      p.shape = static_cast<Tf2DShape>(d.integer(0, 2));
      p.center = {lo + d.uniform(0, 1) * span, d.uniform(0, 1) * span};
      p.half_size = {d.uniform(0.05, 1) * span, d.uniform(0.05, 1) * span};
      p.rgba = glm::vec4(d.colour(), float(d.uniform(0, 1)));
      tf.tf2d.primitives.push_back(p);
    }
    text += fmt::format("tf: 2d, {} primitives\n", count);
  }
  if (d.chance(0.3)) tf.reference_length = d.uniform(0.1, 3.0);
  return tf;
}

} // namespace

RandomCase random_case(std::mt19937_64& rng) {
  Draw d{rng};
  RandomCase c;
  c.volume = random_volume(d, c.description);
  Scene& s = c.scene;
  s.transfer_function = random_tf(d, c.volume, c.description);
  // Shading with k_a + k_d + k_s ≤ 1 (see the property test's header comment).
  s.shading.model = d.chance(0.5) ? ShadingModel::phong : ShadingModel::emission_absorption;
  const double ka = d.uniform(0, 1), kd = d.uniform(0, 1 - ka), ks = d.uniform(0, 1 - ka - kd);
  s.shading.ambient = float(ka), s.shading.diffuse = float(kd), s.shading.specular = float(ks);
  // whole exponents half the time: the SIMD kernel raises those by repeated squaring
  s.shading.shininess = float(d.uniform(1, 64));
  if (d.chance(0.5)) s.shading.shininess = std::round(s.shading.shininess);
  s.shading.gradients = d.chance(0.5) ? GradientMode::precomputed : GradientMode::on_the_fly;

  const VolumeGeometry& g = c.volume.geometry;
  const glm::dvec3 centre = g.world_center();
  const double radius = 0.5 * glm::length(glm::dvec3(g.dims - 1) * g.spacing);
  c.camera_inside = d.chance(0.1);
  const double distance = c.camera_inside ? d.uniform(0.0, 0.3) * radius : d.uniform(1.2, 5.0) * radius;
  s.camera.eye = centre + d.unit() * distance;
  s.camera.target = centre + d.unit() * d.uniform(0, 0.5) * radius;
  if (glm::length(s.camera.target - s.camera.eye) < 1e-3 * radius) s.camera.target = s.camera.eye + d.unit() * radius;
  const glm::dvec3 forward = glm::normalize(s.camera.target - s.camera.eye);
  do s.camera.up = d.unit();
  while (glm::length(glm::cross(s.camera.up, forward)) < 0.1);
  s.camera.fov_y = d.uniform(10, 120);

  s.dof.enabled = d.chance(0.7);
  s.dof.mode = d.chance(0.5) ? DofMode::paper : DofMode::calibrated;
  s.dof.rate = d.chance(0.1) ? d.uniform(1, 20) : d.uniform(0, 0.3);
  s.dof.grid = d.integer(1, 4);
  if (d.chance(0.7)) // a focus point in front of the camera, inside the box or not
    s.dof.focus = s.camera.eye + forward * d.uniform(0.05, 2.5) * (distance + radius) + d.unit() * d.uniform(0, radius);
  // The focus (or the default, the volume's centre) must be in front of the camera.
  if (glm::dot(s.dof.focus.value_or(centre) - s.camera.eye, forward) <= 1e-2 * radius)
    s.dof.focus = s.camera.eye + forward * (0.5 * radius);

  s.render.width = d.chance(0.8) ? 8 : d.integer(5, 9);
  s.render.height = d.chance(0.8) ? 8 : d.integer(5, 9);
  s.render.slice_distance = d.chance(0.5) ? 0.0 : d.uniform(0.25, 1.0) * g.min_spacing();
  s.render.background = {0, 0, 0, 0};
  // Whether the eye really is inside the box (index coordinates within [0, dims − 1]).
  const glm::dvec3 index =
      glm::inverse(g.direction * glm::dmat3(glm::dvec3(g.spacing.x, 0, 0), glm::dvec3(0, g.spacing.y, 0),
                                            glm::dvec3(0, 0, g.spacing.z))) *
      (s.camera.eye - g.origin);
  c.camera_inside = glm::all(glm::greaterThanEqual(index, glm::dvec3(0.0))) &&
                    glm::all(glm::lessThanEqual(index, glm::dvec3(g.dims - 1)));
  c.description += fmt::format(
      "shading {} ka {:.2f} kd {:.2f} ks {:.2f}; eye ({:.3g},{:.3g},{:.3g}) target ({:.3g},{:.3g},{:.3g}) fov {:.1f}; "
      "dof {} {} R {:.3g} grid {}; {}x{} delta {:.3g}",
      s.shading.model == ShadingModel::phong ? "phong" : "ea", ka, kd, ks, s.camera.eye.x, s.camera.eye.y,
      s.camera.eye.z, s.camera.target.x, s.camera.target.y, s.camera.target.z, s.camera.fov_y, s.dof.enabled,
      s.dof.mode == DofMode::paper ? "paper" : "calibrated", s.dof.rate, s.dof.grid, s.render.width, s.render.height,
      s.render.slice_distance);
  return c;
}

std::string check_pixels(const Image& image) {
  constexpr float eps = 1e-4f;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec4 p = image.pixels[static_cast<std::size_t>(y) * image.width + x];
      bool ok = std::isfinite(p.a) && p.a >= 0.0f && p.a <= 1.0f + eps;
      for (int ch = 0; ch < 3; ++ch) ok = ok && std::isfinite(p[ch]) && p[ch] >= -eps && p[ch] <= p.a + eps;
      if (!ok) return fmt::format("pixel ({}, {}) = ({}, {}, {}, {})", x, y, p.r, p.g, p.b, p.a);
    }
  return {};
}

} // namespace focal::test

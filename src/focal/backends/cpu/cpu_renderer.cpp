#include <focal/backends/cpu/cpu_renderer.h>

#include <focal/backends/cpu/sample_shader.h>
#include <focal/backends/cpu/slice_compositor.h>
#include <focal/render/frame_setup.h>

namespace focal::cpu {

namespace {

class CpuRenderer final : public Renderer {
public:
  Image render(const Scene& scene, const Volume& volume) override {
    const FrameSetup frame = prepare_frame(scene, volume);
    const GradientField* gradients = nullptr;
    if (frame.needs_gradient && scene.shading.gradients == GradientMode::precomputed) {
      if (!m_gradients.computed_from(volume)) m_gradients = GradientField(volume);
      gradients = &m_gradients;
    }
    if (!m_minmax.computed_from(volume)) m_minmax = MinMaxGrid(volume);
    const OccupancyGrid occupancy(m_minmax, frame.lut);
    const SampleShader shader(frame, scene.shading, volume, gradients, &occupancy);
    return frame.dof ? composite_dof(frame, scene.dof.grid, shader, volume.geometry)
                     : composite_no_dof(frame, shader, volume.geometry);
  }
  std::string_view name() const override { return "cpu"; }

private:
  GradientField m_gradients; // cached across frames for the same volume
  MinMaxGrid m_minmax;       // likewise; the occupancy derived from it follows the TF
};

} // namespace

std::unique_ptr<Renderer> make_cpu_renderer() { return std::make_unique<CpuRenderer>(); }

std::optional<glm::dvec3> pick_focus(const Scene& scene, const Volume& volume, double x, double y) {
  Scene probe = scene;
  probe.dof.enabled = false;
  probe.dof.focus.reset(); // slices anchored on the volume centre; the rule does not depend on it
  const FrameSetup frame = prepare_frame(probe, volume);
  const SampleShader shader(frame, scene.shading, volume, nullptr);
  const View& view = frame.view;
  const glm::dvec3 dir = view.pixel_dir(x, y);
  const float len = static_cast<float>(frame.plan.delta * glm::length(dir));
  const glm::vec3 to_eye = glm::vec3(-glm::normalize(view.to_world(dir) - view.eye));
  float alpha = 0.0f;
  for (double depth : frame.plan.depths) {
    const glm::dvec3 world = view.to_world(depth * dir);
    const glm::vec4 s = shader.shade(glm::vec3(volume.geometry.world_to_index(world)), to_eye, len);
    alpha += (1.0f - alpha) * s.a;
    if (alpha >= 0.5f) return world;
  }
  return std::nullopt;
}

} // namespace focal::cpu

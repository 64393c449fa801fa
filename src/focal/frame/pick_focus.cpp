#include <focal/frame/pick_focus.h>

#include <glm/geometric.hpp>

#include <focal/frame/frame_setup.h>
#include <focal/frame/sample_shader.h>

namespace focal {

std::optional<glm::dvec3> pick_focus(const Scene& scene, const Volume& volume, double x, double y) {
  Scene probe = scene;
  probe.dof.enabled = false;
  probe.dof.focus.reset(); // slices anchored on the volume centre; the rule does not depend on it
  const FrameSetup frame = prepare_frame(probe, volume);
  const SampleShader shader(frame, volume, nullptr);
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

} // namespace focal

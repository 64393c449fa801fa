#include <focal/backends/cpu/cpu_renderer.h>

#include <focal/core/error.h>

namespace focal::cpu {

std::unique_ptr<Renderer> make_cpu_renderer() { throw InputError("render", "backend", "not implemented yet"); }

std::optional<glm::dvec3> pick_focus(const Scene&, const Volume&, double, double) { return std::nullopt; }

} // namespace focal::cpu

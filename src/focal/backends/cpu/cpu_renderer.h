#pragma once
// The CPU slice renderer (DESIGN §2–5): multithreaded, the reference implementation of
// the paper's method and of the calibrated mode.
#include <memory>
#include <optional>

#include <glm/vec3.hpp>

#include <focal/render/renderer.h>

namespace focal::cpu {

std::unique_ptr<Renderer> make_cpu_renderer();

/// The focus rule shared by `--focus-pixel` and the viewer's click-to-focus: the first
/// point along pixel (x,y)'s ray (slices of the scene, no DOF) where accumulated opacity
/// reaches 0.5; nullopt when it never does.
std::optional<glm::dvec3> pick_focus(const Scene& scene, const Volume& volume, double x, double y);

} // namespace focal::cpu

#pragma once
// The focus rule shared by `--focus-pixel` and the viewer's click-to-focus.
#include <optional>

#include <glm/vec3.hpp>

#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal {

/// The first point along pixel (x,y)'s ray (slices of the scene, no DOF) where accumulated
/// opacity reaches 0.5; nullopt when it never does.
std::optional<glm::dvec3> pick_focus(const Scene& scene, const Volume& volume, double x, double y);

} // namespace focal

#pragma once
// The scene of the built-in demo volume (volume/procedural.h).
#include <focal/scene/scene.h>
#include <focal/volume/procedural.h>

namespace focal {

/// The demo's scene: its TF (cloud semi-transparent blue, solids opaque), Phong shading,
/// anterior view, DOF on (calibrated) focused on the torus.
Scene make_demo_scene();

} // namespace focal

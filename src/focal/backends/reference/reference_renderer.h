#pragma once
// Thin-lens Monte Carlo reference (docs/design.md §6): ground truth for both DOF modes.
#include <memory>

#include <focal/frame/renderer.h>

namespace focal::reference {

std::unique_ptr<Renderer> make_reference_renderer();

} // namespace focal::reference

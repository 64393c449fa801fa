#pragma once
// The CPU slice renderer (docs/design.md §2–5): multithreaded, the reference implementation
// of the paper's method and of the calibrated mode.
#include <memory>

#include <focal/frame/renderer.h>

namespace focal::cpu {

std::unique_ptr<Renderer> make_cpu_renderer();

} // namespace focal::cpu

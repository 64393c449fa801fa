#include <focal/backends/reference/reference_renderer.h>

#include <focal/core/error.h>

namespace focal::reference {

std::unique_ptr<Renderer> make_reference_renderer() { throw InputError("render", "renderer", "not implemented yet"); }

} // namespace focal::reference

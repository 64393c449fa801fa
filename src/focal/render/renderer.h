#pragma once
// The one backend interface (CONVENTIONS "Layout"): CPU, GL and the reference sit behind it.
#include <memory>
#include <string_view>

#include <focal/core/image.h>
#include <focal/render/scene.h>
#include <focal/volume/volume.h>

namespace focal {

class Renderer {
public:
  virtual ~Renderer() = default;
  /// Renders `scene` with `volume`: linear premultiplied RGBA, before the background and
  /// tone mapping (see finish_image). Throws InputError for parameters it cannot honour.
  virtual Image render(const Scene& scene, const Volume& volume) = 0;
  /// "cpu", "gl", "reference".
  virtual std::string_view name() const = 0;
};

/// The explicit factory over the backends. Throws InputError when the backend is not
/// available (e.g. no GL context can be made), saying why and what to use instead.
std::unique_ptr<Renderer> make_renderer(Backend backend, RendererKind kind = RendererKind::slice);

} // namespace focal

#pragma once
// The body of every frame loop: `focal animate` (each MPI rank), Python's focal.animate and
// the viewer's export (which runs `focal animate`) render their frames through one
// FrameRenderer. It keeps the frame's volume while frames in a row share its source
// (volume.path, volume.frame or the demo; one volume in memory) and the renderer of
// render.renderer, made again only when the name changes; it renders, finishes the image
// (background, tone map) and names the frame in errors.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <focal/core/image.h>
#include <focal/frame/renderer.h>
#include <focal/io/volume_reader.h>
#include <focal/scene/scene.h>

namespace focal {

struct RenderedFrame {
  RenderResult result; ///< as Renderer::render returns it
  Image finished;      ///< finish_image(result.image, scene.render): what a frame file holds
};

class FrameRenderer {
public:
  /// Draws a frame with a caller's renderer (Python's focal.Renderer, which keeps its own lock).
  using RenderCall = std::function<RenderResult(const Scene&, const Volume&, const ProgressCallback&)>;

  explicit FrameRenderer(ReadOptions read = {}) : m_read(std::move(read)) {}

  /// Renders every frame with `volume` instead of its scene's.
  void fix_volume(std::shared_ptr<Volume> volume) { m_fixed_volume = std::move(volume); }
  /// Renders every frame with `render` instead of a renderer of render.renderer.
  void fix_renderer(RenderCall render) { m_fixed_renderer = std::move(render); }

  /// The volume of `scene`: the fixed one, or the scene's, loaded when its source differs
  /// from the last frame's (the previous one is let go first).
  std::shared_ptr<Volume> volume(const Scene& scene);
  /// Renders frame `frame` (for its errors: "… (animation frame N)").
  RenderedFrame render(const Scene& scene, int frame, const ProgressCallback& progress = {});

  int loads() const { return m_loads; }
  double load_seconds() const { return m_load_seconds; } ///< all loads together

private:
  ReadOptions m_read;
  std::shared_ptr<Volume> m_fixed_volume;
  RenderCall m_fixed_renderer;
  std::optional<VolumeSource> m_source;
  std::shared_ptr<Volume> m_volume;
  std::unique_ptr<Renderer> m_renderer;
  int m_loads = 0;
  double m_load_seconds = 0.0;
};

} // namespace focal

#pragma once
// The one renderer interface (docs/conventions.md "Layout"): CPU, GL and the reference sit behind
// it, each made by name through make_renderer.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <focal/core/image.h>
#include <focal/core/progress.h>
#include <focal/frame/frame_setup.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal {

/// What a frame did, besides its image.
struct FrameStats {
  std::string renderer;              ///< the renderer's name
  int slices = 0;                    ///< view-aligned slices of the frame's plan
  std::vector<std::string> warnings; ///< parameters clamped rather than rejected, for the caller to show
  LensDescription lens;              ///< the aperture as R and as focal length and f-number
  double lens_samples = 0.0;         ///< a lens tracer's mean lens samples per pixel (0: not one)
  double setup_ms = 0.0;             ///< validating the scene and preparing the frame
  double draw_ms = 0.0;              ///< drawing it, up to the image in memory
  double total_ms() const { return setup_ms + draw_ms; }
};

struct RenderResult {
  /// Linear premultiplied RGBA, row 0 at the top, before the background and tone mapping
  /// (finish_image).
  Image image;
  FrameStats stats;
};

class Renderer {
public:
  virtual ~Renderer() = default;
  /// Renders `scene` with `volume`. Throws InputError for parameters it cannot honour
  /// (before any drawing) and ResourceLimitError for limits. `progress`, when given, hears
  /// how much of the frame is drawn (core/progress.h); quick renderers report only the end.
  RenderResult render(const Scene& scene, const Volume& volume, const ProgressCallback& progress = {});
  /// The name make_renderer knows it by.
  virtual std::string_view name() const = 0;

protected:
  /// Does draw() trace a channel frame's lateral scale itself (FrameSetup::channel)?
  /// Otherwise render() scales the drawn channel (chromatic.h).
  virtual bool traces_lateral_ca() const { return false; }
  /// Does draw() composite `frame`'s DOF sets at the coarser levels of SliceFilters::level?
  /// Otherwise render() hands it the frame's filters without levels (without_blur_levels).
  virtual bool draws_blur_levels(const FrameSetup& /*frame*/) const { return false; }
  /// Draws the frame prepare_frame built from (scene, volume), or one channel frame of it:
  /// everything a backend reads of the scene is in `frame`.
  virtual Image draw(const FrameSetup& frame, const Volume& volume, const ProgressCallback& progress) = 0;
  /// A lens tracer's mean lens samples per pixel over the draws since the last call (0: not
  /// a lens tracer); render() puts it in FrameStats.
  virtual double take_lens_samples() { return 0.0; }

private:
  Image draw_channels(const FrameSetup& frame, const Volume& volume, const ProgressCallback& progress);
};

/// One entry of the renderer registry (backends/make_renderer.cpp), the one table of the
/// renderers focal knows, in the order `--help` lists them.
struct RendererInfo {
  std::string_view name;        ///< what render.renderer, --renderer and Python's renderer= say
  std::string_view description; ///< one line, for --help
  std::unique_ptr<Renderer> (*make)();
};
/// The registry (defined in backends/make_renderer.cpp: link focal::backends).
std::span<const RendererInfo> renderer_infos();
/// "cpu, gl, reference": for messages.
std::string renderer_name_list();
/// Throws InputError at (`source`, `field`) unless `name` is one of renderer_infos().
void check_renderer_name(std::string_view name, const std::string& source, const std::string& field);

/// The one factory over the backends: the registry's entry for `name`. Throws InputError naming
/// render.renderer when `name` is unknown or this build or machine cannot make it (no GL
/// context, say), saying why and what to use instead.
std::unique_ptr<Renderer> make_renderer(std::string_view name);

} // namespace focal

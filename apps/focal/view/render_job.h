#pragma once
// One render of the viewer's: the request (scene at the quality to render, volume, renderer)
// and what comes back. RenderSchedule makes requests; RenderService runs them.
#include <cstdint>
#include <memory>
#include <string>

#include <focal/core/image.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal::view {

struct RenderJob {
  Scene scene; ///< at the resolution and slice distance to render (already scaled)
  std::shared_ptr<const Volume> volume;
  bool use_gl = false;
  std::uint64_t id = 0;
  bool moving = false; ///< drawn while the camera moves (reduced)
};

struct RenderOutput {
  std::uint64_t id = 0;
  Image finished;    ///< finish_image(): over the background, tone mapped (what a PNG stores)
  std::string error; ///< the renderer's message when it failed (then `finished` is empty)
  std::string backend;
  double seconds = 0.0;
  bool moving = false; ///< the job's
};

} // namespace focal::view

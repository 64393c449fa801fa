#pragma once
// Render scheduling: which scene to render now (reduced while the camera moves, full once it
// settles), whether that render is already on its way, and which finished render is shown.
// Renders are told apart by a key (the scene's JSON, the renderer and the volume), so any
// change the panels make to the scene schedules a new render.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <focal/core/image.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

#include "render_job.h"

namespace focal::view {

/// How much further than RenderQuality's factors the frames drawn while the camera moves are
/// reduced, to fit RenderQuality::moving_budget: the slice distance times `slices`
/// (1 … k_max_moving_slices), then the resolution times `scale` (k_min_moving_scale … 1).
struct MovingReduction {
  double slices = 1.0, scale = 1.0;
  /// How many times cheaper a frame is under it: slices / scale² (time ∝ pixels × slices).
  double factor() const { return slices / (scale * scale); }
};
inline constexpr double k_max_moving_slices = 4.0;
inline constexpr double k_min_moving_scale = 0.5;

/// The reduction for the next moving frame, after one under `reduction` took `seconds`, so
/// that it takes about 0.8 × `budget`: the factor scaled by seconds / (0.8 × budget), by at
/// most 2× either way per frame, and kept while the frame took 0.5–1 × the budget; spent on
/// slices first, then on resolution, within the bounds above. budget ≤ 0: no reduction.
MovingReduction adapt_moving(MovingReduction reduction, double seconds, double budget);

/// How much of the full quality the viewer renders (its Render settings panel).
struct RenderQuality {
  double image_scale = 1.0;        ///< render resolution / image size
  double interactive_scale = 0.5;  ///< resolution factor while the camera moves
  double interactive_slices = 2.0; ///< slice distance factor while the camera moves
  /// Pre-integrated classification while the camera moves, whatever the scene's: at the
  /// coarser slices it is closer to the refined frame (docs/viewer.md, "Responsiveness").
  bool interactive_preintegrated = true;
  /// Seconds a frame may take while the camera moves (0: the factors above alone); `moving`
  /// is what adapt_moving made of the last moving frames' times.
  double moving_budget = 0.1;
  MovingReduction moving;
};

/// `scene` at the quality to render: scaled by `quality`, and while `interactive` with
/// coarser slices, fewer lens samples and (`interactive_preintegrated`) pre-integrated
/// classification, reduced further by quality.moving. `volume` is read only when `interactive`.
Scene render_scene(Scene scene, const Volume* volume, const RenderQuality& quality, bool interactive);

/// What tells two renders apart: the scene's JSON form, the renderer, the volume.
std::string render_key(const Scene& scene, bool gl, const Volume* volume);

class RenderSchedule {
public:
  /// The job to submit for the state whose full-quality scene is `full` (`moving`: the
  /// reduced one while the camera moves), or nullopt when that render was the last submitted.
  std::optional<RenderJob> next(const Scene& full, const std::optional<Scene>& moving,
                                std::shared_ptr<const Volume> volume, bool use_gl);
  /// Takes a finished render; true when it brought a new image to show (shown()). A render
  /// older than the one shown is dropped; a failed one keeps the last image.
  bool receive(RenderOutput out);

  /// The last finished render's image (empty before the first).
  const Image& shown() const { return m_shown; }
  /// Whether the image shown is the render with this key.
  bool shows(const std::string& key) const { return m_shown_key == key; }
  /// The image shown is the full-quality render last scheduled.
  bool shows_full() const { return m_shown_key == m_full_key; }
  /// A render (successful or not) has come back.
  bool any_received() const { return m_shown_id != 0; }
  double render_seconds() const { return m_render_seconds; }
  /// The renderer of the last render received ("" before the first).
  const std::string& render_backend() const { return m_render_backend; }
  /// The last render's error ("" when it succeeded).
  const std::string& render_error() const { return m_render_error; }

private:
  std::uint64_t m_next_id = 1, m_shown_id = 0;
  std::string m_submitted_key, m_shown_key, m_full_key;
  std::map<std::uint64_t, std::string> m_key_of_job;
  Image m_shown;
  double m_render_seconds = 0.0;
  std::string m_render_backend, m_render_error;
};

} // namespace focal::view

#include "render_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/io/scene_file.h>

namespace focal::view {

MovingReduction adapt_moving(MovingReduction reduction, double seconds, double budget) {
  if (!(budget > 0.0)) return {};
  if (seconds >= 0.5 * budget && seconds <= budget) return reduction;
  const double factor = reduction.factor() * std::clamp(seconds / (0.8 * budget), 0.5, 2.0);
  const double max_factor = k_max_moving_slices / (k_min_moving_scale * k_min_moving_scale);
  MovingReduction out;
  out.slices = std::clamp(factor, 1.0, k_max_moving_slices);
  out.scale = std::clamp(std::sqrt(out.slices / std::min(factor, max_factor)), k_min_moving_scale, 1.0);
  return out;
}

Scene render_scene(Scene s, const Volume* volume, const RenderQuality& quality, bool interactive) {
  const int width = s.render.width, height = s.render.height;
  const double scale = quality.image_scale * (interactive ? quality.interactive_scale * quality.moving.scale : 1.0);
  s.render.width = std::max(1, static_cast<int>(std::lround(width * scale)));
  s.render.height = std::max(1, static_cast<int>(std::lround(height * scale)));
  if (interactive) {
    s.render.slice_distance = resolve_slice_distance(s, *volume) * quality.interactive_slices * quality.moving.slices;
    s.render.lens_samples = std::max(1, s.render.lens_samples / 8);
    if (quality.interactive_preintegrated) s.render.classification = Classification::preintegrated;
  }
  return s;
}

std::string render_key(const Scene& scene, bool gl, const Volume* volume) {
  return fmt::format("{}|{}|{}", scene_to_json(scene).dump(), gl ? "gl" : "cpu", static_cast<const void*>(volume));
}

std::optional<RenderJob> RenderSchedule::next(const Scene& full, const std::optional<Scene>& moving,
                                              std::shared_ptr<const Volume> volume, bool use_gl) {
  m_full_key = render_key(full, use_gl, volume.get());
  const Scene& scene = moving ? *moving : full;
  const std::string key = moving ? render_key(scene, use_gl, volume.get()) : m_full_key;
  if (key == m_submitted_key) return std::nullopt;
  m_submitted_key = key;
  const std::uint64_t id = m_next_id++;
  m_key_of_job[id] = key;
  return RenderJob{scene, std::move(volume), use_gl, id, moving.has_value()};
}

bool RenderSchedule::receive(RenderOutput out) {
  if (out.id <= m_shown_id) return false;
  m_shown_id = out.id;
  m_shown_key = m_key_of_job[out.id];
  m_key_of_job.erase(m_key_of_job.begin(), m_key_of_job.upper_bound(out.id));
  m_render_seconds = out.seconds;
  m_render_backend = out.backend;
  if (std::getenv("FOCAL_VIEW_VERBOSE"))
    std::fprintf(stderr, "focal view: render %llu on %s, %dx%d, %.3f s %s\n", static_cast<unsigned long long>(out.id),
                 out.backend.c_str(), out.finished.width, out.finished.height, out.seconds, out.error.c_str());
  if (!out.error.empty()) {
    m_render_error = out.error;
    return false;
  }
  m_render_error.clear();
  m_shown = std::move(out.finished);
  return true;
}

} // namespace focal::view

#include <focal/animation/frame_renderer.h>

#include <chrono>

#include <fmt/format.h>

#include <focal/core/error.h>
#include <focal/frame/post_process.h>
#include <focal/io/scene_volume.h>

namespace focal {

namespace {

bool same_source(const VolumeSource& a, const VolumeSource& b) {
  return a.demo == b.demo && a.path == b.path && a.frame == b.frame;
}

} // namespace

std::shared_ptr<Volume> FrameRenderer::volume(const Scene& scene) {
  if (m_fixed_volume) return m_fixed_volume;
  if (!m_source || !same_source(*m_source, scene.volume)) {
    m_source.reset();
    m_volume.reset(); // the old volume goes before the new one loads
    const auto start = std::chrono::steady_clock::now();
    m_volume = std::make_shared<Volume>(load_scene_volume(scene, m_read));
    m_load_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m_source = scene.volume;
    ++m_loads;
  }
  return m_volume;
}

RenderedFrame FrameRenderer::render(const Scene& scene, int frame, const ProgressCallback& progress) {
  const auto in_frame = [frame](const InputError& e) {
    return fmt::format("{} (animation frame {})", e.message(), frame);
  };
  try {
    const std::shared_ptr<Volume> held = volume(scene);
    const Volume& v = *held;
    RenderResult result;
    if (m_fixed_renderer) {
      result = m_fixed_renderer(scene, v, progress);
    } else {
      if (!m_renderer || m_renderer->name() != scene.render.renderer) m_renderer = make_renderer(scene.render.renderer);
      result = m_renderer->render(scene, v, progress);
    }
    Image finished = finish_image(result.image, scene.render);
    return {std::move(result), std::move(finished)};
  } catch (const ResourceLimitError& e) {
    throw ResourceLimitError(e.source(), e.location(), in_frame(e));
  } catch (const InputError& e) {
    throw InputError(e.source(), e.location(), in_frame(e));
  }
}

} // namespace focal

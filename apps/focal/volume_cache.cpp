#include "volume_cache.h"

#include <chrono>

#include "scene_loading.h"

namespace focal::app {

const Volume& VolumeCache::operator()(const Scene& scene) {
  const VolumeSource& s = scene.volume;
  if (!m_source || m_source->demo != s.demo || m_source->path != s.path || m_source->frame != s.frame) {
    m_source.reset();
    const auto start = std::chrono::steady_clock::now();
    m_volume = load_volume(scene, m_options);
    m_load_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m_source = s;
    ++m_loads;
  }
  return m_volume;
}

} // namespace focal::app

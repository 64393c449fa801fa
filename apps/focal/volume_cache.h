#pragma once
// The volume of the frame being rendered: frames in a row that read the same file and
// time-series frame share one load; a new one replaces it (one volume in memory per rank).
#include <optional>
#include <string>

#include <focal/io/volume_reader.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal::app {

class VolumeCache {
public:
  explicit VolumeCache(ReadOptions options = {}) : m_options(std::move(options)) {}
  /// The scene's volume (volume.path and volume.frame, or the demo), loaded when it differs
  /// from the last one. Valid until the next call.
  const Volume& operator()(const Scene& scene);
  int loads() const { return m_loads; }
  /// Seconds spent loading, all loads together.
  double load_seconds() const { return m_load_seconds; }

private:
  ReadOptions m_options;
  std::optional<VolumeSource> m_source;
  Volume m_volume;
  int m_loads = 0;
  double m_load_seconds = 0.0;
};

} // namespace focal::app

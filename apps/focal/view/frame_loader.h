#pragma once
// Volumes off the UI thread: the first scene and volume, and the frames of a time
// series — a 4D file (VolumeInfo::frame_count > 1, read with ReadOptions::frame) or a
// numbered file sequence (name_000.nrrd, name_001.nrrd, ...). The frame after the current
// one is loaded in the background; at most a few frames are kept.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <focal/io/volume_reader.h>
#include <focal/scene/scene.h>

#include "../scene_loading.h"
#include "volume_histogram.h"

namespace focal::view {

/// One frame, ready to render: the voxels and their histograms.
struct LoadedFrame {
  std::shared_ptr<const Volume> volume;
  std::shared_ptr<const VolumeHistogram> histogram;
};

/// Where the frames of a series come from.
struct VolumeSeries {
  VolumeSource first;             ///< the source as given (path, frame or demo)
  std::vector<std::string> files; ///< a numbered sequence, in order (empty otherwise)
  int frame_count = 1;            ///< frames of the 4D file or files of the sequence
  int initial_frame = 0;          ///< where `first` sits in the series
  /// The source of frame `f` (a file of the sequence, or the 4D file with frame f).
  VolumeSource source(int f) const;
};

/// Detects a 4D file (from its header) or a numbered sequence beside `source.path` (at
/// least two files differing only in the last run of digits of their name).
VolumeSeries detect_series(const VolumeSource& source);

/// The files of a numbered sequence containing `path`, sorted by number; empty if none.
std::vector<std::string> numbered_sequence(const std::string& path);

/// What open() produces.
struct OpenedScene {
  app::LoadedScene loaded;
  std::shared_ptr<const VolumeHistogram> histogram;
  VolumeSeries series;
};

/// Async loading of a scene (as `focal render` would read it) and of series frames.
class FrameLoader {
public:
  /// `read`: how to read the frames (memory cap, raw layout; its frame is replaced).
  explicit FrameLoader(ReadOptions read) : m_read(std::move(read)) {}
  ~FrameLoader();

  /// Loads a scene file, a volume or the demo in the background (app::load_scene rules).
  void open(const app::SceneOptions& options);
  /// Loads the volume of `scene` in the background, keeping the scene as it is.
  void open(const Scene& scene);
  /// The scene once open() has finished (taken once); rethrows its error.
  std::optional<OpenedScene> take_opened();
  bool opening() const { return m_open.valid(); }

  /// Starts paging in the frames of `series` (its initial frame is `initial`, already read).
  void set_series(VolumeSeries series, LoadedFrame initial);
  const VolumeSeries& series() const { return m_series; }
  int frame_count() const { return m_series.frame_count; }

  /// Frame `f` if it is loaded; otherwise starts loading it (and the frame after it).
  /// Rethrows a failed load once.
  std::optional<LoadedFrame> frame(int f);

  /// Seconds the oldest load in flight has been running; nullopt when idle.
  std::optional<double> busy_seconds() const;
  /// "frame 3", "chest.nhdr": what is being loaded.
  std::string busy_label() const { return m_busy_label; }
  /// How much of the latest load is done, in [0, 1] (the reader's progress callback).
  double busy_fraction() const { return m_progress ? m_progress->load() : 0.0; }

private:
  void start(int f);
  void evict(int keep);

  ReadOptions m_read;
  std::future<OpenedScene> m_open;
  VolumeSeries m_series;
  std::map<int, LoadedFrame> m_frames;
  std::map<int, std::future<LoadedFrame>> m_loading;
  std::chrono::steady_clock::time_point m_busy_since{};
  std::string m_busy_label;
  std::shared_ptr<std::atomic<double>> m_progress; ///< written by the latest load's reader
  /// A fresh m_progress and the callback that fills it.
  ProgressCallback track_progress();
};

} // namespace focal::view

#include "frame_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include <focal/io/scene_volume.h>
#include <focal/io/volume_reader.h>

namespace focal::view {

namespace fs = std::filesystem;

namespace {

// "name_012.nii.gz" → {"name_", "012", ".nii.gz"}: the last digit run before the extension.
struct NumberedName {
  std::string prefix, digits, suffix;
};

std::optional<NumberedName> split_number(const std::string& filename) {
  const auto dot = filename.find('.');
  const std::string stem = filename.substr(0, dot);
  const std::string ext = dot == std::string::npos ? std::string() : filename.substr(dot);
  auto end = stem.find_last_of("0123456789");
  if (end == std::string::npos) return std::nullopt;
  auto begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  return NumberedName{stem.substr(0, begin), stem.substr(begin, end + 1 - begin), stem.substr(end + 1) + ext};
}

LoadedFrame read_frame(const VolumeSource& source, const ReadOptions& read) {
  Scene scene;
  scene.volume = source;
  auto volume = std::make_shared<Volume>(load_scene_volume(scene, read));
  auto histogram = std::make_shared<VolumeHistogram>(compute_histogram(*volume));
  return {std::move(volume), std::move(histogram)};
}

} // namespace

VolumeSource VolumeSeries::source(int f) const {
  VolumeSource s = first;
  if (!files.empty()) {
    s.path = files[static_cast<std::size_t>(std::clamp(f, 0, static_cast<int>(files.size()) - 1))];
    s.frame = 0;
  } else {
    s.frame = std::clamp(f, 0, frame_count - 1);
  }
  return s;
}

std::vector<std::string> numbered_sequence(const std::string& path) {
  const fs::path p(path);
  const auto name = split_number(p.filename().string());
  if (!name || !fs::is_regular_file(p)) return {};
  std::vector<std::pair<long long, std::string>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(p.parent_path().empty() ? fs::path(".") : p.parent_path(), ec)) {
    if (!entry.is_regular_file()) continue;
    const auto other = split_number(entry.path().filename().string());
    if (!other || other->prefix != name->prefix || other->suffix != name->suffix) continue;
    found.emplace_back(std::stoll(other->digits), (p.parent_path() / entry.path().filename()).string());
  }
  if (found.size() < 2) return {};
  std::sort(found.begin(), found.end());
  std::vector<std::string> files;
  for (auto& [number, file] : found) files.push_back(std::move(file));
  return files;
}

VolumeSeries detect_series(const VolumeSource& source) {
  VolumeSeries series;
  series.first = source;
  if (source.demo || source.path.empty()) return series;
  if (fs::is_regular_file(source.path)) {
    const VolumeInfo info = read_volume_info(source.path);
    if (info.frame_count > 1) {
      series.frame_count = info.frame_count;
      series.initial_frame = std::clamp(source.frame, 0, info.frame_count - 1);
      return series;
    }
  }
  series.files = numbered_sequence(source.path);
  if (series.files.empty()) return series;
  series.frame_count = static_cast<int>(series.files.size());
  const auto here = std::find_if(series.files.begin(), series.files.end(), [&](const std::string& f) {
    std::error_code ec;
    return fs::equivalent(f, source.path, ec);
  });
  series.initial_frame = here == series.files.end() ? 0 : static_cast<int>(here - series.files.begin());
  return series;
}

FrameLoader::~FrameLoader() {
  // futures of std::async wait in their destructors; nothing else to do
}

ProgressCallback FrameLoader::track_progress() {
  m_progress = std::make_shared<std::atomic<double>>(0.0);
  return [progress = m_progress](double fraction) { progress->store(fraction); };
}

void FrameLoader::open(const app::SceneOptions& options) {
  m_busy_since = std::chrono::steady_clock::now();
  m_busy_label = options.demo ? std::string("demo volume") : fs::path(options.input).filename().string();
  app::SceneOptions tracked = options;
  tracked.load_progress = track_progress();
  m_open = std::async(std::launch::async, [options = std::move(tracked)] {
    OpenedScene out;
    out.loaded = app::load_scene(options);
    out.histogram = std::make_shared<VolumeHistogram>(compute_histogram(out.loaded.volume));
    out.series = detect_series(out.loaded.scene.volume);
    return out;
  });
}

void FrameLoader::open(const Scene& scene) {
  m_busy_since = std::chrono::steady_clock::now();
  m_busy_label = scene.volume.demo ? std::string("demo volume") : fs::path(scene.volume.path).filename().string();
  ReadOptions read = m_read;
  read.progress = track_progress();
  m_open = std::async(std::launch::async, [scene, read = std::move(read)] {
    OpenedScene out;
    out.loaded.scene = scene;
    out.loaded.volume = load_scene_volume(scene, read);
    out.histogram = std::make_shared<VolumeHistogram>(compute_histogram(out.loaded.volume));
    out.series = detect_series(scene.volume);
    return out;
  });
}

std::optional<OpenedScene> FrameLoader::take_opened() {
  if (!m_open.valid() || m_open.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
  auto future = std::move(m_open);
  return future.get(); // rethrows the load's InputError
}

void FrameLoader::set_series(VolumeSeries series, LoadedFrame initial) {
  m_series = std::move(series);
  m_frames.clear();
  m_loading.clear(); // waits for loads of the previous series
  m_frames[m_series.initial_frame] = std::move(initial);
}

void FrameLoader::start(int f) {
  if (f < 0 || f >= m_series.frame_count || m_frames.count(f) || m_loading.count(f)) return;
  if (m_loading.empty()) m_busy_since = std::chrono::steady_clock::now();
  m_busy_label = fmt::format("frame {}", f);
  ReadOptions read = m_read;
  read.progress = track_progress();
  m_loading[f] = std::async(std::launch::async,
                            [source = m_series.source(f), read = std::move(read)] { return read_frame(source, read); });
}

void FrameLoader::evict(int keep) {
  // keep the current frame, its neighbours and whatever is in flight
  for (auto it = m_frames.begin(); it != m_frames.end();) {
    const int d = std::abs(it->first - keep);
    const bool wrap_neighbour = d == m_series.frame_count - 1;
    it = (d <= 1 || wrap_neighbour) ? std::next(it) : m_frames.erase(it);
  }
}

std::optional<LoadedFrame> FrameLoader::frame(int f) {
  for (auto it = m_loading.begin(); it != m_loading.end();) {
    if (it->second.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      ++it;
      continue;
    }
    const int done = it->first;
    auto future = std::move(it->second);
    it = m_loading.erase(it);
    m_frames[done] = future.get(); // a failed load throws here, once
  }
  start(f);
  if (m_series.frame_count > 1) start((f + 1) % m_series.frame_count); // page in the next frame
  evict(f);
  const auto it = m_frames.find(f);
  if (it == m_frames.end()) return std::nullopt;
  return it->second;
}

std::optional<double> FrameLoader::busy_seconds() const {
  if (!m_open.valid() && m_loading.empty()) return std::nullopt;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_busy_since).count();
}

} // namespace focal::view

#include <focal/animation/stale_partials.h>

#include <algorithm>
#include <cerrno>
#include <string_view>

#include <signal.h>

namespace focal {

namespace fs = std::filesystem;

namespace {

bool is_number(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

} // namespace

std::optional<PartialFile> parse_partial_name(const std::string& file_name) {
  if (file_name.size() < 2 || file_name.front() != '.') return std::nullopt;
  const std::string_view name = std::string_view(file_name).substr(1);
  for (const std::string_view marker : {std::string_view(".partial-"), std::string_view(".tmp-")}) {
    const std::size_t at = name.rfind(marker);
    if (at == std::string_view::npos || at == 0) continue;
    std::string_view pid = name.substr(at + marker.size());
    if (marker == ".partial-") { // a video: PID, or PID.log (ffmpeg's messages)
      if (pid.ends_with(".log")) pid.remove_suffix(4);
    } else { // an image: PID-N, N the writer's counter
      const std::size_t dash = pid.find('-');
      if (dash == std::string_view::npos || !is_number(pid.substr(dash + 1))) continue;
      pid = pid.substr(0, dash);
    }
    if (!is_number(pid) || pid.size() > 9) continue; // pid_t holds 9 digits
    const long value = std::stol(std::string(pid));
    if (value > 0) return PartialFile{std::string(name.substr(0, at)), value};
  }
  return std::nullopt;
}

bool process_alive(long pid) {
  // EPERM: the process exists but belongs to another user
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::vector<std::string> remove_stale_partials(const fs::path& folder,
                                               const std::function<bool(const std::string& target)>& belongs) {
  std::vector<std::string> removed;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return removed;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const auto partial = parse_partial_name(entry.path().filename().string());
    if (!partial || !belongs(partial->target) || process_alive(partial->pid)) continue;
    if (fs::remove(entry.path(), ec)) removed.push_back(entry.path().string());
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

} // namespace focal

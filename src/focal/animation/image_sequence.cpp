#include <focal/animation/image_sequence.h>

#include <optional>

#include <fmt/format.h>

#include <focal/core/error.h>

namespace focal {

namespace {

// The expansion of `pattern` for `frame`, or nullopt when it has not exactly one field.
std::optional<std::string> expand(const std::string& pattern, int frame) {
  std::string out;
  int fields = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    const bool zero = j < pattern.size() && pattern[j] == '0';
    if (zero) ++j;
    int width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100)
      width = width * 10 + (pattern[j++] - '0');
    if (j >= pattern.size() || pattern[j] != 'd' || width > 16) return std::nullopt;
    out += zero ? fmt::format("{:0{}d}", frame, width) : fmt::format("{:{}d}", frame, width);
    ++fields;
    i = j;
  }
  if (fields != 1) return std::nullopt;
  return out;
}

} // namespace

bool is_image_sequence_pattern(const std::string& pattern) { return expand(pattern, 0).has_value(); }

std::string image_sequence_path(const std::string& pattern, int frame, const std::string& option) {
  if (auto path = expand(pattern, frame)) return *path;
  throw InputError("command line", option,
                   fmt::format("\"{}\" is neither a video (.mp4, .webm, .mov, .mkv) nor an image sequence with one "
                               "frame-number field (frames/%04d.png or frames/%04d.exr)",
                               pattern));
}

} // namespace focal

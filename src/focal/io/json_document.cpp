#include <focal/io/json_document.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <focal/core/error.h>

namespace focal::detail {

std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto begin = text.begin(), at = text.begin() + static_cast<std::ptrdiff_t>(offset);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(begin, at, '\n'));
  const auto last_newline = text.rfind('\n', offset == 0 ? std::string::npos : offset - 1);
  const std::size_t column = last_newline == std::string::npos || offset == 0 ? offset + 1 : offset - last_newline;
  return {line, column};
}

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based: the byte that could not be read (text.size() + 1 at the end).
    const auto [line, column] = line_and_column(text, e.byte == 0 ? 0 : e.byte - 1);
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line 1, column 2: what";
    // keep only "what", the position is in the location.
    std::string message = e.what();
    if (const auto colon = message.find(": ", message.find("parse error")); colon != std::string::npos)
      message = message.substr(colon + 2);
    throw InputError(source, fmt::format("{}:{}", line, column), "invalid JSON: " + message);
  } catch (const nlohmann::json::exception& e) {
    // The parser also throws out_of_range 406 for numbers beyond double ("1e400"): bad
    // input, not a crash (found by fuzz_scene, docs/robustness.md).
    std::string message = e.what();
    if (const auto bracket = message.find("] "); bracket != std::string::npos) message = message.substr(bracket + 2);
    throw InputError(source, "invalid JSON: " + message);
  }
}

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  // A regular file of bounded size: a scene naming /dev/zero or a FIFO as its ParaView
  // preset would otherwise read forever (found by fuzz_scene, docs/robustness.md).
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError(path, fmt::format("cannot open {}: {}", what, std::strerror(ENOENT)));
  if (!std::filesystem::is_regular_file(status)) throw InputError(path, fmt::format("{} is not a regular file", what));
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > k_max_json_bytes)
    throw ResourceLimitError(path,
                             fmt::format("{} of {} bytes exceeds the limit of {} bytes", what, size, k_max_json_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, fmt::format("cannot open {}: {}", what, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, fmt::format("cannot read {}", what));
  return parse_json_text(text.str(), path);
}

} // namespace focal::detail

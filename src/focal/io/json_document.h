#pragma once
// Reading JSON text and files, with syntax errors reported as "file:line:column: message".
#include <cstdint>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace focal::detail {

/// Parses JSON text (// and /* */ comments allowed); a syntax error is an InputError from
/// `source` at "line:column".
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// Largest JSON file read (scene files, ParaView presets): 64 MiB, far above any real one.
inline constexpr std::uintmax_t k_max_json_bytes = std::uintmax_t{64} << 20;

/// Reads and parses a JSON file (a regular file of at most k_max_json_bytes; larger is a
/// ResourceLimitError); `what` names it in errors ("scene file", "ParaView preset").
nlohmann::json read_json_file(const std::string& path, const std::string& what);

/// 1-based line and column of a 0-based byte offset in `text`.
std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t offset);

} // namespace focal::detail

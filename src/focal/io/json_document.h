#pragma once
// Reading JSON text and files, with syntax errors reported as "file:line:column: message".
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace focal::detail {

/// Parses JSON text (// and /* */ comments allowed); a syntax error is an InputError from
/// `source` at "line:column".
nlohmann::json parse_json_text(const std::string& text, const std::string& source);

/// Reads and parses a JSON file; `what` names it in errors ("scene file", "ParaView preset").
nlohmann::json read_json_file(const std::string& path, const std::string& what);

/// 1-based line and column of a 0-based byte offset in `text`.
std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t offset);

} // namespace focal::detail

#pragma once
// Command-line options that say how to read a volume (`--frame`, `--max-memory`, and the
// raw layout `--dims/--type/--spacing/--endian/--header-bytes`), shared by `focal info`
// and `focal render`.
#include <cstddef>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include <focal/io/volume_reader.h>

namespace focal::app {

struct ReadCliOptions {
  int frame = 0;
  std::string max_memory; ///< bytes, with an optional k/M/G/T (×1000) or Ki/Mi/Gi/Ti (×1024) suffix
  std::string dims;       ///< WxHxD
  std::string type;       ///< uint8, int16, ...
  std::string spacing;    ///< x,y,z
  std::string endian;     ///< little|big
  std::size_t header_bytes = 0;
};

/// Adds the options to `command`, storing into `options` (which must outlive parsing).
void add_read_options(CLI::App& command, ReadCliOptions& options);

/// Converts the parsed strings; InputError("command line", "--dims", ...) when malformed.
ReadOptions to_read_options(const ReadCliOptions& options);

/// "8G" → 8'000'000'000, "512Mi" → 536'870'912; InputError on anything else.
std::size_t parse_byte_size(const std::string& text, const std::string& option);

} // namespace focal::app

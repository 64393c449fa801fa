#pragma once
// Headerless raw volumes: layout from RawLayout (`--dims/--type/--spacing/--endian`) or
// from a `name_WxHxD_type.raw` file name such as head_256x256x128_uint16.raw.
#include <optional>
#include <string>

#include <focal/io/volume_reader.h>

namespace focal {

/// The layout a file name encodes (`_WxHxD_type` before the extension), or nullopt.
/// Only dims and type are set; spacing stays 1 and endian little.
std::optional<RawLayout> parse_raw_file_name(const std::string& path);

} // namespace focal

#pragma once
// The list of volume formats read_volume dispatches over (internal): one entry a format,
// with how a path is recognised as it and its two entry points. Adding a format is one
// entry in volume_formats.cpp.
#include <span>
#include <string>
#include <string_view>

#include <focal/io/volume_reader.h>

namespace focal::detail {

struct VolumeFormat {
  std::string_view name;                        ///< for messages and tests ("NRRD", "NIfTI", ...)
  std::span<const std::string_view> extensions; ///< lower case, matched at the end of the file name
  /// Recognises the format from the first 132 bytes of a file of another extension; null:
  /// by extension only.
  bool (*sniff)(std::string_view head) = nullptr;
  VolumeInfo (*read_info)(const std::string& path, const ReadOptions& options) = nullptr;
  Volume (*read)(const std::string& path, const ReadOptions& options) = nullptr;
  bool reads_folders = false;    ///< a folder is this format (DICOM series)
  bool reads_raw_layout = false; ///< ReadOptions::raw forces this format
};

/// Every format, in the order files are sniffed.
std::span<const VolumeFormat> volume_formats();

/// The format of `path`: a folder, ReadOptions::raw, the extension, then the content.
/// InputError when the file does not exist or nothing recognises it.
const VolumeFormat& detect_volume_format(const std::string& path, const ReadOptions& options);

} // namespace focal::detail

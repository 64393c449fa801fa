#pragma once
// NRRD header parsing (internal to the NRRD reader; exposed for tests of the parser).
#include <cstdint>
#include <string>

#include <focal/io/volume_reader.h>

namespace focal::detail {

struct NrrdHeader {
  VolumeGeometry geometry; ///< file's own space: columns of `space directions`
  VoxelType type = VoxelType::uint8;
  std::string encoding; ///< "none", "gzip", "bzip2"
  Endian endian = Endian::little;
  std::string space;              ///< `space:` as written ("" when absent)
  std::string data_file;          ///< the header itself for attached data
  std::uintmax_t data_offset = 0; ///< byte where the (possibly compressed) data starts
  long long byte_skip = 0;        ///< bytes to skip in the decoded data; -1: data at end (raw)
  std::size_t stored_bytes = 0;   ///< voxels × type size
};

/// Parses and checks a NRRD header; InputError "path:line: message" on anything wrong.
NrrdHeader parse_nrrd_header(const std::string& path);

} // namespace focal::detail

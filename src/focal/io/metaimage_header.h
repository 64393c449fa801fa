#pragma once
// MetaImage header parsing (internal to the MetaImage reader).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include <focal/io/volume_reader.h>

namespace focal::detail {

struct MetaHeader {
  int ndims = 0;
  glm::ivec3 dims{1};
  int frame_count = 1;
  VoxelType type = VoxelType::uint8;
  bool compressed = false;
  std::string data_file;
  std::uintmax_t data_offset = 0;
  bool data_at_end = false; ///< HeaderSize = -1: the voxels are the last bytes of the file
  std::size_t frame_bytes = 0;
  /// CompressedDataSize: MetaIO allocates this many bytes for the zlib stream before
  /// reading it, so it is checked against the file like the voxel bytes.
  std::optional<std::uintmax_t> compressed_size;
};

/// Parses and checks a .mhd/.mha header (up to ElementDataFile); InputError
/// "path:line: message" on anything MetaIO would misread.
MetaHeader parse_meta_header(const std::string& path);

} // namespace focal::detail

// NRRD (.nrrd attached, .nhdr detached): the header is parsed and checked first (sizes,
// type, encoding, endian, data file, byte counts: nrrd_header.cpp) and the voxel bytes here,
// so that ITK's NrrdImageIO only ever sees files whose voxel bytes exist; ITK then decodes
// them (bzip2: focal).
//
// World space is the file's own: `space directions` columns and `space origin` as
// written (not converted to LPS as ITK does for RAS files), docs/design.md §1.
#include <cstring>
#include <vector>

#include <focal/core/error.h>
#include <focal/io/itk_image_io.h>
#include <focal/io/memory_limits.h>
#include <focal/io/nrrd_reader.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

/// Checks that the voxel bytes are present without decoding into a volume-sized buffer.
void check_nrrd_data(const std::string& path, const NrrdHeader& h) {
  const std::string location = "data file";
  if (h.encoding == "none") {
    if (h.byte_skip == -1)
      require_bytes(h.data_file, 0, h.stored_bytes, path, location);
    else
      require_bytes(h.data_file, h.data_offset + static_cast<std::uintmax_t>(h.byte_skip), h.stored_bytes, path,
                    location);
  } else if (h.encoding == "gzip") {
    const std::size_t expected =
        checked_add(h.stored_bytes, static_cast<std::size_t>(h.byte_skip), path, location, "byte count");
    inflate_checked(h.data_file, h.data_offset, expected, nullptr, path, location);
  } else { // bzip2: decoded by us, ITK 5.2's bundled NrrdIO is built without libbz2
    const std::size_t expected =
        checked_add(h.stored_bytes, static_cast<std::size_t>(h.byte_skip), path, location, "byte count");
    bunzip2_checked(h.data_file, h.data_offset, expected, nullptr, path, location);
  }
}

// bzip2 data: the decoded bytes (after `byte skip`) in a VoxelBuffer.
VoxelBuffer read_bzip2_voxels(const std::string& path, const NrrdHeader& h, const ReadOptions& options) {
  const std::size_t skip = static_cast<std::size_t>(h.byte_skip);
  const std::size_t decoded = checked_add(h.stored_bytes, skip, path, "data file", "byte count");
  const std::size_t voxels = h.stored_bytes / voxel_size(h.type);
  check_memory(checked_add(decoded, voxel_read_bytes(h.type, voxels, path, "sizes"), path, "sizes", "byte count"),
               options, path);
  std::vector<std::byte> bytes(decoded);
  bunzip2_checked(h.data_file, h.data_offset, decoded, bytes.data(), path, "data file");
  VoxelBuffer out(h.type, voxels);
  if (out.type() == h.type) {
    std::memcpy(out.bytes(), bytes.data() + skip, out.byte_size());
    finish_voxels(out.bytes(), h.type, h.endian, 1.0, 0.0, out);
  } else {
    finish_voxels(bytes.data() + skip, h.type, h.endian, 1.0, 0.0, out);
  }
  return out;
}

VolumeInfo to_info(const std::string& path, const NrrdHeader& h) {
  VolumeInfo info;
  info.path = path;
  info.format = "NRRD";
  info.geometry = h.geometry;
  info.stored_type = h.type;
  info.stored_bytes = h.stored_bytes;
  info.compression = h.encoding;
  return info;
}

} // namespace

VolumeInfo read_nrrd_info(const std::string& path, const ReadOptions&) {
  const NrrdHeader h = parse_nrrd_header(path);
  check_nrrd_data(path, h);
  return to_info(path, h);
}

Volume read_nrrd(const std::string& path, const ReadOptions& options) {
  const NrrdHeader h = parse_nrrd_header(path);
  if (h.encoding == "bzip2") { // decoding is the check
    const VolumeInfo info = to_info(path, h);
    const int frame = checked_frame(options, info.frame_count, path);
    return make_volume(info, frame, read_bzip2_voxels(path, h, options));
  }
  check_nrrd_data(path, h);
  const VolumeInfo info = to_info(path, h);
  const int frame = checked_frame(options, info.frame_count, path);
  const ItkHeader itk = itk_read_header(ItkFormat::nrrd, path);
  for (int axis = 0; axis < 3; ++axis)
    if (itk.size[axis] != static_cast<std::size_t>(h.geometry.dims[axis]) || itk.size[3] != 1)
      throw InputError(path, "sizes", "ITK reads different sizes than the header declares");
  VoxelBuffer voxels = itk_read_frame(ItkFormat::nrrd, path, itk, frame, options);
  return make_volume(info, frame, std::move(voxels));
}

} // namespace focal::detail

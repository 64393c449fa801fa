// MetaImage (.mhd + data file, .mha with local data, raw or zlib-compressed). The header
// (NDims, DimSize, ElementType, data file: metaimage_header.cpp) and the byte counts are
// checked before ITK's MetaImageIO reads geometry and voxels.
//
// World space is the file's own: Offset and TransformMatrix as ITK's MetaImageIO reports
// them (MetaImage has no space field; ITK and 3D Slicer treat it as LPS, focal does not
// convert anything), docs/design.md §1.
#include <focal/core/error.h>
#include <focal/io/itk_image_io.h>
#include <focal/io/memory_limits.h>
#include <focal/io/metaimage_header.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

void check_meta_data(const std::string& path, const MetaHeader& h) {
  const std::size_t bytes =
      checked_mul(h.frame_bytes, static_cast<std::size_t>(h.frame_count), path, "DimSize", "byte count");
  if (h.compressed && h.compressed_size)
    require_bytes(h.data_file, h.data_offset, *h.compressed_size, path, "CompressedDataSize");
  if (h.compressed)
    inflate_checked(h.data_file, h.data_offset, bytes, nullptr, path, "ElementDataFile", StreamEnd::required);
  else if (h.data_at_end)
    require_bytes(h.data_file, 0, bytes, path, "ElementDataFile");
  else
    require_bytes(h.data_file, h.data_offset, bytes, path, "ElementDataFile");
}

VolumeInfo meta_info(const std::string& path, const MetaHeader& h, const ItkHeader& itk) {
  VolumeInfo info;
  info.path = path;
  info.format = "MetaImage";
  info.geometry.dims = h.dims;
  info.geometry.spacing = itk.spacing;
  info.geometry.origin = itk.origin;
  info.geometry.direction = itk.direction;
  validate_spacing(info.geometry.spacing, path, "ElementSpacing");
  validate_placement(info.geometry.origin, info.geometry.direction, path, "TransformMatrix");
  info.stored_type = h.type;
  info.frame_count = h.frame_count;
  info.stored_bytes = h.frame_bytes;
  info.compression = h.compressed ? "zlib" : "none";
  return info;
}

} // namespace

VolumeInfo read_metaimage_info(const std::string& path, const ReadOptions&) {
  const MetaHeader h = parse_meta_header(path);
  check_meta_data(path, h);
  return meta_info(path, h, itk_read_header(ItkFormat::metaimage, path));
}

Volume read_metaimage(const std::string& path, const ReadOptions& options) {
  const MetaHeader h = parse_meta_header(path);
  check_meta_data(path, h);
  const ItkHeader itk = itk_read_header(ItkFormat::metaimage, path);
  const VolumeInfo info = meta_info(path, h, itk);
  const int frame = checked_frame(options, info.frame_count, path);
  if (itk.size[0] != static_cast<std::size_t>(h.dims.x) || itk.size[1] != static_cast<std::size_t>(h.dims.y) ||
      itk.size[2] != static_cast<std::size_t>(h.dims.z) || itk.size[3] != static_cast<std::size_t>(h.frame_count))
    throw InputError(path, "DimSize", "ITK reads different sizes than the header declares");
  return make_volume(info, frame, itk_read_frame(ItkFormat::metaimage, path, itk, frame, options));
}

} // namespace focal::detail

#include <focal/io/itk_image_io.h>

#include <cstring>
#include <memory>
#include <optional>

#include <itkImageIOBase.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

#include <focal/core/error.h>
#include <focal/io/io_helpers.h>
#include <focal/io/itk_voxel_type.h>
#include <focal/io/memory_limits.h>
#include <focal/io/raw_stream.h>

namespace focal::detail {

std::optional<VoxelType> to_voxel_type(itk::IOComponentEnum c) {
  using C = itk::IOComponentEnum;
  switch (c) {
  case C::UCHAR: return VoxelType::uint8;
  case C::CHAR: return VoxelType::int8;
  case C::USHORT: return VoxelType::uint16;
  case C::SHORT: return VoxelType::int16;
  case C::UINT: return VoxelType::uint32;
  case C::INT: return VoxelType::int32;
  case C::FLOAT: return VoxelType::float32;
  case C::DOUBLE: return VoxelType::float64;
  default: return std::nullopt;
  }
}

namespace {

itk::ImageIOBase::Pointer make_io(ItkFormat format) {
  switch (format) {
  case ItkFormat::nrrd: return itk::NrrdImageIO::New().GetPointer();
  case ItkFormat::nifti: return itk::NiftiImageIO::New().GetPointer();
  case ItkFormat::metaimage: return itk::MetaImageIO::New().GetPointer();
  }
  return nullptr;
}

/// ITK's descriptions start with the source location; keep only the message.
std::string itk_message(const itk::ExceptionObject& e) {
  return "ITK could not read the file: " + trim_end(e.GetDescription(), "\n ");
}

} // namespace

ItkHeader itk_read_header(ItkFormat format, const std::string& path) {
  try {
    auto io = make_io(format);
    io->SetFileName(path);
    io->ReadImageInformation();
    ItkHeader h;
    h.dimensions = static_cast<int>(io->GetNumberOfDimensions());
    if (h.dimensions < 1 || h.dimensions > 4)
      throw InputError(path, "dimension", std::to_string(h.dimensions) + " axes (expected 3, or 4 for a time series)");
    h.size.fill(1);
    for (int axis = 0; axis < h.dimensions; ++axis) h.size[axis] = io->GetDimensions(axis);
    for (int axis = 0; axis < std::min(h.dimensions, 3); ++axis) {
      h.spacing[axis] = io->GetSpacing(axis);
      h.origin[axis] = io->GetOrigin(axis);
      const std::vector<double> column = io->GetDirection(axis);
      for (int row = 0; row < std::min<int>(3, static_cast<int>(column.size())); ++row)
        h.direction[axis][row] = column[row];
    }
    h.components = static_cast<int>(io->GetNumberOfComponents());
    if (h.components != 1)
      throw InputError(path, "pixel type",
                       std::to_string(h.components) + "-component pixels (" +
                           itk::ImageIOBase::GetPixelTypeAsString(io->GetPixelType()) +
                           ") are not supported (expected scalar voxels)");
    const auto type = to_voxel_type(io->GetComponentType());
    if (!type)
      throw InputError(path, "type",
                       "voxel type " + itk::ImageIOBase::GetComponentTypeAsString(io->GetComponentType()) +
                           " is not supported (expected " + enum_choices<VoxelType>() + ")");
    h.component = *type;
    return h;
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, itk_message(e));
  }
}

VoxelBuffer itk_read_frame(ItkFormat format, const std::string& path, const ItkHeader& header, int frame,
                           const ReadOptions& options) {
  const glm::ivec3 dims(static_cast<int>(header.size[0]), static_cast<int>(header.size[1]),
                        static_cast<int>(header.size[2]));
  const std::size_t frame_voxels = checked_voxel_count(dims, path, "size");
  const std::size_t frames = header.size[3];
  const std::size_t all_voxels = checked_mul(frame_voxels, frames, path, "size", "voxel count");
  const std::size_t itk_bytes = checked_mul(all_voxels, voxel_size(header.component), path, "size", "byte count");
  const VoxelType kept = VoxelBuffer::storage_type(header.component);
  const bool direct = frames == 1 && kept == header.component; // ITK writes into the VoxelBuffer
  const std::size_t frame_bytes = checked_add(checked_mul(frame_voxels, voxel_size(kept), path, "size", "byte count"),
                                              VoxelBuffer::k_padding, path, "size", "byte count");
  check_memory(direct ? frame_bytes : checked_add(itk_bytes, frame_bytes, path, "size", "byte count"), options, path);
  try {
    auto io = make_io(format);
    io->SetFileName(path);
    io->ReadImageInformation();
    // The whole image in one region: NRRD and NIfTI cannot stream, so ITK writes it all.
    itk::ImageIORegion region(static_cast<unsigned>(header.dimensions));
    for (int axis = 0; axis < header.dimensions; ++axis) {
      region.SetIndex(axis, 0);
      region.SetSize(axis, header.size[axis]);
    }
    io->SetIORegion(region);
    VoxelBuffer out(header.component, frame_voxels);
    if (direct) {
      io->Read(out.bytes());
      return out;
    }
    std::vector<std::byte> buffer(itk_bytes);
    io->Read(buffer.data());
    const std::size_t offset = static_cast<std::size_t>(frame) * frame_voxels * voxel_size(header.component);
    if (kept == header.component)
      std::memcpy(out.bytes(), buffer.data() + offset, out.byte_size());
    else
      convert_to_float(buffer.data() + offset, header.component, native_endian(), frame_voxels, 1.0, 0.0,
                       out.data<float>());
    return out;
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, itk_message(e));
  }
}

} // namespace focal::detail

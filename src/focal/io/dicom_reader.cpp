// DICOM series: a folder of slices (GDCMSeriesFileNames groups and orders them by
// ImagePositionPatient), or one (multi-frame) file. Each slice is read with GDCMImageIO,
// which applies RescaleSlope/RescaleIntercept, so values arrive in data units (e.g. HU).
//
// World space is DICOM's patient space (LPS: +x left, +y posterior, +z superior, mm) as
// the file states it: origin = ImagePositionPatient of the first slice, direction columns
// = ImageOrientationPatient row/column cosines and the slice normal, slice spacing = the
// distance between consecutive positions along that normal (DESIGN §1).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>

#include <focal/core/error.h>
#include <focal/io/memory_limits.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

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

struct Slice {
  std::string file;
  glm::dvec3 position{0.0};
  double along_normal = 0.0;
};

struct Series {
  VolumeInfo info;
  std::vector<Slice> slices;                ///< sorted along the slice normal
  VoxelType read_type = VoxelType::float32; ///< type GDCMImageIO::Read writes (after rescale)
  int slice_depth = 1;                      ///< frames per file (1 for a classic series)
};

itk::GDCMImageIO::Pointer read_header(const std::string& file, const std::string& source) {
  auto io = itk::GDCMImageIO::New();
  io->SetFileName(file);
  if (!io->CanReadFile(file.c_str())) throw InputError(source, file + " is not a readable DICOM file");
  io->ReadImageInformation();
  return io;
}

Series scan_series(const std::string& path) {
  Series s;
  std::vector<std::string> files;
  if (std::filesystem::is_directory(path)) {
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(false);
    names->SetDirectory(path);
    const auto uids = names->GetSeriesUIDs();
    if (uids.empty()) throw InputError(path, "no DICOM series found in the folder");
    // Several series in one folder: take the one with the most slices.
    for (const auto& uid : uids) {
      auto candidate = names->GetFileNames(uid);
      if (candidate.size() > files.size()) files = candidate;
    }
  } else {
    files = {path};
  }
  if (files.empty()) throw InputError(path, "no DICOM files found");
  const auto first = read_header(files[0], path);
  if (first->GetNumberOfComponents() != 1)
    throw InputError(path, "PhotometricInterpretation", "colour DICOM images are not supported (expected MONOCHROME)");
  const auto stored = to_voxel_type(first->GetInternalComponentType());
  const auto read = to_voxel_type(first->GetComponentType());
  if (!stored || !read) throw InputError(path, "BitsAllocated", "unsupported pixel type");
  s.read_type = *read;
  s.info.path = path;
  s.info.format = "DICOM";
  s.info.stored_type = *stored;
  s.info.rescale_slope = first->GetRescaleSlope();
  s.info.rescale_intercept = first->GetRescaleIntercept();
  std::string syntax;
  s.info.compression = first->GetValueFromTag("0002|0010", syntax) ? syntax : "unknown";
  while (!s.info.compression.empty() && (s.info.compression.back() == ' ' || s.info.compression.back() == '\0'))
    s.info.compression.pop_back();
  VolumeGeometry& g = s.info.geometry;
  const int depth = first->GetNumberOfDimensions() > 2 ? static_cast<int>(first->GetDimensions(2)) : 1;
  s.slice_depth = depth;
  g.dims = {static_cast<int>(first->GetDimensions(0)), static_cast<int>(first->GetDimensions(1)), depth};
  for (int axis = 0; axis < 3; ++axis) {
    g.spacing[axis] = axis < static_cast<int>(first->GetNumberOfDimensions()) ? first->GetSpacing(axis) : 1.0;
    const auto column = first->GetDirection(axis);
    for (int row = 0; row < 3 && row < static_cast<int>(column.size()); ++row) g.direction[axis][row] = column[row];
  }
  const glm::dvec3 normal = g.direction[2];
  for (const auto& file : files) {
    const auto io = file == files[0] ? first : read_header(file, path);
    if (io->GetDimensions(0) != first->GetDimensions(0) || io->GetDimensions(1) != first->GetDimensions(1))
      throw InputError(path, "Rows/Columns", file + " has a different slice size than " + files[0]);
    if (io->GetComponentType() != first->GetComponentType())
      throw InputError(path, "BitsAllocated", file + " has a different pixel type than " + files[0]);
    Slice slice{file, {io->GetOrigin(0), io->GetOrigin(1), io->GetOrigin(2)}, 0.0};
    slice.along_normal = glm::dot(slice.position, normal);
    s.slices.push_back(slice);
  }
  std::stable_sort(s.slices.begin(), s.slices.end(),
                   [](const Slice& a, const Slice& b) { return a.along_normal < b.along_normal; });
  g.origin = s.slices.front().position;
  if (s.slices.size() > 1) {
    if (depth != 1) throw InputError(path, "NumberOfFrames", "a series of multi-frame files is not supported");
    const double step =
        (s.slices.back().along_normal - s.slices.front().along_normal) / static_cast<double>(s.slices.size() - 1);
    for (std::size_t k = 1; k < s.slices.size(); ++k) {
      const double gap = s.slices[k].along_normal - s.slices[k - 1].along_normal;
      if (!(step > 0) || std::abs(gap - step) > 0.01 * step + 1e-6)
        throw InputError(path, "ImagePositionPatient",
                         "slices are not evenly spaced (" + s.slices[k - 1].file + " → " + s.slices[k].file + ": " +
                             std::to_string(gap) + " mm, expected " + std::to_string(step) + " mm)");
    }
    g.spacing.z = step;
    g.dims.z = static_cast<int>(s.slices.size());
  }
  validate_spacing(g.spacing, path, "PixelSpacing");
  validate_placement(g.origin, g.direction, path, "ImageOrientationPatient");
  const std::size_t voxels = checked_voxel_count(g.dims, path, "Rows/Columns");
  s.info.stored_bytes = checked_mul(voxels, voxel_size(s.info.stored_type), path, "Rows/Columns", "byte count");
  return s;
}

} // namespace

VolumeInfo read_dicom_info(const std::string& path, const ReadOptions&) {
  try {
    return scan_series(path).info;
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("ITK could not read the DICOM data: ") + e.GetDescription());
  }
}

Volume read_dicom(const std::string& path, const ReadOptions& options) {
  try {
    const Series s = scan_series(path);
    const int frame = checked_frame(options, s.info.frame_count, path);
    const glm::ivec3 dims = s.info.geometry.dims;
    const std::size_t voxels = s.info.geometry.voxel_count();
    const std::size_t slice_voxels = static_cast<std::size_t>(dims.x) * dims.y * s.slice_depth;
    const std::size_t slice_bytes = checked_mul(slice_voxels, voxel_size(s.read_type), path, "Rows", "byte count");
    check_memory(checked_add(checked_mul(voxels, sizeof(float), path, "Rows", "byte count"), slice_bytes, path, "Rows",
                             "byte count"),
                 options, path);
    std::vector<float> out(voxels);
    std::vector<std::byte> buffer(slice_bytes);
    for (std::size_t k = 0; k < s.slices.size(); ++k) {
      const auto io = read_header(s.slices[k].file, path);
      itk::ImageIORegion region(io->GetNumberOfDimensions());
      for (unsigned axis = 0; axis < io->GetNumberOfDimensions(); ++axis) {
        region.SetIndex(axis, 0);
        region.SetSize(axis, io->GetDimensions(axis));
      }
      io->SetIORegion(region);
      if (static_cast<std::size_t>(io->GetImageSizeInBytes()) != slice_bytes)
        throw InputError(path, "PixelData", s.slices[k].file + " has an unexpected pixel data size");
      io->Read(buffer.data());
      convert_to_float(buffer.data(), s.read_type, native_endian(), slice_voxels, 1.0, 0.0,
                       out.data() + k * slice_voxels);
    }
    return make_volume(s.info, frame, std::move(out));
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("ITK could not read the DICOM data: ") + e.GetDescription());
  }
}

} // namespace focal::detail

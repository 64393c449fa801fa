#pragma once
// A MetaImage writer for the reader tests: .mhd/.mha files of the test pattern written by
// ITK's MetaImageIO (every type, rotated, compressed, 4D).
#include <bit>
#include <filesystem>
#include <vector>

#include <itkMetaImageIO.h>

#include "io/volume_files.h"

namespace focal::test {

/// The ITK component type of a voxel type.
inline itk::IOComponentEnum itk_type(VoxelType t) {
  using C = itk::IOComponentEnum;
  switch (t) {
  case VoxelType::uint8: return C::UCHAR;
  case VoxelType::int8: return C::CHAR;
  case VoxelType::uint16: return C::USHORT;
  case VoxelType::int16: return C::SHORT;
  case VoxelType::uint32: return C::UINT;
  case VoxelType::int32: return C::INT;
  case VoxelType::float32: return C::FLOAT;
  case VoxelType::float64: return C::DOUBLE;
  }
  return C::UCHAR;
}

struct MetaSpec {
  glm::ivec3 dims{5, 4, 3};
  int frames = 1;
  VoxelType type = VoxelType::int16;
  bool compress = false;
  glm::dvec3 spacing{1.0}, origin{0.0};
  glm::dmat3 direction{1.0};
};

/// Writes `s` (the test pattern, + frame in frame t) to `path` with ITK's MetaImageIO.
inline std::filesystem::path write_itk(const std::filesystem::path& path, const MetaSpec& s) {
  auto io = itk::MetaImageIO::New();
  const unsigned n = s.frames > 1 ? 4 : 3;
  io->SetNumberOfDimensions(n);
  itk::ImageIORegion region(n);
  for (unsigned a = 0; a < n; ++a) {
    const auto size =
        a < 3 ? static_cast<std::size_t>(s.dims[static_cast<int>(a)]) : static_cast<std::size_t>(s.frames);
    io->SetDimensions(a, size);
    region.SetSize(a, size);
    io->SetSpacing(a, a < 3 ? s.spacing[static_cast<int>(a)] : 1.0);
    io->SetOrigin(a, a < 3 ? s.origin[static_cast<int>(a)] : 0.0);
    std::vector<double> column(n, 0.0);
    for (unsigned r = 0; r < n; ++r)
      column[r] = (a < 3 && r < 3) ? s.direction[static_cast<int>(a)][static_cast<int>(r)] : (a == r ? 1.0 : 0.0);
    io->SetDirection(a, column);
  }
  io->SetComponentType(itk_type(s.type));
  io->SetPixelType(itk::IOPixelEnum::SCALAR);
  io->SetNumberOfComponents(1);
  io->SetUseCompression(s.compress);
  io->SetFileName(path.string());
  io->SetIORegion(region);
  const auto bytes = pattern_bytes(s.dims, s.type,
                                   std::endian::native == std::endian::little ? Endian::little : Endian::big, s.frames);
  io->WriteImageInformation();
  io->Write(bytes.data());
  return path;
}

} // namespace focal::test

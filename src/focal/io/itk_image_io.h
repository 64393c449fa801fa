#pragma once
// The thin layer over ITK's ImageIO classes (NrrdImageIO, NiftiImageIO, MetaImageIO),
// instantiated explicitly — no factory registration. ITK headers stay in the .cpp so
// nothing else in focal sees them; itk::ExceptionObject becomes InputError here.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <focal/io/volume_reader.h>

namespace focal::detail {

enum class ItkFormat { nrrd, nifti, metaimage };

/// What ITK's ReadImageInformation reports, in ITK's conventions: geometry in LPS for
/// NIfTI and NRRD with a declared RAS space; MetaImage as written.
struct ItkHeader {
  int dimensions = 0;                ///< ImageIO's GetNumberOfDimensions
  std::array<std::size_t, 4> size{}; ///< axes past `dimensions` are 1
  glm::dvec3 spacing{1.0}, origin{0.0};
  glm::dmat3 direction{1.0};              ///< columns: GetDirection(0..2)
  VoxelType component = VoxelType::uint8; ///< type ITK's Read() writes (after its own rescale)
  int components = 1;
};

/// Runs ReadImageInformation on `path`; multi-component pixels and types focal cannot
/// hold (64-bit integers, long double, complex) are InputErrors.
ItkHeader itk_read_header(ItkFormat format, const std::string& path);

/// Reads frame `frame` (4th axis). A single frame of a type VoxelBuffer keeps is read by
/// ITK straight into the buffer; otherwise ITK's buffer holds every frame in
/// `header.component` beside the frame's buffer. Checked against the memory cap first.
VoxelBuffer itk_read_frame(ItkFormat format, const std::string& path, const ItkHeader& header, int frame,
                           const ReadOptions& options);

} // namespace focal::detail

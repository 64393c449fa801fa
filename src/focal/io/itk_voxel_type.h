#pragma once
// ITK's pixel component types as focal voxel types; for the readers that talk to ITK
// directly (itk_image_io.cpp, dicom_reader.cpp). Includes ITK: keep it out of public headers.
#include <optional>

#include <itkImageIOBase.h>

#include <focal/volume/voxel_type.h>

namespace focal::detail {

/// The voxel type of an ITK component type; nullopt for types focal does not read.
std::optional<VoxelType> to_voxel_type(itk::IOComponentEnum component);

} // namespace focal::detail

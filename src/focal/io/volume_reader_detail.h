#pragma once
// Internals shared by the per-format readers (one .cpp per format) and the format table in
// volume_formats.cpp. Every reader validates its header with these before allocating.
#include <string>
#include <vector>

#include <focal/io/volume_reader.h>

namespace focal::detail {

/// Spacing must be finite and > 0 on every axis: InputError(source, location, ...).
void validate_spacing(const glm::dvec3& spacing, const std::string& source, const std::string& location);
/// Origin finite; direction finite with linearly independent columns.
void validate_placement(const glm::dvec3& origin, const glm::dmat3& direction, const std::string& source,
                        const std::string& location);
/// Checks options.frame against the file's frame count; returns it.
int checked_frame(const ReadOptions& options, int frame_count, const std::string& source);

/// Builds the Volume from a header and one decoded frame (float data units); read_volume
/// computes its range.
Volume make_volume(const VolumeInfo& info, int frame, VoxelBuffer voxels);

// Per-format entry points (the table in volume_formats.cpp lists them). Each info function
// reads only the header (and checks that the voxel bytes are present); each read function
// also decodes one frame.
VolumeInfo read_nrrd_info(const std::string& path, const ReadOptions& options);
Volume read_nrrd(const std::string& path, const ReadOptions& options);
VolumeInfo read_nifti_info(const std::string& path, const ReadOptions& options);
Volume read_nifti(const std::string& path, const ReadOptions& options);
VolumeInfo read_metaimage_info(const std::string& path, const ReadOptions& options);
Volume read_metaimage(const std::string& path, const ReadOptions& options);
VolumeInfo read_dicom_info(const std::string& path, const ReadOptions& options);
Volume read_dicom(const std::string& path, const ReadOptions& options);
VolumeInfo read_raw_info(const std::string& path, const ReadOptions& options);
Volume read_raw(const std::string& path, const ReadOptions& options);

} // namespace focal::detail

#pragma once
// The volume model (docs/design.md §1): a 3D scalar grid in data units with its geometry.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <focal/volume/voxel_buffer.h>
#include <focal/volume/voxel_type.h>

namespace focal {

/// Where the grid sits in world space: voxel (i,j,k) is at origin + D·((i,j,k)∘spacing).
struct VolumeGeometry {
  glm::ivec3 dims{0};
  glm::dvec3 spacing{1.0};
  glm::dvec3 origin{0.0};
  glm::dmat3 direction{1.0}; ///< columns: world directions of the index axes i, j, k

  std::size_t voxel_count() const;
  glm::dvec3 index_to_world(glm::dvec3 ijk) const;
  glm::dvec3 world_to_index(glm::dvec3 world) const;
  /// The 8 corners of the box spanned by the voxel centres, in world space.
  std::array<glm::dvec3, 8> world_corners() const;
  glm::dvec3 world_center() const;
  double min_spacing() const;
};

/// What a cache of data derived from a volume keys on: the voxels' id (VoxelBuffer::id) and
/// the geometry the derived data depends on.
struct VolumeKey {
  std::uint64_t voxels = 0;
  glm::ivec3 dims{0};
  glm::dvec3 spacing{0.0};
  bool operator==(const VolumeKey&) const = default;
};

struct ValueRange {
  double min = 0.0;
  double max = 0.0;
};

/// A 3D frame of scalar data in data units, stored as the file stores it (VoxelBuffer:
/// value = stored·scale + offset), x fastest, then y, then z.
struct Volume {
  VolumeGeometry geometry;
  VoxelBuffer voxels;
  ValueRange range;                           ///< over finite voxels
  VoxelType stored_type = VoxelType::float32; ///< the type in the file
  std::string format;                         ///< "NRRD", "NIfTI-1", "MetaImage", "DICOM", "raw", "procedural"
  std::string path;
  int frame = 0;       ///< index of this frame in a time series
  int frame_count = 1; ///< frames in the file (4D files)

  const glm::ivec3& dims() const { return geometry.dims; }
  /// Changes whenever the voxels can have changed (every frame of a time series has its own).
  std::uint64_t id() const { return voxels.id(); }
  VolumeKey key() const { return {voxels.id(), geometry.dims, geometry.spacing}; }
  /// Voxel (i,j,k) in data units.
  float at(int i, int j, int k) const {
    return voxels.value((static_cast<std::size_t>(k) * geometry.dims.y + j) * geometry.dims.x + i);
  }
  /// Recomputes `range` over finite voxels (NaN/Inf are ignored).
  void update_range();
};

} // namespace focal

#pragma once
// Two frames of a time series for the cache tests: the same size, a ball of value 1 at a
// different place in each, written into the SAME voxel buffer, as a player that reuses its
// frame buffer does (so the buffer address and size cannot tell the frames apart).
#include <focal/core/image.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal::test {

/// A 32³ float volume of 1 mm voxels holding a ball of radius 5 around voxel `centre`.
Volume blob_frame(glm::ivec3 centre);

/// Writes frame `centre` into `volume`'s own buffer (same address, same size).
void write_blob_frame(Volume& volume, glm::ivec3 centre);

/// The ball's two positions: the left and the right half of the volume.
inline constexpr glm::ivec3 k_blob_left{8, 16, 16}, k_blob_right{24, 16, 16};

/// A scene looking down −z at such a frame, 32×32 pixels: an opaque, Phong-shaded ball with
/// precomputed gradients (so both CPU caches, the min/max grid and the gradient field, and the
/// GL textures are used).
Scene blob_scene(const Volume& volume);

/// Summed α over image columns [x0, x1).
double alpha_in_columns(const Image& image, int x0, int x1);

} // namespace focal::test

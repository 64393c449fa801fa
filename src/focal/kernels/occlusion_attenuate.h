#pragma once
// Directional occlusion applied to a traversal's samples (docs/design.md §2.1): each sample's
// colour scaled by 1 − strength·(1 − O), O read bilinearly from its slice's stored 8-bit plane.
#include <cstdint>

#include <glm/vec4.hpp>

namespace focal {

/// An 8-bit occlusion plane (255 = 1) of width × height texels; pixel (x, y) reads it at the
/// texel coordinates ((x, y) − origin)·inv, edges clamped.
struct OcclusionPlane {
  const std::uint8_t* texels = nullptr;
  int width = 0, height = 0;
  float origin = 0.0f, inv = 1.0f;
};

/// Scales the colour of the premultiplied samples rgba[0, count), pixels [x0, x0 + count) of
/// pixel row y, by the occlusion factor 1 − strength·(1 − O); α stays. The factor is linear in
/// O, so the row's two texel rows are blended into factors once per texel column, and each
/// sample takes the blend of two of those (the SIMD kernel skips vectors without opacity: a
/// premultiplied sample without it has no colour to scale).
void attenuate_row(const OcclusionPlane& plane, int y, int x0, int count, float strength, glm::vec4* rgba);

} // namespace focal

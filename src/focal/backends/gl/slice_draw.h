#pragma once
// What the GL backend draws of one slice (gl_renderer.cpp): its rectangle, the tiles it draws
// with the full shader and with the blur-only one, a separable blur's x pass, and under a
// tilted plane its u_tilted; with the small helpers that plan them.
#include <cmath>
#include <vector>

#include <glm/vec4.hpp>

#include <focal/backends/gl/geometry_batch.h>
#include <focal/backends/gl/occupied_tiles.h>
#include <focal/backends/gl/shader_shared.h>
#include <focal/frame/pixel_rect.h>
#include <focal/frame/slicing.h>

namespace focal::gl {

// One slice to draw: its index k, the rectangle of its footprint dilated by rho_k, the
// geometry to draw and, under a tilted plane, its u_tilted for the set it is drawn in.
// `blend`: a slice that blurs nothing (no DOF, or radius 0), composited by blending over
// its occupied tiles (`tiles`). A blurring slice draws `tiles` with the full shader and
// `blur_tiles`, where no sample is visible, with the blur-only one; under a tilted plane
// `tiles` is its dilated footprint polygon. A DOF set draws it at resolution level `level`
// (SliceFilters::level): its rectangle, geometry and uniform block are in that level's pixels.
struct SliceDraw {
  int k = 0;
  int level = 0;
  PixelRect rect;
  VertexRange tiles, blur_tiles;
  PixelRect drawn;    // bounds of the geometry
  VertexRange x_pass; // a separable blur's x pass (empty: the one-pass filter)
  bool separable = false;
  glm::vec4 tilted{0.0f};
  float tilted_owed = 0.0f; // side * 1/z of the slice a calibrated blur's variance is owed to
  bool blend = false;
};

// Per slice of a frame, in plan order: what it draws, its footprint and its uniform block.
struct FrameDraws {
  std::vector<SliceDraw> draws;
  std::vector<SliceFootprint> footprints;
  std::vector<shared::SliceUniforms> blocks;
};

// The blur of a buffer that is zero outside a region is zero outside that region grown by
// the filter's reach: taps at most r (1 - 1/n) away, each reading texels up to 1 pixel on.
inline int blur_reach(double radius) { return static_cast<int>(std::ceil(radius)) + 1; }

inline PixelRect bounds_of(const std::vector<PixelRect>& rects) {
  PixelRect b;
  for (const PixelRect& r : rects) b = unite(b, r);
  return b;
}

inline SliceAffine affine_of(const shared::SliceUniforms& u) {
  return {glm::dvec3(u.index_origin), glm::dvec3(u.index_dx), glm::dvec3(u.index_dy), glm::dvec3(u.front_origin),
          u.front_origin.w};
}

} // namespace focal::gl

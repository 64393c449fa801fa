#pragma once
// What the GL backend draws of a frame, planned on the CPU before any GL pass (gl_renderer.cpp
// runs the passes): each slice's uniform block, and per set the slices in drawing order with
// the tiles they draw (occupied, blur-only, not culled) at their resolution level, their
// separable x pass, and under a tilted plane their footprint polygons. The geometry goes into one GeometryBatch.
#include <vector>

#include <focal/backends/gl/geometry_batch.h>
#include <focal/backends/gl/shader_shared.h>
#include <focal/backends/gl/slice_draw.h>
#include <focal/camera/camera.h>

namespace focal {
struct FrameSetup;
struct Volume;
class OccupancyGrid;
} // namespace focal

namespace focal::gl {

class OccupiedTiles;

struct GlFramePlan {
  /// The views of the resolution levels the DOF sets draw at: [0] the frame's, [L] it halved
  /// L times (View::halved), up to the coarsest level a slice uses (docs/design.md §4, "Levels")
  std::vector<View> levels;
  std::vector<shared::SliceUniforms> blocks; ///< per slice, plan order, each at its slice's level
  std::vector<SliceDraw> back;               ///< DOF: the back set, far to near; empty without DOF
  std::vector<SliceDraw> front;              ///< the front set, near to far; without DOF every slice
};

/// Whether a slice's filter (grid n, radius in pixels) runs as an x pass and a y pass of 2n
/// fetches each rather than in one pass of 4n² fetches: worth the second pass for the
/// general grid, not for the n = 2 sub-pixel filter that slice.frag computes from 9 texels.
bool separable_filter(const FrameSetup& frame, double radius);

class FramePlanner {
public:
  /// Plans `frame` on `volume`, whose visible macro cells are `occupancy` (`occupied` in tiles);
  /// clears `geometry` and appends the frame's geometry to it (not uploaded).
  GlFramePlan plan(const FrameSetup& frame, const Volume& volume, const OccupancyGrid& occupancy,
                   const OccupiedTiles& occupied, GeometryBatch& geometry);

private:
  std::vector<float> m_segment_lengths; ///< the culling pre-pass's, per pixel
};

} // namespace focal::gl

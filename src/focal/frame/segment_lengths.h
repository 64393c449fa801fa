#pragma once
// The per-pixel segment length of the slice traversals (docs/design.md §3).
#include <vector>

#include <focal/frame/frame_setup.h>

namespace focal {

/// ℓ_p = Δ·|dir_p| for every pixel, row-major into `seg` (resized); returns it.
const std::vector<float>& segment_lengths(const FrameSetup& frame, std::vector<float>& seg);

/// The same for `view` (a coarser level of the frame's, View::halved) and slice distance Δ.
const std::vector<float>& segment_lengths(const View& view, double delta, std::vector<float>& seg);

} // namespace focal

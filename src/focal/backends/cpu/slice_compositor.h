#pragma once
// The slice traversals of the CPU backend: plain front-to-back (docs/design.md §3) and the
// paper's two-set depth-of-field traversal with incremental filtering (docs/design.md §4–5).
#include <focal/core/image.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/sample_shader.h>

namespace focal::cpu {

/// Front to back over every slice with early termination at α ≥ k_early_termination_alpha (1 − 1/1024).
Image composite_no_dof(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry);

/// Back set far→near into the eye buffer, front set near→far into the intermediate
/// buffer, each slice blurring the buffer with its grid over its dilated footprint;
/// returns intermediate over eye. With frame.cull_occluded, back-set samples behind what the
/// back set makes opaque are skipped (kernels/back_set_culling.h: exact within its bound).
Image composite_dof(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry);

/// The same under a tilted plane of focus (frame.tilted_filters()): each slice's samples split between
/// the sets along a line, the blur radius varying across the image (tilted_compositor.cpp).
Image composite_dof_tilted(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry);

} // namespace focal::cpu

#pragma once
// Transfer-function editors (ImGui): 1D control points over the value histogram, 2D
// primitives over the value × |∇v| histogram. Edits the scene's TransferFunction in place.
#include <focal/volume/transfer_function.h>

#include "volume_histogram.h"

namespace focal::view {

/// What the editors remember between frames.
struct TfEditorState {
  int selected_point = -1;     ///< 1D
  int selected_primitive = -1; ///< 2D
  int drag_handle = 0;         ///< 2D: 0 none, 1 centre, 2 size
  bool dragging = false;
  float alpha_axis = 1.0f; ///< 1D: top of the opacity axis (small opacities need zoom)
};

/// The 1D/2D switch and the active editor. Returns true when `tf` changed.
/// 1D: left click adds a point (or picks one), drag moves it, right click deletes it.
/// 2D: drag a primitive's centre or its corner handle, right click deletes it.
bool edit_transfer_function(TransferFunction& tf, const VolumeHistogram& histogram, TfEditorState& state);

/// 1D editor alone.
bool edit_tf_1d(TransferFunction1D& tf, const VolumeHistogram& histogram, TfEditorState& state);
/// 2D editor alone.
bool edit_tf_2d(TransferFunction2D& tf, const VolumeHistogram& histogram, TfEditorState& state);

} // namespace focal::view

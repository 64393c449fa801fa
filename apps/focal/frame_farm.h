#pragma once
// Hands the frames of an animation to the ranks of a parallel run and collects them in
// order (docs/animation.md "Frame-parallel rendering (MPI)"). Rank 0 keeps every other rank two
// frames ahead, renders frames itself between messages, and hands each finished image to
// the writer in frame order; so frames of different cost balance themselves. A worker gets
// a frame's whole scene as JSON text and loads only the volumes those scenes name. The
// images are the same bytes whatever the number of ranks: every frame is rendered from the
// same scene text by the same deterministic renderer.
#include <functional>
#include <string>
#include <vector>

#include <focal/core/image.h>

#include "parallel_run.h"

namespace focal::app {

/// A rendered frame and what it cost.
struct FrameImage {
  Image image;
  double render_ms = 0.0;
};

/// The scene of a frame, as the text every rank renders from.
using FrameText = std::function<std::string(int frame)>;
/// Renders a frame's text (on any rank).
using RenderText = std::function<FrameImage(const std::string& text)>;
/// Receives the frames in order (rank 0 only).
using WriteFrame = std::function<void(int frame, const FrameImage& image)>;

/// Rank 0 (or a single process): renders `frames` and writes them in order. A failure on
/// another rank is rethrown here as std::runtime_error naming the rank and the frame.
void farm_frames(const ParallelRun& run, const std::vector<int>& frames, const FrameText& text_of,
                 const RenderText& render, const WriteFrame& write);

/// Every other rank: renders what rank 0 sends until it says stop.
void serve_frames(const ParallelRun& run, const RenderText& render);

} // namespace focal::app

#pragma once
// Where the frames of an animation go: a video through ffmpeg (video_encoder.h) or numbered
// PNG/EXR files (image_sequence.h), by the target's name. `focal animate -o` and the Python
// module's focal.animate(output=) write through it.
#include <memory>
#include <string>
#include <vector>

#include <focal/animation/video_encoder.h>
#include <focal/core/image.h>

namespace focal {

class FrameOutput {
public:
  /// Checks `target` (a video path, or a pattern with one frame field ending in .png or .exr)
  /// and, for a video, that ffmpeg exists, before any frame is rendered. Errors are
  /// InputErrors naming `source` and `option` (the CLI: "command line", "-o").
  FrameOutput(std::string target, double fps, std::string source = "command line", std::string option = "-o");
  bool video() const { return m_video; }
  /// The file frame `frame` goes to (the video itself for a video).
  std::string path_of(int frame) const;

  /// Writes frame `frame`, a finished image (post_process.h finish_image): its image file, or
  /// the video's next frame (every frame of a video has the first frame's size). Makes
  /// missing folders.
  void write(int frame, const Image& image);
  /// Removes the hidden partial files (stale_partials.h) that interrupted runs into this
  /// target left and whose process no longer runs: the video's, or, for an image sequence,
  /// those of image files with its extension in the folder of its frames. Returns their paths.
  std::vector<std::string> remove_stale_partials() const;

  /// Finishes the video (VideoEncoder::finish); nothing for image files. A video that was not
  /// finished is removed when the FrameOutput goes.
  void finish();

private:
  std::string m_target, m_source, m_option;
  double m_fps;
  bool m_video = false;
  std::unique_ptr<VideoEncoder> m_encoder;
};

} // namespace focal

#pragma once
// Video through the ffmpeg program: frames are piped to `ffmpeg -f rawvideo` as 8-bit sRGB
// RGB and encoded as H.264 (CRF 18, yuv420p, so every player opens it) or, for .webm, VP9.
// The video is written to a hidden file beside the target and renamed when ffmpeg has
// finished without error, so an interrupted or failed run never leaves a file that looks
// complete (docs/animation.md "Video").
#include <cstdio>
#include <optional>
#include <string>

#include <sys/types.h>

#include <focal/core/image.h>

namespace focal {

/// Whether `path` names a video (.mp4, .mov, .mkv: H.264; .webm: VP9) rather than images.
bool is_video_path(const std::string& path);

/// The ffmpeg program: $FOCAL_FFMPEG when set, else `ffmpeg` on PATH; nullopt when absent.
std::optional<std::string> find_ffmpeg();

/// find_ffmpeg(), or a std::runtime_error for `output` saying that video needs ffmpeg and
/// that image sequences work without it.
std::string require_ffmpeg(const std::string& output);

class VideoEncoder {
public:
  /// Starts ffmpeg for a `width`×`height` video at `fps`. Throws std::runtime_error when
  /// ffmpeg is missing (the message says image sequences work without it) or cannot start.
  VideoEncoder(std::string path, int width, int height, double fps);
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;
  /// Stops ffmpeg and removes the unfinished file unless finish() succeeded.
  ~VideoEncoder();

  /// Appends a frame (`width`×`height`, 3 channels).
  void write(const Image8& rgb);
  /// Closes the pipe, waits for ffmpeg and renames the file into place; throws when ffmpeg
  /// failed (its last messages are in the error).
  void finish();

  int width() const { return m_width; }
  int height() const { return m_height; }

private:
  std::string m_path, m_temp, m_log;
  int m_width, m_height;
  pid_t m_pid = -1;
  int m_pipe = -1;
  bool m_finished = false;

  int wait_for_ffmpeg();
};

} // namespace focal

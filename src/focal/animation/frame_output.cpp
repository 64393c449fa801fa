#include <focal/animation/frame_output.h>

#include <filesystem>

#include <fmt/format.h>

#include <focal/animation/image_sequence.h>
#include <focal/animation/stale_partials.h>
#include <focal/core/error.h>
#include <focal/io/image_io.h>

namespace focal {

namespace fs = std::filesystem;

FrameOutput::FrameOutput(std::string target, double fps, std::string source, std::string option)
    : m_target(std::move(target)), m_source(std::move(source)), m_option(std::move(option)), m_fps(fps) {
  m_video = is_video_path(m_target);
  if (!m_video) { // a pattern with a frame field, for PNG or EXR
    const std::string ext = fs::path(path_of(0)).extension().string();
    if (ext != ".png" && ext != ".exr")
      throw InputError(
          m_source, m_option,
          fmt::format("\"{}\": image sequences are .png or .exr, videos .mp4, .webm, .mov or .mkv", m_target));
  }
  if (m_video) require_ffmpeg(m_target);
}

std::string FrameOutput::path_of(int frame) const {
  if (m_video) return m_target;
  try {
    return image_sequence_path(m_target, frame, m_option);
  } catch (const InputError& e) {
    throw InputError(m_source, e.location(), e.message());
  }
}

void FrameOutput::write(int frame, const Image& image) {
  if (!m_video) {
    const fs::path path = path_of(frame);
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    write_image(path.string(), image);
    return;
  }
  if (!m_encoder) {
    const fs::path path(m_target);
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    m_encoder = std::make_unique<VideoEncoder>(m_target, image.width, image.height, m_fps);
  }
  if (image.width != m_encoder->width() || image.height != m_encoder->height())
    throw InputError(m_source, m_option,
                     fmt::format("frame {} is {}x{}, the video's first frame {}x{}: a video needs one size", frame,
                                 image.width, image.height, m_encoder->width(), m_encoder->height()));
  m_encoder->write(to_srgb8_rgb(image));
}

std::vector<std::string> FrameOutput::remove_stale_partials() const {
  const fs::path first = path_of(0);
  const fs::path folder = first.has_parent_path() ? first.parent_path() : fs::path(".");
  if (m_video) {
    const std::string name = first.filename().string();
    return focal::remove_stale_partials(folder, [&](const std::string& target) { return target == name; });
  }
  const std::string ext = first.extension().string();
  return focal::remove_stale_partials(folder,
                                      [&](const std::string& target) { return fs::path(target).extension() == ext; });
}

void FrameOutput::finish() {
  if (m_encoder) m_encoder->finish();
}

} // namespace focal

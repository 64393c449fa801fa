#include <focal/animation/video_encoder.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <focal/core/check.h>

extern char** environ;

namespace focal {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool is_executable(const fs::path& p) { return ::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p); }

std::string tail_of_file(const std::string& path, std::size_t max_chars) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text.size() > max_chars ? "…" + text.substr(text.size() - max_chars) : text;
}

} // namespace

bool is_video_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".mp4" || ext == ".mov" || ext == ".mkv" || ext == ".webm";
}

std::optional<std::string> find_ffmpeg() {
  if (const char* forced = std::getenv("FOCAL_FFMPEG"); forced && *forced) {
    if (is_executable(forced)) return std::string(forced);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "ffmpeg";
    if (is_executable(candidate)) return candidate.string();
  }
  return std::nullopt;
}

std::string require_ffmpeg(const std::string& output) {
  if (auto ffmpeg = find_ffmpeg()) return *ffmpeg;
  throw std::runtime_error(fmt::format(
      "{}: video output needs the ffmpeg program, which is not on PATH (Debian: apt-get install ffmpeg; or set "
      "FOCAL_FFMPEG); image sequences need no ffmpeg: -o frames/%04d.png or frames/%04d.exr",
      output));
}

VideoEncoder::VideoEncoder(std::string path, int width, int height, double fps)
    : m_path(std::move(path)), m_width(width), m_height(height) {
  const std::string ffmpeg = require_ffmpeg(m_path);
  const fs::path target(m_path);
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  m_temp = (dir / fmt::format(".{}.partial-{}", target.filename().string(), static_cast<long>(::getpid()))).string();
  m_log = m_temp + ".log";
  const bool webm = lower_extension(m_path) == ".webm";
  const std::string ext = lower_extension(m_path);
  const std::string container = webm ? "webm" : ext == ".mkv" ? "matroska" : ext == ".mov" ? "mov" : "mp4";
  std::vector<std::string> args = {ffmpeg, "-hide_banner", "-nostdin", "-loglevel", "error", "-y", "-f", "rawvideo",
                                   "-pix_fmt", "rgb24", "-s", fmt::format("{}x{}", width, height), "-framerate",
                                   fmt::format("{}", fps), "-i", "-",
                                   // yuv420p needs even sizes: pad odd ones by a row or column
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"};
  // A fixed encoder thread count: x264 picks one from the cores it may use (fewer under
  // mpirun's core binding), and its bitstream and header depend on it; fixed, the same frames
  // give the same file on any machine and for any number of ranks.
  if (webm) {
    for (const char* a : {"-c:v", "libvpx-vp9", "-crf", "32", "-b:v", "0", "-pix_fmt", "yuv420p", "-threads", "8"})
      args.emplace_back(a);
  } else {
    for (const char* a : {"-c:v", "libx264", "-crf", "18", "-preset", "medium", "-pix_fmt", "yuv420p", "-threads", "8"})
      args.emplace_back(a);
    if (container == "mp4" || container == "mov") {
      args.emplace_back("-movflags");
      args.emplace_back("+faststart");
    }
  }
  args.insert(args.end(), {"-f", container, m_temp});

  int fds[2];
  if (::pipe(fds) != 0)
    throw std::runtime_error(fmt::format("{}: cannot make a pipe: {}", m_path, std::strerror(errno)));
  ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, m_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&m_pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    m_pid = -1;
    throw std::runtime_error(fmt::format("{}: cannot start {}: {}", m_path, ffmpeg, std::strerror(rc)));
  }
  m_pipe = fds[1];
  // a dying ffmpeg must turn into an error from write(), not a SIGPIPE that kills focal
  std::signal(SIGPIPE, SIG_IGN);
}

VideoEncoder::~VideoEncoder() {
  if (m_pipe >= 0) ::close(m_pipe);
  if (m_pid > 0) {
    if (!m_finished) ::kill(m_pid, SIGTERM);
    wait_for_ffmpeg();
  }
  std::error_code ignored;
  if (!m_finished) fs::remove(m_temp, ignored);
  fs::remove(m_log, ignored);
}

int VideoEncoder::wait_for_ffmpeg() {
  int status = 0;
  while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {
  }
  m_pid = -1;
  return status;
}

void VideoEncoder::write(const Image8& rgb) {
  FOCAL_CHECK(rgb.channels == 3 && rgb.width == m_width && rgb.height == m_height);
  FOCAL_CHECK(m_pipe >= 0);
  const std::uint8_t* data = rgb.data.data();
  std::size_t left = rgb.data.size();
  while (left > 0) {
    const ssize_t n = ::write(m_pipe, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(m_pipe);
      m_pipe = -1;
      const int status = wait_for_ffmpeg();
      throw std::runtime_error(fmt::format("{}: ffmpeg stopped (exit status {}): {}", m_path,
                                           WIFEXITED(status) ? WEXITSTATUS(status) : -1, tail_of_file(m_log, 600)));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

void VideoEncoder::finish() {
  FOCAL_CHECK(m_pipe >= 0);
  ::close(m_pipe);
  m_pipe = -1;
  const int status = wait_for_ffmpeg();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(fmt::format("{}: ffmpeg failed (exit status {}): {}", m_path,
                                         WIFEXITED(status) ? WEXITSTATUS(status) : -1, tail_of_file(m_log, 600)));
  std::error_code ec;
  fs::rename(m_temp, m_path, ec);
  if (ec)
    throw std::runtime_error(fmt::format("{}: cannot move the finished video into place: {}", m_path, ec.message()));
  m_finished = true;
}

} // namespace focal

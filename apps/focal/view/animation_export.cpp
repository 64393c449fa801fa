#include "animation_export.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

extern char** environ;

namespace focal::view {

namespace {

// The last non-empty line of a file.
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line.find_first_not_of(" \r") != std::string::npos) last = line;
  return last;
}

} // namespace

AnimationExport::~AnimationExport() {
  if (m_pid > 0) {
    ::kill(m_pid, SIGTERM);
    ::waitpid(m_pid, nullptr, 0);
  }
}

void AnimationExport::start(const std::string& animation, const std::string& output) {
  if (running()) throw std::runtime_error("an export is running already");
  m_output = output;
  m_log = (std::filesystem::temp_directory_path() / fmt::format("focal-export-{}.log", ::getpid())).string();
  std::vector<std::string> args = {"/proc/self/exe", "animate", animation, "-o", output, "--progress-lines"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, m_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  const int rc = ::posix_spawn(&m_pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    m_pid = -1;
    throw std::runtime_error(fmt::format("cannot start focal animate: {}", std::strerror(rc)));
  }
}

double AnimationExport::progress() const {
  int done = 0, total = 0;
  if (std::sscanf(last_line(m_log).c_str(), "frame %d/%d", &done, &total) == 2 && total > 0)
    return static_cast<double>(done) / total;
  return 0.0;
}

std::optional<AnimationExport::Result> AnimationExport::poll() {
  if (m_pid <= 0) return std::nullopt;
  int status = 0;
  if (::waitpid(m_pid, &status, WNOHANG) == 0) return std::nullopt;
  m_pid = -1;
  std::string message = last_line(m_log);
  std::error_code ignored;
  std::filesystem::remove(m_log, ignored);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
    return Result{true, message.empty() ? "wrote " + m_output : message};
  return Result{false, message.empty() ? std::string("focal animate failed") : message};
}

} // namespace focal::view

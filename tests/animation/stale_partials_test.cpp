// Partial files of interrupted runs: recognised by name, removed when their writer is gone.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <focal/animation/stale_partials.h>

#include "support/test_data.h"

namespace focal {

namespace {

namespace fs = std::filesystem;

// The id of a process that has exited and been reaped: no process has it (until the system
// hands it out again, which takes a whole cycle of process ids).
long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

void touch(const fs::path& p) { std::ofstream(p) << "partial"; }

} // namespace

TEST(StalePartials, ParsesTheWritersNames) {
  const auto video = parse_partial_name(".out.mp4.partial-1234");
  ASSERT_TRUE(video);
  EXPECT_EQ(video->target, "out.mp4");
  EXPECT_EQ(video->pid, 1234);
  const auto log = parse_partial_name(".out.mp4.partial-77.log");
  ASSERT_TRUE(log);
  EXPECT_EQ(log->target, "out.mp4");
  EXPECT_EQ(log->pid, 77);
  const auto image = parse_partial_name(".0004.png.tmp-4321-12");
  ASSERT_TRUE(image);
  EXPECT_EQ(image->target, "0004.png");
  EXPECT_EQ(image->pid, 4321);
}

TEST(StalePartials, IgnoresOtherNames) {
  for (const char* name : {"0004.png", ".hidden", "out.mp4.partial-12", ".out.mp4.partial-", ".out.mp4.partial-12a",
                           ".out.mp4.partial-12.txt", ".x.png.tmp-12", ".x.png.tmp-12-", ".x.png.tmp-a-1",
                           ".partial-12", ".x.partial-0", ".x.partial-12345678901"})
    EXPECT_FALSE(parse_partial_name(name)) << name;
}

TEST(StalePartials, RemovesTheFilesOfDeadWritersOnly) {
  const fs::path dir = test::temp_dir("partials");
  const long dead = dead_pid();
  const long live = ::getpid();
  const std::string d = std::to_string(dead), l = std::to_string(live);
  for (const std::string& name : {".out.mp4.partial-" + d, ".out.mp4.partial-" + d + ".log", ".out.mp4.partial-" + l,
                                  ".other.mp4.partial-" + d, std::string("out.mp4")})
    touch(dir / name);
  const auto removed = remove_stale_partials(dir, [](const std::string& target) { return target == "out.mp4"; });
  EXPECT_EQ(removed, (std::vector<std::string>{(dir / (".out.mp4.partial-" + d)).string(),
                                               (dir / (".out.mp4.partial-" + d + ".log")).string()}));
  EXPECT_TRUE(fs::exists(dir / (".out.mp4.partial-" + l))) << "its writer still runs";
  EXPECT_TRUE(fs::exists(dir / (".other.mp4.partial-" + d))) << "another target's";
  EXPECT_TRUE(fs::exists(dir / "out.mp4"));
}

TEST(StalePartials, MissingFolderHasNone) {
  EXPECT_TRUE(
      remove_stale_partials(test::temp_dir("partials") / "absent", [](const std::string&) { return true; }).empty());
}

} // namespace focal

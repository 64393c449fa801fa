// The script runner against a fake viewer: steps call the commands in order, steps that need
// a finished image wait for idle, waits time out, and failures name the step's line.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <focal/core/error.h>

#include "view/script.h"
#include "view/script_runner.h"
#include "view/script_target.h"

namespace focal::view {

namespace {

// Records each command as a line ("orbit 10 -5"); its state is set by the test.
class FakeViewer final : public ScriptTarget {
public:
  std::vector<std::string> calls;
  bool is_ready = true, is_opening = false, is_idle = true, is_exporting = false;
  std::optional<std::string> fail, export_failure;
  int frame = 0;
  double depth = 100.0;
  std::string header = "cpu  96x96  12.0 ms render";
  bool focal_plane_shown = false, autofocus = false, click_hits = true, set_throws = false;

  bool ready() const override { return is_ready; }
  bool opening() const override { return is_opening; }
  bool idle() const override { return is_idle; }
  std::optional<std::string> failure() const override { return fail; }
  int current_frame() const override { return frame; }
  glm::ivec2 image_size() const override { return {96, 64}; }
  double focus_depth() const override { return depth; }
  std::string header_text() const override { return header; }
  bool exporting() const override { return is_exporting; }
  std::optional<std::string> export_error() const override { return export_failure; }

  void orbit(double yaw, double pitch) override { record(fmt::format("orbit {} {}", yaw, pitch)); }
  void pan(glm::dvec2 px) override { record(fmt::format("pan {} {}", px.x, px.y)); }
  void zoom(double f) override { record(fmt::format("zoom {}", f)); }
  void reset_camera() override { record("reset"); }
  void standard_view(NamedView v) override { record(fmt::format("view {}", to_string(v))); }
  bool click_focus(glm::dvec2 px) override {
    record(fmt::format("click {} {}", px.x, px.y));
    return click_hits;
  }
  void pick_plane() override { record("pick-plane"); }
  void set_show_focal_plane(bool on) override { focal_plane_shown = on; }
  void set(const std::string& key, const std::string& value) override {
    if (set_throws) throw InputError("--set", key, "must be >= 0, got " + value);
    record("set " + key + "=" + value);
  }
  void set_renderer(const std::string& name) override { record("renderer " + name); }
  void set_autofocus(bool on) override { autofocus = on; }
  void open(const std::string& path) override { record("open " + path); }
  void show_frame(int f) override { record(fmt::format("frame {}", f)); }
  void play(bool on) override { record(on ? "play" : "pause"); }
  void screenshot(const std::string& path) const override { record("screenshot " + path); }
  void save_scene(const std::string& path) const override { record("save-scene " + path); }
  void add_keyframe(double t) override { record(fmt::format("add-keyframe {}", t)); }
  void remove_keyframe(std::size_t i) override { record(fmt::format("remove-keyframe {}", i)); }
  void scrub(double t) override { record(fmt::format("scrub {}", t)); }
  void save_animation(const std::string& path) const override { record("save-animation " + path); }
  void export_animation(const std::string& a, const std::string& o) override { record("export " + a + " " + o); }

private:
  void record(std::string call) const { const_cast<FakeViewer*>(this)->calls.push_back(std::move(call)); }
};

// Advances `runner` up to `frames` times (one per UI frame) until it stops running.
ScriptStatus run_frames(ScriptRunner& runner, FakeViewer& viewer, int frames = 100, double wall = 0.0) {
  ScriptStatus status = ScriptStatus::running;
  for (int i = 0; i < frames && status == ScriptStatus::running; ++i) status = runner.advance(viewer, wall);
  return status;
}

ScriptRunner runner_of(const std::string& text, double timeout = 300.0) {
  return ScriptRunner(parse_script(text, "steps.txt"), timeout);
}

} // namespace

TEST(ScriptRunner, RunsTheCommandsInOrder) {
  FakeViewer v;
  auto runner = runner_of("orbit 10 -5\npan 3 4\nzoom 2\nview left\nreset\nclick 10 20\npick-plane\n"
                          "set dof.R 0.05\nrenderer gl\nplay\npause\nadd-keyframe 1.5\nscrub 0.5\n"
                          "remove-keyframe 0\nsave-animation a.json\nsave-scene s.json\nscreenshot a.png\n");
  ASSERT_EQ(run_frames(runner, v), ScriptStatus::done) << runner.error();
  EXPECT_EQ(v.calls, (std::vector<std::string>{"orbit 10 -5", "pan 3 4", "zoom 2", "view left", "reset", "click 10 20",
                                               "pick-plane", "set dof.R=0.05", "renderer gl", "play", "pause",
                                               "add-keyframe 1.5", "scrub 0.5", "remove-keyframe 0",
                                               "save-animation a.json", "save-scene s.json", "screenshot a.png"}));
}

TEST(ScriptRunner, OnOffStepsSetTheirSwitch) {
  FakeViewer v;
  auto runner = runner_of("show-focal-plane on\nautofocus true\n");
  ASSERT_EQ(run_frames(runner, v), ScriptStatus::done) << runner.error();
  EXPECT_TRUE(v.focal_plane_shown);
  EXPECT_TRUE(v.autofocus);
  auto bad = runner_of("wait-frames 0\nautofocus maybe\n");
  ASSERT_EQ(run_frames(bad, v), ScriptStatus::failed);
  EXPECT_EQ(bad.error(), "steps.txt:2: autofocus: expected on or off, got \"maybe\"");
}

TEST(ScriptRunner, AScreenshotWaitsUntilTheViewerIsIdle) {
  FakeViewer v;
  v.is_idle = false;
  auto runner = runner_of("orbit 1 0\nscreenshot a.png\n");
  EXPECT_EQ(run_frames(runner, v, 5), ScriptStatus::running);
  EXPECT_EQ(v.calls, (std::vector<std::string>{"orbit 1 0"})); // orbit needs no idle
  v.is_idle = true;
  EXPECT_EQ(run_frames(runner, v), ScriptStatus::done);
  EXPECT_EQ(v.calls.back(), "screenshot a.png");
}

TEST(ScriptRunner, NothingRunsBeforeTheSceneIsLoaded) {
  FakeViewer v;
  v.is_ready = false;
  auto runner = runner_of("orbit 1 0\n");
  EXPECT_EQ(run_frames(runner, v, 5), ScriptStatus::running);
  EXPECT_TRUE(v.calls.empty());
  v.is_ready = true;
  v.is_opening = true;
  EXPECT_EQ(run_frames(runner, v, 5), ScriptStatus::running);
  v.is_opening = false;
  EXPECT_EQ(run_frames(runner, v), ScriptStatus::done);
}

TEST(ScriptRunner, WaitFramesLetsThatManyFramesPass) {
  FakeViewer v;
  auto runner = runner_of("wait-frames 3\norbit 1 0\n");
  for (int frame = 0; frame < 3; ++frame) {
    EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::running);
    EXPECT_TRUE(v.calls.empty()) << "frame " << frame;
  }
  EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::done);
  EXPECT_EQ(v.calls.size(), 1u);
}

TEST(ScriptRunner, LoadingStepsLetAFramePass) {
  FakeViewer v;
  auto runner = runner_of("open a.nrrd\nframe 2\nstep\nstep -2\n");
  EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::running);
  EXPECT_EQ(v.calls, (std::vector<std::string>{"open a.nrrd"}));
  v.frame = 2;
  EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::running);
  EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::running);
  EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::running);
  EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::done);
  EXPECT_EQ(v.calls, (std::vector<std::string>{"open a.nrrd", "frame 2", "frame 3", "frame 0"}));
}

TEST(ScriptRunner, ScreenshotWindowHandsTheCaptureToTheLoopOnce) {
  FakeViewer v;
  auto runner = runner_of("screenshot-window w.png\n");
  EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::running);
  EXPECT_EQ(runner.take_window_capture(), std::optional<std::string>("w.png"));
  EXPECT_EQ(runner.take_window_capture(), std::nullopt);
  EXPECT_EQ(runner.advance(v, 0.0), ScriptStatus::done);
}

TEST(ScriptRunner, ExpectationsFailWithTheirLine) {
  FakeViewer v;
  auto depth = runner_of("expect-focus-depth 100 0.5\nexpect-focus-depth 50 1\n");
  ASSERT_EQ(run_frames(depth, v), ScriptStatus::failed);
  EXPECT_EQ(depth.error(), "steps.txt:2: expect-focus-depth: focus depth is 100, expected 50 +- 1");
  auto frame = runner_of("expect-frame 0\nexpect-frame 4\n");
  ASSERT_EQ(run_frames(frame, v), ScriptStatus::failed);
  EXPECT_EQ(frame.error(), "steps.txt:2: expect-frame: frame 0 is shown, expected 4");
  auto header = runner_of("expect-header 96x96  12.0\nexpect-header gl\n");
  ASSERT_EQ(run_frames(header, v), ScriptStatus::failed);
  EXPECT_NE(header.error().find("steps.txt:2: expect-header: the header reads"), std::string::npos) << header.error();
}

TEST(ScriptRunner, AClickOutsideTheImageOrOnEmptySpaceFails) {
  FakeViewer v;
  auto outside = runner_of("click 96 10\n");
  ASSERT_EQ(run_frames(outside, v), ScriptStatus::failed);
  EXPECT_EQ(outside.error(), "steps.txt:1: click: pixel 96,10 is outside the 96x64 image");
  v.click_hits = false;
  auto miss = runner_of("click 5 5\n");
  ASSERT_EQ(run_frames(miss, v), ScriptStatus::failed);
  EXPECT_NE(miss.error().find("nothing to focus on"), std::string::npos) << miss.error();
}

TEST(ScriptRunner, AnUnknownViewNameListsTheViews) {
  FakeViewer v;
  auto runner = runner_of("view sideways\n");
  ASSERT_EQ(run_frames(runner, v), ScriptStatus::failed);
  EXPECT_NE(runner.error().find("expected one of"), std::string::npos) << runner.error();
  EXPECT_NE(runner.error().find("anterior"), std::string::npos) << runner.error();
}

TEST(ScriptRunner, AViewerFailureFailsTheNextStep) {
  FakeViewer v;
  v.fail = "chest.nhdr: cannot open";
  auto runner = runner_of("wait-frames 1\norbit 1 0\n");
  ASSERT_EQ(run_frames(runner, v), ScriptStatus::failed);
  EXPECT_EQ(runner.error(), "steps.txt:2: orbit: chest.nhdr: cannot open");
}

TEST(ScriptRunner, AnErrorOfACommandKeepsItsSource) {
  FakeViewer v;
  v.set_throws = true;
  auto runner = runner_of("set dof.R -1\n");
  ASSERT_EQ(run_frames(runner, v), ScriptStatus::failed);
  EXPECT_EQ(runner.error(), "steps.txt:1: set: --set:dof.R: must be >= 0, got -1");
}

TEST(ScriptRunner, WaitingTimesOut) {
  FakeViewer v;
  v.is_idle = false;
  auto runner = runner_of("wait-idle\n", 10.0);
  EXPECT_EQ(runner.advance(v, 100.0), ScriptStatus::running);
  EXPECT_EQ(runner.advance(v, 109.0), ScriptStatus::running);
  EXPECT_EQ(runner.advance(v, 111.0), ScriptStatus::failed);
  EXPECT_EQ(runner.error(), "steps.txt:1: wait-idle: timed out after 10 s waiting for the viewer to become idle");
}

TEST(ScriptRunner, WaitExportWaitsAndReportsAFailedExport) {
  FakeViewer v;
  v.is_exporting = true;
  auto runner = runner_of("export-animation a.json o.mp4\nwait-export\n");
  EXPECT_EQ(run_frames(runner, v, 5), ScriptStatus::running);
  v.is_exporting = false;
  v.export_failure = "frame 3: out of memory";
  ASSERT_EQ(run_frames(runner, v), ScriptStatus::failed);
  EXPECT_EQ(runner.error(), "steps.txt:2: wait-export: the export failed: frame 3: out of memory");
}

} // namespace focal::view

// focal animate: every frame of an animation file (docs/animation.md) to a video (through
// ffmpeg) or numbered PNG/EXR files, on one process or frame-parallel over MPI ranks.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/animation/animation_file.h>
#include <focal/animation/frame_output.h>
#include <focal/animation/frame_renderer.h>
#include <focal/animation/frame_scene.h>
#include <focal/core/error.h>
#include <focal/frame/renderer.h>
#include <focal/io/scene_file.h>

#include "commands.h"
#include "frame_farm.h"
#include "parallel_run.h"
#include "terminal_progress.h"

namespace focal::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct AnimateOptions {
  std::string input, output, frames, renderer, size;
  std::vector<std::string> sets;
  bool resume = false, quiet = false, progress_lines = false;
};

// "A:B" (inclusive), "A:", ":B" or "N" → the first and last frame, within [0, count).
std::pair<int, int> parse_frame_range(const std::string& text, int count) {
  const auto fail = [&](const std::string& why) { throw InputError("command line", "--frames", why); };
  if (text.empty()) return {0, count - 1};
  const auto number = [&](const std::string& s, int fallback) {
    if (s.empty()) return fallback;
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || s.empty()) fail(fmt::format("expected A:B, A:, :B or N (frame numbers), got \"{}\"", text));
    return value;
  };
  const std::size_t colon = text.find(':');
  const int first = number(text.substr(0, colon), 0);
  const int last = colon == std::string::npos ? first : number(text.substr(colon + 1), count - 1);
  if (first < 0 || last >= count || first > last)
    fail(fmt::format("{} is not a range of frames within 0:{} (the animation has {} frame{})", text, count - 1, count,
                     count == 1 ? "" : "s"));
  return {first, last};
}

// Command-line overrides of the base scene; tracks still set their keys on top.
void apply_overrides(Animation& anim, const AnimateOptions& o) {
  std::vector<std::string> sets;
  if (!o.renderer.empty()) {
    check_renderer_name(o.renderer, "command line", "--renderer");
    sets.push_back("render.renderer=\"" + o.renderer + "\"");
  }
  if (!o.size.empty()) { // WxH or N
    const auto x = o.size.find('x');
    sets.push_back("render.width=" + o.size.substr(0, x));
    sets.push_back("render.height=" + (x == std::string::npos ? o.size : o.size.substr(x + 1)));
  }
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  for (const std::string& s : sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos) throw InputError("command line", s, "expected key.path=value (e.g. dof.R=0.6)");
    json value = json::parse(s.substr(eq + 1), nullptr, /*allow_exceptions=*/false);
    if (value.is_discarded()) value = s.substr(eq + 1);
    set_scene_key(anim.base_scene, s.substr(0, eq), std::move(value), "command line");
  }
  if (!sets.empty()) parse_scene(anim.base_scene, "command line", anim.base_dir);
}

// What every rank renders a frame's text with: one FrameRenderer per process.
class FrameTextRenderer {
public:
  FrameImage operator()(const std::string& text) {
    const json doc = json::parse(text);
    const Scene scene =
        parse_scene(doc.at("scene"), doc.at("source").get<std::string>(), doc.at("base_dir").get<std::string>());
    RenderedFrame frame = m_frames.render(scene, doc.at("frame").get<int>());
    return {std::move(frame.finished), frame.result.stats.total_ms()};
  }

  /// The scene's volume, shared with the renders (the frames' volumes stay loaded).
  const Volume& volume(const Scene& scene) { return *m_frames.volume(scene); }
  double load_seconds() const { return m_frames.load_seconds(); }

private:
  FrameRenderer m_frames;
};

int run_animate(const AnimateOptions& o) {
  ParallelRun run;
  FrameTextRenderer renderer;
  const RenderText render = [&renderer](const std::string& text) { return renderer(text); };
  if (run.rank() > 0) {
    serve_frames(run, render);
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  Animation anim = load_animation_file(o.input);
  apply_overrides(anim, o);
  FrameOutput output(o.output, anim.fps);
  if (o.resume && output.video())
    throw InputError("command line", "--resume",
                     "keeps the frames of an image sequence that exist already; a video is written whole "
                     "(render frames/%04d.png with --resume, then encode)");
  for (const std::string& stale : output.remove_stale_partials())
    if (!o.quiet) std::fprintf(stderr, "focal: removed %s, left by an interrupted run\n", stale.c_str());
  const auto [first, last] = parse_frame_range(o.frames, anim.frame_count);
  resolve_animation(anim, [&renderer](const Scene& scene) -> const Volume& { return renderer.volume(scene); });

  std::vector<int> frames;
  int kept = 0;
  for (int f = first; f <= last; ++f) {
    if (o.resume && fs::exists(output.path_of(f)))
      ++kept;
    else
      frames.push_back(f);
  }
  const FrameText text_of = [&anim](int frame) {
    json doc = {{"frame", frame},
                {"source", anim.source},
                {"base_dir", anim.base_dir},
                {"scene", frame_scene_json(anim, anim.time_of(frame))}};
    frame_scene(anim, frame); // validates, naming the frame in errors
    return doc.dump();
  };
  const ProgressCallback bar =
      terminal_progress(fmt::format("animate ({} rank{})", run.size(), run.size() == 1 ? "" : "s"), !o.quiet);
  double render_ms = 0.0, write_s = 0.0;
  int done = 0, width = 0, height = 0;
  const auto timed = [&write_s](auto&& work) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    write_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const WriteFrame write = [&](int frame, const FrameImage& image) {
    timed([&] { output.write(frame, image.image); });
    render_ms += image.render_ms;
    width = image.image.width;
    height = image.image.height;
    ++done;
    if (bar) bar(static_cast<double>(done) / static_cast<double>(frames.size()));
    if (o.progress_lines) {
      std::printf("frame %d/%zu\n", done, frames.size());
      std::fflush(stdout);
    }
  };
  farm_frames(run, frames, text_of, render, write);
  timed([&] { output.finish(); });
  if (!o.quiet) {
    // renders: summed over every rank; loads and writing (encoding, or waiting for ffmpeg): rank 0
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string resumed = kept > 0 ? fmt::format(", {} kept from before", kept) : std::string();
    std::printf("wrote %s (%zu frame%s%s, %dx%d, %d rank%s, renders %.2f s, volume loads %.2f s, writing %.2f s, "
                "total %.2f s, %.2f frames/s)\n",
                o.output.c_str(), frames.size(), frames.size() == 1 ? "" : "s", resumed.c_str(), width, height,
                run.size(), run.size() == 1 ? "" : "s", render_ms * 1e-3, renderer.load_seconds(), write_s, seconds,
                seconds > 0 ? static_cast<double>(frames.size()) / seconds : 0.0);
  }
  return 0;
}

} // namespace

Action add_animate_command(CLI::App& app) {
  auto options = std::make_shared<AnimateOptions>();
  auto* cmd = app.add_subcommand(
      "animate", "Render an animation file (docs/animation.md) to a video (.mp4, .webm; needs ffmpeg) or numbered "
                 "PNG/EXR files; frame-parallel under mpirun");
  cmd->add_option("input", options->input, "Animation file (.json)")->required();
  cmd->add_option("-o,--output", options->output, "out.mp4, out.webm, or frames/%04d.png | frames/%04d.exr")
      ->required();
  cmd->add_option("--frames", options->frames, "Render frames A:B only (inclusive; A:, :B or N also work)");
  cmd->add_flag("--resume", options->resume, "Keep the image files that exist already; render the others");
  cmd->add_option("--renderer", options->renderer, "Renderer for every frame: " + renderer_name_list());
  cmd->add_option("--size", options->size, "Image size WxH (or N for N x N) of every frame");
  cmd->add_option("--set", options->sets, "Override a key of the base scene: --set render.width=256 (repeatable)");
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  cmd->add_flag("--progress-lines", options->progress_lines,
                "Print \"frame N/M\" on stdout as frames are written (the viewer's export reads them)");
  return [options] { return run_animate(*options); };
}

} // namespace focal::app

#include "scene_loading.h"

#include "key_flags.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/pick_focus.h>
#include <focal/frame/renderer.h>
#include <focal/frame/volume_scene.h>
#include <focal/io/scene_file.h>
#include <focal/io/scene_volume.h>
#include <focal/io/volume_reader.h>

namespace focal::app {

namespace {

// Whether `inner` is the key path `outer` or lies inside it ("dof.R" in "dof").
bool within(std::string_view inner, std::string_view outer) {
  return inner.starts_with(outer) &&
         (inner.size() == outer.size() || inner[outer.size()] == '.' || inner[outer.size()] == '[');
}

// Whether one of the "key.path=value" assignments sets `key`, a part of it or its section.
bool sets_key(const std::vector<std::string>& sets, std::string_view key) {
  return std::any_of(sets.begin(), sets.end(), [&](const std::string& s) {
    const std::string_view path = std::string_view(s).substr(0, s.find('='));
    return within(key, path) || within(path, key);
  });
}

} // namespace

bool is_scene_file(const std::string& path) { return std::filesystem::path(path).extension() == ".json"; }

void add_scene_options(CLI::App& cmd, SceneOptions& o, const SceneKeys& keys) {
  o.keys = &keys;
  cmd.add_option("input", o.input, "Scene file (.json) or volume (NRRD, NIfTI, MetaImage, DICOM folder, raw)");
  cmd.add_flag("--demo", o.demo, "Use the built-in procedural demo scene");
  cmd.add_option("--set", o.sets, "Override any scene key: --set dof.R=0.6 (repeatable; value is JSON)");
  add_key_flags(cmd, keys, o.key_flags);
  cmd.add_option("--focal-plane", o.focal_plane,
                 "Plane of focus through three world points: x1,y1,z1,x2,y2,z2,x3,y3,z3 (dof.focal_plane)");
  cmd.add_option("--focus-pixel", o.focus_pixel,
                 "Focus on the first point along pixel X,Y's ray where accumulated opacity reaches 0.5");
  cmd.add_option("--size", o.size, "Image size WxH (or N for N x N): render.width, render.height");
  add_read_options(cmd, o.read);
  o.frame_option = cmd.get_option("--frame");
}

LoadedScene load_scene(const SceneOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  LoadedScene out;
  Scene& scene = out.scene;
  bool bare_volume = false;
  if (o.demo) {
    scene = make_demo_scene();
  } else if (o.input.empty()) {
    throw InputError("command line", "input", "give a scene file or a volume, or --demo");
  } else if (is_scene_file(o.input)) {
    scene = load_scene_file(o.input);
    check_renderer_name(scene.render.renderer, o.input, "render.renderer");
  } else {
    scene = default_scene_base(VolumeSource{.path = o.input});
    bare_volume = true;
  }
  // the command line's own options, then the table's flags in the order given, then --set
  std::vector<std::string> sets;
  if (o.focal_plane) {
    const nlohmann::json p = nlohmann::json::parse(numbers_json("--focal-plane", *o.focal_plane, 9));
    sets.push_back(fmt::format("dof.focal_plane=[[{},{},{}],[{},{},{}],[{},{},{}]]", p[0].dump(), p[1].dump(),
                               p[2].dump(), p[3].dump(), p[4].dump(), p[5].dump(), p[6].dump(), p[7].dump(),
                               p[8].dump()));
  }
  if (o.size) {
    const auto x = o.size->find('x');
    const std::string w = o.size->substr(0, x), h = x == std::string::npos ? w : o.size->substr(x + 1);
    sets.push_back("render.width=" + w);
    sets.push_back("render.height=" + h);
  }
  if (o.frame_option && o.frame_option->count() > 0) sets.push_back(fmt::format("volume.frame={}", o.read.frame));
  check_exclusive_flags(o.key_flags, *o.keys);
  for (const KeyFlag& f : o.key_flags)
    if (f.keys.front()->path == "render.renderer") check_renderer_name(f.text, "command line", f.flag);
  for (std::string& s : flag_assignments(o.key_flags)) sets.push_back(std::move(s));
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  for (const auto& s : sets) apply_override(scene, s, *o.keys);

  ReadOptions read = to_read_options(o.read);
  read.progress = o.load_progress;
  read.times = &out.read_times;
  out.volume = load_scene_volume(scene, read);
  if (bare_volume) // what the command line leaves to the volume (frame/volume_scene.h)
    complete_scene_for_volume(
        scene, out.volume,
        {.transfer_function =
             !sets_key(sets, "transfer_function.points") && !sets_key(sets, "transfer_function.paraview_preset"),
         .focus = !o.focus_pixel && !sets_key(sets, "dof.focus") && !sets_key(sets, "dof.focal_plane"),
         .rate = !sets_key(sets, "dof.R") && !sets_key(sets, "dof.f_number")});
  if (o.focus_pixel) {
    const std::string xy = numbers_json("--focus-pixel", *o.focus_pixel, 2);
    double x = 0, y = 0;
    std::sscanf(xy.c_str(), "[%lf,%lf]", &x, &y);
    if (x < 0 || y < 0 || x >= scene.render.width || y >= scene.render.height)
      throw InputError("command line", "--focus-pixel",
                       fmt::format("{},{} is outside the {}x{} image", x, y, scene.render.width, scene.render.height));
    const auto hit = pick_focus(scene, out.volume, x, y);
    if (!hit)
      throw InputError("command line", "--focus-pixel",
                       fmt::format("the ray of pixel {},{} never reaches opacity 0.5: nothing to focus on", x, y));
    scene.dof.focus = *hit;
  }
  out.load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

} // namespace focal::app

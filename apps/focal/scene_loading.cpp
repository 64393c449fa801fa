#include "scene_loading.h"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/io/scene_file.h>
#include <focal/io/volume_reader.h>
#include <focal/render/demo_scene.h>
#include <focal/render/pick_focus.h>
#include <focal/render/renderer.h>
#include <focal/render/volume_scene.h>

namespace focal::app {

namespace {

// "a,b,c" → [a,b,c] as JSON text, checking the count.
std::string numbers_json(const std::string& option, const std::string& text, int count) {
  std::vector<double> values;
  std::string item;
  std::stringstream ss(text);
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("command line", option,
                       fmt::format("expected {} comma-separated numbers, got \"{}\"", count, text));
    }
  }
  if (static_cast<int>(values.size()) != count)
    throw InputError("command line", option,
                     fmt::format("expected {} comma-separated numbers, got \"{}\"", count, text));
  return fmt::format("[{}]", fmt::join(values, ","));
}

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

bool is_scene_file(const std::string& path) { return std::filesystem::path(path).extension() == ".json"; }

std::string renderer_help() {
  std::string help = "Renderer:";
  for (const RendererInfo& r : renderer_infos()) help += fmt::format(" {} ({});", r.name, r.description);
  help.back() = '.';
  return help;
}

} // namespace

void add_scene_options(CLI::App& cmd, SceneOptions& o) {
  cmd.add_option("input", o.input, "Scene file (.json) or volume (NRRD, NIfTI, MetaImage, DICOM folder, raw)");
  cmd.add_flag("--demo", o.demo, "Use the built-in procedural demo scene");
  cmd.add_option("--set", o.sets, "Override any scene key: --set dof.R=0.6 (repeatable; value is JSON)");
  cmd.add_option("--renderer", o.renderer, renderer_help());
  cmd.add_flag("--dof", o.dof_on, "Enable depth of field");
  cmd.add_flag("--no-dof", o.dof_off, "Disable depth of field");
  cmd.add_option("--dof-mode", o.dof_mode, "paper|calibrated");
  cmd.add_option("-R,--rate", o.rate, "Circle-of-confusion rate R (paper eq. 7), >= 0");
  cmd.add_option("--f-number", o.f_number, "Aperture as an f-number N (instead of -R): A = f/N, R = A/(2 z_f)");
  cmd.add_option("--focal-length", o.focal_length,
                 "Focal length in mm (default: the camera's vertical field of view on a 24 mm sensor)");
  cmd.add_option("--grid", o.grid, "Filter sample grid n (n x n taps)");
  cmd.add_option("--tilt", o.tilt,
                 "Tilt the plane of focus X,Y degrees about the image's horizontal and vertical axes (Scheimpflug)");
  cmd.add_option("--focal-plane", o.focal_plane,
                 "Plane of focus through three world points: x1,y1,z1,x2,y2,z2,x3,y3,z3");
  cmd.add_option("--shift", o.shift, "Lens shift X,Y as fractions of the image width and height");
  cmd.add_option("--axial-ca", o.axial_ca, "Axial chromatic aberration: red focus x(1+d), blue x(1-d)");
  cmd.add_option("--lateral-ca", o.lateral_ca, "Lateral chromatic aberration: red image scaled by 1+l, blue by 1-l");
  cmd.add_option("--aperture", o.aperture,
                 "disk|gaussian: a plain iris or an apodized lens (what the reference traces)");
  cmd.add_option("--focus", o.focus, "Focus point in world space: x,y,z");
  cmd.add_option("--focus-pixel", o.focus_pixel,
                 "Focus on the first point along pixel X,Y's ray where accumulated opacity reaches 0.5");
  cmd.add_option("--slice-distance", o.slice_distance,
                 "Distance between slices, world units (0: half the smallest spacing)");
  cmd.add_option("--lens-samples", o.lens_samples,
                 "Reference renderer: lens samples per pixel (the most per pixel with --lens-noise)");
  cmd.add_option("--lens-noise", o.lens_noise,
                 "Reference renderer: adaptive sampling until each pixel's standard error is below this (0: off)");
  cmd.add_option("--tonemap", o.tonemap, "none|reinhard|aces");
  cmd.add_option("--exposure", o.exposure, "Exposure multiplier before tone mapping");
  cmd.add_option("--width", o.width, "Image width in pixels");
  cmd.add_option("--height", o.height, "Image height in pixels");
  cmd.add_option("--size", o.size, "Image size WxH (or N for N x N)");
  cmd.add_option("--view", o.view, "Fit the camera from a named side: anterior|posterior|left|right|superior|inferior");
  cmd.add_option("--fov", o.fov, "Vertical field of view, degrees");
  add_read_options(cmd, o.read);
  o.frame_option = cmd.get_option("--frame");
}

Volume load_volume(const Scene& scene, ReadOptions options) {
  if (scene.volume.demo) return make_demo_volume();
  options.frame = scene.volume.frame;
  return read_volume(scene.volume.path, options);
}

LoadedScene load_scene(const SceneOptions& o) {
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
  std::vector<std::string> sets;
  const auto quoted = [](const std::string& s) { return "\"" + s + "\""; };
  if (o.renderer) {
    check_renderer_name(*o.renderer, "command line", "--renderer");
    sets.push_back("render.renderer=" + quoted(*o.renderer));
  }
  if (o.dof_on) sets.push_back("dof.enabled=true");
  if (o.dof_off) sets.push_back("dof.enabled=false");
  if (o.dof_mode) sets.push_back("dof.mode=" + quoted(*o.dof_mode));
  if (o.rate && o.f_number)
    throw InputError("command line", "--f-number", "give the aperture once: -R or --f-number, not both");
  if (o.rate) sets.push_back(fmt::format("dof.R={}", *o.rate));
  if (o.f_number) sets.push_back(fmt::format("dof.f_number={}", *o.f_number));
  if (o.focal_length) sets.push_back(fmt::format("dof.focal_length={}", *o.focal_length));
  if (o.grid) sets.push_back(fmt::format("dof.grid={}", *o.grid));
  if (o.focus) sets.push_back("dof.focus=" + numbers_json("--focus", *o.focus, 3));
  if (o.tilt) {
    const nlohmann::json t = nlohmann::json::parse(numbers_json("--tilt", *o.tilt, 2));
    sets.push_back(fmt::format("dof.tilt_x={}", t[0].dump()));
    sets.push_back(fmt::format("dof.tilt_y={}", t[1].dump()));
  }
  if (o.focal_plane) {
    const nlohmann::json p = nlohmann::json::parse(numbers_json("--focal-plane", *o.focal_plane, 9));
    sets.push_back(fmt::format("dof.focal_plane=[[{},{},{}],[{},{},{}],[{},{},{}]]", p[0].dump(), p[1].dump(),
                               p[2].dump(), p[3].dump(), p[4].dump(), p[5].dump(), p[6].dump(), p[7].dump(),
                               p[8].dump()));
  }
  if (o.shift) {
    const nlohmann::json t = nlohmann::json::parse(numbers_json("--shift", *o.shift, 2));
    sets.push_back(fmt::format("camera.shift_x={}", t[0].dump()));
    sets.push_back(fmt::format("camera.shift_y={}", t[1].dump()));
  }
  if (o.axial_ca) sets.push_back(fmt::format("dof.axial_ca={}", *o.axial_ca));
  if (o.lateral_ca) sets.push_back(fmt::format("dof.lateral_ca={}", *o.lateral_ca));
  if (o.aperture) sets.push_back("dof.aperture=" + quoted(*o.aperture));
  if (o.slice_distance) sets.push_back(fmt::format("render.slice_distance={}", *o.slice_distance));
  if (o.lens_samples) sets.push_back(fmt::format("render.lens_samples={}", *o.lens_samples));
  if (o.lens_noise) sets.push_back(fmt::format("render.lens_noise={}", *o.lens_noise));
  if (o.tonemap) sets.push_back("render.tonemap=" + quoted(*o.tonemap));
  if (o.exposure) sets.push_back(fmt::format("render.exposure={}", *o.exposure));
  if (o.size) {
    const auto x = o.size->find('x');
    const std::string w = o.size->substr(0, x), h = x == std::string::npos ? w : o.size->substr(x + 1);
    sets.push_back("render.width=" + w);
    sets.push_back("render.height=" + h);
  }
  if (o.width) sets.push_back(fmt::format("render.width={}", *o.width));
  if (o.height) sets.push_back(fmt::format("render.height={}", *o.height));
  if (o.view) sets.push_back("camera.view=" + quoted(*o.view));
  if (o.fov) sets.push_back(fmt::format("camera.fov_y={}", *o.fov));
  if (o.frame_option && o.frame_option->count() > 0) sets.push_back(fmt::format("volume.frame={}", o.read.frame));
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  for (const auto& s : sets) apply_override(scene, s);

  ReadOptions read = to_read_options(o.read);
  read.progress = o.load_progress;
  out.volume = load_volume(scene, read);
  if (bare_volume) // what the command line leaves to the volume (render/volume_scene.h)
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
  return out;
}

} // namespace focal::app

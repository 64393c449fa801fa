// `focal info FILE`: what a volume file holds — header, geometry, value range and a
// histogram summary — as text or `--json`; for a scene file, the frame it renders (renderer,
// size, slices, DOF, classification) and then its volume. Reading the voxels is what makes the
// range honest, so the memory cap and every reader check apply here as in `focal render`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <focal/frame/frame_setup.h>
#include <focal/frame/renderer.h>
#include <focal/io/scene_file.h>
#include <focal/io/scene_volume.h>
#include <focal/io/volume_reader.h>
#include <focal/volume/histogram.h>

#include "commands.h"
#include "raw_options.h"
#include "scene_loading.h"
#include "terminal_progress.h"

namespace focal::app {

namespace {

/// Per-bin count and smallest value over 65536 bins: percentiles from it are exact for
/// data with fewer distinct values than bins (all 8/16-bit data) and within range/65536
/// otherwise, without sorting a copy of the volume.
struct FineHistogram {
  std::vector<std::size_t> counts;
  std::vector<float> lowest;
  std::size_t total = 0;
};

FineHistogram fine_histogram(const Volume& volume) {
  constexpr int bins = 65536;
  FineHistogram h{std::vector<std::size_t>(bins, 0), std::vector<float>(bins, INFINITY), 0};
  volume.voxels.for_each_value([&](float v) {
    if (!std::isfinite(v)) return;
    const int bin = value_bin(volume.range, v, bins);
    h.counts[static_cast<std::size_t>(bin)]++;
    h.lowest[static_cast<std::size_t>(bin)] = std::min(h.lowest[static_cast<std::size_t>(bin)], v);
    ++h.total;
  });
  return h;
}

/// Smallest value v with at least p% (0..100) of the finite voxels <= v.
double percentile(const FineHistogram& h, double p) {
  if (h.total == 0) return 0.0;
  const double target = std::max(1.0, p / 100.0 * static_cast<double>(h.total));
  std::size_t seen = 0;
  for (std::size_t b = 0; b < h.counts.size(); ++b) {
    seen += h.counts[b];
    if (static_cast<double>(seen) >= target) return h.lowest[b];
  }
  return 0.0;
}

std::string num(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string vec(const glm::dvec3& v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }

struct Summary {
  VolumeInfo info;
  Volume volume;
  std::size_t finite = 0, non_finite = 0;
  double p1 = 0, p50 = 0, p99 = 0;
  std::vector<std::size_t> bins;
};

Summary summarise(VolumeInfo info, Volume volume) {
  Summary s;
  s.info = std::move(info);
  s.volume = std::move(volume);
  s.volume.voxels.for_each_value([&](float v) { (std::isfinite(v) ? s.finite : s.non_finite)++; });
  const FineHistogram fine = fine_histogram(s.volume);
  s.p1 = percentile(fine, 1);
  s.p50 = percentile(fine, 50);
  s.p99 = percentile(fine, 99);
  s.bins = value_histogram(s.volume, 16);
  return s;
}

void print_text(const Summary& s) {
  const VolumeInfo& info = s.info;
  const VolumeGeometry& g = info.geometry;
  const glm::dvec3 extent = glm::dvec3(g.dims - 1) * g.spacing;
  std::printf("file         %s\n", info.path.c_str());
  std::printf("format       %s (compression: %s)\n", info.format.c_str(), info.compression.c_str());
  std::printf("dims         %d x %d x %d voxels\n", g.dims.x, g.dims.y, g.dims.z);
  std::printf("frames       %d (showing frame %d)\n", info.frame_count, s.volume.frame);
  std::printf("voxel type   %s (stored), float32 in memory\n", std::string(to_string(info.stored_type)).c_str());
  if (info.rescale_slope != 1.0 || info.rescale_intercept != 0.0)
    std::printf("rescale      value = stored x %s + %s\n", num(info.rescale_slope).c_str(),
                num(info.rescale_intercept).c_str());
  std::printf("spacing      %s x %s x %s\n", num(g.spacing.x).c_str(), num(g.spacing.y).c_str(),
              num(g.spacing.z).c_str());
  std::printf("extent       %s x %s x %s (voxel centre to centre)\n", num(extent.x).c_str(), num(extent.y).c_str(),
              num(extent.z).c_str());
  std::printf("origin       %s\n", vec(g.origin).c_str());
  std::printf("direction    i %s  j %s  k %s\n", vec(g.direction[0]).c_str(), vec(g.direction[1]).c_str(),
              vec(g.direction[2]).c_str());
  const double stored = static_cast<double>(info.stored_bytes);
  const VoxelBuffer& voxels = s.volume.voxels;
  std::printf("bytes        %zu per frame stored (%.1f MB), %zu in memory as %s (%.1f MB)\n", info.stored_bytes,
              stored / 1e6, voxels.byte_size(), std::string(to_string(voxels.type())).c_str(),
              static_cast<double>(voxels.byte_size()) / 1e6);
  std::printf("range        %s .. %s", num(s.volume.range.min).c_str(), num(s.volume.range.max).c_str());
  if (s.non_finite) std::printf(" (%zu NaN/Inf voxels ignored)", s.non_finite);
  std::printf("\npercentiles  p1 %s  p50 %s  p99 %s\n", num(s.p1).c_str(), num(s.p50).c_str(), num(s.p99).c_str());
  std::printf("histogram    16 bins over the range, %% of finite voxels\n");
  std::size_t largest = 1;
  for (auto c : s.bins) largest = std::max(largest, c);
  const double width = (s.volume.range.max - s.volume.range.min) / 16.0;
  for (std::size_t b = 0; b < s.bins.size(); ++b) {
    const double lo = s.volume.range.min + width * static_cast<double>(b);
    const int bar = static_cast<int>(std::lround(40.0 * static_cast<double>(s.bins[b]) / static_cast<double>(largest)));
    const double percent = s.finite ? 100.0 * static_cast<double>(s.bins[b]) / static_cast<double>(s.finite) : 0.0;
    std::printf("  %10s %10s %6.2f%% %s\n", num(lo).c_str(), num(lo + width).c_str(), percent,
                std::string(static_cast<std::size_t>(bar), '#').c_str());
  }
}

nlohmann::json volume_json(const Summary& s) {
  const VolumeInfo& info = s.info;
  const VolumeGeometry& g = info.geometry;
  const auto v3 = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  nlohmann::json j;
  j["path"] = info.path;
  j["format"] = info.format;
  j["compression"] = info.compression;
  j["dims"] = {g.dims.x, g.dims.y, g.dims.z};
  j["frame_count"] = info.frame_count;
  j["frame"] = s.volume.frame;
  j["voxel_type"] = std::string(to_string(info.stored_type));
  j["rescale"] = {{"slope", info.rescale_slope}, {"intercept", info.rescale_intercept}};
  j["spacing"] = v3(g.spacing);
  j["origin"] = v3(g.origin);
  j["direction"] = {v3(g.direction[0]), v3(g.direction[1]), v3(g.direction[2])}; // columns i, j, k
  j["stored_bytes"] = info.stored_bytes;
  j["memory_bytes"] = s.volume.voxels.byte_size();
  j["memory_type"] = std::string(to_string(s.volume.voxels.type()));
  j["range"] = {{"min", s.volume.range.min}, {"max", s.volume.range.max}};
  j["non_finite_voxels"] = s.non_finite;
  j["percentiles"] = {{"p1", s.p1}, {"p50", s.p50}, {"p99", s.p99}};
  j["histogram"] = {{"min", s.volume.range.min}, {"max", s.volume.range.max}, {"counts", s.bins}};
  return j;
}

void print_json(const Summary& s) { std::cout << volume_json(s).dump(2) << "\n"; }

/// What a scene file renders: its frame, resolved as `focal render` resolves it.
struct SceneSummary {
  std::string path;
  Scene scene;
  FrameSetup frame;
};

nlohmann::json scene_json(const SceneSummary& s) {
  const FrameSetup& f = s.frame;
  const RenderSettings& r = s.scene.render;
  nlohmann::json j;
  j["path"] = s.path;
  j["renderer"] = r.renderer;
  j["size"] = {f.view.width, f.view.height};
  j["slice_distance"] = f.plan.delta;
  j["slices"] = f.plan.slice_count();
  j["front_set_slices"] = f.dof ? f.plan.first_back : f.plan.slice_count();
  j["classification"] = std::string(to_string(r.classification));
  j["shading"] = std::string(to_string(s.scene.shading.model));
  j["dof"] = f.dof ? std::string(to_string(f.mode)) : "none";
  if (f.dof)
    j["lens"] = {{"R", f.lens.rate}, {"f_number", f.lens.f_number}, {"focus_distance_mm", f.lens.focus_distance_mm}};
  j["focus"] = {f.focus.x, f.focus.y, f.focus.z};
  return j;
}

void print_scene_text(const SceneSummary& s) {
  const FrameSetup& f = s.frame;
  const RenderSettings& r = s.scene.render;
  std::printf("scene        %s\n", s.path.c_str());
  std::printf("renders      %d x %d, %s renderer, %s shading, %s classification\n", f.view.width, f.view.height,
              r.renderer.c_str(), std::string(to_string(s.scene.shading.model)).c_str(),
              std::string(to_string(r.classification)).c_str());
  std::printf("slices       %d, %s apart%s\n", f.plan.slice_count(), num(f.plan.delta).c_str(),
              r.slice_distance == 0.0 ? " (half the smallest spacing)" : "");
  if (f.dof)
    std::printf("dof          %s, %s; %d slices in front of the focal plane\n", std::string(to_string(f.mode)).c_str(),
                to_string(f.lens).c_str(), f.plan.first_back);
  else
    std::printf("dof          none\n");
  std::printf("focus        %s\n", vec(f.focus).c_str());
  for (const std::string& w : f.warnings) std::printf("warning      %s\n", w.c_str());
  std::printf("\n");
}

} // namespace

Action add_info_command(CLI::App& app) {
  auto* command = app.add_subcommand("info", "print a volume's header, geometry, value range and histogram");
  struct State {
    std::string path;
    bool json = false;
    ReadCliOptions read;
  };
  auto state = std::make_shared<State>();
  command
      ->add_option("file", state->path,
                   "volume file (.nrrd .nhdr .nii .nii.gz .hdr .mhd .mha .raw), DICOM folder, or scene file (.json)")
      ->required();
  command->add_flag("--json", state->json, "print JSON instead of text");
  add_read_options(*command, state->read);
  return [state] {
    ReadOptions read = to_read_options(state->read);
    read.progress = terminal_progress("loading");
    if (!is_scene_file(state->path)) {
      const Summary s = summarise(read_volume_info(state->path, read), read_volume(state->path, read));
      if (state->json)
        print_json(s);
      else
        print_text(s);
      return 0;
    }
    SceneSummary scene{state->path, load_scene_file(state->path), {}};
    check_renderer_name(scene.scene.render.renderer, state->path, "render.renderer");
    Volume volume = load_scene_volume(scene.scene, read, state->path);
    scene.frame = prepare_frame(scene.scene, volume);
    const VolumeSource& source = scene.scene.volume;
    VolumeInfo info;
    if (source.demo) {
      info.path = "(the built-in demo volume)";
      info.format = "procedural";
      info.compression = "none";
      info.geometry = volume.geometry;
      info.stored_type = volume.voxels.type();
      info.stored_bytes = volume.voxels.byte_size();
    } else {
      info = read_volume_info(source.path, read);
    }
    const Summary s = summarise(std::move(info), std::move(volume));
    if (state->json) {
      std::cout << nlohmann::json{{"scene", scene_json(scene)}, {"volume", volume_json(s)}}.dump(2) << "\n";
    } else {
      print_scene_text(scene);
      print_text(s);
    }
    return 0;
  };
}

} // namespace focal::app

// Classification + shading of one sample (SampleShader::shade): value → TF (1D or 2D) →
// opacity correction → emission-absorption or Blinn-Phong, gradients on the fly or
// precomputed. The TF is non-zero over the whole value range, so every sample takes the
// full path (no early return). Items = samples.
//
// Variants, timed on the same positions: `scalar` (SampleShader::shade per sample) and
// `simd` (shade_span over each row, the kernel the traversals call; SIMD switch on).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <focal/frame/frame_setup.h>
#include <focal/frame/sample_shader.h>
#include <focal/kernels/shade_span.h>
#include <focal/kernels/simd.h>

#include "support/test_volumes.h"

namespace {

using namespace focal;
using focal::GradientField;
using focal::SampleShader;

constexpr int k_n = 128;
constexpr std::size_t k_batch = 1 << 15;

float field(int i, int j, int k) {
  const float x = static_cast<float>(i), y = static_cast<float>(j), z = static_cast<float>(k);
  return 0.5f + 0.25f * std::sin(0.11f * x + 0.07f * y) * std::cos(0.05f * z) +
         0.25f * std::sin(0.31f * (x + z) - 0.23f * y);
}

const Volume& volume() {
  static const Volume v = test::make_volume({k_n, k_n, k_n}, {1.0, 1.0, 1.0}, field);
  return v;
}

TransferFunction tf(bool two_d) {
  TransferFunction t;
  if (!two_d) {
    t.tf1d.points = {
        {0.0, {0.2f, 0.3f, 0.8f, 0.05f}}, {0.5, {0.9f, 0.4f, 0.2f, 0.3f}}, {1.0, {1.0f, 1.0f, 0.9f, 0.8f}}};
    return t;
  }
  t.kind = TfKind::two_d;
  Tf2DPrimitive wide; // covers the whole (value, |grad|) domain: every sample visible
  wide.center = {0.5, 0.0};
  wide.half_size = {1.0, 1e3};
  wide.rgba = {0.3f, 0.5f, 0.9f, 0.05f};
  Tf2DPrimitive edge;
  edge.shape = Tf2DShape::gaussian;
  edge.center = {0.6, 0.1};
  edge.half_size = {0.1, 0.05};
  edge.rgba = {1.0f, 0.9f, 0.8f, 0.6f};
  t.tf2d.primitives = {wide, edge};
  return t;
}

constexpr int k_row = 128;
const glm::vec3 k_step(0.5f, 0.3f, 0.4f); // ~0.7 voxel per pixel

// the compositor's pattern: rows of k_row pixels along k_step from random starts inside
std::vector<glm::vec3> positions() {
  std::vector<glm::vec3> out(k_batch);
  std::mt19937 rng(11);
  for (std::size_t s = 0; s < out.size(); s += k_row) {
    glm::vec3 p;
    for (int a = 0; a < 3; ++a)
      p[a] = std::uniform_real_distribution<float>(0.0f, static_cast<float>(k_n - 1) - k_step[a] * k_row)(rng);
    for (std::size_t x = s; x < s + k_row; ++x, p += k_step) out[x] = p;
  }
  return out;
}

using Kernel = void (*)(const SampleShader&, const std::vector<glm::vec3>&, glm::vec3, float, std::vector<glm::vec4>&);
void shade_scalar(const SampleShader& s, const std::vector<glm::vec3>& pos, glm::vec3 to_light, float seg,
                  std::vector<glm::vec4>& out) {
  for (std::size_t i = 0; i < pos.size(); ++i) out[i] = s.shade(pos[i], to_light, seg);
}
void shade_simd(const SampleShader& s, const std::vector<glm::vec3>& pos, glm::vec3 to_light, float seg,
                std::vector<glm::vec4>& out) {
  static const std::vector<float> segs(k_row, seg);
  RowWalk walk;
  walk.du = k_step;
  walk.dir0 = -to_light; // the same light direction for every pixel
  for (std::size_t r = 0; r < pos.size(); r += k_row) {
    walk.u0 = pos[r];
    shade_span(s, walk, 0, k_row, segs.data(), {}, &out[r]);
  }
}
struct Variant {
  const char* name;
  Kernel shade;
};
const Variant k_variants[] = {{"scalar", shade_scalar}, {"simd", shade_simd}};

void run(benchmark::State& state, Kernel kernel) {
  const bool two_d = state.range(0) != 0;
  const bool phong = state.range(1) != 0;
  const bool precomputed = state.range(2) != 0;
  const Volume& v = volume();
  Scene scene = test::axis_scene(v, 400.0, 64, tf(two_d));
  scene.shading.model = phong ? ShadingModel::phong : ShadingModel::emission_absorption;
  scene.shading.gradients = precomputed ? GradientMode::precomputed : GradientMode::on_the_fly;
  const FrameSetup frame = prepare_frame(scene, v);
  static GradientField field_cache;
  if (precomputed && !field_cache.computed_from(v)) field_cache = GradientField(v);
  const SampleShader shader(frame, v, precomputed ? &field_cache : nullptr);
  const auto pos = positions();
  std::vector<glm::vec4> out(pos.size());
  const glm::vec3 to_light = glm::normalize(glm::vec3(0.2f, 0.3f, 1.0f));
  const float seg = 0.5f;
  set_simd_enabled(true);
  for (auto _ : state) {
    kernel(shader, pos, to_light, seg, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  std::size_t visible = 0;
  for (const auto& c : out) visible += c.a > 0.0f;
  state.counters["visible"] = static_cast<double>(visible) / static_cast<double>(out.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(pos.size()));
  state.SetLabel(std::string(two_d ? "2D TF" : "1D TF") + (phong ? ", phong" : ", emission-absorption") +
                 (phong || two_d ? (precomputed ? ", precomputed gradients" : ", gradients on the fly") : ""));
}

void args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"tf2d", "phong", "precomputed"});
  for (int two_d : {0, 1})
    for (int phong : {0, 1})
      for (int pre : {0, 1})
        if (phong || two_d || !pre) b->Args({two_d, phong, pre}); // 1D EA never reads gradients
}

[[maybe_unused]] const bool registered = [] {
  for (const Variant& v : k_variants)
    benchmark::RegisterBenchmark((std::string("Shade/") + v.name).c_str(), [k = v.shade](benchmark::State& s) {
      run(s, k);
    })->Apply(args);
  return true;
}();

} // namespace

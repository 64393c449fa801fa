#include <focal/backends/gl/shader_programs.h>

#include <span>
#include <string_view>

namespace focal::gl {

namespace {

struct PassFiles {
  std::string_view vertex, fragment;
};

constexpr std::array<PassFiles, static_cast<int>(Pass::count)> k_pass_files{{
    {"rects.vert", "blur_x.frag"},
    {"quad.vert", "saturated.frag"},
    {"quad.vert", "copy.frag"},
    {"quad.vert", "combine.frag"},
    {"quad.vert", "gradient.frag"},
    {"quad.vert", "upsample.frag"},
}};

} // namespace

std::string slice_defines(const SliceVariant& v) {
  std::string d = "#define FOCAL_COMPOSITE " + std::to_string(v.composite) + "\n";
  if (v.hardware_filter) d += "#define FOCAL_HARDWARE_FILTER 1\n";
  if (v.blur_only) d += "#define FOCAL_NO_SAMPLE 1\n";
  if (v.separable) d += "#define FOCAL_SEPARABLE 1\n";
  if (v.occlusion) d += "#define FOCAL_OCCLUSION 1\n";
  return d;
}

const ShaderProgram& ShaderPrograms::slice(const SliceVariant& v) {
  auto it = m_slices.find(v);
  if (it == m_slices.end()) {
    const std::array<std::string_view, 2> with_occlusion{"occlusion.frag", "slice.frag"};
    const std::span<const std::string_view> files =
        v.occlusion ? std::span<const std::string_view>(with_occlusion) : std::span(with_occlusion).subspan(1);
    it = m_slices.emplace(v, Entry{ShaderProgram("rects.vert", files, slice_defines(v))}).first;
  }
  return sized(it->second);
}

const ShaderProgram& ShaderPrograms::pass(Pass p) {
  std::optional<Entry>& entry = m_passes[static_cast<std::size_t>(p)];
  if (!entry) {
    const PassFiles& files = k_pass_files[static_cast<std::size_t>(p)];
    entry.emplace(Entry{ShaderProgram(files.vertex, files.fragment)});
  }
  return p == Pass::gradient ? entry->program : sized(*entry);
}

std::string sweep_defines(const SweepVariant& v) {
  return "#define FOCAL_COMPOSITE FOCAL_COMPOSITE_SOURCE\n#define FOCAL_OCCLUSION_SWEEP 1\n#define FOCAL_SWEEP_STAGE " +
         std::to_string(v.stage) + "\n#define FOCAL_SWEEP_CLASSIFY " + std::to_string(v.classify) +
         "\n#define FOCAL_SWEEP_RAY_TARGETS " + std::to_string(v.ray_targets) + "\n";
}

const ShaderProgram& ShaderPrograms::sweep(const SweepVariant& v) {
  auto it = m_sweeps.find(v);
  if (it == m_sweeps.end()) {
    const std::array<std::string_view, 2> files{"slice.frag", "occlusion_sweep.frag"};
    // the sampling and applying stages draw the slice's tiles (pixel rectangles), the others one quad
    const bool tiles = v.stage == FOCAL_SWEEP_SAMPLE || v.stage == FOCAL_SWEEP_APPLY;
    const char* vertex = tiles ? "rects.vert" : "quad.vert";
    it = m_sweeps.emplace(v, ShaderProgram(vertex, files, sweep_defines(v))).first;
  }
  return it->second;
}

const ShaderProgram& ShaderPrograms::sized(Entry& entry) const {
  if (entry.width != m_width || entry.height != m_height) {
    entry.program.use();
    glUniform2f(entry.program.uniform("u_target_size"), static_cast<float>(m_width), static_cast<float>(m_height));
    entry.width = m_width;
    entry.height = m_height;
  }
  return entry.program;
}

void ShaderPrograms::set_target_size(int width, int height) {
  m_width = width;
  m_height = height;
}

} // namespace focal::gl

#include <focal/backends/gl/shader_program.h>

#include <array>
#include <vector>

#include <fmt/format.h>
#include <focal_gl_embedded.h>

#include <focal/backends/gl/shader_shared.h>
#include <focal/core/check.h>
#include <focal/core/error.h>
#include <focal/frame/compositing.h>
#include <focal/scene/render_settings.h>
#include <focal/volume/preintegrated_tf.h>

namespace focal::gl {

static_assert(static_cast<float>(FOCAL_TERMINATION_ALPHA) == k_early_termination_alpha,
              "shader_shared.h and compositing.h disagree on early termination");
static_assert(FOCAL_MAX_GRID == k_max_grid, "shader_shared.h and render_settings.h disagree on the grid limit");
static_assert(FOCAL_PREINT_PIECES == k_preint_pieces, "shader_shared.h and preintegrated_tf.h disagree on the pieces");

namespace {

const std::array<ShaderFile, 11> k_files{{
    {"quad.vert", shaders::quad_vert()},
    {"rects.vert", shaders::rects_vert()},
    {"saturated.frag", shaders::saturated_frag()},
    {"copy.frag", shaders::copy_frag()},
    {"slice.frag", shaders::slice_frag()},
    {"blur_x.frag", shaders::blur_x_frag()},
    {"combine.frag", shaders::combine_frag()},
    {"gradient.frag", shaders::gradient_frag()},
    {"occlusion.frag", shaders::occlusion_frag()},
    {"occlusion_sweep.frag", shaders::occlusion_sweep_frag()},
    {"upsample.frag", shaders::upsample_frag()},
}};

struct SamplerUnit {
  const char* name;
  int unit;
};
// the sampler names used by the shaders and their units from shader_shared.h
constexpr std::array<SamplerUnit, 9> k_samplers{{{"u_volume", FOCAL_UNIT_VOLUME},
                                                 {"u_gradients", FOCAL_UNIT_GRADIENTS},
                                                 {"u_tf", FOCAL_UNIT_TF},
                                                 {"u_buffer", FOCAL_UNIT_BUFFER},
                                                 {"u_eye", FOCAL_UNIT_EYE},
                                                 {"u_occlusion", FOCAL_UNIT_OCCLUSION},
                                                 {"u_transmittance", FOCAL_UNIT_TRANSMIT},
                                                 {"u_partial", FOCAL_UNIT_PARTIAL},
                                                 {"u_rays", FOCAL_UNIT_RAYS}}};

struct BlockBinding {
  const char* name;
  GLuint binding;
};
constexpr std::array<BlockBinding, 2> k_blocks{
    {{"FrameUniforms", FOCAL_BINDING_FRAME}, {"SliceUniforms", FOCAL_BINDING_SLICE}}};

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  is_program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  is_program ? glGetProgramInfoLog(object, length, nullptr, log.data())
             : glGetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compile(GLenum stage, std::string_view file, std::string_view body, std::string_view defines) {
  const std::string text = assemble_shader(body, defines);
  const GLuint shader = glCreateShader(stage);
  const char* source = text.c_str();
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(shader, false);
    glDeleteShader(shader);
    throw InputError("gl", std::string(file),
                     fmt::format("the driver rejected the shader{}:\n{}\n(use --renderer cpu)",
                                 defines.empty() ? "" : fmt::format(" with {}", defines), log));
  }
  return shader;
}

} // namespace

std::span<const ShaderFile> shader_files() { return k_files; }

std::string_view shader_file(std::string_view name) {
  for (const auto& f : k_files)
    if (f.name == name) return f.body;
  ::focal::detail::check_failed("shader file is embedded", __FILE__, __LINE__, std::string(name));
}

std::string joined_bodies(std::span<const std::string_view> names) {
  std::string body;
  for (const std::string_view name : names) {
    if (!body.empty()) body += "\n#line 1\n";
    body += shader_file(name);
  }
  return body;
}

std::string assemble_shader(std::string_view body, std::string_view defines) {
  std::string text = "#version 330 core\n";
  text += defines;
  if (!defines.empty() && defines.back() != '\n') text += '\n';
  text += shaders::shader_shared_h();
  text += "\n#line 1\n"; // compiler messages give the shader file's own line numbers
  text += body;
  return text;
}

ShaderProgram::ShaderProgram(std::string_view vertex_file, std::string_view fragment_file, std::string_view defines)
    : ShaderProgram(vertex_file, std::span<const std::string_view>(&fragment_file, 1), defines) {}

ShaderProgram::ShaderProgram(std::string_view vertex_file, std::span<const std::string_view> fragment_files,
                             std::string_view defines) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_file, shader_file(vertex_file), defines);
  std::string fragment_file;
  for (const std::string_view f : fragment_files)
    fragment_file += (fragment_file.empty() ? "" : " + ") + std::string(f);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment_file, joined_bodies(fragment_files), defines);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  m_program = Program::create();
  const GLuint p = m_program.id();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDetachShader(p, vs);
  glDetachShader(p, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok)
    throw InputError(
        "gl", fmt::format("{} + {}", vertex_file, fragment_file),
        fmt::format("the driver could not link the program:\n{}\n(use --renderer cpu)", info_log(p, true)));
  glUseProgram(p);
  for (const auto& s : k_samplers)
    if (const GLint location = glGetUniformLocation(p, s.name); location >= 0) glUniform1i(location, s.unit);
  for (const auto& b : k_blocks)
    if (const GLuint index = glGetUniformBlockIndex(p, b.name); index != GL_INVALID_INDEX)
      glUniformBlockBinding(p, index, b.binding);
#ifndef NDEBUG
  // every sampler the shaders declare must have a unit in k_samplers
  GLint count = 0;
  glGetProgramiv(p, GL_ACTIVE_UNIFORMS, &count);
  for (GLint i = 0; i < count; ++i) {
    std::array<char, 128> name{};
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(p, static_cast<GLuint>(i), name.size(), nullptr, &size, &type, name.data());
    if (type != GL_SAMPLER_2D && type != GL_SAMPLER_3D && type != GL_SAMPLER_2D_ARRAY) continue;
    bool known = false;
    for (const auto& s : k_samplers) known = known || std::string_view(name.data()) == s.name;
    if (!known) ::focal::detail::check_failed("sampler has a texture unit", __FILE__, __LINE__, name.data());
  }
#endif
  glUseProgram(0);
}

} // namespace focal::gl

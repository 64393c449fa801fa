#pragma once
// Shader programs from the embedded shaders/*.vert|*.frag files, with shader_shared.h
// inserted after the #version line and compile-time variant #defines before it.
#include <span>
#include <string>
#include <string_view>

#include <focal/backends/gl/gl_objects.h>

namespace focal::gl {

/// One embedded shader file.
struct ShaderFile {
  std::string_view name; ///< file name, e.g. "slice.frag"
  std::string_view body; ///< its text as in the repository
};

/// Every embedded shader file (for glslangValidator in the tests).
std::span<const ShaderFile> shader_files();
/// The embedded file `name`; aborts when there is none (a build error).
std::string_view shader_file(std::string_view name);

/// The text handed to the compiler: "#version 330 core", `defines` (lines such as
/// "#define FOCAL_COMPOSITE 1"), shader_shared.h, a #line directive, the body.
std::string assemble_shader(std::string_view body, std::string_view defines = {});

/// The bodies of embedded files `names` in order, each after a "#line 1" directive, so that
/// compiler messages give each file's own line numbers (the first file's line needs none).
std::string joined_bodies(std::span<const std::string_view> names);

/// A linked program whose sampler uniforms are bound to the FOCAL_UNIT_* texture units and
/// whose uniform blocks to the FOCAL_BINDING_* points. Throws InputError with the
/// compiler's or linker's log when the driver rejects it.
class ShaderProgram {
public:
  ShaderProgram() = default;
  ShaderProgram(std::string_view vertex_file, std::string_view fragment_file, std::string_view defines = {});
  /// A fragment shader made of several files, in order (e.g. occlusion.frag + slice.frag).
  ShaderProgram(std::string_view vertex_file, std::span<const std::string_view> fragment_files,
                std::string_view defines = {});

  GLuint id() const { return m_program.id(); }
  void use() const { glUseProgram(m_program.id()); }
  /// Location of a plain uniform (−1 when the compiler removed it).
  GLint uniform(const char* name) const { return glGetUniformLocation(m_program.id(), name); }

private:
  Program m_program;
};

} // namespace focal::gl

#include <focal/backends/gl/gl_renderer.h>

#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#include <focal/backends/gl/egl_context.h>
#include <focal/backends/gl/frame_uniforms.h>
#include <focal/backends/gl/gl_check.h>
#include <focal/backends/gl/render_targets.h>
#include <focal/backends/gl/shader_program.h>
#include <focal/backends/gl/tf_texture.h>
#include <focal/backends/gl/volume_textures.h>
#include <focal/render/frame_setup.h>

namespace focal::gl {

namespace {

std::string composite_define(int composite, bool hardware_filtering) {
  std::string d = "#define FOCAL_COMPOSITE " + std::to_string(composite) + "\n";
  if (hardware_filtering) d += "#define FOCAL_HARDWARE_FILTER 1\n";
  return d;
}

// One slice to draw: its index k, the pixels it covers and, under a tilted plane, its
// u_tilted for the set it is drawn in.
struct SliceDraw {
  int k = 0;
  PixelRect rect;
  glm::vec4 tilted{0.0f};
};

class GlRenderer final : public Renderer {
public:
  GlRenderer(std::shared_ptr<GlContext> context, const GlRendererOptions& options)
      : m_context(std::move(context)), m_options(options) {
    m_context->make_current();
    m_source = ShaderProgram("quad.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_SOURCE, false));
    m_back =
        ShaderProgram("quad.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_BACK, options.hardware_filtering));
    m_front =
        ShaderProgram("quad.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_FRONT, options.hardware_filtering));
    m_combine = ShaderProgram("quad.vert", "combine.frag");
    m_gradient = ShaderProgram("quad.vert", "gradient.frag");
    m_vertex_array = VertexArray::create();
    FOCAL_GL_DCHECK("renderer setup");
  }

  ~GlRenderer() override {
    try {
      m_context->make_current(); // GL objects are deleted in the members' destructors
    } catch (...) {
    }
  }

  std::string_view name() const override { return "gl"; }

protected:
  Image draw(const FrameSetup& frame, const Scene& /*scene*/, const Volume& volume,
             const ProgressCallback& progress) override {
    m_context->make_current();
    const View& view = frame.view;
    m_targets.resize(view.width, view.height, m_options.half_float_buffers);
    m_volume.update(volume);
    m_tf.update(frame.lut);
    m_frame_block.upload(make_frame_uniforms(frame, volume.geometry));

    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_VOLUME);
    glBindTexture(GL_TEXTURE_3D, m_volume.values());
    if (frame.shading.precomputed_gradients) {
      const GLuint gradients = m_volume.gradients(m_gradient, m_vertex_array.id());
      glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_GRADIENTS);
      glBindTexture(GL_TEXTURE_3D, gradients);
    }
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_TF);
    glBindTexture(GL_TEXTURE_2D, m_tf.id());

    // slices with a footprint, in plan order, and their uniform blocks
    const int count = frame.plan.slice_count();
    std::vector<SliceDraw> draws(static_cast<std::size_t>(count));
    std::vector<shared::SliceUniforms> blocks(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
      const SliceFootprint fp = slice_footprint(view, volume.geometry, frame.plan.depths[k]);
      draws[k].k = k;
      if (fp.empty()) continue;
      const double dilation = frame.dof && !tilted_dof(frame) ? frame.filters.dilation[k] : 0.0;
      draws[k].rect = fp.bounds(dilation, view.width, view.height);
      blocks[k] = make_slice_uniforms(frame, volume.geometry, k, fp);
    }
    m_slice_blocks.upload(blocks);

    glViewport(0, 0, view.width, view.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(m_vertex_array.id());
    const int result = !frame.dof          ? draw_no_dof(draws)
                       : tilted_dof(frame) ? draw_dof_tilted(frame, volume.geometry, draws)
                                           : draw_dof(frame, draws);

    Image image(view.width, view.height);
    m_targets.read(result, &image.pixels[0].x);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (progress) progress(1.0);
    return image;
  }

private:
  void set_rect(const ShaderProgram& program, PixelRect r) const {
    glUniform4f(program.uniform("u_rect"), static_cast<float>(r.x0), static_cast<float>(r.y0), static_cast<float>(r.x1),
                static_cast<float>(r.y1));
  }
  void set_target_size(const ShaderProgram& program) const {
    glUniform2f(program.uniform("u_target_size"), static_cast<float>(m_targets.width()),
                static_cast<float>(m_targets.height()));
  }

  // docs/design.md §3: every slice front to back, A ← A + (1 − A.α)·S, by blending.
  int draw_no_dof(const std::vector<SliceDraw>& draws) {
    m_targets.clear(0);
    glBindFramebuffer(GL_FRAMEBUFFER, m_targets.framebuffer(0));
    m_source.use();
    set_target_size(m_source);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    for (const SliceDraw& d : draws) {
      if (d.rect.empty()) continue;
      m_slice_blocks.bind(d.k);
      set_rect(m_source, d.rect);
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
      FOCAL_GL_DCHECK("no-DOF slice");
    }
    glDisable(GL_BLEND);
    return 0;
  }

  // One DOF set (docs/design.md §4.2–4.3) ping-ponging between targets a and b, visiting `order`:
  // each slice reads the buffer from one and writes the other over its dilated footprint.
  // Invariant: after each slice the two targets differ only inside the rectangle just
  // drawn, so copying that rectangle before the next slice makes pixels the next slice
  // does not write keep their value. Returns the target holding the result.
  int draw_set(const ShaderProgram& program, const std::vector<SliceDraw>& order, int a, int b) {
    m_targets.clear(a);
    m_targets.clear(b);
    program.use();
    set_target_size(program);
    int current = a, next = b;
    PixelRect last;
    const GLint tilted = program.uniform("u_tilted");
    for (const SliceDraw& d : order) {
      const int k = d.k;
      if (d.rect.empty()) continue;
      m_targets.copy(current, next, last);
      glBindFramebuffer(GL_FRAMEBUFFER, m_targets.framebuffer(next));
      glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
      glBindTexture(GL_TEXTURE_2D, m_targets.texture(current));
      m_slice_blocks.bind(k);
      set_rect(program, d.rect);
      glUniform4f(tilted, d.tilted.x, d.tilted.y, d.tilted.z, d.tilted.w);
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
      FOCAL_GL_DCHECK("DOF slice");
      last = d.rect;
      std::swap(current, next);
    }
    return current;
  }

  int draw_dof(const FrameSetup& frame, const std::vector<SliceDraw>& draws) {
    const int count = frame.plan.slice_count(), first_back = frame.plan.first_back;
    std::vector<SliceDraw> back, front;
    for (int k = count - 1; k >= first_back; --k) back.push_back(draws[k]); // far → near
    for (int k = 0; k < first_back; ++k) front.push_back(draws[k]);         // near → far
    return combine(draw_set(m_back, back, 0, 1), front);
  }

  // docs/design.md §4.6: each set's slices in its order, each with its own dilation and side.
  int draw_dof_tilted(const FrameSetup& frame, const VolumeGeometry& geometry, const std::vector<SliceDraw>& draws) {
    const View& view = frame.view;
    const TiltedFilters& filters = frame.tilted;
    const auto order = [&](const TiltedSet& set) {
      std::vector<SliceDraw> out;
      for (const TiltedSlice& t : set.slices) {
        if (draws[t.k].rect.empty()) continue;
        const SliceFootprint fp = slice_footprint(view, geometry, frame.plan.depths[t.k]);
        const double dilation = filters.dilation(set, t, fp, view.width, view.height);
        const double from = filters.mode == DofMode::paper ? t.inv_depth : t.blur_inv_depth;
        out.push_back({t.k, fp.bounds(dilation, view.width, view.height),
                       glm::vec4(glm::dvec4(set.side * t.inv_depth, set.side * from, t.blur ? 1.0 : 0.0, dilation))});
      }
      return out;
    };
    const std::vector<SliceDraw> back = order(filters.back);
    return combine(draw_set(m_back, back, 0, 1), order(filters.front));
  }

  // The front set into target 2 or the one the eye buffer is not in, then F = I + (1 − I.α)·E.
  int combine(int eye, const std::vector<SliceDraw>& front) {
    const int spare = 1 - eye;
    const int intermediate = draw_set(m_front, front, 2, spare);
    const int out = intermediate == 2 ? spare : 2;
    // F = I + (1 − I.α)·E (docs/design.md §4.4)
    glBindFramebuffer(GL_FRAMEBUFFER, m_targets.framebuffer(out));
    m_combine.use();
    set_target_size(m_combine);
    set_rect(m_combine, {0, 0, m_targets.width(), m_targets.height()});
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
    glBindTexture(GL_TEXTURE_2D, m_targets.texture(intermediate));
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_EYE);
    glBindTexture(GL_TEXTURE_2D, m_targets.texture(eye));
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    FOCAL_GL_DCHECK("DOF combine");
    return out;
  }

  std::shared_ptr<GlContext> m_context; // first member: destroyed last
  GlRendererOptions m_options;
  ShaderProgram m_source, m_back, m_front, m_combine, m_gradient;
  VertexArray m_vertex_array;
  VolumeTextures m_volume;
  TfTexture m_tf;
  FrameBlockBuffer m_frame_block;
  SliceBlockBuffer m_slice_blocks;
  RenderTargets m_targets;
};

} // namespace

std::unique_ptr<Renderer> make_gl_renderer(const GlRendererOptions& options) {
  std::shared_ptr<GlContext> context = make_egl_context();
  // diagnostics for benchmarks: which device renders (an NVIDIA GPU or Mesa's llvmpipe)
  if (const char* verbose = std::getenv("FOCAL_GL_VERBOSE"); verbose && std::string_view(verbose) != "0")
    std::fprintf(stderr, "focal gl: %s\n", context->description().c_str());
  return make_gl_renderer(std::move(context), options);
}

std::unique_ptr<Renderer> make_gl_renderer(std::shared_ptr<GlContext> context, const GlRendererOptions& options) {
  return std::make_unique<GlRenderer>(std::move(context), options);
}

} // namespace focal::gl

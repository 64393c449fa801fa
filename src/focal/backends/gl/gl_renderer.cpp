#include <focal/backends/gl/gl_renderer.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#include <focal/backends/gl/egl_context.h>
#include <focal/backends/gl/frame_plan.h>
#include <focal/backends/gl/frame_uniforms.h>
#include <focal/backends/gl/geometry_batch.h>
#include <focal/backends/gl/gl_check.h>
#include <focal/backends/gl/occlusion_layers.h>
#include <focal/backends/gl/occupied_tiles.h>
#include <focal/backends/gl/render_targets.h>
#include <focal/backends/gl/shader_programs.h>
#include <focal/backends/gl/slice_draw.h>
#include <focal/backends/gl/tf_texture.h>
#include <focal/backends/gl/upsample_pass.h>
#include <focal/backends/gl/volume_textures.h>
#include <focal/core/check.h>
#include <focal/frame/frame_setup.h>
#include <focal/scene/render_settings.h>
#include <focal/volume/occupancy_grid.h>

namespace focal::gl {

namespace {

// The render target that holds a separable blur's x pass (RenderTargets::k_count − 1).
constexpr int k_x_pass_target = RenderTargets::k_count - 1;

// No-DOF slices drawn between two updates of the early-termination mask: each update is a
// pass over the drawn pixels (and a sync point), so it is paid for every few slices; a pixel
// goes on compositing for at most this many slices after its opacity reached
// k_early_termination_alpha.
constexpr int k_termination_period = 4;

class GlRenderer final : public Renderer {
public:
  explicit GlRenderer(std::shared_ptr<GlContext> context) : m_context(std::move(context)) {
    m_context->make_current();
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
  // Its levels shade at their own pixel centres (render.coarse_shading); the block means of
  // coarse_shading: false, and directional occlusion (whose planes are full-resolution, so the
  // CPU takes that path), are drawn at full resolution instead.
  bool draws_blur_levels(const FrameSetup& frame) const override {
    return frame.coarse_shading && frame.shading.settings.occlusion == OcclusionModel::none;
  }

protected:
  // The resources the frame needs, its plan (CPU), then its passes (GL).
  Image draw(const FrameSetup& frame, const Volume& volume, const ProgressCallback& progress) override {
    m_context->make_current();
    const View& view = frame.view;
    // empty-space skipping: the macro cells the TF makes visible (the CPU's grid)
    if (!m_minmax.computed_from(volume)) m_minmax = MinMaxGrid(volume);
    const OccupancyGrid occupancy(m_minmax, frame.lut);
    const OccupiedTiles occupied(occupancy, glm::dvec3(glm::max(volume.geometry.dims - 1, glm::ivec3(0))));
    const GlFramePlan plan = m_planner.plan(frame, volume, occupancy, occupied, m_geometry);
    // the targets of the frame and of the DOF sets' coarser levels, before the resources are
    // bound (allocating a texture binds it to the active unit)
    for (std::size_t level = 0; level < plan.levels.size(); ++level)
      m_targets[level].resize(plan.levels[level].width, plan.levels[level].height, frame.gl.half_float_buffers);
    use_level(0);
    bind_resources(frame, volume);
    m_slice_blocks.upload(plan.blocks);
    m_geometry.upload();
    // directional occlusion: O of every slice before any shading (docs/design.md §2.1)
    m_occlusion_on = frame.shading.settings.occlusion != OcclusionModel::none;
    FOCAL_CHECK(!m_occlusion_on || plan.levels.size() == 1); // its planes are full-resolution (draws_blur_levels)
    if (m_occlusion_on) m_occlusion.compute(frame, volume.geometry, plan.blocks, occupied, m_slice_blocks, m_programs);

    use_level(0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    m_hardware_filter = frame.gl.hardware_filtering;
    const int result = !frame.dof ? draw_no_dof(plan.front) : combine(draw_set(true, plan.back, 0, 1), plan.front);

    Image image(view.width, view.height);
    m_targets[0].read(result, &image.pixels[0].x);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (progress) progress(1.0);
    return image;
  }

private:
  // The render targets of the level the passes draw at now (use_level).
  const RenderTargets& targets() const { return m_targets[static_cast<std::size_t>(m_level)]; }

  // The passes from now on draw into resolution level `level`'s targets (0: the frame's).
  void use_level(int level) {
    m_level = level;
    glViewport(0, 0, targets().width(), targets().height());
    m_programs.set_target_size(targets().width(), targets().height());
  }

  // The volume, its gradients where precomputed, the TF and the frame's uniform block.
  void bind_resources(const FrameSetup& frame, const Volume& volume) {
    m_volume.update(volume);
    m_tf.update(frame.lut, frame.preint);
    m_frame_block.upload(make_frame_uniforms(frame, volume.geometry));
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_VOLUME);
    glBindTexture(GL_TEXTURE_3D, m_volume.values());
    if (frame.shading.precomputed_gradients) {
      const GLuint gradients = m_volume.gradients(m_programs.pass(Pass::gradient), m_vertex_array.id());
      glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_GRADIENTS);
      glBindTexture(GL_TEXTURE_3D, gradients);
    }
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_TF);
    glBindTexture(GL_TEXTURE_2D, m_tf.id());
  }

  // The slice shader of a DOF set: with samples or blur-only, one pass or a separable y pass.
  const ShaderProgram& set_program(bool back, bool blur_only, bool separable) {
    return m_programs.slice({back ? FOCAL_COMPOSITE_BACK : FOCAL_COMPOSITE_FRONT, blur_only, separable,
                             m_hardware_filter && !separable, m_occlusion_on && !blur_only});
  }

  static void set_rect(const ShaderProgram& program, PixelRect r) {
    glUniform4f(program.uniform("u_rect"), static_cast<float>(r.x0), static_cast<float>(r.y0), static_cast<float>(r.x1),
                static_cast<float>(r.y1));
  }

  // A full-target quad of pass `program` (already in use) over `rect`.
  void draw_quad(const ShaderProgram& program, PixelRect rect) {
    set_rect(program, rect);
    glBindVertexArray(m_vertex_array.id());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }

  // A slice's occupied tiles composited into `target` by blending: no DOF and the front set
  // A <- A + (1 - A.alpha)*S (ONE_MINUS_DST_ALPHA, ONE); the back set E <- S + (1 - S.alpha)*E
  // (ONE, ONE_MINUS_SRC_ALPHA). No buffer is read, so nothing has to be ping-ponged.
  void blend_slice(const SliceDraw& d, int target, bool back) {
    glBindFramebuffer(GL_FRAMEBUFFER, targets().framebuffer(target));
    SliceVariant variant;
    variant.occlusion = m_occlusion_on;
    const ShaderProgram& program = m_programs.slice(variant);
    program.use();
    if (m_occlusion_on) m_occlusion.bind(program, d.k);
    glEnable(GL_BLEND);
    if (back)
      glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    else
      glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    m_geometry.bind();
    m_slice_blocks.bind(d.k);
    GeometryBatch::draw(d.tiles);
    FOCAL_GL_DCHECK("blended slice");
  }

  // Early ray termination: marks in target 0's stencil the pixels of `rect` whose opacity
  // reached k_early_termination_alpha (saturated.frag), so later slices' fragments there fail
  // the stencil test before they are shaded. Already marked pixels are not tested again.
  void mark_saturated(PixelRect rect) {
    if (rect.empty()) return;
    glDisable(GL_BLEND);
    glBindFramebuffer(GL_FRAMEBUFFER, targets().stencil_framebuffer());
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
    glBindTexture(GL_TEXTURE_2D, targets().texture(0));
    const ShaderProgram& saturated = m_programs.pass(Pass::saturated);
    saturated.use();
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    draw_quad(saturated, rect);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    FOCAL_GL_DCHECK("termination mask");
  }

  // docs/design.md §3: every slice front to back, A <- A + (1 - A.alpha)*S, by blending, over
  // its occupied tiles only, and not where the stencil marks the ray as finished.
  int draw_no_dof(const std::vector<SliceDraw>& draws) {
    targets().clear(0);
    targets().clear_depth_stencil();
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    int since_mark = 0;
    PixelRect unmarked; // pixels drawn since the last mask update
    for (const SliceDraw& d : draws) {
      if (d.tiles.empty()) continue;
      blend_slice(d, 0, false);
      unmarked = unite(unmarked, d.drawn);
      if (++since_mark < k_termination_period) continue;
      mark_saturated(unmarked);
      since_mark = 0;
      unmarked = {};
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    return 0;
  }

  // One blurring slice of a DOF set (draw_set): the x pass of a separable filter into
  // k_x_pass_target, then the slice's full and blur-only tiles, reading `current` (or the
  // x pass) and writing `other` at depth z.
  void blur_slice(const SliceDraw& d, bool back, int current, int other, float z) {
    glDisable(GL_BLEND);
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
    glBindTexture(GL_TEXTURE_2D, targets().texture(current));
    m_geometry.bind();
    m_slice_blocks.bind(d.k);
    if (d.separable) { // the x pass, read by the slice's y pass
      glDisable(GL_DEPTH_TEST);
      glBindFramebuffer(GL_FRAMEBUFFER, targets().framebuffer(k_x_pass_target));
      m_programs.pass(Pass::blur_x).use();
      GeometryBatch::draw(d.x_pass);
      glBindTexture(GL_TEXTURE_2D, targets().texture(k_x_pass_target));
      FOCAL_GL_DCHECK("DOF x pass");
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glBindFramebuffer(GL_FRAMEBUFFER, targets().framebuffer(other));
    for (const bool blur_only : {false, true}) {
      const VertexRange tiles = blur_only ? d.blur_tiles : d.tiles;
      if (blur_only && tiles.empty()) continue;
      const ShaderProgram& program = set_program(back, blur_only, d.separable);
      program.use();
      glUniform1f(program.uniform("u_depth"), z);
      glUniform4f(program.uniform("u_tilted"), d.tilted.x, d.tilted.y, d.tilted.z, d.tilted.w);
      glUniform1f(program.uniform("u_tilted_owed"), d.tilted_owed);
      if (m_occlusion_on && !blur_only) m_occlusion.bind(program, d.k);
      GeometryBatch::draw(tiles);
    }
    if (d.separable) { // for the catch-up
      glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
      glBindTexture(GL_TEXTURE_2D, targets().texture(current));
    }
    FOCAL_GL_DCHECK("DOF slice");
  }

  // Upsamples the set's buffer, in target `current` of the present level, level by level down
  // to `level`, each into target `current` of the next finer level, which is still zero (a
  // set only gets finer). `content` bounds the buffer's non-zero pixels; returns their bounds
  // at `level`.
  PixelRect descend(int level, int current, PixelRect content) {
    while (m_level > level) {
      const GLuint coarse = targets().texture(current);
      const RenderTargets& fine = m_targets[static_cast<std::size_t>(m_level - 1)];
      content = upsampled_rect(content, fine.width(), fine.height());
      draw_upsample(m_programs, m_vertex_array.id(), coarse, fine.framebuffer(current), fine.width(), fine.height(),
                    content);
      use_level(m_level - 1);
    }
    return content;
  }

  // One DOF set (docs/design.md §4, traversal steps 2–3) in targets a and b, visiting `order`,
  // each slice at its level (SliceDraw::level): the set starts at its first slice's and, where
  // a slice's is finer, upsamples the buffer into that level's targets (descend).
  // A slice with a blur reads the buffer from `current` and writes the other target over its
  // dilated footprint; one without (radius 0) blends into `current` (blend_slice). Invariant:
  // `current` holds the buffer everywhere, and the other target differs from it only inside
  // `stale`. A blurring slice writes depth z_j (decreasing from slice to slice) where it
  // writes colour; then the catch-up pass copies `stale` from `current` with the depth test
  // LESS, so only the stale pixels the slice did not write are copied (the blurred slice
  // already brought the others up to date) and no full copy pass is needed.
  // Returns the target holding the result, at full resolution.
  int draw_set(bool back, const std::vector<SliceDraw>& order, int a, int b) {
    const int top = order.empty() ? 0 : order.front().level;
    for (int level = top; level >= 0; --level) {
      const RenderTargets& t = m_targets[static_cast<std::size_t>(level)];
      t.clear(a);
      t.clear(b);
      t.clear_depth_stencil();
    }
    use_level(top);
    int current = a, other = b;
    PixelRect stale, content; // content: bounds the buffer's non-zero pixels
    int blurring = 0;
    for (const SliceDraw& d : order) blurring += d.blend ? 0 : 1;
    int j = 0;
    for (const SliceDraw& d : order) {
      if (d.level < m_level) stale = content = descend(d.level, current, content); // the other target is zero
      if (d.tiles.empty() && d.blur_tiles.empty()) continue;                       // nothing to change
      content = unite(content, d.drawn);
      if (d.blend) {
        glDisable(GL_DEPTH_TEST);
        blend_slice(d, current, back);
        stale = unite(stale, d.drawn);
        continue;
      }
      const float z = 1.0f - 2.0f * static_cast<float>(++j) / static_cast<float>(blurring + 1);
      blur_slice(d, back, current, other, z);
      if (!stale.empty()) { // catch-up: stale pixels this slice did not write
        glDepthFunc(GL_LESS);
        glDepthMask(GL_FALSE);
        const ShaderProgram& copy = m_programs.pass(Pass::copy);
        copy.use();
        glUniform1f(copy.uniform("u_depth"), z);
        draw_quad(copy, stale);
        FOCAL_GL_DCHECK("DOF catch-up");
      }
      stale = d.drawn; // the slice changed pixels only there
      std::swap(current, other);
    }
    descend(0, current, content);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    return current;
  }

  // The front set into target 2 or the one the eye buffer is not in, then
  // F = I + (1 − I.α)·E (docs/design.md §4, traversal step 4).
  int combine(int eye, const std::vector<SliceDraw>& front) {
    const int spare = 1 - eye;
    const int intermediate = draw_set(false, front, 2, spare);
    const int out = intermediate == 2 ? spare : 2;
    glBindFramebuffer(GL_FRAMEBUFFER, targets().framebuffer(out));
    const ShaderProgram& combine = m_programs.pass(Pass::combine);
    combine.use();
    glUniform1f(combine.uniform("u_depth"), 0.0f);
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
    glBindTexture(GL_TEXTURE_2D, targets().texture(intermediate));
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_EYE);
    glBindTexture(GL_TEXTURE_2D, targets().texture(eye));
    draw_quad(combine, {0, 0, targets().width(), targets().height()});
    FOCAL_GL_DCHECK("DOF combine");
    return out;
  }

  std::shared_ptr<GlContext> m_context; // first member: destroyed last
  ShaderPrograms m_programs;
  bool m_hardware_filter = false; ///< this frame's render.gl_hardware_filter
  bool m_occlusion_on = false;    ///< this frame's shading.occlusion is not none
  OcclusionLayers m_occlusion;    ///< its stored planes, kept across frames
  VertexArray m_vertex_array;
  GeometryBatch m_geometry;
  FramePlanner m_planner;
  MinMaxGrid m_minmax; // of the resident volume; the occupancy derived from it follows the TF
  VolumeTextures m_volume;
  TfTexture m_tf;
  FrameBlockBuffer m_frame_block;
  SliceBlockBuffer m_slice_blocks;
  /// Per resolution level (0: the frame's, L: View::halved L times), as far as a frame used them
  std::array<RenderTargets, k_max_blur_levels + 1> m_targets;
  int m_level = 0; ///< the level the passes draw at (use_level)
};

} // namespace

std::unique_ptr<Renderer> make_gl_renderer() {
  std::shared_ptr<GlContext> context = make_egl_context();
  // diagnostics for benchmarks: which device renders (an NVIDIA GPU or Mesa's llvmpipe)
  if (const char* verbose = std::getenv("FOCAL_GL_VERBOSE"); verbose && std::string_view(verbose) != "0")
    std::fprintf(stderr, "focal gl: %s\n", context->description().c_str());
  return make_gl_renderer(std::move(context));
}

std::unique_ptr<Renderer> make_gl_renderer(std::shared_ptr<GlContext> context) {
  return std::make_unique<GlRenderer>(std::move(context));
}

} // namespace focal::gl

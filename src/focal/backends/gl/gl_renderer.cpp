#include <focal/backends/gl/gl_renderer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include <focal/backends/gl/blur_regions.h>
#include <focal/backends/gl/content_rows.h>
#include <focal/backends/gl/culled_tiles.h>
#include <focal/backends/gl/egl_context.h>
#include <focal/backends/gl/frame_uniforms.h>
#include <focal/backends/gl/geometry_batch.h>
#include <focal/backends/gl/gl_check.h>
#include <focal/backends/gl/occupied_tiles.h>
#include <focal/backends/gl/render_targets.h>
#include <focal/backends/gl/shader_program.h>
#include <focal/backends/gl/slice_draw.h>
#include <focal/backends/gl/tf_texture.h>
#include <focal/backends/gl/volume_textures.h>
#include <focal/core/error.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/sample_shader.h>
#include <focal/frame/segment_lengths.h>
#include <focal/kernels/back_set_culling.h>
#include <focal/volume/occupancy_grid.h>

namespace focal::gl {

namespace {

std::string composite_define(int composite, bool hardware_filtering, bool no_sample = false, bool separable = false) {
  std::string d = "#define FOCAL_COMPOSITE " + std::to_string(composite) + "\n";
  if (hardware_filtering) d += "#define FOCAL_HARDWARE_FILTER 1\n";
  if (no_sample) d += "#define FOCAL_NO_SAMPLE 1\n";
  if (separable) d += "#define FOCAL_SEPARABLE 1\n";
  return d;
}

// The render target that holds a separable blur's x pass (RenderTargets::k_count − 1).
constexpr int k_x_pass_target = RenderTargets::k_count - 1;

// The programs of one DOF set: the full shader and the blur-only variant, each with the
// one-pass filter and with the y pass of the separable one.
struct SetPrograms {
  const ShaderProgram *full, *blur_only, *full_separable, *blur_only_separable;
};

// Whether a slice's filter runs as an x pass and a y pass (2n fetches each) rather than in
// one pass of 4n² fetches: worth the second pass for the general grid, not for the n = 2
// sub-pixel filter that slice.frag computes from 9 texels.
bool separable_filter(int n, double radius, const GlRendererOptions& options) {
  return options.separable_blur && !options.hardware_filtering && n >= 2 && radius > 0.0 && !(n == 2 && radius < 2.0);
}

// No-DOF slices drawn between two updates of the early-termination mask: each update is a
// pass over the drawn pixels (and a sync point), so it is paid for every few slices; a pixel
// goes on compositing for at most this many slices after its opacity reached k_early_termination_alpha.
constexpr int k_termination_period = 4;

// Pixels by which a blurring slice's polygon is drawn larger than its dilated footprint, so
// every pixel centre slice.frag's exact test accepts is rasterised.
constexpr double k_polygon_margin = 0.75;

// Whether a tile of slice k is hidden: culled whole by the pre-pass's current group (no test
// where slice k culls nothing).
std::function<bool(PixelRect)> hidden_tiles(BackSetCulling* culling, int first_back, int k) {
  if (culling == nullptr || k < first_back || !culling->prepare(k)) return {};
  return [&c = *culling](PixelRect tile) { return tile_culled(c, tile); };
}

class GlRenderer final : public Renderer {
public:
  GlRenderer(std::shared_ptr<GlContext> context, const GlRendererOptions& options)
      : m_context(std::move(context)), m_options(options) {
    m_context->make_current();
    m_back =
        ShaderProgram("rects.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_BACK, options.hardware_filtering));
    m_front =
        ShaderProgram("rects.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_FRONT, options.hardware_filtering));
    m_back_blur = ShaderProgram("rects.vert", "slice.frag",
                                composite_define(FOCAL_COMPOSITE_BACK, options.hardware_filtering, true));
    m_front_blur = ShaderProgram("rects.vert", "slice.frag",
                                 composite_define(FOCAL_COMPOSITE_FRONT, options.hardware_filtering, true));
    m_back_separable =
        ShaderProgram("rects.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_BACK, false, false, true));
    m_front_separable =
        ShaderProgram("rects.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_FRONT, false, false, true));
    m_back_blur_separable =
        ShaderProgram("rects.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_BACK, false, true, true));
    m_front_blur_separable =
        ShaderProgram("rects.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_FRONT, false, true, true));
    m_blur_x = ShaderProgram("rects.vert", "blur_x.frag");
    m_source = ShaderProgram("rects.vert", "slice.frag", composite_define(FOCAL_COMPOSITE_SOURCE, false));
    m_saturated = ShaderProgram("quad.vert", "saturated.frag");
    m_copy = ShaderProgram("quad.vert", "copy.frag");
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
  Image draw(const FrameSetup& frame, const Volume& volume, const ProgressCallback& progress) override {
    if (frame.shading.settings.occlusion != OcclusionModel::none)
      throw InputError("render", "shading.occlusion",
                       "the GL renderer has no occlusion shading yet (use --renderer cpu or reference)");
    m_context->make_current();
    const View& view = frame.view;
    m_targets.resize(view.width, view.height, m_options.half_float_buffers);
    m_volume.update(volume);
    m_tf.update(frame.lut, frame.preint);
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

    // empty-space skipping: the macro cells the TF makes visible (the CPU's grid)
    if (!m_minmax.computed_from(volume)) m_minmax = MinMaxGrid(volume);
    const OccupancyGrid occupancy(m_minmax, frame.lut);
    const OccupiedTiles occupied(occupancy, glm::dvec3(glm::max(volume.geometry.dims - 1, glm::ivec3(0))));

    const bool tilted = tilted_dof(frame);
    FrameDraws plan = plan_slices(frame, volume.geometry, tilted);
    m_slice_blocks.upload(plan.blocks);

    // back-set occlusion culling: the CPU's pre-pass (kernels/back_set_culling.h), on the fly
    // gradients, no lighting; tiles it culls whole hold no visible sample (culled_tiles.h)
    const int count = frame.plan.slice_count();
    std::optional<BackSetCulling> culling;
    if (frame.dof && !tilted && frame.cull_occluded && frame.plan.first_back < count) {
      const SampleShader shader(frame, volume, nullptr, &occupancy);
      culling.emplace(frame, SpanShader(shader), volume.geometry, segment_lengths(frame, m_segment_lengths));
      if (!culling->enabled()) culling.reset();
    }
    BackSetCulling* const cull = culling ? &*culling : nullptr;

    // the geometry: each set in its order, following where its buffer can be non-zero
    m_geometry.clear();
    if (!frame.dof) {
      plan_set(frame, occupied, cull, plan, 0, count, 1);
    } else if (!tilted) {
      plan_set(frame, occupied, cull, plan, count - 1, frame.plan.first_back - 1, -1); // back set, far to near
      plan_set(frame, occupied, cull, plan, 0, frame.plan.first_back, 1);              // front set, near to far
    }

    glViewport(0, 0, view.width, view.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    for (const ShaderProgram* p :
         {&m_source, &m_back, &m_front, &m_back_blur, &m_front_blur, &m_back_separable, &m_front_separable,
          &m_back_blur_separable, &m_front_blur_separable, &m_blur_x, &m_saturated, &m_copy, &m_combine})
      set_target_size(*p);
    if (!tilted) m_geometry.upload();
    const std::vector<SliceDraw>& draws = plan.draws;
    const int result = !frame.dof ? draw_no_dof(draws)
                       : tilted   ? draw_dof_tilted(frame, volume.geometry, draws)
                                  : draw_dof(frame, draws);

    Image image(view.width, view.height);
    m_targets.read(result, &image.pixels[0].x);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (progress) progress(1.0);
    return image;
  }

private:
  // The slices with a footprint, in plan order, and their uniform blocks.
  static FrameDraws plan_slices(const FrameSetup& frame, const VolumeGeometry& geometry, bool tilted) {
    const View& view = frame.view;
    const auto count = static_cast<std::size_t>(frame.plan.slice_count());
    FrameDraws plan{std::vector<SliceDraw>(count), std::vector<SliceFootprint>(count),
                    std::vector<shared::SliceUniforms>(count)};
    for (int k = 0; k < frame.plan.slice_count(); ++k) {
      const SliceFootprint& fp = plan.footprints[k] = slice_footprint(view, geometry, frame.plan.depths[k]);
      SliceDraw& d = plan.draws[k];
      d.k = k;
      if (fp.empty()) continue;
      const double dilation = frame.dof && !tilted ? frame.filters.dilation[k] : 0.0;
      d.rect = fp.bounds(dilation, view.width, view.height);
      plan.blocks[k] = make_slice_uniforms(frame, geometry, k, fp);
      d.blend = !frame.dof || (!tilted && (frame.grid <= 1 || frame.filters.radius[k] <= 0.0));
    }
    return plan;
  }

  // The geometry of slices from, from + step, … (to excluded), one set in its order, which
  // follows where the set's buffer can be non-zero: a slice's blur-only tiles are those its
  // blur reaches from the content so far.
  void plan_set(const FrameSetup& frame, const OccupiedTiles& occupied, BackSetCulling* culling, FrameDraws& plan,
                int from, int to, int step) {
    std::vector<PixelRect> full, blur_only;
    ContentRows content(frame.view.height); // the buffer is zero outside
    const auto meets_content = [&content](PixelRect tile) { return content.meets(tile); };
    for (int k = from; k != to; k += step) {
      SliceDraw& d = plan.draws[k];
      if (d.rect.empty()) continue;
      full.clear();
      blur_only.clear();
      const SliceAffine slice = affine_of(plan.blocks[k]);
      const std::function<bool(PixelRect)> hidden = hidden_tiles(culling, frame.plan.first_back, k);
      if (d.blend) {
        occupied.classify(slice, d.rect, plan.footprints[k].edges, 0.0, full, nullptr, {}, hidden);
      } else {
        content.grow(blur_reach(frame.filters.radius[k]));
        occupied.classify(slice, d.rect, plan.footprints[k].edges, frame.filters.dilation[k], full, &blur_only,
                          meets_content, hidden);
      }
      d.tiles = m_geometry.add(full.data(), full.size());
      d.blur_tiles = m_geometry.add(blur_only.data(), blur_only.size());
      d.drawn = unite(bounds_of(full), bounds_of(blur_only));
      // what the slice's samples add (its blur-only tiles stay zero outside the content)
      for (const PixelRect& r : full) content.add(r);
      const double radius = d.blend ? 0.0 : frame.filters.radius[k]; // no filters without DOF
      if (separable_filter(frame.grid, radius, m_options)) {
        // the y taps read rows floor(y + r·g_j) and the next, |r·g_j| ≤ r(1 − 1/n)
        const int reach = static_cast<int>(std::ceil(radius * (1.0 - 1.0 / frame.grid))) + 1;
        full.insert(full.end(), blur_only.begin(), blur_only.end());
        const std::vector<PixelRect> x_pass = grown_rows_union(full, reach, frame.view.height);
        d.x_pass = m_geometry.add(x_pass.data(), x_pass.size());
        d.separable = true;
      }
    }
  }

  void set_rect(const ShaderProgram& program, PixelRect r) const {
    glUniform4f(program.uniform("u_rect"), static_cast<float>(r.x0), static_cast<float>(r.y0), static_cast<float>(r.x1),
                static_cast<float>(r.y1));
  }
  void set_target_size(const ShaderProgram& program) const {
    program.use();
    glUniform2f(program.uniform("u_target_size"), static_cast<float>(m_targets.width()),
                static_cast<float>(m_targets.height()));
  }

  // A slice's occupied tiles composited into `target` by blending: no DOF and the front set
  // A <- A + (1 - A.alpha)*S (ONE_MINUS_DST_ALPHA, ONE); the back set E <- S + (1 - S.alpha)*E
  // (ONE, ONE_MINUS_SRC_ALPHA). No buffer is read, so nothing has to be ping-ponged.
  void blend_slice(const SliceDraw& d, int target, bool back) {
    glBindFramebuffer(GL_FRAMEBUFFER, m_targets.framebuffer(target));
    m_source.use();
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
  // reached k_early_termination_alpha (saturated.frag), so later slices' fragments there fail the stencil test
  // before they are shaded. Already marked pixels are not tested again.
  void mark_saturated(PixelRect rect) {
    if (rect.empty()) return;
    glDisable(GL_BLEND);
    glBindFramebuffer(GL_FRAMEBUFFER, m_targets.stencil_framebuffer());
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
    glBindTexture(GL_TEXTURE_2D, m_targets.texture(0));
    m_saturated.use();
    set_rect(m_saturated, rect);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glBindVertexArray(m_vertex_array.id());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    FOCAL_GL_DCHECK("termination mask");
  }

  // docs/design.md §3: every slice front to back, A <- A + (1 - A.alpha)*S, by blending, over
  // its occupied tiles only, and not where the stencil marks the ray as finished.
  int draw_no_dof(const std::vector<SliceDraw>& draws) {
    m_targets.clear(0);
    m_targets.clear_depth_stencil();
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

  // One DOF set (docs/design.md §4, traversal steps 2–3) in targets a and b, visiting `order`. A slice
  // with a blur reads the buffer from `current` and writes the other target over its dilated
  // footprint; one without (radius 0) blends into `current` (blend_slice). Invariant:
  // `current` holds the buffer everywhere, and the other target differs from it only inside
  // `stale`. A blurring slice writes depth z_j (decreasing from slice to slice) where it
  // writes colour; then the catch-up pass copies `stale` from `current` with the depth test
  // LESS, so only the stale pixels the slice did not write are copied (the blurred slice
  // already brought the others up to date) and no full copy pass is needed.
  // A separable blur first writes its x pass into k_x_pass_target, which the slice then reads.
  // Returns the target holding the result.
  int draw_set(const SetPrograms& programs, bool back, const std::vector<SliceDraw>& order, int a, int b) {
    m_targets.clear(a);
    m_targets.clear(b);
    m_targets.clear_depth_stencil();
    int current = a, other = b;
    PixelRect stale;
    const GLint copy_depth = m_copy.uniform("u_depth");
    int blurring = 0;
    for (const SliceDraw& d : order) blurring += d.blend ? 0 : 1;
    int j = 0;
    for (const SliceDraw& d : order) {
      if (d.tiles.empty() && d.blur_tiles.empty()) continue; // nothing to change
      if (d.blend) {
        glDisable(GL_DEPTH_TEST);
        blend_slice(d, current, back);
        stale = unite(stale, d.drawn);
        continue;
      }
      const float z = 1.0f - 2.0f * static_cast<float>(++j) / static_cast<float>(blurring + 1);
      glDisable(GL_BLEND);
      glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
      glBindTexture(GL_TEXTURE_2D, m_targets.texture(current));
      m_geometry.bind();
      m_slice_blocks.bind(d.k);
      if (d.separable) { // the x pass, read by the slice's y pass
        glDisable(GL_DEPTH_TEST);
        glBindFramebuffer(GL_FRAMEBUFFER, m_targets.framebuffer(k_x_pass_target));
        m_blur_x.use();
        GeometryBatch::draw(d.x_pass);
        glBindTexture(GL_TEXTURE_2D, m_targets.texture(k_x_pass_target));
        FOCAL_GL_DCHECK("DOF x pass");
      }
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_ALWAYS);
      glDepthMask(GL_TRUE);
      glBindFramebuffer(GL_FRAMEBUFFER, m_targets.framebuffer(other));
      const ShaderProgram& full = d.separable ? *programs.full_separable : *programs.full;
      full.use();
      glUniform1f(full.uniform("u_depth"), z);
      glUniform4f(full.uniform("u_tilted"), d.tilted.x, d.tilted.y, d.tilted.z, d.tilted.w);
      glUniform1f(full.uniform("u_tilted_owed"), d.tilted_owed);
      GeometryBatch::draw(d.tiles);
      if (!d.blur_tiles.empty()) {
        const ShaderProgram& blur_only = d.separable ? *programs.blur_only_separable : *programs.blur_only;
        blur_only.use();
        glUniform1f(blur_only.uniform("u_depth"), z);
        glUniform4f(blur_only.uniform("u_tilted"), d.tilted.x, d.tilted.y, d.tilted.z, d.tilted.w);
        glUniform1f(blur_only.uniform("u_tilted_owed"), d.tilted_owed);
        GeometryBatch::draw(d.blur_tiles);
      }
      if (d.separable) glBindTexture(GL_TEXTURE_2D, m_targets.texture(current)); // for the catch-up
      FOCAL_GL_DCHECK("DOF slice");
      if (!stale.empty()) { // catch-up: stale pixels this slice did not write
        glDepthFunc(GL_LESS);
        glDepthMask(GL_FALSE);
        m_copy.use();
        glUniform1f(copy_depth, z);
        set_rect(m_copy, stale);
        glBindVertexArray(m_vertex_array.id());
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        FOCAL_GL_DCHECK("DOF catch-up");
      }
      stale = d.drawn; // the slice changed pixels only there
      std::swap(current, other);
    }
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_BLEND);
    return current;
  }

  int draw_dof(const FrameSetup& frame, const std::vector<SliceDraw>& draws) {
    const int count = frame.plan.slice_count(), first_back = frame.plan.first_back;
    std::vector<SliceDraw> back, front;
    for (int k = count - 1; k >= first_back; --k) back.push_back(draws[k]); // far → near
    for (int k = 0; k < first_back; ++k) front.push_back(draws[k]);         // near → far
    return combine(draw_set(back_programs(), true, back, 0, 1), front);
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
        SliceDraw d;
        d.k = t.k;
        d.rect = fp.bounds(dilation, view.width, view.height);
        d.tiles = m_geometry.add_polygon(clip_rect(d.rect, fp.edges, dilation + k_polygon_margin));
        d.drawn = d.rect;
        d.tilted = glm::vec4(glm::dvec4(set.side * t.inv_depth, set.side * from, t.blur ? 1.0 : 0.0, dilation));
        d.tilted_owed =
            static_cast<float>(set.side * (filters.mode == DofMode::paper ? t.inv_depth : t.owed_inv_depth));
        out.push_back(d);
      }
      return out;
    };
    const std::vector<SliceDraw> back = order(filters.back), front = order(filters.front);
    m_geometry.upload();
    return combine(draw_set(back_programs(), true, back, 0, 1), front);
  }

  // The front set into target 2 or the one the eye buffer is not in, then F = I + (1 − I.α)·E.
  int combine(int eye, const std::vector<SliceDraw>& front) {
    const int spare = 1 - eye;
    const int intermediate = draw_set(front_programs(), false, front, 2, spare);
    const int out = intermediate == 2 ? spare : 2;
    // F = I + (1 − I.α)·E (docs/design.md §4, traversal step 4)
    glBindFramebuffer(GL_FRAMEBUFFER, m_targets.framebuffer(out));
    m_combine.use();
    glUniform1f(m_combine.uniform("u_depth"), 0.0f);
    glBindVertexArray(m_vertex_array.id());
    set_rect(m_combine, {0, 0, m_targets.width(), m_targets.height()});
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_BUFFER);
    glBindTexture(GL_TEXTURE_2D, m_targets.texture(intermediate));
    glActiveTexture(GL_TEXTURE0 + FOCAL_UNIT_EYE);
    glBindTexture(GL_TEXTURE_2D, m_targets.texture(eye));
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    FOCAL_GL_DCHECK("DOF combine");
    return out;
  }

  SetPrograms back_programs() const { return {&m_back, &m_back_blur, &m_back_separable, &m_back_blur_separable}; }
  SetPrograms front_programs() const { return {&m_front, &m_front_blur, &m_front_separable, &m_front_blur_separable}; }

  std::shared_ptr<GlContext> m_context; // first member: destroyed last
  GlRendererOptions m_options;
  ShaderProgram m_source, m_back, m_front, m_back_blur, m_front_blur, m_saturated, m_copy, m_combine, m_gradient;
  ShaderProgram m_back_separable, m_front_separable, m_back_blur_separable, m_front_blur_separable, m_blur_x;
  VertexArray m_vertex_array;
  GeometryBatch m_geometry;
  MinMaxGrid m_minmax; // of the resident volume; the occupancy derived from it follows the TF
  VolumeTextures m_volume;
  TfTexture m_tf;
  FrameBlockBuffer m_frame_block;
  SliceBlockBuffer m_slice_blocks;
  RenderTargets m_targets;
  std::vector<float> m_segment_lengths; // the culling pre-pass's, per pixel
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

#include <focal/backends/gl/frame_plan.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <focal/backends/gl/blur_regions.h>
#include <focal/backends/gl/content_rows.h>
#include <focal/backends/gl/culled_tiles.h>
#include <focal/backends/gl/frame_uniforms.h>
#include <focal/backends/gl/occupied_tiles.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/sample_shader.h>
#include <focal/frame/segment_lengths.h>
#include <focal/kernels/back_set_culling.h>
#include <focal/volume/occupancy_grid.h>

namespace focal::gl {

namespace {

// Pixels by which a blurring slice's polygon is drawn larger than its dilated footprint, so
// every pixel centre slice.frag's exact test accepts is rasterised.
constexpr double k_polygon_margin = 0.75;

// Whether a tile of slice k is hidden: culled whole by the pre-pass's current group (no test
// where slice k culls nothing).
std::function<bool(PixelRect)> hidden_tiles(BackSetCulling* culling, int first_back, int k) {
  if (culling == nullptr || k < first_back || !culling->prepare(k)) return {};
  return [&c = *culling](PixelRect tile) { return tile_culled(c, tile); };
}

// The resolution level slice k is drawn at: SliceFilters::level under DOF with a
// fronto-parallel plane, full resolution otherwise.
int slice_level(const FrameSetup& frame, bool tilted, int k) {
  return frame.dof && !tilted ? frame.untilted_filters().level[k] : 0;
}

// The views of levels 0 … the coarsest a slice is drawn at.
std::vector<View> level_views(const FrameSetup& frame, bool tilted) {
  int top = 0;
  for (int k = 0; k < frame.plan.slice_count(); ++k) top = std::max(top, slice_level(frame, tilted, k));
  std::vector<View> views{frame.view};
  while (static_cast<int>(views.size()) <= top) views.push_back(views.back().halved());
  return views;
}

// The slices with a footprint, in plan order, and their uniform blocks, each at its level.
FrameDraws plan_slices(const FrameSetup& frame, const VolumeGeometry& geometry, bool tilted,
                       const std::vector<View>& views) {
  const auto count = static_cast<std::size_t>(frame.plan.slice_count());
  FrameDraws plan{std::vector<SliceDraw>(count), std::vector<SliceFootprint>(count),
                  std::vector<shared::SliceUniforms>(count)};
  for (int k = 0; k < frame.plan.slice_count(); ++k) {
    SliceDraw& d = plan.draws[k];
    d.k = k;
    d.level = slice_level(frame, tilted, k);
    const View& view = views[static_cast<std::size_t>(d.level)];
    const SliceFootprint& fp = plan.footprints[k] = slice_footprint(view, geometry, frame.plan.depths[k]);
    if (fp.empty()) continue;
    const double dilation =
        frame.dof && !tilted ? frame.untilted_filters().dilation[k] / std::ldexp(1.0, d.level) : 0.0;
    d.rect = fp.bounds(dilation, view.width, view.height);
    plan.blocks[k] = make_slice_uniforms(frame, view, d.level, geometry, k, fp);
    d.blend = !frame.dof || (!tilted && (frame.grid <= 1 || frame.untilted_filters().radius[k] <= 0.0));
  }
  return plan;
}

// The geometry of slices from, from + step, … (to excluded), one set in its order, which
// follows where the set's buffer can be non-zero: a slice's blur-only tiles are those its
// blur reaches from the content so far. Returns the set's draws in that order, every slice.
std::vector<SliceDraw> plan_set(const FrameSetup& frame, const std::vector<View>& views, const OccupiedTiles& occupied,
                                BackSetCulling* culling, FrameDraws& plan, GeometryBatch& geometry, int from, int to,
                                int step) {
  std::vector<SliceDraw> order;
  std::vector<PixelRect> full, blur_only;
  int level = from != to ? plan.draws[from].level : 0;                // the set's buffer's, from its first slice's on
  ContentRows content(views[static_cast<std::size_t>(level)].height); // the buffer is zero outside
  const auto meets_content = [&content](PixelRect tile) { return content.meets(tile); };
  for (int k = from; k != to; k += step) {
    SliceDraw& d = plan.draws[k];
    while (level > d.level) content.upsample(views[static_cast<std::size_t>(--level)].height); // draw_set's upsample
    const int height = views[static_cast<std::size_t>(level)].height;
    if (d.rect.empty()) {
      order.push_back(d); // draws nothing, but counts among the set's depth steps (draw_set)
      continue;
    }
    full.clear();
    blur_only.clear();
    const SliceAffine slice = affine_of(plan.blocks[k]);
    const std::function<bool(PixelRect)> hidden = hidden_tiles(culling, frame.plan.first_back, k);
    // the filter in the level's pixels; no filters without DOF
    const double scale = std::ldexp(1.0, d.level);
    const double radius = d.blend ? 0.0 : frame.untilted_filters().radius[k] / scale;
    if (d.blend) {
      occupied.classify(slice, d.rect, plan.footprints[k].edges, 0.0, full, nullptr, {}, hidden);
    } else {
      content.grow(blur_reach(radius));
      const double dilation = frame.untilted_filters().dilation[k] / scale;
      occupied.classify(slice, d.rect, plan.footprints[k].edges, dilation, full, &blur_only, meets_content, hidden);
    }
    d.tiles = geometry.add(full.data(), full.size());
    d.blur_tiles = geometry.add(blur_only.data(), blur_only.size());
    d.drawn = unite(bounds_of(full), bounds_of(blur_only));
    // what the slice's samples add (its blur-only tiles stay zero outside the content)
    for (const PixelRect& r : full) content.add(r);
    if (separable_filter(frame, radius)) {
      // the y taps read rows floor(y + r·g_j) and the next, |r·g_j| ≤ r(1 − 1/n)
      const int reach = static_cast<int>(std::ceil(radius * (1.0 - 1.0 / frame.grid))) + 1;
      full.insert(full.end(), blur_only.begin(), blur_only.end());
      const std::vector<PixelRect> x_pass = grown_rows_union(full, reach, height);
      d.x_pass = geometry.add(x_pass.data(), x_pass.size());
      d.separable = true;
    }
    order.push_back(d);
  }
  return order;
}

// docs/design.md §4.6: one set of a tilted plane, its slices in its order, each with its own
// dilation and side, drawn as its dilated footprint polygon.
std::vector<SliceDraw> plan_tilted_set(const FrameSetup& frame, const VolumeGeometry& geometry, const FrameDraws& plan,
                                       const TiltedSet& set, GeometryBatch& batch) {
  const View& view = frame.view;
  const TiltedFilters& filters = frame.tilted_filters();
  std::vector<SliceDraw> out;
  for (const TiltedSlice& t : set.slices) {
    if (plan.draws[t.k].rect.empty()) continue;
    const SliceFootprint fp = slice_footprint(view, geometry, frame.plan.depths[t.k]);
    const double dilation = filters.dilation(set, t, fp, view.width, view.height);
    const double from = filters.mode == DofMode::paper ? t.inv_depth : t.blur_inv_depth;
    SliceDraw d;
    d.k = t.k;
    d.rect = fp.bounds(dilation, view.width, view.height);
    d.tiles = batch.add_polygon(clip_rect(d.rect, fp.edges, dilation + k_polygon_margin));
    d.drawn = d.rect;
    d.tilted = glm::vec4(glm::dvec4(set.side * t.inv_depth, set.side * from, t.blur ? 1.0 : 0.0, dilation));
    d.tilted_owed = static_cast<float>(set.side * (filters.mode == DofMode::paper ? t.inv_depth : t.owed_inv_depth));
    out.push_back(d);
  }
  return out;
}

} // namespace

bool separable_filter(const FrameSetup& frame, double radius) {
  const int n = frame.grid;
  return frame.gl.separable_blur && !frame.gl.hardware_filtering && n >= 2 && radius > 0.0 && !(n == 2 && radius < 2.0);
}

GlFramePlan FramePlanner::plan(const FrameSetup& frame, const Volume& volume, const OccupancyGrid& occupancy,
                               const OccupiedTiles& occupied, GeometryBatch& geometry) {
  const bool tilted = tilted_dof(frame);
  GlFramePlan plan;
  plan.levels = level_views(frame, tilted);
  FrameDraws draws = plan_slices(frame, volume.geometry, tilted, plan.levels);
  geometry.clear();
  const int count = frame.plan.slice_count(), first_back = frame.plan.first_back;
  if (tilted) {
    plan.back = plan_tilted_set(frame, volume.geometry, draws, frame.tilted_filters().back, geometry);
    plan.front = plan_tilted_set(frame, volume.geometry, draws, frame.tilted_filters().front, geometry);
  } else {
    // back-set occlusion culling: the CPU's pre-pass (kernels/back_set_culling.h), on the fly
    // gradients, no lighting; tiles it culls whole hold no visible sample (culled_tiles.h)
    std::optional<BackSetCulling> culling;
    if (frame.dof && frame.cull_occluded && first_back < count) {
      const SampleShader shader(frame, volume, nullptr, &occupancy);
      culling.emplace(frame, SpanShader(shader), volume.geometry, segment_lengths(frame, m_segment_lengths));
      if (!culling->enabled()) culling.reset();
    }
    BackSetCulling* const cull = culling ? &*culling : nullptr;
    // each set in its order, following where its buffer can be non-zero
    if (!frame.dof) {
      plan.front = plan_set(frame, plan.levels, occupied, cull, draws, geometry, 0, count, 1);
    } else {
      plan.back =
          plan_set(frame, plan.levels, occupied, cull, draws, geometry, count - 1, first_back - 1, -1); // far to near
      plan.front = plan_set(frame, plan.levels, occupied, cull, draws, geometry, 0, first_back, 1);     // near to far
    }
  }
  plan.blocks = std::move(draws.blocks);
  return plan;
}

} // namespace focal::gl

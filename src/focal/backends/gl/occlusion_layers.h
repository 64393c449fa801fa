#pragma once
// Directional occlusion on the GL backend (docs/design.md §2.1), the CPU's scheme
// (cpu::OcclusionField) on the GPU: before any shading, one opacity-only sweep front to back
// (occlusion_sweep.frag), one pass per slice between two R32F planes, stores O of every slice
// as an R8 layer of texture arrays, at the resolution of the shared rule
// (frame/occlusion_planes.h: at most k_occlusion_max_bytes). Under the rays gather
// (shading.occlusion_gather "rays") each cone ray's buffer is a layer of an R32F texture array,
// two of them taking turns, counted against the same budget as on the CPU. Every traversal's
// slice shader then scales each sample's colour by its slice's layer (occlusion.frag), in any
// slice order.
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>

#include <focal/backends/gl/geometry_batch.h>
#include <focal/backends/gl/gl_objects.h>
#include <focal/backends/gl/shader_shared.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/occlusion_planes.h>

namespace focal::gl {

class OccupiedTiles;
class ShaderProgram;
class ShaderPrograms;
class SliceBlockBuffer;

class OcclusionLayers {
public:
  /// The sweep of `frame` (shading.occlusion must not be none) on a volume of `geometry`, whose
  /// slices' uniform blocks are `slices` (uploaded in `blocks`), with the volume, gradient and
  /// TF textures bound; the sweep samples only the tiles of each slice that `occupied` finds
  /// may hold a visible sample. Leaves the viewport, framebuffer, vertex array and program
  /// changed. Storage is kept between frames of the same plane and layer counts.
  void compute(const FrameSetup& frame, const VolumeGeometry& geometry,
               const std::vector<shared::SliceUniforms>& slices, const OccupiedTiles& occupied,
               const SliceBlockBuffer& blocks, ShaderPrograms& programs);

  /// For slice k drawn by `program` (a FOCAL_OCCLUSION variant, in use): its layer and the
  /// strength as uniforms, its texture array bound to FOCAL_UNIT_OCCLUSION.
  void bind(const ShaderProgram& program, int k) const;

  [[nodiscard]] int factor() const { return m_planes.factor; }
  /// The stored layers' bytes (8 bits a texel), as the CPU's OcclusionField::bytes.
  [[nodiscard]] std::size_t bytes() const { return m_planes.texels * static_cast<std::size_t>(m_stored); }
  /// The sweep's working planes (R32F; four where a stencil needs several passes; and the rays
  /// gather's two layers per ray).
  [[nodiscard]] std::size_t working_bytes() const;

private:
  void allocate(const OcclusionPlanes& planes, int stored, int rays);
  // The rays gather's buffers of the first slice: 1 in m_rays[m_ray_half].
  void clear_rays();
  // The rays gather from slice k − 1 to slice k, radius texels per unit of the taps: each
  // ray's buffer through slice k − 1 (C_i), shifted along the ray, into the other array (B_i),
  // FOCAL_MAX_RAY_TARGETS rays (or the GL's draw-buffer limit) a pass.
  void advance_rays(ShaderPrograms& programs, const std::vector<glm::vec2>& taps, float radius);
  // The rays' buffers through this slice, C_i = B_i · F, F in m_transmittance[factor], over
  // the slice's occupied `tiles` (blending and depth test as the sampling pass).
  void apply_rays(ShaderPrograms& programs, const VertexRange& tiles, int factor);
  // Layers r0 … of `array` (at most m_ray_targets) as the framebuffer's draw buffers 0 …;
  // returns their number.
  int attach_rays(GLuint array, int r0);
  void detach_rays(int n);
  // Slice k's pass over the whole plane: O_k (the stencil's gather from entry e0 on, of
  // T_(k−1) in m_transmittance[src] and any partial sums; or the rays' mean) into its layer
  // (none where layer < 0), T_k = O_k (rays: 1) into m_transmittance[1 − src], its dark texels
  // marked in the depth plane.
  void store(ShaderPrograms& programs, const std::vector<float>& stencil, int e0, int layer, int src,
             float path_factor);
  // A long stencil's entries before its last pass, summed into m_partial; returns that
  // pass's first entry (0 when the stencil fits one pass).
  int gather_partials(ShaderPrograms& programs, const std::vector<float>& stencil, int src);

  OcclusionPlanes m_planes;
  float m_strength = 1.0f;
  int m_first = 0;               ///< slices k ≤ m_first see O = 1 (nothing in front of them is in the box)
  int m_stored = 0;              ///< layers of slices m_first + 1 … m_first + m_stored
  int m_per_array = 1;           ///< layers per texture array (the GL's limit)
  std::vector<Texture> m_arrays; ///< R8 layers; layer i in array i / m_per_array
  Texture m_transmittance[2];    ///< T of the slice before and of this one (R32F)
  Texture m_partial[2];          ///< a long stencil's sums so far (R32F), allocated when needed
  int m_ray_count = 0;           ///< the rays gather's rays, one per cone tap (0: the disk gather)
  int m_ray_half = 0;            ///< the array of m_rays holding the buffers of the slice before
  int m_ray_targets = 1;         ///< rays a pass writes: FOCAL_MAX_RAY_TARGETS or the GL's draw-buffer limit
  Texture m_rays[2];             ///< the rays gather's buffers (B_i, then C_i), one R32F layer per ray
  Renderbuffer m_dark;           ///< depth 0 where O of the slice is under 1/1024, else 1
  Framebuffer m_framebuffer;
  GeometryBatch m_tiles; ///< each slice's occupied tiles, in pixels
};

} // namespace focal::gl

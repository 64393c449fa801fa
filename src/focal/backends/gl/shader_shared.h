// Constants and uniform-block layouts shared by the GL backend's C++ code and its GLSL
// shaders (docs/conventions.md "Shaders"; OSPRay's *Shared.h). Valid C++20 and GLSL 330 core: only
// preprocessor lines, comments and the two std140 blocks written with the macros below.
// The shader loader inserts this file after each shader's #version line. ASCII only: GLSL 330
// allows no other characters, not even in comments.
// An include guard rather than #pragma once: GLSL has no #pragma once.
#ifndef FOCAL_GL_SHADER_SHARED_H
#define FOCAL_GL_SHADER_SHARED_H

#ifdef __cplusplus
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
namespace focal::gl::shared {
#define FOCAL_UNIFORM_BLOCK(name) struct name
#define FOCAL_VEC4 glm::vec4
#define FOCAL_IVEC4 glm::ivec4
#define FOCAL_MAT4 glm::mat4
#else
#define FOCAL_UNIFORM_BLOCK(name) layout(std140) uniform name
#define FOCAL_VEC4 vec4
#define FOCAL_IVEC4 ivec4
#define FOCAL_MAT4 mat4
#endif

// Texture units of the samplers (the C++ side binds sampler uniforms by name to these).
#define FOCAL_UNIT_VOLUME 0    // sampler3D u_volume: R32F data units
#define FOCAL_UNIT_GRADIENTS 1 // sampler3D u_gradients: precomputed index-space gradients
#define FOCAL_UNIT_TF 2        // sampler2D u_tf: the TfLut, value fastest
#define FOCAL_UNIT_BUFFER 3    // sampler2D u_buffer: the buffer being filtered (E or I)
#define FOCAL_UNIT_EYE 4       // sampler2D u_eye: the eye buffer E in the final combine
#define FOCAL_UNIT_OCCLUSION 5 // sampler2DArray u_occlusion: the slices' stored occlusion planes (R8)
#define FOCAL_UNIT_TRANSMIT 6  // sampler2D u_transmittance: the occlusion sweep's T of the slice before
#define FOCAL_UNIT_PARTIAL 7   // sampler2D u_partial: a gather's sum over the stencil's earlier entries
#define FOCAL_UNIT_RAYS 8      // sampler2DArray u_rays: the rays gather's buffers, one layer per ray (R32F)

// Pieces of a pre-integrated segment (preintegrated_tf.h k_preint_pieces).
#define FOCAL_PREINT_PIECES 4

// Uniform-block binding points.
#define FOCAL_BINDING_FRAME 0
#define FOCAL_BINDING_SLICE 1

// FrameUniforms.modes.x
#define FOCAL_SHADING_EMISSION_ABSORPTION 0
#define FOCAL_SHADING_PHONG 1
// FrameUniforms.modes.y
#define FOCAL_GRADIENTS_ON_THE_FLY 0
#define FOCAL_GRADIENTS_PRECOMPUTED 1

// Compile-time variants of slice.frag (FOCAL_COMPOSITE is defined by the loader).
#define FOCAL_COMPOSITE_SOURCE 0 // output S; blended A += (1 - A.alpha)*S (no DOF, docs/design.md sec. 3)
#define FOCAL_COMPOSITE_BACK 1   // E' = S + (1 - S.alpha)*D (docs/design.md sec. 4.2)
#define FOCAL_COMPOSITE_FRONT 2  // I' = D + (1 - D.alpha)*S (docs/design.md sec. 4.3)

// Accumulated opacity at which a pixel's ray stops (k_early_termination_alpha, compositing.h).
#define FOCAL_TERMINATION_ALPHA 0.9990234375

// A plane cuts a box in at most 6 edges; 8 leaves room.
#define FOCAL_MAX_EDGES 8
// Largest DOF grid n (k_max_grid in render_settings.h).
#define FOCAL_MAX_GRID 16
// Occlusion gather stencil entries per pass (occlusion_sweep.frag); a longer stencil takes
// several passes (occlusion_layers.cpp).
#define FOCAL_MAX_STENCIL 64
// Rays the rays gather advances per pass at most, one draw buffer each (GL 3.3 guarantees 8).
#define FOCAL_MAX_RAY_TARGETS 8
// Compile-time variants of the occlusion sweep: FOCAL_SWEEP_STAGE, FOCAL_SWEEP_CLASSIFY and
// (FOCAL_SWEEP_RAYS) FOCAL_SWEEP_RAY_TARGETS.
#define FOCAL_SWEEP_GATHER 1     // a long stencil's earlier entries: their sum
#define FOCAL_SWEEP_STORE 2      // O of the slice into its layer, T = O
#define FOCAL_SWEEP_SAMPLE 3     // T = T * (1 - alpha)^c over the slice's occupied tiles
#define FOCAL_SWEEP_RAYS 4       // the rays gather: B_i = C_i of the slice before read along ray i, for some rays
#define FOCAL_SWEEP_STORE_RAYS 5 // the rays gather: O = mean of B_i into its layer, T = 1 (F starts)
#define FOCAL_SWEEP_APPLY 6      // the rays gather: C_i = B_i * F over the slice's occupied tiles, for some rays
#define FOCAL_SWEEP_POST_1D 0
#define FOCAL_SWEEP_POST_2D 1
#define FOCAL_SWEEP_PREINTEGRATED 2

// Per render. Pixel coordinates p are continuous image coordinates, x right, y down, pixel
// centres at +0.5; GL window coordinates are used as image coordinates (image row 0 is GL
// row 0), so gl_FragCoord.xy is p and glReadPixels returns the top row first.
FOCAL_UNIFORM_BLOCK(FrameUniforms) {
  FOCAL_MAT4 gradient_to_view; // index-space gradient (data units per world unit) -> view space
  FOCAL_VEC4 volume_dims;      // xyz: voxels per axis
  FOCAL_VEC4 volume_hi;        // xyz: dims - 1, the box of voxel centres in index space
  FOCAL_VEC4 volume_inv_2h;    // xyz: 1 / (2*spacing), central-difference divisor
  FOCAL_VEC4 ray;              // dir_p = (ray.x*p.x + ray.y, ray.z*p.y + ray.w, -1), view space
  FOCAL_VEC4 tf_map; // x: the first bin centre's value (TfLut::first_centre), y: value_bins / (value_max - value_min),
                     // z: gradient_bins / gradient_max
  FOCAL_IVEC4 tf_size; // x: value_bins, y: gradient_bins (1: 1D TF), z: 1 pre-integrated (u_tf rows: see tf_texture.h)
  FOCAL_VEC4 opacity;  // x: delta / l_ref, y: |grad v| at or below which there is no normal
  FOCAL_VEC4 phong;    // k_a, k_d, k_s, shininess
  FOCAL_IVEC4 modes;   // x: shading model, y: gradient mode, z: needs gradient, w: grid n
  FOCAL_VEC4 focal_plane; // tilted plane of focus: 1/z_f(p) = x*p.x + y*p.y + z; w: a*s (pixels per unit 1/z)
  FOCAL_IVEC4 lens_modes; // x: 1 with a tilted plane (u_tilted per slice), y: 1 in calibrated mode
};

// Under a tilted plane a slice belongs to both sets, so its per-set values are a plain
// uniform set per draw: vec4 u_tilted = (side * 1/z_k, side * 1/z_j of the owed variance,
// blur (0 or 1), footprint dilation); side +1 in the back set, -1 in the front set.

// Per slice k: the sample of pixel p is at index coordinates u = origin + p.x*dx + p.y*dy
// (affine in p on a view-aligned plane). A DOF set draws slice k into a buffer at its level L
// (1/2^L of the image's resolution): p, the origin, dx, dy, the edges and the radii are that
// level's, and its pixel p has the ray of full-resolution coordinate 2^L * p.
FOCAL_UNIFORM_BLOCK(SliceUniforms) {
  FOCAL_VEC4 index_origin;
  FOCAL_VEC4 index_dx;
  FOCAL_VEC4 index_dy;
  // pre-integrated segments: the previous slice's sample on the same ray is at
  // front_origin.xyz + front_origin.w*(p.x*dx + p.y*dy), front_origin.w = 1 - delta/z_k
  FOCAL_VEC4 front_origin;
  // x: grid radius, y: footprint dilation rho_k (both in the slice's level's pixels), z: edge
  // count, w: full-resolution pixels per pixel of that level, 2^L (docs/design.md sec. 4, "Levels")
  FOCAL_VEC4 taps;
  FOCAL_VEC4 edges[FOCAL_MAX_EDGES]; // footprint half-planes n*p + c <= 0 as (n.x, n.y, c, 0)
};

#ifdef __cplusplus
} // namespace focal::gl::shared
#endif

#endif // FOCAL_GL_SHADER_SHARED_H

// The opacity-only sweep of directional occlusion (docs/design.md sec. 2.1, the CPU's
// OcclusionField::compute), put after slice.frag with FOCAL_OCCLUSION_SWEEP (which leaves out
// slice.frag's main). One fragment per texel of the occlusion planes (texel i's centre at
// pixel f*(i + 1/2)); per slice k, front to back, between two R32F planes:
//   FOCAL_SWEEP_STORE:  over the whole plane, O_k = the gather of T_(k-1) with the CPU's
//                       stencil (kernels/occlusion_gather.h) to location 1 (the slice's R8
//                       layer), T_k = O_k to location 0 and depth 0 where O_k < 1/1024;
//   FOCAL_SWEEP_SAMPLE: over the slice's occupied tiles where the depth test finds O_k at
//                       least 1/1024 (elsewhere alpha_k = 0, or the CPU takes no sample: the
//                       light is gone), (1 - alpha_k)^c to location 0, which blending
//                       multiplies into T_k: T_k = O_k * (1 - alpha_k)^c. alpha_k is the
//                       slice's sample at the texel centre (classification and opacity
//                       correction, no light; FOCAL_SWEEP_CLASSIFY selects the path at compile
//                       time: llvmpipe, like a GPU's lanes, runs both sides of a branch);
//   FOCAL_SWEEP_GATHER: a stencil of more than FOCAL_MAX_STENCIL entries is summed over
//                       several passes: the earlier ones write their sum (location 0), handed
//                       on in u_partial.
// Under the rays gather (shading.occlusion_gather "rays", the CPU's advance_ray_rows) the
// R32F plane holds the slice's factor F = (1 - alpha)^c instead (the sampling stage blends
// it into 1), and one R32F layer of u_rays per cone ray i its buffer, taken through the slice:
// C_i = B_i * F. Per slice k:
//   FOCAL_SWEEP_RAYS:   over the whole plane, for FOCAL_SWEEP_RAY_TARGETS rays (locations 0,
//                       1, ...: layers of the other array), B_i = C_i of slice k-1 read
//                       bilinearly at the ray's shift (RayShift), edges clamped;
//   FOCAL_SWEEP_STORE_RAYS: over the whole plane, O_k = the mean of the B_i to location 1,
//                       F = 1 to location 0 and depth 0 where O_k < 1/1024;
//   (FOCAL_SWEEP_SAMPLE: F_k into the plane);
//   FOCAL_SWEEP_APPLY:  over the slice's occupied tiles, F_k to FOCAL_SWEEP_RAY_TARGETS
//                       locations, which blending multiplies into the rays' layers: C_i = B_i * F_k.
// (FOCAL_SWEEP_STAGE, FOCAL_SWEEP_CLASSIFY and FOCAL_SWEEP_RAY_TARGETS: see shader_shared.h)

uniform sampler2D u_transmittance;         // T of the slice before (R32F)
uniform sampler2D u_partial;               // the gather's sum over the stencil's earlier entries
uniform vec4 u_stencil[FOCAL_MAX_STENCIL]; // (dx, dy, weight, 0): GatherStencil::entries
uniform ivec2 u_sweep;                     // x: entries in u_stencil (0 and y = 0: O = 1), y: 1 adds u_partial
uniform vec2 u_sweep_map;                  // x: f, pixels per texel; y: the cone's path factor c
uniform sampler2DArray u_rays;             // the rays gather: C_i of the slice before, or B_i (one layer per ray)
uniform ivec4 u_ray_tap[FOCAL_MAX_RAY_TARGETS];   // (dx, dy, layer, 0): RayShift's texel and ray i's layer
uniform vec4 u_ray_weight[FOCAL_MAX_RAY_TARGETS]; // RayShift's w00, w10, w01, w11
uniform vec2 u_ray_mean;                   // x: the rays (layers of u_rays), y: 1/x

#if FOCAL_SWEEP_STAGE == FOCAL_SWEEP_STORE || FOCAL_SWEEP_STAGE == FOCAL_SWEEP_STORE_RAYS
layout(location = 1) out vec4 o_occlusion;
#endif
#if (FOCAL_SWEEP_STAGE == FOCAL_SWEEP_RAYS || FOCAL_SWEEP_STAGE == FOCAL_SWEEP_APPLY) && FOCAL_SWEEP_RAY_TARGETS > 1
layout(location = 1) out vec4 o_rays[FOCAL_SWEEP_RAY_TARGETS - 1]; // the pass's rays after its first
#endif

// The mean over the stencil of T_(k-1) around texel t, edges clamped.
float gathered(ivec2 t) {
  ivec2 hi = textureSize(u_transmittance, 0) - 1;
  float o = u_sweep.x > 0 || u_sweep.y != 0 ? 0.0 : 1.0;
  if (u_sweep.y != 0) o = texelFetch(u_partial, t, 0).r;
  for (int e = 0; e < u_sweep.x; ++e)
    o += u_stencil[e].z * texelFetch(u_transmittance, clamp(t + ivec2(u_stencil[e].xy), ivec2(0), hi), 0).r;
  return o;
}

// Ray r of this pass at texel t: its buffer through the slice before, read at its shift,
// edges clamped.
float advanced(ivec2 t, int r) {
  ivec2 hi = textureSize(u_rays, 0).xy - 1;
  ivec2 a = clamp(t + u_ray_tap[r].xy, ivec2(0), hi), b = clamp(t + u_ray_tap[r].xy + 1, ivec2(0), hi);
  int l = u_ray_tap[r].z;
  vec4 w = u_ray_weight[r];
  return w.x * texelFetch(u_rays, ivec3(a, l), 0).r + w.y * texelFetch(u_rays, ivec3(b.x, a.y, l), 0).r +
         w.z * texelFetch(u_rays, ivec3(a.x, b.y, l), 0).r + w.w * texelFetch(u_rays, ivec3(b, l), 0).r;
}

// The mean of the rays' buffers at texel t, summed in the rays' order.
float ray_mean(ivec2 t) {
  float o = 0.0;
  for (int i = 0; i < int(u_ray_mean.x); ++i) o += u_ray_mean.y * texelFetch(u_rays, ivec3(t, i), 0).r;
  return o;
}

#if FOCAL_SWEEP_STAGE == FOCAL_SWEEP_SAMPLE
// The opacity of pixel p's sample on this slice: source_sample's alpha without its light.
float sample_alpha(vec2 p) {
#if FOCAL_SWEEP_CLASSIFY == FOCAL_SWEEP_PREINTEGRATED
  return source_sample(p).a; // the segment's opacity
#else
  vec3 u = index_origin.xyz + p.x * index_dx.xyz + p.y * index_dy.xyz;
  if (any(lessThan(u, vec3(0.0))) || any(greaterThan(u, volume_hi.xyz))) return 0.0;
  float v = volume_value(u);
  if (not_finite(v)) return 0.0;
  float g_len = 0.0;
#if FOCAL_SWEEP_CLASSIFY == FOCAL_SWEEP_POST_2D
  view_gradient(u, g_len);
#endif
  float a = tf_lookup(v, g_len).a;
  if (a <= 0.0) return 0.0;
  vec3 dir = vec3(ray.x * p.x + ray.y, ray.z * p.y + ray.w, -1.0);
  return a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - a, opacity.x * length(dir));
#endif
}
#endif

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
#if FOCAL_SWEEP_STAGE == FOCAL_SWEEP_SAMPLE
  float alpha = sample_alpha(u_sweep_map.x * (vec2(t) + 0.5));
  float attenuation = alpha <= 0.0 ? 1.0 : alpha >= 1.0 ? 0.0 : pow(1.0 - alpha, u_sweep_map.y);
  o_colour = vec4(attenuation, 0.0, 0.0, 0.0);
#elif FOCAL_SWEEP_STAGE == FOCAL_SWEEP_RAYS
  o_colour = vec4(advanced(t, 0), 0.0, 0.0, 0.0);
#if FOCAL_SWEEP_RAY_TARGETS > 1
  for (int r = 1; r < FOCAL_SWEEP_RAY_TARGETS; ++r) o_rays[r - 1] = vec4(advanced(t, r), 0.0, 0.0, 0.0);
#endif
#elif FOCAL_SWEEP_STAGE == FOCAL_SWEEP_APPLY
  vec4 factor = vec4(texelFetch(u_transmittance, t, 0).r, 0.0, 0.0, 0.0);
  o_colour = factor;
#if FOCAL_SWEEP_RAY_TARGETS > 1
  for (int r = 1; r < FOCAL_SWEEP_RAY_TARGETS; ++r) o_rays[r - 1] = factor;
#endif
#else
#if FOCAL_SWEEP_STAGE == FOCAL_SWEEP_STORE_RAYS
  float o = ray_mean(t);
#else
  float o = gathered(t);
#endif
#if FOCAL_SWEEP_STAGE == FOCAL_SWEEP_STORE || FOCAL_SWEEP_STAGE == FOCAL_SWEEP_STORE_RAYS
  o_occlusion = vec4(o, 0.0, 0.0, 0.0);
  // where the light no longer reaches (O < 1/1024, under the planes' 8-bit step) the CPU takes
  // no sample: depth 0 there fails the sampling pass's depth test
  gl_FragDepth = 1.0 - o < 1.0 - 1.0 / 1024.0 ? 1.0 : 0.0;
#endif
#if FOCAL_SWEEP_STAGE == FOCAL_SWEEP_STORE_RAYS
  o_colour = vec4(1.0, 0.0, 0.0, 0.0); // the factor plane starts at 1: the sampling stage blends F in
#else
  o_colour = vec4(o, 0.0, 0.0, 0.0);
#endif
#endif
}

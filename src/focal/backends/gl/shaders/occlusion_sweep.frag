// The opacity-only sweep of directional occlusion (docs/design.md sec. 2.1, the CPU's
// OcclusionField::compute), put after slice.frag with FOCAL_OCCLUSION_SWEEP (which leaves out
// slice.frag's main): one fragment per texel of the occlusion planes (texel i's centre at
// pixel f*(i + 1/2)), one pass per slice, front to back, between two R32F buffers. Slice k's
// pass gathers O_k from T_(k-1) with the CPU's stencil (kernels/occlusion_gather.h), writes
// O_k to location 1 (its R8 layer) and T_k = O_k * (1 - alpha_k)^c to location 0, alpha_k
// the slice's sample at the texel centre (classification and opacity correction, no light).
// A stencil of more than FOCAL_MAX_STENCIL entries is summed over several passes: the
// earlier ones gather only (u_sweep.w) and hand their sum on in u_partial.

uniform sampler2D u_transmittance;         // T of the slice before (R32F)
uniform sampler2D u_partial;               // the gather's sum over the stencil's earlier entries
uniform vec4 u_stencil[FOCAL_MAX_STENCIL]; // (dx, dy, weight, 0): GatherStencil::entries
// x: entries in u_stencil (0 with y = 0: O = 1, the first visible slice), y: 1 starts from u_partial,
// z: 1 samples the slice (0: no footprint, alpha = 0), w: 1 only gathers (writes the sum to location 0)
uniform ivec4 u_sweep;
uniform vec2 u_sweep_map; // x: f, pixels per texel; y: the cone's path factor c

layout(location = 1) out vec4 o_occlusion;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  ivec2 hi = textureSize(u_transmittance, 0) - 1;
  float o = u_sweep.x > 0 || u_sweep.y != 0 ? 0.0 : 1.0;
  if (u_sweep.y != 0) o = texelFetch(u_partial, t, 0).r;
  for (int e = 0; e < u_sweep.x; ++e)
    o += u_stencil[e].z * texelFetch(u_transmittance, clamp(t + ivec2(u_stencil[e].xy), ivec2(0), hi), 0).r;
  if (u_sweep.w != 0) {
    o_colour = vec4(o, 0.0, 0.0, 0.0);
    return;
  }
  o_occlusion = vec4(o, 0.0, 0.0, 0.0);
  float transmittance = o;
  // where the light no longer reaches (O < 1/1024, under the planes' 8-bit step) no sample
  // is taken: whatever lies there, O behind stays as dark
  if (u_sweep.z != 0 && 1.0 - o < 1.0 - 1.0 / 1024.0) {
    float alpha = source_sample(u_sweep_map.x * (vec2(t) + 0.5)).a;
    if (alpha > 0.0) transmittance *= alpha >= 1.0 ? 0.0 : pow(1.0 - alpha, u_sweep_map.y);
  }
  o_colour = vec4(transmittance, 0.0, 0.0, 0.0);
}

// Precomputed gradients (docs/design.md sec. 2, the paper's alternative to on-the-fly): one z layer of
// central differences at voxel centres, neighbours clamped, divided by 2*spacing.

uniform sampler3D u_volume;
uniform int u_layer;

layout(location = 0) out vec4 o_gradient;

float voxel(ivec3 i) { return texelFetch(u_volume, clamp(i, ivec3(0), ivec3(volume_hi.xyz)), 0).r; }

void main() {
  ivec3 i = ivec3(ivec2(gl_FragCoord.xy), u_layer);
  vec3 d = vec3(voxel(i + ivec3(1, 0, 0)) - voxel(i - ivec3(1, 0, 0)), voxel(i + ivec3(0, 1, 0)) - voxel(i - ivec3(0, 1, 0)),
                voxel(i + ivec3(0, 0, 1)) - voxel(i - ivec3(0, 0, 1)));
  o_gradient = vec4(d * volume_inv_2h.xyz, 0.0);
}

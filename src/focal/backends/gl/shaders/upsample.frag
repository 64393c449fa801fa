// A DOF set's buffer from one resolution level to the next finer one (docs/design.md sec. 4,
// "Levels"; kernels/upsample.h upsample_2x): fine pixel x is 3/4 of coarse pixel x/2 and 1/4 of
// the coarse neighbour towards it (x/2 - 1 for an even x, x/2 + 1 for an odd one), per axis,
// clamped to the coarse image's edge.

uniform sampler2D u_buffer; // the coarse level

layout(location = 0) out vec4 o_colour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 i = p / 2;
  ivec2 towards = i + 2 * (p - 2 * i) - 1; // odd p: i + 1, even p: i - 1
  ivec2 n = clamp(towards, ivec2(0), textureSize(u_buffer, 0) - 1);
  vec4 near_row = texelFetch(u_buffer, i, 0), near_next = texelFetch(u_buffer, ivec2(n.x, i.y), 0);
  vec4 far_row = texelFetch(u_buffer, ivec2(i.x, n.y), 0), far_next = texelFetch(u_buffer, n, 0);
  o_colour = 0.5625 * near_row + 0.1875 * (near_next + far_row) + 0.0625 * far_next;
}

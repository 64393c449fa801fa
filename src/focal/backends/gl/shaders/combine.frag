// The end of the DOF traversal (docs/design.md sec. 4.4): F = I + (1 - I.alpha) * E.

uniform sampler2D u_buffer; // I
uniform sampler2D u_eye;    // E

layout(location = 0) out vec4 o_colour;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 i = texelFetch(u_buffer, p, 0);
  o_colour = i + (1.0 - i.a) * texelFetch(u_eye, p, 0);
}

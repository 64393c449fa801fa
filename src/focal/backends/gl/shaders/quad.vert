// A pixel rectangle as a triangle strip of 4 vertices generated from gl_VertexID (no
// vertex buffers). Pixel coordinates map to window coordinates one to one (shader_shared.h).

uniform vec4 u_rect;        // x0, y0, x1, y1 in pixels
uniform vec2 u_target_size; // width, height of the target in pixels
uniform float u_depth;      // z in NDC: orders the DOF passes' depth tests (gl_renderer.cpp)

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  vec2 pixel = mix(u_rect.xy, u_rect.zw, corner);
  gl_Position = vec4(pixel / u_target_size * 2.0 - 1.0, u_depth, 1.0);
}

// Pixel rectangles and polygons from a vertex buffer (geometry_batch.h): the corner in
// pixels, mapped to window coordinates one to one (shader_shared.h).

layout(location = 0) in vec2 a_pixel;
uniform vec2 u_target_size; // width, height of the target in pixels
uniform float u_depth;      // z in NDC: orders the DOF passes' depth tests (gl_renderer.cpp)

void main() { gl_Position = vec4(a_pixel / u_target_size * 2.0 - 1.0, u_depth, 1.0); }

// Catch-up of a DOF ping-pong target (gl_renderer.cpp draw_set): the pixels the slice just
// drawn did not write (the depth test passes only there) take the buffer's value.

uniform sampler2D u_buffer;

layout(location = 0) out vec4 o_colour;

void main() { o_colour = texelFetch(u_buffer, ivec2(gl_FragCoord.xy), 0); }

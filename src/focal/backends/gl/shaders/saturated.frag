// Early ray termination (docs/gpu-backend.md): drawn into the stencil-only framebuffer with
// the stencil op INCR, it marks the pixels whose accumulated opacity has reached
// FOCAL_TERMINATION_ALPHA; the no-DOF slices' stencil test then rejects their fragments
// before they are shaded, as the CPU stops compositing those pixels.

uniform sampler2D u_buffer;

void main() {
  if (texelFetch(u_buffer, ivec2(gl_FragCoord.xy), 0).a < FOCAL_TERMINATION_ALPHA) discard;
}

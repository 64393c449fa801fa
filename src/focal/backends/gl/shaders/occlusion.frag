// Directional occlusion in the slice traversals (docs/design.md sec. 2.1), put before
// slice.frag in its FOCAL_OCCLUSION variants: a sample's colour (not its alpha) times
// 1 - strength*(1 - O), O its slice's stored plane (occlusion_sweep.frag) at the sample's
// pixel, bilinear between texels, edges clamped (cpu::OcclusionField::attenuate).

uniform sampler2DArray u_occlusion; // the slices' planes (R8), one texel per f x f pixels
uniform int u_occlusion_layer;      // this slice's layer; -1: O = 1 (nothing visible in front)
uniform vec2 u_occlusion_map;       // x: f, pixels per texel along each axis; y: strength

float occlusion_at(vec2 p) {
  if (u_occlusion_map.x == 1.0) return texelFetch(u_occlusion, ivec3(ivec2(p), u_occlusion_layer), 0).r;
  // texel i's centre is at continuous pixel coordinate f*(i + 1/2)
  ivec2 hi = textureSize(u_occlusion, 0).xy - 1;
  vec2 t = clamp(p / u_occlusion_map.x - 0.5, vec2(0.0), vec2(hi));
  ivec2 a = min(ivec2(t), hi), b = min(a + 1, hi);
  vec2 w = t - vec2(a);
  float top = mix(texelFetch(u_occlusion, ivec3(a.x, a.y, u_occlusion_layer), 0).r,
                  texelFetch(u_occlusion, ivec3(b.x, a.y, u_occlusion_layer), 0).r, w.x);
  float bottom = mix(texelFetch(u_occlusion, ivec3(a.x, b.y, u_occlusion_layer), 0).r,
                     texelFetch(u_occlusion, ivec3(b.x, b.y, u_occlusion_layer), 0).r, w.x);
  return mix(top, bottom, w.y);
}

// The premultiplied sample s of pixel p, occluded.
vec4 occluded(vec4 s, vec2 p) {
  if (u_occlusion_layer < 0 || s.a <= 0.0) return s;
  return vec4(s.rgb * (1.0 - u_occlusion_map.y * (1.0 - occlusion_at(p))), s.a);
}

// The x pass of a separable DOF filter (gl_renderer.cpp draw_set): the grid filter of
// docs/design.md sec. 4, the mean of n x n bilinear taps at offsets r*(g_i, g_j), factors
// into n linear taps along x and then n along y (bilinear interpolation is separable, and so
// is clamp-to-edge). This pass writes X(p) = (1/n) sum_i lerp_x(buffer, p.x + r*g_i) on the
// pixel's own row; slice.frag's FOCAL_SEPARABLE variant takes the y taps of X. 2n fetches per
// pixel in each pass instead of 4n^2 in one.

uniform sampler2D u_buffer;

layout(location = 0) out vec4 o_colour;

void main() {
  vec2 p = gl_FragCoord.xy;
  int n = modes.w;
  float r = taps.x;
  ivec2 i = ivec2(p);
  int hi = textureSize(u_buffer, 0).x - 1;
  vec4 sum = vec4(0.0);
  for (int k = 0; k < n; ++k) {
    // tap at x = p.x + r*g_k; texel centres at +0.5, so q = x - 0.5 lies between texels f and f + 1
    float q = (p.x + r * (-1.0 + float(2 * k + 1) / float(n))) - 0.5;
    float f = floor(q);
    int x0 = int(f);
    vec4 a = texelFetch(u_buffer, ivec2(clamp(x0, 0, hi), i.y), 0);
    vec4 b = texelFetch(u_buffer, ivec2(clamp(x0 + 1, 0, hi), i.y), 0);
    sum += mix(a, b, q - f);
  }
  o_colour = sum / float(n);
}

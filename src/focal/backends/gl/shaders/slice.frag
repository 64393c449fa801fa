// One view-aligned slice (docs/design.md sec. 2-4): sample, classify, shade and, for the DOF
// variants, filter the previous buffer and composite. FOCAL_COMPOSITE selects the variant;
// FOCAL_HARDWARE_FILTER, when defined, uses the texture unit's bilinear filter for the
// grid taps instead of exact float interpolation; FOCAL_NO_SAMPLE, when defined, filters
// and composites a zero sample (tiles of a blurring slice where nothing is visible);
// FOCAL_SEPARABLE, when defined, reads the x-filtered buffer (blur_x.frag) and takes only the
// filter's y taps. FOCAL_OCCLUSION, when defined, scales each sample's colour by its slice's
// directional occlusion (occlusion.frag, put before this file).

uniform sampler3D u_volume;
uniform sampler3D u_gradients;
uniform sampler2D u_tf;
#if FOCAL_COMPOSITE != FOCAL_COMPOSITE_SOURCE
uniform sampler2D u_buffer;
uniform vec4 u_tilted; // tilted plane: see shader_shared.h
uniform float u_tilted_owed; // side * 1/z of the slice a calibrated blur's variance is owed to
#endif

layout(location = 0) out vec4 o_colour;

// Trilinear value at index coordinates u (voxel centres at integers).
float volume_value(vec3 u) { return texture(u_volume, (u + 0.5) / volume_dims.xyz).r; }

float volume_value_clamped(vec3 u) { return volume_value(clamp(u, vec3(0.0), volume_hi.xyz)); }

// Central differences in index space / (2*spacing), neighbours clamped to the box.
vec3 index_gradient(vec3 u) {
  if (modes.y == FOCAL_GRADIENTS_PRECOMPUTED) return texture(u_gradients, (u + 0.5) / volume_dims.xyz).xyz;
  vec3 d = vec3(volume_value_clamped(u + vec3(1, 0, 0)) - volume_value_clamped(u - vec3(1, 0, 0)),
                volume_value_clamped(u + vec3(0, 1, 0)) - volume_value_clamped(u - vec3(0, 1, 0)),
                volume_value_clamped(u + vec3(0, 0, 1)) - volume_value_clamped(u - vec3(0, 0, 1)));
  return d * volume_inv_2h.xyz;
}

// TfLut::lookup: linear between bin centres, clamped to the edge bins.
vec4 tf_lookup(float value, float gradient_magnitude) {
  float fv = clamp((value - tf_map.x) * tf_map.y, 0.0, float(tf_size.x - 1));
  int v0 = min(int(fv), tf_size.x - 1);
  int v1 = min(v0 + 1, tf_size.x - 1);
  float tv = fv - float(v0);
  if (tf_size.y <= 1) return mix(texelFetch(u_tf, ivec2(v0, 0), 0), texelFetch(u_tf, ivec2(v1, 0), 0), tv);
  float fg = clamp(gradient_magnitude * tf_map.z - 0.5, 0.0, float(tf_size.y - 1));
  int g0 = min(int(fg), tf_size.y - 1);
  int g1 = min(g0 + 1, tf_size.y - 1);
  float tg = fg - float(g0);
  vec4 a = mix(texelFetch(u_tf, ivec2(v0, g0), 0), texelFetch(u_tf, ivec2(v1, g0), 0), tv);
  vec4 b = mix(texelFetch(u_tf, ivec2(v0, g1), 0), texelFetch(u_tf, ivec2(v1, g1), 0), tv);
  return mix(a, b, tg);
}

bool not_finite(float x) { return isnan(x) || isinf(x); }

// PreintegratedTf::Point: the integral functions at node coordinate x of gradient rows g0 and
// g1 blended by tg (a 1D TF: row 0), from the node rows (2*tf_size.y on) and the prefix rows
// (tf_size.y on).
struct PreintPoint {
  int bin;
  float t, x;
  vec4 n0, n1, p0;
};
PreintPoint preint_point(float x, int g0, int g1, float tg) {
  PreintPoint p;
  p.x = x;
  p.bin = min(int(x), tf_size.x - 2);
  p.t = x - float(p.bin);
  p.n0 = texelFetch(u_tf, ivec2(p.bin, 2 * tf_size.y + g0), 0);
  p.n1 = texelFetch(u_tf, ivec2(p.bin + 1, 2 * tf_size.y + g0), 0);
  p.p0 = texelFetch(u_tf, ivec2(p.bin, tf_size.y + g0), 0);
  if (tf_size.y > 1) {
    p.n0 = mix(p.n0, texelFetch(u_tf, ivec2(p.bin, 2 * tf_size.y + g1), 0), tg);
    p.n1 = mix(p.n1, texelFetch(u_tf, ivec2(p.bin + 1, 2 * tf_size.y + g1), 0), tg);
    p.p0 = mix(p.p0, texelFetch(u_tf, ivec2(p.bin, tf_size.y + g1), 0), tg);
  }
  return p;
}

// preint_run_mean: the mean (tau, tau*rgb) over the run between two points, in either order.
vec4 preint_run_mean(PreintPoint a, PreintPoint b) {
  PreintPoint l = a.x <= b.x ? a : b;
  PreintPoint h = a.x <= b.x ? b : a;
  if (l.bin == h.bin) return mix(l.n0, l.n1, 0.5 * (l.t + h.t)); // linear within a bin: its value halfway
  vec4 whole = h.p0 - (l.p0 + 0.5 * (l.n0 + l.n1));
  vec4 integral = (1.0 - l.t) * mix(l.n0, l.n1, 0.5 * (1.0 + l.t)) + whole + h.t * mix(h.n0, h.n1, 0.5 * h.t);
  return integral / (float(h.bin - l.bin) + (h.t - l.t));
}

// 1 - exp(-x), x >= 0, without the cancellation of small x
float one_minus_exp(float x) { return x < 1e-3 ? x * (1.0 - 0.5 * x) : 1.0 - exp(-x); }

// The gradient rows g0, g1 and weight tg of a 2D TF at gradient magnitude gradient_magnitude.
void preint_rows(float gradient_magnitude, out int g0, out int g1, out float tg) {
  float fg = clamp(gradient_magnitude * tf_map.z - 0.5, 0.0, float(tf_size.y - 1));
  g0 = min(int(fg), tf_size.y - 1);
  g1 = min(g0 + 1, tf_size.y - 1);
  tg = fg - float(g0);
}

// PreintegratedTf::composite's loop body: the piece from point a to b, `ratio` reference
// lengths, its colour times lit.x plus lit.y, centred at `at` along the segment.
void preint_piece(PreintPoint a, PreintPoint b, float ratio, vec2 lit, float at, inout vec3 colour,
                  inout float transmittance, inout float weighted) {
  vec4 mean = preint_run_mean(a, b);
  if (!(mean.x > 0.0)) return;
  float w = transmittance * one_minus_exp(mean.x * ratio);
  colour += (w / mean.x) * mean.yzw * lit.x + vec3(w * lit.y);
  weighted += w * at;
  transmittance -= w;
}

// The previous slice's sample on pixel p's ray (pre-integrated segments), and whether it is in the box.
vec3 segment_front(vec2 p) { return front_origin.xyz + front_origin.w * (p.x * index_dx.xyz + p.y * index_dy.xyz); }
bool in_box(vec3 u) { return !any(lessThan(u, vec3(0.0))) && !any(greaterThan(u, volume_hi.xyz)); }

// Blinn-Phong, light at the eye, two-sided, h = l = -normalize(dir) (shading.h phong_terms),
// on straight colour.
vec3 phong_lit(vec3 colour, vec3 g, float g_len, vec3 dir) {
  if (g_len > opacity.y) {
    float d = abs(dot(g, -normalize(dir)) / g_len);
    return colour * (phong.x + phong.y * d) + vec3(phong.z * pow(d, phong.w));
  }
  return colour * (phong.x + phong.y);
}

// The view-space gradient at u and its length (zero where not finite).
vec3 view_gradient(vec3 u, out float g_len) {
  vec3 g = (gradient_to_view * vec4(index_gradient(u), 0.0)).xyz;
  g_len = length(g);
  if (not_finite(g_len)) {
    g_len = 0.0;
    return vec3(0.0);
  }
  return g;
}

// VolumeSampler::inside_fraction: from `from` (inside the box) towards `to`, the largest t in
// [0, 1] with from + t*(to - from) inside.
float inside_fraction(vec3 from, vec3 to) {
  float t = 1.0;
  for (int k = 0; k < 3; ++k) {
    float d = to[k] - from[k];
    if (to[k] < 0.0) t = min(t, -from[k] / d);
    if (to[k] > volume_hi[k]) t = min(t, (volume_hi[k] - from[k]) / d);
  }
  return max(t, 0.0);
}

// phong_terms: (diffuse factor, specular term) of gradient g of length g_len.
vec2 phong_factors(vec3 g, float g_len, vec3 dir) {
  if (!(g_len > opacity.y)) return vec2(phong.x + phong.y, 0.0);
  float d = abs(dot(g, -normalize(dir)) / g_len);
  return vec2(phong.x + phong.y * d, phong.z * pow(d, phong.w));
}

// SampleShader::shade_segment: the pre-integrated segment from the previous slice's sample on
// pixel p's ray to u (value v), clipped to the box, with the tail of the next segment inside the
// box where its sample is outside; FOCAL_PREINT_PIECES pieces through the values at the front,
// halfway and the back. A 1D TF lit where its emission is centred; a 2D TF's pieces each at the
// gradient at their centre (piecewise linear through the front's, halfway's and the back's),
// lit with it.
vec4 segment_sample(vec2 p, vec3 u, float v, vec3 dir) {
  vec3 uf = segment_front(p);
  vec3 step = u - uf;
  float at0 = 1.0 - inside_fraction(u, uf);
  float te = inside_fraction(u, u + step);
  float tail = te < 1.0 ? te : 0.0;
  vec3 f = clamp(uf + at0 * step, vec3(0.0), volume_hi.xyz);
  vec3 mid = 0.5 * (f + u);
  float vf = volume_value(f), vm = volume_value(mid), ve = v;
  if (not_finite(vf)) vf = v;
  if (not_finite(vm)) vm = 0.5 * (vf + v);
  if (tail > 0.0) {
    float e = volume_value(clamp(u + tail * step, vec3(0.0), volume_hi.xyz));
    if (!not_finite(e)) ve = e;
  }
  float n = float(tf_size.x - 1);
  float xf = clamp((vf - tf_map.x) * tf_map.y, 0.0, n), xm = clamp((vm - tf_map.x) * tf_map.y, 0.0, n);
  float xb = clamp((v - tf_map.x) * tf_map.y, 0.0, n), xe = clamp((ve - tf_map.x) * tf_map.y, 0.0, n);
  float ratio = opacity.x * length(dir);
  bool tf_2d = tf_size.y > 1, lit_pieces = tf_2d && modes.x == FOCAL_SHADING_PHONG;
  vec3 gv[3];
  float gl[3];
  if (tf_2d) {
    gv[0] = view_gradient(f, gl[0]);
    gv[1] = view_gradient(mid, gl[1]);
    gv[2] = view_gradient(u, gl[2]);
  }
  const int pieces = FOCAL_PREINT_PIECES, half_pieces = pieces / 2;
  float piece_ratio = ratio * (1.0 - at0) / float(pieces);
  vec3 colour = vec3(0.0);
  float transmittance = 1.0, weighted = 0.0, tg = 0.0;
  int g0 = 0, g1 = 0;
  PreintPoint previous = preint_point(xf, 0, 0, 0.0);
  float x0 = xf;
  for (int k = 0; k < pieces; ++k) {
    float t = float(k + 1 <= half_pieces ? k + 1 : k + 1 - half_pieces) / float(half_pieces);
    float x1 = k + 1 == half_pieces ? xm : k + 1 == pieces ? xb : k + 1 < half_pieces ? mix(xf, xm, t) : mix(xm, xb, t);
    float at = at0 + (float(k) + 0.5) / float(pieces) * (1.0 - at0);
    if (tf_2d) {
      float h = 2.0 * (float(k) + 0.5) / float(pieces);
      int i = h < 1.0 ? 0 : 1;
      float s = h - float(i);
      preint_rows(mix(gl[i], gl[i + 1], s), g0, g1, tg);
      vec3 g = mix(gv[i], gv[i + 1], s);
      vec2 lit = lit_pieces ? phong_factors(g, length(g), dir) : vec2(1.0, 0.0);
      preint_piece(preint_point(x0, g0, g1, tg), preint_point(x1, g0, g1, tg), piece_ratio, lit, at, colour,
                   transmittance, weighted);
    } else {
      PreintPoint next = preint_point(x1, 0, 0, 0.0);
      preint_piece(previous, next, piece_ratio, vec2(1.0, 0.0), at, colour, transmittance, weighted);
      previous = next;
    }
    x0 = x1;
  }
  if (tail > 0.0) {
    if (tf_2d) preint_rows(gl[2], g0, g1, tg);
    vec2 lit = lit_pieces ? phong_factors(gv[2], gl[2], dir) : vec2(1.0, 0.0);
    preint_piece(preint_point(xb, g0, g1, tg), preint_point(xe, g0, g1, tg), ratio * tail, lit, 1.0 + 0.5 * tail,
                 colour, transmittance, weighted);
  }
  float alpha = 1.0 - transmittance;
  if (!(alpha > 0.0)) return vec4(0.0);
  colour /= alpha;
  if (modes.x == FOCAL_SHADING_PHONG && !tf_2d) {
    float g_len;
    vec3 g = view_gradient(clamp(uf + (weighted / alpha) * step, vec3(0.0), volume_hi.xyz), g_len);
    colour = phong_lit(colour, g, g_len, dir);
  }
  return vec4(colour * alpha, alpha);
}

// The premultiplied source sample S of pixel p on this slice; zero outside the box.
vec4 source_sample(vec2 p) {
  vec3 u = index_origin.xyz + p.x * index_dx.xyz + p.y * index_dy.xyz;
  if (any(lessThan(u, vec3(0.0))) || any(greaterThan(u, volume_hi.xyz))) return vec4(0.0);
  float v = volume_value(u);
  if (not_finite(v)) return vec4(0.0);
  vec2 q = taps.w * p; // the full-resolution coordinate of p's ray
  vec3 dir = vec3(ray.x * q.x + ray.y, ray.z * q.y + ray.w, -1.0);
  if (tf_size.z != 0) return segment_sample(p, u, v, dir);
  bool tf_2d = tf_size.y > 1;
  vec4 tf = vec4(0.0);
  if (!tf_2d) {
    tf = tf_lookup(v, 0.0);
    if (tf.a <= 0.0) return vec4(0.0);
  }
  vec3 g = vec3(0.0);
  float g_len = 0.0;
  if (modes.z != 0) g = view_gradient(u, g_len);
  if (tf_2d) {
    tf = tf_lookup(v, g_len);
    if (tf.a <= 0.0) return vec4(0.0);
  }
  // opacity correction alpha = 1 - (1 - alpha_tf)^(l/l_ref), l = delta*|dir_p| (docs/design.md sec. 2-3)
  float alpha = tf.a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - tf.a, opacity.x * length(dir));
  vec3 colour = tf.rgb;
  if (modes.x == FOCAL_SHADING_PHONG) colour = phong_lit(colour, g, g_len, dir);
  return vec4(colour * alpha, alpha);
}

#if FOCAL_COMPOSITE != FOCAL_COMPOSITE_SOURCE
// Bilinear fetch at continuous pixel coordinate p, clamp-to-edge.
vec4 buffer_bilinear(vec2 p) {
#ifdef FOCAL_HARDWARE_FILTER
  return texture(u_buffer, p / vec2(textureSize(u_buffer, 0)));
#else
  ivec2 hi = textureSize(u_buffer, 0) - 1;
  vec2 q = p - 0.5;
  vec2 f = floor(q);
  vec2 t = q - f;
  ivec2 i0 = ivec2(f);
  ivec2 a = clamp(i0, ivec2(0), hi), b = clamp(i0 + 1, ivec2(0), hi);
  vec4 r0 = mix(texelFetch(u_buffer, ivec2(a.x, a.y), 0), texelFetch(u_buffer, ivec2(b.x, a.y), 0), t.x);
  vec4 r1 = mix(texelFetch(u_buffer, ivec2(a.x, b.y), 0), texelFetch(u_buffer, ivec2(b.x, b.y), 0), t.x);
  return mix(r0, r1, t.y);
#endif
}

// Per-axis variance of one bilinear tap at offset o and of the n-tap grid of radius r
// (circle_of_confusion.h).
float tap_variance(float o) {
  float a = abs(o);
  float i = floor(a);
  return i * i + (2.0 * i + 1.0) * (a - i);
}
float grid_variance(float r, int n) {
  float sum = 0.0;
  for (int i = 0; i < n; ++i) sum += tap_variance(r * (-1.0 + float(2 * i + 1) / float(n)));
  return sum / float(n);
}
// The grid radius of per-axis variance v (GridRadiusTable): closed form for n = 2, else bisection.
float radius_for_variance(float v, int n) {
  if (v <= 0.0 || n < 2) return 0.0;
  if (n == 2) {
    float i = floor(sqrt(v));
    if ((i + 1.0) * (i + 1.0) <= v) i += 1.0;
    if (i > 0.0 && i * i > v) i -= 1.0;
    return 2.0 * (i + (v - i * i) / (2.0 * i + 1.0));
  }
  float lo = 0.0, hi = 1.0;
  for (int it = 0; it < 24 && grid_variance(hi, n) < v; ++it) hi *= 2.0;
  for (int it = 0; it < 32; ++it) {
    float mid = 0.5 * (lo + hi);
    if (grid_variance(mid, n) < v) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

#ifdef FOCAL_SEPARABLE
// The y pass of D: u_buffer holds X = the buffer filtered by the n taps along x
// (blur_x.frag), so D(p) = (1/n) sum_j lerp_y(X, p.y + r*g_j), the same sum as below.
vec4 filtered_buffer(vec2 p, float r) {
  int n = modes.w;
  ivec2 i = ivec2(p);
  int hi = textureSize(u_buffer, 0).y - 1;
  vec4 sum = vec4(0.0);
  for (int j = 0; j < n; ++j) {
    float q = (p.y + r * (-1.0 + float(2 * j + 1) / float(n))) - 0.5;
    float f = floor(q);
    int y0 = int(f);
    vec4 a = texelFetch(u_buffer, ivec2(i.x, clamp(y0, 0, hi)), 0);
    vec4 b = texelFetch(u_buffer, ivec2(i.x, clamp(y0 + 1, 0, hi)), 0);
    sum += mix(a, b, q - f);
  }
  return sum / float(n);
}
#else
// D = (1/n^2) sum_ij buffer(p + r*(g_i, g_j)), g_i = -1 + (2i+1)/n (docs/design.md sec. 4).
vec4 filtered_buffer(vec2 p, float r) {
  int n = modes.w;
  if (r <= 0.0 || n <= 1) return texelFetch(u_buffer, ivec2(p), 0);
#ifndef FOCAL_HARDWARE_FILTER
  if (n == 2 && r < 2.0) {
    // the calibrated mode's sub-pixel increments: per axis the two taps at +-r/2 read only the
    // pixel and its neighbours, with weights r/4, 1 - r/2, r/4 (the same sum, 9 fetches, not 16)
    float w = 0.25 * r, c = 1.0 - 2.0 * w;
    ivec2 i = ivec2(p), hi = textureSize(u_buffer, 0) - 1;
    ivec2 lo = max(i - 1, ivec2(0)), up = min(i + 1, hi);
    vec4 rows[3];
    int ys[3] = int[3](lo.y, i.y, up.y);
    for (int k = 0; k < 3; ++k)
      rows[k] = w * (texelFetch(u_buffer, ivec2(lo.x, ys[k]), 0) + texelFetch(u_buffer, ivec2(up.x, ys[k]), 0)) +
                c * texelFetch(u_buffer, ivec2(i.x, ys[k]), 0);
    return w * (rows[0] + rows[2]) + c * rows[1];
  }
#endif
  vec4 sum = vec4(0.0);
  for (int j = 0; j < n; ++j) {
    float gy = -1.0 + float(2 * j + 1) / float(n);
    for (int i = 0; i < n; ++i) {
      float gx = -1.0 + float(2 * i + 1) / float(n);
      sum += buffer_bilinear(p + r * vec2(gx, gy));
    }
  }
  return sum / float(n * n);
}
#endif
#endif

#ifndef FOCAL_OCCLUSION_SWEEP // occlusion_sweep.frag has the sweep's main
void main() {
  vec2 p = gl_FragCoord.xy;
#if FOCAL_COMPOSITE == FOCAL_COMPOSITE_SOURCE
  o_colour = source_sample(p);
#ifdef FOCAL_OCCLUSION
  o_colour = occluded(o_colour, p); // occlusion.frag
#endif
#else
  // the slice polygon dilated by rho_k (the paper's scaled proxy geometry, docs/design.md sec. 4.5);
  // the geometry drawn is a little larger, so the exact test is here. Pixels outside keep
  // their value: they are not written (nor is their depth), and the catch-up pass fills them.
  bool tilted = lens_modes.x != 0;
  float dilation = tilted ? u_tilted.w : taps.y;
  int edge_count = int(taps.z);
  for (int e = 0; e < edge_count; ++e)
    if (edges[e].x * p.x + edges[e].y * p.y + edges[e].z > dilation) discard;
  float r = taps.x;
  bool with_sample = true;
  if (tilted) {
    // docs/design.md sec. 4.6: g = side*(L(p) - 1/z) >= 0 (back) or > 0 (front) on this set's side
    float side = FOCAL_COMPOSITE == FOCAL_COMPOSITE_BACK ? 1.0 : -1.0;
    float l = side * (focal_plane.x * p.x + focal_plane.y * p.y + focal_plane.z);
    float g_k = l - u_tilted.x, g_j = l - u_tilted.y;
    with_sample = FOCAL_COMPOSITE == FOCAL_COMPOSITE_BACK ? g_k >= 0.0 : g_k > 0.0;
    if (!with_sample && !(u_tilted.z > 0.0 && g_j > 0.0)) discard;
    float rho_k = focal_plane.w * max(g_k, 0.0);
    if (u_tilted.z <= 0.0) {
      r = 0.0;
    } else if (lens_modes.y == 0) {
      r = rho_k;
    } else {
      float rho_j = focal_plane.w * max(g_j, 0.0), rho_e = focal_plane.w * max(l - u_tilted_owed, 0.0);
      r = radius_for_variance((rho_j * rho_j - rho_e * rho_e) / 4.0, modes.w);
    }
  }
  vec4 d = filtered_buffer(p, r);
#ifdef FOCAL_NO_SAMPLE
  vec4 s = vec4(0.0); // a tile where no sample is visible (occupied_tiles.h)
#else
  vec4 s = with_sample ? source_sample(p) : vec4(0.0);
#ifdef FOCAL_OCCLUSION
  s = occluded(s, p); // occlusion.frag
#endif
#endif
#if FOCAL_COMPOSITE == FOCAL_COMPOSITE_BACK
  o_colour = s + (1.0 - s.a) * d;
#else
  o_colour = d + (1.0 - d.a) * s;
#endif
#endif
}
#endif

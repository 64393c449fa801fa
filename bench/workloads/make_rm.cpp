// focal_make_rm [OUT] [NX NY NZ]: a synthetic Richtmyer–Meshkov-like mixing layer (the
// paper's largest data set is LLNL's 2048×2048×1920 RM entropy field, its 1024×1024×384
// cut-out in the paper's table), written as headerless uint8 raw, x fastest. Default OUT
// /tmp/rm_1024x1024x384_uint8.raw (the name carries dims and type for focal's raw reader).
//
// Field: two fluids separated by a multi-mode perturbed interface z = h(x, y) halfway up;
// the mixing zone around it (width varying with x, y) holds bubble/spike turbulence from 4
// octaves of value noise; pure fluid below and above is low and uniform. Values: ~20 heavy
// fluid, ~5 light fluid, 40–255 in the mixing zone. Deterministic; ~10 s on 2 cores.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <focal/core/parallel.h>

namespace {

std::uint32_t hash(int x, int y, int z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return h;
}
float lattice(int x, int y, int z) { return static_cast<float>(hash(x, y, z) & 0xffffu) * (1.0f / 65535.0f); }

// trilinear value noise in [0, 1] with a smoothstep fade
float noise(float x, float y, float z) {
  const float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy), iz = static_cast<int>(fz);
  auto fade = [](float t) { return t * t * (3.0f - 2.0f * t); };
  const float u = fade(x - fx), v = fade(y - fy), w = fade(z - fz);
  auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
  const float c00 = lerp(lattice(ix, iy, iz), lattice(ix + 1, iy, iz), u);
  const float c10 = lerp(lattice(ix, iy + 1, iz), lattice(ix + 1, iy + 1, iz), u);
  const float c01 = lerp(lattice(ix, iy, iz + 1), lattice(ix + 1, iy, iz + 1), u);
  const float c11 = lerp(lattice(ix, iy + 1, iz + 1), lattice(ix + 1, iy + 1, iz + 1), u);
  return lerp(lerp(c00, c10, v), lerp(c01, c11, v), w);
}

float fbm(float x, float y, float z) {
  float sum = 0.0f, amp = 0.5f, norm = 0.0f;
  for (int o = 0; o < 4; ++o) {
    sum += amp * noise(x, y, z);
    norm += amp;
    x *= 2.03f, y *= 2.03f, z *= 2.03f, amp *= 0.5f;
  }
  return sum / norm;
}

} // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "/tmp/rm_1024x1024x384_uint8.raw";
  const int nx = argc > 4 ? std::stoi(argv[2]) : 1024, ny = argc > 4 ? std::stoi(argv[3]) : 1024,
            nz = argc > 4 ? std::stoi(argv[4]) : 384;
  std::vector<std::uint8_t> data(static_cast<std::size_t>(nx) * ny * nz);
  // interface height and mixing width per column (x, y)
  std::vector<float> height(static_cast<std::size_t>(nx) * ny), width(height.size());
  const float tau = 6.2831853f;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const float u = static_cast<float>(x) / nx, v = static_cast<float>(y) / ny;
      const float modes = 0.5f * std::sin(tau * 3 * u) * std::sin(tau * 3 * v) + 0.3f * std::sin(tau * 7 * u + 1.0f) +
                          0.2f * std::cos(tau * 5 * v + 2.0f) + 0.6f * (fbm(u * 12, v * 12, 0.5f) - 0.5f);
      height[static_cast<std::size_t>(y) * nx + x] = nz * (0.5f + 0.12f * modes);
      width[static_cast<std::size_t>(y) * nx + x] = nz * (0.06f + 0.05f * fbm(u * 6 + 9, v * 6, 3.5f));
    }
  focal::parallel_for(static_cast<std::int64_t>(nz) * ny, 8, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t r = a; r < b; ++r) {
      const int z = static_cast<int>(r / ny), y = static_cast<int>(r % ny);
      std::uint8_t* row = &data[static_cast<std::size_t>(r) * nx];
      for (int x = 0; x < nx; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx + x;
        const float d = (static_cast<float>(z) - height[c]) / width[c];
        float value = d < 0.0f ? 20.0f : 5.0f; // heavy fluid below, light above
        if (std::abs(d) < 3.0f) {
          const float envelope = std::exp(-0.5f * d * d);
          // bubbles and spikes: turbulence stretched along z, finer towards the centre
          const float t = fbm(x * (1.0f / 24), y * (1.0f / 24), z * (1.0f / 40));
          const float mix = envelope * (0.35f + 0.65f * t * t * 2.0f);
          value = std::max(value, 40.0f + 215.0f * std::min(mix, 1.0f) * (envelope > 0.05f));
          if (envelope <= 0.05f) value = d < 0.0f ? 20.0f : 5.0f;
        }
        row[x] = static_cast<std::uint8_t>(std::clamp(value, 0.0f, 255.0f));
      }
    }
  });
  std::ofstream f(out, std::ios::binary);
  f.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  if (!f) {
    std::fprintf(stderr, "focal_make_rm: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("%s: %dx%dx%d uint8, %zu bytes\n", out.c_str(), nx, ny, nz, data.size());
  return 0;
}

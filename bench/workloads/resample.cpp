// focal_resample IN OUT.nhdr [FACTOR]: reads IN with focal's own reader (any format focal
// reads: NRRD, NIfTI, MetaImage, DICOM, raw) and writes it resampled FACTOR× per axis
// (default 2) as a detached NRRD header OUT.nhdr + raw little-endian data OUT.raw.
//
// The output keeps the world box exactly: N' = FACTOR·N voxels per axis at spacing
// s' = s·(N − 1)/(N' − 1), same origin and direction (written as `space directions` /
// `space origin`, which focal reads as world space as written), values trilinear in the
// input. uint8 inputs stay uint8 (rounded), everything else is written as float32.
// FACTOR 1 is a plain re-write (used to hand VTK an uncompressed raw file).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <focal/io/volume_reader.h>

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: focal_resample IN OUT.nhdr [FACTOR]\n");
    return 2;
  }
  try {
    const std::string out_header = argv[2];
    const int factor = argc == 4 ? std::stoi(argv[3]) : 2;
    if (factor < 1 || factor > 8) throw std::runtime_error("FACTOR must be 1..8");
    focal::ReadOptions options;
    options.max_memory = std::size_t{1} << 40;
    const focal::Volume in = focal::read_volume(argv[1], options);
    const glm::ivec3 n = in.geometry.dims;
    const glm::ivec3 m = n * factor;
    glm::dvec3 spacing = in.geometry.spacing, step{1.0};
    for (int a = 0; a < 3; ++a)
      if (n[a] > 1) {
        step[a] = static_cast<double>(n[a] - 1) / static_cast<double>(m[a] - 1);
        spacing[a] *= step[a];
      }
    const bool as_uint8 = in.stored_type == focal::VoxelType::uint8;
    const std::size_t count = static_cast<std::size_t>(m.x) * m.y * m.z;
    std::vector<std::uint8_t> out8(as_uint8 ? count : 0);
    std::vector<float> out32(as_uint8 ? 0 : count);
    // per-axis index pairs and weights
    auto axis = [&](int a, std::vector<int>& i0, std::vector<int>& i1, std::vector<float>& f) {
      i0.resize(m[a]), i1.resize(m[a]), f.resize(m[a]);
      for (int i = 0; i < m[a]; ++i) {
        const double c = std::min(i * step[a], static_cast<double>(n[a] - 1));
        i0[i] = static_cast<int>(c);
        i1[i] = std::min(i0[i] + 1, n[a] - 1);
        f[i] = static_cast<float>(c - i0[i]);
      }
    };
    std::vector<int> x0, x1, y0, y1, z0, z1;
    std::vector<float> fx, fy, fz;
    axis(0, x0, x1, fx), axis(1, y0, y1, fy), axis(2, z0, z1, fz);
    const auto at = [&](int i, int j, int k) { return in.at(i, j, k); };
    std::size_t o = 0;
    for (int k = 0; k < m.z; ++k)
      for (int j = 0; j < m.y; ++j)
        for (int i = 0; i < m.x; ++i, ++o) {
          const auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
          const float c00 = lerp(at(x0[i], y0[j], z0[k]), at(x1[i], y0[j], z0[k]), fx[i]);
          const float c10 = lerp(at(x0[i], y1[j], z0[k]), at(x1[i], y1[j], z0[k]), fx[i]);
          const float c01 = lerp(at(x0[i], y0[j], z1[k]), at(x1[i], y0[j], z1[k]), fx[i]);
          const float c11 = lerp(at(x0[i], y1[j], z1[k]), at(x1[i], y1[j], z1[k]), fx[i]);
          const float v = lerp(lerp(c00, c10, fy[j]), lerp(c01, c11, fy[j]), fz[k]);
          if (as_uint8)
            out8[o] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
          else
            out32[o] = v;
        }
    const std::filesystem::path header(out_header);
    std::filesystem::path raw = header;
    raw.replace_extension(".raw");
    {
      std::ofstream data(raw, std::ios::binary);
      if (as_uint8)
        data.write(reinterpret_cast<const char*>(out8.data()), static_cast<std::streamsize>(out8.size()));
      else
        data.write(reinterpret_cast<const char*>(out32.data()), static_cast<std::streamsize>(out32.size() * 4));
      if (!data) throw std::runtime_error("cannot write " + raw.string());
    }
    const auto& d = in.geometry.direction;
    std::ofstream h(header);
    h << "NRRD0004\n"
      << fmt::format("# {} resampled x{} per axis by focal_resample (trilinear, same world box)\n",
                     std::filesystem::path(argv[1]).filename().string(), factor)
      << "type: " << (as_uint8 ? "uint8" : "float") << "\n"
      << "dimension: 3\nspace dimension: 3\n"
      << fmt::format("sizes: {} {} {}\n", m.x, m.y, m.z) << "space directions:";
    for (int a = 0; a < 3; ++a)
      h << fmt::format(" ({:.17g},{:.17g},{:.17g})", d[a].x * spacing[a], d[a].y * spacing[a], d[a].z * spacing[a]);
    h << "\n"
      << fmt::format("space origin: ({:.17g},{:.17g},{:.17g})\n", in.geometry.origin.x, in.geometry.origin.y,
                     in.geometry.origin.z)
      << "endian: little\nencoding: raw\n"
      << "data file: " << raw.filename().string() << "\n";
    if (!h) throw std::runtime_error("cannot write " + out_header);
    std::printf("%s: %dx%dx%d %s, spacing %g %g %g\n", out_header.c_str(), m.x, m.y, m.z, as_uint8 ? "uint8" : "float",
                spacing.x, spacing.y, spacing.z);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "focal_resample: %s\n", e.what());
    return 1;
  }
}

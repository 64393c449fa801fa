// ParaView presets: fuzzed text written to a .json file → import_paraview_preset. The
// imported transfer function must have points in ascending order with finite values.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <focal/core/error.h>
#include <focal/io/scene_file.h>

#include "fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace focal;
  const std::string path = fuzz::write_input("preset.json", data, size);
  TransferFunction tf;
  try {
    tf = import_paraview_preset(path);
  } catch (const InputError&) {
    return 0;
  }
  const auto& points = tf.tf1d.points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool ok = std::isfinite(points[i].value) && (i == 0 || points[i - 1].value < points[i].value);
    for (int c = 0; c < 4; ++c) ok = ok && points[i].rgba[c] >= 0.0f && points[i].rgba[c] <= 1.0f;
    if (!ok) {
      std::fprintf(stderr, "focal fuzz finding: imported point %zu is unordered or out of range\n", i);
      std::abort();
    }
  }
  return 0;
}

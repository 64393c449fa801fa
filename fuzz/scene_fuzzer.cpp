// Scene files: fuzzed text → JSON → parse_scene. A scene that parses must survive a round
// trip through scene_to_json. InputError is the expected answer to a bad scene; any other
// exception (e.g. an nlohmann type_error), a crash or a sanitizer report is a finding.
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/io/json_document.h>
#include <focal/io/scene_file.h>

#include "fuzz_files.h"

/// A preset for scenes that name "preset.json" (the seeds do): the import path gets fuzzed too.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::string preset = R"([{"Name": "Cool to Warm", "RGBPoints": [0, 0.2, 0.3, 0.8, 1, 0.7, 0.0, 0.1],
                                  "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}])";
  focal::fuzz::write_bytes(focal::fuzz::scratch_dir() / "preset.json", preset.data(), preset.size());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace focal;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scene scene;
  try {
    // Relative paths (volume.path, paraview_preset) resolve in the scratch folder.
    scene = parse_scene(detail::parse_json_text(text, "fuzz.json"), "fuzz.json", fuzz::scratch_dir().string());
  } catch (const InputError&) {
    return 0;
  }
  try {
    parse_scene(scene_to_json(scene), "round trip");
  } catch (const InputError& e) {
    std::fprintf(stderr, "focal fuzz finding: a parsed scene does not round-trip: %s\n", e.what());
    std::abort();
  }
  return 0;
}

// Animation files: fuzzed text → JSON → parse_animation → resolve_animation (pixel and
// "auto" focus keys picked on a small procedural volume, fitted views) → the scenes of the
// first, middle and last frames. InputError (ResourceLimitError included) is the expected
// answer to a bad file; any other exception, a crash, a sanitizer report or a time-out is a
// finding.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <focal/animation/animation_file.h>
#include <focal/animation/frame_scene.h>
#include <focal/core/error.h>
#include <focal/io/json_document.h>
#include <focal/volume/procedural.h>

#include "fuzz_files.h"

/// The plain scene files of scenes/ beside the input, so the seeds' `"scene": "demo.json"`
/// (and a fuzzed file name) resolve in the scratch folder, never in the source tree.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  namespace fs = std::filesystem;
  for (const auto& entry : fs::directory_iterator(FOCAL_SCENES_DIR))
    if (entry.path().extension() == ".json")
      fs::copy_file(entry.path(), focal::fuzz::scratch_dir() / entry.path().filename(),
                    fs::copy_options::overwrite_existing);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace focal;
  static const Volume volume = make_demo_volume(16);
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    Animation anim =
        parse_animation(detail::parse_json_text(text, "fuzz.json"), "fuzz.json", fuzz::scratch_dir().string());
    resolve_animation(anim, [](const Scene&) -> const Volume& { return volume; });
    for (const int frame : {0, anim.frame_count / 2, anim.frame_count - 1}) frame_scene(anim, frame);
  } catch (const InputError&) {
    return 0;
  }
  return 0;
}

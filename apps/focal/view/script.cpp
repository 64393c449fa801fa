#include "script.h"

#include <array>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <focal/core/error.h>

namespace focal::view {

namespace {

// Each verb: how many numbers, how many words, and what they mean (for errors and help).
struct VerbSpec {
  std::string_view verb;
  int numbers; ///< numeric arguments (-1: 0 or 1)
  int words;   ///< word arguments (-1: a key and the rest of the line; -2: the rest of the line)
  std::string_view usage;
};

constexpr std::array<VerbSpec, 31> k_verbs{{
    {"orbit", 2, 0, "DX DY: turn the volume about the target, degrees (left drag)"},
    {"pan", 2, 0, "DX DY: move the view, image pixels (middle drag)"},
    {"zoom", 1, 0, "F: move F times closer to the target (wheel)"},
    {"view", 0, 1, "NAME: standard view anterior|posterior|left|right|superior|inferior"},
    {"reset", 0, 0, ": the camera the scene started with"},
    {"click", 2, 0, "X Y: click to focus at image pixel X,Y (right click)"},
    {"pick-plane", 0, 0, ": the next three clicks tilt the plane of focus onto their points"},
    {"show-focal-plane", 0, 1, "on|off: draw the plane of focus over the image"},
    {"set", 0, -1, "KEY VALUE: any scene key, as --set KEY=VALUE"},
    {"renderer", 0, 1, "NAME: switch the renderer: cpu|gl|reference"},
    {"autofocus", 0, 1, "on|off: refocus on the image centre after camera moves"},
    {"frame", 1, 0, "N: show frame N of a time series"},
    {"step", -1, 0, "[N]: advance N frames (default 1)"},
    {"play", 0, 0, ": play the time series"},
    {"pause", 0, 0, ": pause playback"},
    {"wait-frames", 1, 0, "N: let N UI frames pass"},
    {"wait-idle", 0, 0, ": wait until loading, animation and refinement are done"},
    {"screenshot", 0, 1, "PATH: write the rendered image (full quality, no UI) as PNG/EXR"},
    {"screenshot-window", 0, 1, "PATH: write the whole window, UI included, as PNG"},
    {"save-scene", 0, 1, "PATH: write the current scene as JSON"},
    {"open", 0, 1, "PATH: open a scene file or a volume"},
    {"expect-focus-depth", 2, 0, "Z TOL: fail unless the focus view depth is within TOL of Z"},
    {"wait-frame", 1, 0, "N: wait until frame N of a time series is shown (e.g. while playing)"},
    {"expect-frame", 1, 0, "N: fail unless frame N is shown"},
    {"expect-header", 0, -2, "TEXT: fail unless the view panel's header contains TEXT (spaces kept)"},
    {"add-keyframe", 1, 0, "T: keyframe the current camera, focus, R and frame at T seconds"},
    {"remove-keyframe", 1, 0, "I: remove keyframe I (0 the first)"},
    {"scrub", 1, 0, "T: show the animation at T seconds"},
    {"save-animation", 0, 1, "PATH: write the keyframes as an animation file (docs/animation.md)"},
    {"export-animation", 0, 2, "ANIM OUT: save the animation to ANIM and run focal animate ANIM -o OUT"},
    {"wait-export", 0, 0, ": wait until the export has finished"},
}};

const VerbSpec* find_verb(std::string_view verb) {
  for (const auto& v : k_verbs)
    if (v.verb == verb) return &v;
  return nullptr;
}

std::string verb_list() {
  std::string out;
  for (const auto& v : k_verbs) out += (out.empty() ? "" : ", ") + std::string(v.verb);
  return out;
}

ScriptStep parse_line(const std::string& raw, int line, const std::string& path) {
  ScriptStep step;
  step.line = line;
  std::istringstream in(raw);
  in >> step.verb;
  const VerbSpec* spec = find_verb(step.verb);
  const auto fail = [&](const std::string& message) { throw InputError(path, std::to_string(line), message); };
  if (!spec && step.verb == "backend") fail("the step \"backend cpu|gl\" is now \"renderer cpu|gl|reference\"");
  if (!spec) fail(fmt::format("unknown step \"{}\" (expected one of {})", step.verb, verb_list()));
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  const std::string usage = fmt::format("{} {}", spec->verb, spec->usage);
  if (spec->words == -1) { // set KEY VALUE: the value is the rest of the line, spaces kept
    if (words.size() < 2) fail(fmt::format("expected KEY VALUE ({})", usage));
    const auto key_at = raw.find(words[0], raw.find(step.verb) + step.verb.size());
    std::string value = raw.substr(raw.find_first_not_of(" \t", key_at + words[0].size()));
    while (!value.empty() && (value.back() == ' ' || value.back() == '\t' || value.back() == '\r')) value.pop_back();
    step.args = {words[0], value};
    return step;
  }
  if (spec->words == -2) { // expect-header TEXT: the rest of the line, spaces kept
    if (words.empty()) fail(fmt::format("expected TEXT ({})", usage));
    std::string text = raw.substr(raw.find_first_not_of(" \t", raw.find(step.verb) + step.verb.size()));
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.pop_back();
    step.args = {text};
    return step;
  }
  const int max_numbers = spec->numbers == -1 ? 1 : spec->numbers;
  const int min_numbers = spec->numbers == -1 ? 0 : spec->numbers;
  const int expected = spec->words + max_numbers;
  if (static_cast<int>(words.size()) > expected || static_cast<int>(words.size()) < spec->words + min_numbers)
    fail(fmt::format("expected {} argument{}, got {} ({})", expected, expected == 1 ? "" : "s", words.size(), usage));
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (static_cast<int>(i) < spec->words) {
      step.args.push_back(words[i]);
      continue;
    }
    try {
      std::size_t used = 0;
      step.numbers.push_back(std::stod(words[i], &used));
      if (used != words[i].size()) throw std::invalid_argument(words[i]);
    } catch (const std::exception&) {
      fail(fmt::format("expected a number, got \"{}\" ({})", words[i], usage));
    }
  }
  return step;
}

} // namespace

Script parse_script(const std::string& text, const std::string& path) {
  Script script;
  script.path = path;
  std::istringstream in(text);
  int line = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line;
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.erase(hash);
    if (raw.find_first_not_of(" \t\r") == std::string::npos) continue;
    script.steps.push_back(parse_line(raw, line, path));
  }
  return script;
}

Script parse_script_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path, "cannot open the script file");
  std::stringstream text;
  text << file.rdbuf();
  return parse_script(text.str(), path);
}

std::string script_help() {
  std::string out;
  for (const auto& v : k_verbs) out += fmt::format("  {:<20} {}\n", v.verb, v.usage);
  return out;
}

} // namespace focal::view

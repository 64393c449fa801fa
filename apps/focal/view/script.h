#pragma once
// `focal view --script FILE`: the viewer driven without a display (docs/viewer.md). One step
// per line, `#` starts a comment. Every line is checked before the window opens, so a typo
// fails at once with its line: `steps.txt:3: orbit: expected 2 numbers (DX DY degrees), got 1`.
#include <string>
#include <vector>

namespace focal::view {

struct ScriptStep {
  int line = 0;
  std::string verb;              ///< "orbit", "click", "set", ...
  std::vector<std::string> args; ///< words after the verb (`set`: key and the rest of the line)
  std::vector<double> numbers;   ///< numeric arguments, parsed
  double number(std::size_t i) const { return numbers.at(i); }
};

struct Script {
  std::string path;
  std::vector<ScriptStep> steps;
  /// "steps.txt:3" for messages about a step.
  std::string where(const ScriptStep& step) const { return path + ":" + std::to_string(step.line); }
};

/// Parses and checks a script file. Throws InputError(path, line, message).
Script parse_script_file(const std::string& path);
/// Parses script text; `path` names it in errors.
Script parse_script(const std::string& text, const std::string& path);

/// One line per verb: "orbit DX DY  rotate the camera about the target, degrees".
std::string script_help();

} // namespace focal::view

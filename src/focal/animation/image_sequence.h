#pragma once
// Numbered image files of an animation: a printf-style pattern with one integer field,
// "frames/%04d.png" → frames/0000.png, frames/0001.png, … (PNG or EXR by extension).
#include <string>

namespace focal {

/// Whether `pattern` holds exactly one %d field (optionally %0Nd); "%%" is a literal %.
bool is_image_sequence_pattern(const std::string& pattern);

/// The file of frame `frame`. Throws InputError (source "command line", location `option`)
/// unless is_image_sequence_pattern(pattern).
std::string image_sequence_path(const std::string& pattern, int frame, const std::string& option = "-o");

} // namespace focal

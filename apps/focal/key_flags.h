#pragma once
// The command-line flags of the scene key table: one per distinct flag of the table, its
// help from the rows it sets, its value turned into "key.path=value" assignments.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <focal/scene/scene_keys.h>

namespace focal::app {

struct KeyFlag;

/// Declares each flag of `keys` on `cmd`; a given flag appends its assignments to `out`.
void add_key_flags(CLI::App& cmd, const SceneKeys& keys, std::vector<KeyFlag>& out);

/// "a,b,c" → "[a,b,c]" (JSON text), checking the count; errors name `option`.
std::string numbers_json(const std::string& option, const std::string& text, int count);

/// Rejects two given flags whose keys exclude each other (-R with --f-number).
void check_exclusive_flags(const std::vector<KeyFlag>& flags, const SceneKeys& keys);

} // namespace focal::app

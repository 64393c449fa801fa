#pragma once
// The command-line flags of the scene key table: one per distinct flag of the table, its
// help from the rows it sets, its value turned into "key.path=value" assignments.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <focal/scene/scene_keys.h>

namespace focal::app {

/// A flag of the key table as given ("--axial-ca 0.05", "--tilt 10,0", "--no-dof").
struct KeyFlag {
  std::string flag;                  ///< its long name ("--rate" for "-R,--rate")
  std::vector<const SceneKey*> keys; ///< the rows it sets (several: comma-separated values)
  std::string text;                  ///< the value as given; "true" / "false" for a switch
};

/// Declares each flag of `keys` on `cmd`; a given flag is appended to `out`.
void add_key_flags(CLI::App& cmd, const SceneKeys& keys, std::vector<KeyFlag>& out);

/// The flags as "key.path=value" assignments, as apply_override reads them ("--tilt 10,0" →
/// dof.tilt_x=10, dof.tilt_y=0); a wrong count of numbers is an error naming the flag.
std::vector<std::string> flag_assignments(const std::vector<KeyFlag>& flags);

/// "a,b,c" → "[a,b,c]" (JSON text), checking the count; errors name `option`.
std::string numbers_json(const std::string& option, const std::string& text, int count);

/// Rejects two given flags whose keys exclude each other (-R with --f-number).
void check_exclusive_flags(const std::vector<KeyFlag>& flags, const SceneKeys& keys);

} // namespace focal::app

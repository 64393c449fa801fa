#pragma once
// One scene key: its path, type, range, help, command-line flag and how to reach its field
// in a Scene. The table of every key is scene_keys() (scene/scene_keys.cpp); the JSON reader
// and writer, validation, the command line, the viewer's sliders, Python and the
// documentation are all read from it (docs/scene-format.md).
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <focal/core/number_range.h>

namespace focal {

struct Scene;

enum class KeyType {
  boolean,
  integer,   ///< a whole number within the range
  seed,      ///< an unsigned 64-bit integer
  number,    ///< a finite double within the range
  number32,  ///< a number stored as a float (written as the shortest decimal of that float)
  choice,    ///< one of `choices`
  text,      ///< a string
  file,      ///< a non-empty path, resolved against the scene file's folder
  vec3,      ///< [x, y, z], finite
  rgba,      ///< [r, g, b] or [r, g, b, a], each in [0, 1]
  structured ///< lists and point sets the reader and writer handle by name (io/json_scene_reader.cpp)
};

/// The type's name ("boolean", "number", "vec3", …): Python's scene_keys() "type".
std::string_view key_type_name(KeyType type);
/// What a value of the type looks like, for docs/scene-format.md's type column ("[x, y, z]");
/// a structured key's own type_text.
std::string key_type_description(const struct SceneKey& key);

/// A key's value in the table's typed form (choices as their label); monostate: not set.
using KeyValue =
    std::variant<std::monostate, bool, std::int64_t, std::uint64_t, double, std::string, glm::dvec3, glm::dvec4>;

/// A slider's span in the viewer, when it differs from the key's range (an unbounded range,
/// or a span that covers the useful values).
struct SliderSpan {
  double lo = 0.0, hi = 0.0;
  bool logarithmic = false;
  bool empty() const { return !(lo < hi); }
};

/// How the writer treats a key: always written (when set), or only when it differs from
/// the default, which keeps saved files short.
enum class WriteRule { always, unless_default };

struct SceneKey {
  std::string path; ///< "dof.axial_ca": section, '.', name
  KeyType type = KeyType::number;
  std::string help; ///< one line
  NumberRange range{};
  std::vector<std::string> choices; ///< choice: the labels, in order
  /// Command-line flag ("--axial-ca", "-R,--rate"); keys that share a flag take its
  /// comma-separated values in table order ("--tilt 10,0"). A boolean's flag "--dof" comes
  /// with "--no-dof".
  std::string flag;
  /// Keys of one group that exclude each other: side 1 against side 2. A file that sets
  /// both is an error, setting one side drops the other, and the writer leaves side 2 out
  /// when side 1 is set.
  std::string exclusive_group;
  int exclusive_side = 0;
  bool optional = false; ///< may be unset (null in JSON)
  WriteRule write = WriteRule::always;
  SliderSpan slider;        ///< the viewer's span; empty: the range
  std::string default_text; ///< the documented default, where the struct's default says less
  std::string type_text;    ///< the documented type of a structured key ("array of points")
  std::function<KeyValue(const Scene&)> get;
  std::function<void(Scene&, const KeyValue&)> set; ///< the value is checked (check_key_value)
  /// A further condition on a vec3 value (a direction's side): why it fails, or
  /// empty. None: the type and range are the whole check.
  std::function<std::string(const KeyValue&)> check;

  std::string_view section() const { return std::string_view(path).substr(0, path.find('.')); }
  std::string_view name() const { return std::string_view(path).substr(path.find('.') + 1); }
  bool numeric() const { return type == KeyType::integer || type == KeyType::number || type == KeyType::number32; }
  /// The slider's span: `slider`, else the range where it is bounded on both sides.
  SliderSpan slider_span() const;
};

/// Why `value` is not a valid value of `key` ("must be in [-0.5, 0.5], got 0.9"), or
/// empty. Unset values are valid for optional keys.
std::string check_key_value(const SceneKey& key, const KeyValue& value);

/// The value as scene-file text: 0.3, "phong", [0, 0, 1], true; "unset" for monostate.
std::string key_value_text(const SceneKey& key, const KeyValue& value);

} // namespace focal

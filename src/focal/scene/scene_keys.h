#pragma once
// The table of scene keys (docs/scene-format.md): every key of a scene file, in the order
// the documentation lists them. Adding a key is one row in scene_keys.cpp, the struct
// field and its use; the reader, writer, validation, command line, viewer, Python and the
// documented table follow from the row.
#include <string>
#include <string_view>
#include <vector>

#include <focal/scene/scene_key.h>

namespace focal {

struct Scene;

class SceneKeys {
public:
  /// The built-in table.
  static const SceneKeys& builtin();

  /// Adds a row (a key's path must be new and name a section, "section.name").
  void add(SceneKey key);

  const std::vector<SceneKey>& rows() const { return m_rows; }
  /// The row of `path` ("dof.R"), or nullptr.
  const SceneKey* find(std::string_view path) const;
  /// The rows of one section, in table order.
  std::vector<const SceneKey*> section(std::string_view name) const;
  /// The sections in table order: volume, transfer_function, shading, camera, dof, render.
  std::vector<std::string> sections() const;
  /// Other keys in `key`'s exclusive group, on the other side.
  std::vector<const SceneKey*> excluded_by(const SceneKey& key) const;

  /// Checks every key of `scene` against its range (check_key_value); the first failure is
  /// an InputError naming `source` and the key.
  void validate(const Scene& scene, const std::string& source) const;

  /// The documented key table (Markdown): key, type, default, range or choices, flag, help.
  /// One block per section, then the exclusive groups' block (exclusive_markdown).
  std::string markdown() const;
  /// The exclusive groups as a Markdown table: section, side 1's keys, side 2's keys.
  std::string exclusive_markdown() const;

private:
  std::vector<SceneKey> m_rows;
};

} // namespace focal

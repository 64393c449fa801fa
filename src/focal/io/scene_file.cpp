// Scene files on disk and command-line overrides; the JSON ↔ Scene mapping is in
// json_scene_reader.cpp / json_scene_writer.cpp.
#include <focal/io/scene_file.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <focal/core/error.h>
#include <focal/io/json_document.h>

namespace focal {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* k_command_line = "command line";

/// One step of an override's key path: a key ("dof") or an array index ("[2]").
struct PathStep {
  std::string key;
  std::optional<std::size_t> index;
};

/// "transfer_function.points[1].alpha" → transfer_function, points, [1], alpha.
std::vector<PathStep> parse_key_path(std::string_view path, const std::string& source) {
  const auto bad = [&] {
    throw InputError(source, std::string(path), "invalid key path (expected e.g. dof.R or camera.eye[0])");
  };
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i <= path.size()) {
    const std::size_t end = std::min(path.find_first_of(".[", i), path.size());
    if (end == i) bad();
    steps.push_back({std::string(path.substr(i, end - i)), {}});
    i = end;
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos || close == i + 1) bad();
      std::size_t index = 0;
      for (char c : path.substr(i + 1, close - i - 1)) {
        if (c < '0' || c > '9') bad();
        index = index * 10 + static_cast<std::size_t>(c - '0');
      }
      steps.push_back({{}, index});
      i = close + 1;
    }
    if (i == path.size()) break;
    if (path[i] != '.') bad();
    ++i;
  }
  return steps;
}

/// Sets `value` at `steps` in `root`, creating missing objects on the way.
void set_at_path(json& root, const std::vector<PathStep>& steps, json value, const std::string& source) {
  json* node = &root;
  std::string walked;
  for (const auto& step : steps) {
    if (step.index) {
      if (!node->is_array() || *step.index >= node->size())
        throw InputError(source, walked,
                         fmt::format("index {} out of range ({} elements)", *step.index,
                                     node->is_array() ? node->size() : std::size_t{0}));
      node = &(*node)[*step.index];
      walked += fmt::format("[{}]", *step.index);
    } else {
      if (node->is_null()) *node = json::object();
      if (!node->is_object()) throw InputError(source, walked, "is not an object, cannot set " + step.key);
      node = &(*node)[step.key];
      walked += (walked.empty() ? "" : ".") + step.key;
    }
  }
  *node = std::move(value);
}

/// Setting "camera.view" drops camera.eye/target/up, and so on (the key table's exclusive groups).
void drop_excluded_keys(json& root, const std::vector<PathStep>& steps, const SceneKeys& keys) {
  if (steps.size() < 2 || steps[0].index || steps[1].index) return;
  const SceneKey* key = keys.find(steps[0].key + "." + steps[1].key);
  if (!key) return;
  for (const SceneKey* other : keys.excluded_by(*key)) root[steps[0].key].erase(std::string(other->name()));
}

} // namespace

Scene load_scene_file(const std::string& path) {
  const json doc = detail::read_json_file(path, "scene file");
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  return parse_scene(doc, path, (ec ? fs::path(path) : absolute).parent_path().string());
}

void apply_override(Scene& scene, std::string_view assignment, const SceneKeys& keys) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos)
    throw InputError(k_command_line, std::string(assignment), "expected key.path=value (e.g. dof.R=0.6)");
  const std::string text(assignment.substr(eq + 1));
  // The value is JSON (0.6, [1,2,3], true, "x", null); anything else is a bare string (calibrated).
  json value = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) value = text;
  set_scene_key(scene, assignment.substr(0, eq), std::move(value), k_command_line, keys);
}

void set_scene_key(Scene& scene, std::string_view key_path, nlohmann::json value, const std::string& source,
                   const SceneKeys& keys) {
  json doc = scene_to_json(scene, keys);
  set_scene_key(doc, key_path, std::move(value), source, keys);
  scene = parse_scene(doc, source, {}, keys);
}

void set_scene_key(json& doc, std::string_view key_path, json value, const std::string& source, const SceneKeys& keys) {
  const auto steps = parse_key_path(key_path, source);
  set_at_path(doc, steps, std::move(value), source);
  drop_excluded_keys(doc, steps, keys);
}

void save_scene_file(const Scene& scene, const std::string& path) {
  const std::string text = scene_to_json(scene).dump(2) + "\n";
  // Write a temporary file beside the target, then rename: readers never see half a file.
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path temp = target.parent_path() / fmt::format(".{}.tmp{}-{}", target.filename().string(),
                                                           static_cast<long>(::getpid()), counter++);
  const auto fail = [&](const std::string& why) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw InputError(path, "cannot write scene file: " + why);
  };
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) fail(std::strerror(errno));
    out << text;
    out.close();
    if (!out) fail("write failed");
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) fail(ec.message());
}

} // namespace focal

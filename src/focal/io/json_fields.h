#pragma once
// Typed readers for JSON values that know where they are ("render.width") and throw
// InputErrors naming that path: wrong types, out-of-range values and unknown keys
// (docs/conventions.md "Errors"). Used by the scene file and the ParaView preset importer.
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include <focal/core/enum_labels.h>
#include <focal/core/number_range.h>

namespace focal::detail {

/// Where a JSON value sits: the file (or "command line") and the JSON path inside it.
struct JsonPath {
  std::string source;
  std::string path; ///< "dof.R", "transfer_function.points[2].color"; empty: the root

  JsonPath key(std::string_view k) const;
  JsonPath index(std::size_t i) const;
  [[noreturn]] void fail(std::string message) const;
};

/// A short printable form of a value for "got …" in messages (strings quoted, long values cut).
std::string describe_json(const nlohmann::json& value);

using focal::NumberRange;

bool json_to_bool(const nlohmann::json& v, const JsonPath& at);
/// An integer in [lo, hi]; 2.0 is accepted as 2, 2.5 is not.
std::int64_t json_to_int(const nlohmann::json& v, const JsonPath& at, std::int64_t lo, std::int64_t hi);
std::uint64_t json_to_uint64(const nlohmann::json& v, const JsonPath& at);
/// A finite number within `range`.
double json_to_double(const nlohmann::json& v, const JsonPath& at, NumberRange range = {});
std::string json_to_string(const nlohmann::json& v, const JsonPath& at);
/// An array of `min_count` to `max_count` numbers, each within `range`.
std::vector<double> json_to_numbers(const nlohmann::json& v, const JsonPath& at, std::size_t min_count,
                                    std::size_t max_count, NumberRange range = {});
glm::dvec2 json_to_dvec2(const nlohmann::json& v, const JsonPath& at, NumberRange range = {});
glm::dvec3 json_to_dvec3(const nlohmann::json& v, const JsonPath& at);
/// [r,g,b] (alpha 1) or, with `allow_alpha`, [r,g,b,a]; components in [0,1].
glm::vec4 json_to_color(const nlohmann::json& v, const JsonPath& at, bool allow_alpha);
const nlohmann::json& json_expect_array(const nlohmann::json& v, const JsonPath& at);

/// "a, b, c": the labels of an enum's table, for "expected one of …".
template <class E> std::string enum_label_list() {
  std::string out;
  for (const auto& [e, label] : EnumLabels<E>::table) {
    if (!out.empty()) out += ", ";
    out += label;
  }
  return out;
}

template <class E> E json_to_enum(const nlohmann::json& v, const JsonPath& at) {
  if (v.is_string())
    if (auto e = parse_enum<E>(v.get_ref<const std::string&>())) return *e;
  at.fail("expected one of " + enum_label_list<E>() + ", got " + describe_json(v));
}

/// A JSON object with a fixed set of allowed keys: constructing it rejects other keys and
/// non-objects; the getters return the default for absent keys and for `null`, so an
/// override "dof.focus=null" restores the default.
class JsonObject {
public:
  JsonObject(const nlohmann::json& value, JsonPath at, std::initializer_list<std::string_view> keys)
      : JsonObject(value, std::move(at), std::vector<std::string_view>(keys)) {}
  JsonObject(const nlohmann::json& value, JsonPath at, std::vector<std::string_view> keys);

  const JsonPath& at() const { return m_at; }
  JsonPath at(std::string_view key) const { return m_at.key(key); }
  /// The value of `key`, or nullptr when absent or null. `key` must be an allowed key.
  const nlohmann::json* find(std::string_view key) const;
  bool has(std::string_view key) const { return find(key) != nullptr; }
  /// The value of `key`; absent or null is an error ("missing required key").
  const nlohmann::json& require(std::string_view key) const;

  /// `convert(value, path)` for a present key, else `fallback`.
  template <class T, class F> T get(std::string_view key, T fallback, F&& convert) const {
    const auto* v = find(key);
    return v ? static_cast<T>(convert(*v, at(key))) : fallback;
  }
  bool get_bool(std::string_view key, bool fallback) const;
  int get_int(std::string_view key, int fallback, int lo, int hi) const;
  double get_double(std::string_view key, double fallback, NumberRange range = {}) const;
  float get_float(std::string_view key, float fallback, NumberRange range = {}) const;
  std::string get_string(std::string_view key, std::string fallback) const;
  template <class E> E get_enum(std::string_view key, E fallback) const { return get(key, fallback, json_to_enum<E>); }

private:
  const nlohmann::json& m_value;
  JsonPath m_at;
  std::vector<std::string_view> m_keys;
};

} // namespace focal::detail

#include <focal/scene/scene_key.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include <focal/core/check.h>

namespace focal {

namespace {

/// The shortest decimal that reads back as the same float (0.2f → "0.2").
std::string float_text(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v)).ptr;
  return std::string(buf, end);
}

std::string number_text(const SceneKey& key, double v) {
  return key.type == KeyType::number32 ? float_text(v) : fmt::format("{}", v);
}

std::string range_failure(const SceneKey& key, double v) {
  if (!std::isfinite(v)) return fmt::format("must be finite, got {}", v);
  if (!key.range.contains(v)) return fmt::format("must be {}, got {}", key.range.describe(), number_text(key, v));
  return {};
}

} // namespace

namespace {

struct KeyTypeText {
  KeyType type;
  std::string_view name, description;
};

constexpr std::array<KeyTypeText, 11> k_key_types{{
    {KeyType::boolean, "boolean", "boolean"},
    {KeyType::integer, "integer", "integer"},
    {KeyType::seed, "seed", "integer ≥ 0 (64 bit)"},
    {KeyType::number, "number", "number"},
    {KeyType::number32, "number", "number"},
    {KeyType::choice, "choice", "choice"},
    {KeyType::text, "string", "string"},
    {KeyType::file, "path", "path"},
    {KeyType::vec3, "vec3", "[x, y, z]"},
    {KeyType::rgba, "rgba", "[r, g, b] or [r, g, b, a], each in [0, 1]"},
    {KeyType::structured, "structured", ""},
}};

const KeyTypeText& type_text(KeyType type) {
  for (const KeyTypeText& t : k_key_types)
    if (t.type == type) return t;
  FOCAL_CHECK(false);
  return k_key_types.front();
}

} // namespace

std::string_view key_type_name(KeyType type) { return type_text(type).name; }

std::string key_type_description(const SceneKey& key) {
  return key.type == KeyType::structured ? key.type_text : std::string(type_text(key.type).description);
}

SliderSpan SceneKey::slider_span() const {
  if (!slider.empty()) return slider;
  if (range.bounded_below() && range.bounded_above()) return {range.min, range.max};
  return {};
}

std::string check_key_value(const SceneKey& key, const KeyValue& value) {
  if (std::holds_alternative<std::monostate>(value)) return key.optional ? "" : "must be set";
  if (const auto* d = std::get_if<double>(&value)) return range_failure(key, *d);
  if (const auto* i = std::get_if<std::int64_t>(&value)) return range_failure(key, static_cast<double>(*i));
  if (const auto* s = std::get_if<std::string>(&value)) {
    if (key.type == KeyType::file && s->empty()) return "must not be empty";
    if (key.type == KeyType::choice && std::find(key.choices.begin(), key.choices.end(), *s) == key.choices.end())
      return fmt::format("expected one of {}, got \"{}\"", fmt::join(key.choices, ", "), *s);
  }
  if (const auto* v = std::get_if<glm::dvec3>(&value))
    if (!std::isfinite(v->x) || !std::isfinite(v->y) || !std::isfinite(v->z))
      return fmt::format("must be finite, got [{}, {}, {}]", v->x, v->y, v->z);
  if (const auto* c = std::get_if<glm::dvec4>(&value))
    for (int i = 0; i < 4; ++i)
      if (!((*c)[i] >= 0.0 && (*c)[i] <= 1.0))
        return fmt::format("each component must be in [0, 1], got [{}, {}, {}, {}]", c->r, c->g, c->b, c->a);
  return key.check ? key.check(value) : std::string();
}

std::string key_value_text(const SceneKey& key, const KeyValue& value) {
  struct Visitor {
    const SceneKey& key;
    std::string operator()(std::monostate) const { return "unset"; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return fmt::format("{}", i); }
    std::string operator()(std::uint64_t u) const { return fmt::format("{}", u); }
    std::string operator()(double d) const { return number_text(key, d); }
    std::string operator()(const std::string& s) const { return fmt::format("\"{}\"", s); }
    std::string operator()(glm::dvec3 v) const { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }
    std::string operator()(glm::dvec4 c) const {
      return fmt::format("[{}, {}, {}, {}]", float_text(c.r), float_text(c.g), float_text(c.b), float_text(c.a));
    }
  };
  return std::visit(Visitor{key}, value);
}

} // namespace focal

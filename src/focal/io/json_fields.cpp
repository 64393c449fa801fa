#include <focal/io/json_fields.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <focal/core/check.h>
#include <focal/core/error.h>

namespace focal::detail {

using nlohmann::json;

JsonPath JsonPath::key(std::string_view k) const {
  return {source, path.empty() ? std::string(k) : path + "." + std::string(k)};
}

JsonPath JsonPath::index(std::size_t i) const { return {source, fmt::format("{}[{}]", path, i)}; }

void JsonPath::fail(std::string message) const { throw InputError(source, path, std::move(message)); }

std::string describe_json(const json& value) {
  std::string s = value.dump();
  constexpr std::size_t k_max = 60;
  if (s.size() > k_max) s = s.substr(0, k_max - 3) + "...";
  return s;
}

namespace {

std::string type_name(const json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

[[noreturn]] void fail_type(const json& v, const JsonPath& at, std::string_view expected) {
  at.fail(fmt::format("expected {}, got {}", expected, v.is_structured() ? type_name(v) : describe_json(v)));
}

} // namespace

bool json_to_bool(const json& v, const JsonPath& at) {
  if (!v.is_boolean()) fail_type(v, at, "true or false");
  return v.get<bool>();
}

std::int64_t json_to_int(const json& v, const JsonPath& at, std::int64_t lo, std::int64_t hi) {
  // "[lo, hi]", or ">= lo" when hi is just the type's limit
  const auto range = hi == std::numeric_limits<std::int64_t>::max() || hi == std::numeric_limits<int>::max()
                         ? NumberRange::at_least(double(lo))
                         : NumberRange::closed(double(lo), double(hi));
  const auto out_of_range = [&](const std::string& got) {
    at.fail(fmt::format("must be {}, got {}", range.describe(), got));
  };
  std::int64_t x = 0;
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
    out_of_range(v.dump());
  } else if (v.is_number_integer()) {
    x = v.get<std::int64_t>();
  } else if (v.is_number_float() && std::nearbyint(v.get<double>()) == v.get<double>() &&
             std::abs(v.get<double>()) < 9e15) {
    x = static_cast<std::int64_t>(v.get<double>());
  } else {
    fail_type(v, at, "an integer");
  }
  if (x < lo || x > hi) out_of_range(fmt::format("{}", x));
  return x;
}

std::uint64_t json_to_uint64(const json& v, const JsonPath& at) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer()) { // a signed integer (JSON built in code, Python's ints) that is >= 0 is fine
    const std::int64_t i = v.get<std::int64_t>();
    if (i >= 0) return static_cast<std::uint64_t>(i);
    at.fail(fmt::format("must be >= 0, got {}", i));
  }
  fail_type(v, at, "a non-negative integer");
}

double json_to_double(const json& v, const JsonPath& at, NumberRange range) {
  if (!v.is_number()) fail_type(v, at, "a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) at.fail(fmt::format("must be finite, got {}", x));
  if (!range.contains(x)) at.fail(fmt::format("must be {}, got {}", range.describe(), x));
  return x;
}

std::string json_to_string(const json& v, const JsonPath& at) {
  if (!v.is_string()) fail_type(v, at, "a string");
  return v.get<std::string>();
}

const json& json_expect_array(const json& v, const JsonPath& at) {
  if (!v.is_array()) fail_type(v, at, "an array");
  return v;
}

std::vector<double> json_to_numbers(const json& v, const JsonPath& at, std::size_t min_count, std::size_t max_count,
                                    NumberRange range) {
  const std::string count =
      min_count == max_count ? fmt::format("{}", min_count) : fmt::format("{} or {}", min_count, max_count);
  if (!v.is_array() || v.size() < min_count || v.size() > max_count)
    at.fail(fmt::format("expected an array of {} numbers, got {}", count, describe_json(v)));
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(json_to_double(v[i], at.index(i), range));
  return out;
}

glm::dvec2 json_to_dvec2(const json& v, const JsonPath& at, NumberRange range) {
  const auto x = json_to_numbers(v, at, 2, 2, range);
  return {x[0], x[1]};
}

glm::dvec3 json_to_dvec3(const json& v, const JsonPath& at) {
  const auto x = json_to_numbers(v, at, 3, 3);
  return {x[0], x[1], x[2]};
}

glm::vec4 json_to_color(const json& v, const JsonPath& at, bool allow_alpha) {
  const auto x = json_to_numbers(v, at, 3, allow_alpha ? 4 : 3, NumberRange::unit());
  return {float(x[0]), float(x[1]), float(x[2]), x.size() == 4 ? float(x[3]) : 1.0f};
}

JsonObject::JsonObject(const json& value, JsonPath at, std::vector<std::string_view> keys)
    : m_value(value), m_at(std::move(at)), m_keys(std::move(keys)) {
  if (!m_value.is_object()) fail_type(m_value, m_at, "an object");
  for (const auto& [key, v] : m_value.items()) {
    if (std::find(m_keys.begin(), m_keys.end(), key) != m_keys.end()) continue;
    std::string expected;
    for (auto k : m_keys) expected += (expected.empty() ? "" : ", ") + std::string(k);
    m_at.key(key).fail("unknown key (expected one of " + expected + ")");
  }
}

const json* JsonObject::find(std::string_view key) const {
  FOCAL_CHECK(std::find(m_keys.begin(), m_keys.end(), key) != m_keys.end());
  const auto it = m_value.find(std::string(key));
  return it == m_value.end() || it->is_null() ? nullptr : &*it;
}

const json& JsonObject::require(std::string_view key) const {
  const auto* v = find(key);
  if (!v) at(key).fail("missing required key");
  return *v;
}

bool JsonObject::get_bool(std::string_view key, bool fallback) const { return get(key, fallback, json_to_bool); }

int JsonObject::get_int(std::string_view key, int fallback, int lo, int hi) const {
  return get(key, fallback, [&](const json& v, const JsonPath& p) { return json_to_int(v, p, lo, hi); });
}

double JsonObject::get_double(std::string_view key, double fallback, NumberRange range) const {
  return get(key, fallback, [&](const json& v, const JsonPath& p) { return json_to_double(v, p, range); });
}

float JsonObject::get_float(std::string_view key, float fallback, NumberRange range) const {
  return static_cast<float>(get_double(key, fallback, range));
}

std::string JsonObject::get_string(std::string_view key, std::string fallback) const {
  return get(key, std::move(fallback), json_to_string);
}

} // namespace focal::detail

#pragma once
// Text headers as field tables (internal; NRRD and MetaImage): the values read from the
// header by name, and one table of rules {name, alias, what absence means, parser} run in
// order over them, so the first error a header has is the one reported.
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>

#include <focal/core/error.h>

namespace focal::detail {

/// A field as the header gives it, with its 1-based line for "file:line: message" errors.
struct HeaderValue {
  std::string key, value;
  int line = 0;
  std::string where() const { return std::to_string(line); }
};

/// The header's values by name (a table rule's name where the format has aliases).
using HeaderValues = std::map<std::string, HeaderValue, std::less<>>;

inline const HeaderValue* find_value(const HeaderValues& values, std::string_view name) {
  const auto it = values.find(name);
  return it == values.end() ? nullptr : &it->second;
}

/// What a header without the field gets: nothing, "missing required field", or its parser
/// called with nullptr (a default, or a check that needs the field).
enum class Absent { skip, error, parse };

/// One field of a format's table: its name, another spelling (or empty), what its absence
/// means, and the parser that checks it and stores it in the format's Parse state (null:
/// a known field focal ignores).
template <class Parse> struct FieldRule {
  std::string_view name;
  std::string_view alias = {};
  Absent absent = Absent::skip;
  void (*parse)(const HeaderValue* value, Parse& p) = nullptr;
};

/// The rule whose name or alias is `key`, or nullptr.
template <class Parse>
const FieldRule<Parse>* find_rule(std::span<const FieldRule<Parse>> rules, std::string_view key) {
  for (const FieldRule<Parse>& rule : rules)
    if (key == rule.name || (!rule.alias.empty() && key == rule.alias)) return &rule;
  return nullptr;
}

/// Runs the rules in table order over `values` (looked up by rule name).
template <class Parse>
void run_rules(std::span<const FieldRule<Parse>> rules, const HeaderValues& values, Parse& p, const std::string& path) {
  for (const FieldRule<Parse>& rule : rules) {
    const HeaderValue* value = find_value(values, rule.name);
    if (!value && rule.absent == Absent::error)
      throw InputError(path, std::string(rule.name), "missing required field");
    if (rule.parse && (value || rule.absent == Absent::parse)) rule.parse(value, p);
  }
}

} // namespace focal::detail

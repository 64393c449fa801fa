#pragma once
// One label table per enum feeds parsing, printing and GUI combos (docs/conventions.md "Names").
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace focal {

/// Specialise for each enum: `static constexpr std::array<std::pair<E, std::string_view>, N> table`.
template <class E> struct EnumLabels;

template <class E> constexpr std::string_view to_string(E value) {
  for (const auto& [e, label] : EnumLabels<E>::table)
    if (e == value) return label;
  return "?";
}

template <class E> std::optional<E> parse_enum(std::string_view label) {
  for (const auto& [e, l] : EnumLabels<E>::table)
    if (l == label) return e;
  return std::nullopt;
}

/// "a|b|c": the accepted labels, for error messages and --help.
template <class E> std::string enum_choices() {
  std::string out;
  for (const auto& [e, l] : EnumLabels<E>::table) {
    if (!out.empty()) out += '|';
    out += l;
  }
  return out;
}

} // namespace focal

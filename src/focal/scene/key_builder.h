#pragma once
// Builds a SceneKey row from the Scene field it reads and writes: the type, the choices of
// an enum and whether the key is optional follow from the field's C++ type
// (scene/builtin_scene_keys.cpp; a test adds a throwaway row the same way).
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <focal/core/enum_labels.h>
#include <focal/scene/scene_key.h>

namespace focal::keys {

/// How a field's C++ type maps to a KeyType and a KeyValue.
template <class T, class = void> struct FieldTraits;

template <> struct FieldTraits<bool> {
  static constexpr KeyType type = KeyType::boolean;
  static KeyValue to(bool v) { return v; }
  static bool from(const KeyValue& v) { return std::get<bool>(v); }
};
template <> struct FieldTraits<int> {
  static constexpr KeyType type = KeyType::integer;
  static KeyValue to(int v) { return std::int64_t{v}; }
  static int from(const KeyValue& v) { return static_cast<int>(std::get<std::int64_t>(v)); }
};
template <> struct FieldTraits<std::uint64_t> {
  static constexpr KeyType type = KeyType::seed;
  static KeyValue to(std::uint64_t v) { return v; }
  static std::uint64_t from(const KeyValue& v) { return std::get<std::uint64_t>(v); }
};
template <> struct FieldTraits<double> {
  static constexpr KeyType type = KeyType::number;
  static KeyValue to(double v) { return v; }
  static double from(const KeyValue& v) { return std::get<double>(v); }
};
template <> struct FieldTraits<float> {
  static constexpr KeyType type = KeyType::number32;
  static KeyValue to(float v) { return double{v}; }
  static float from(const KeyValue& v) { return static_cast<float>(std::get<double>(v)); }
};
template <> struct FieldTraits<std::string> {
  static constexpr KeyType type = KeyType::text;
  static KeyValue to(const std::string& v) { return v; }
  static std::string from(const KeyValue& v) { return std::get<std::string>(v); }
};
template <> struct FieldTraits<glm::dvec3> {
  static constexpr KeyType type = KeyType::vec3;
  static KeyValue to(glm::dvec3 v) { return v; }
  static glm::dvec3 from(const KeyValue& v) { return std::get<glm::dvec3>(v); }
};
template <> struct FieldTraits<glm::vec4> {
  static constexpr KeyType type = KeyType::rgba;
  static KeyValue to(glm::vec4 v) { return glm::dvec4(v); }
  static glm::vec4 from(const KeyValue& v) { return glm::vec4(std::get<glm::dvec4>(v)); }
};
template <class E> struct FieldTraits<E, std::enable_if_t<std::is_enum_v<E>>> {
  static constexpr KeyType type = KeyType::choice;
  static KeyValue to(E v) { return std::string(to_string(v)); }
  static E from(const KeyValue& v) { return *parse_enum<E>(std::get<std::string>(v)); }
};
template <class T> struct FieldTraits<std::optional<T>> {
  static constexpr KeyType type = FieldTraits<T>::type;
  static KeyValue to(const std::optional<T>& v) { return v ? FieldTraits<T>::to(*v) : KeyValue{}; }
  static std::optional<T> from(const KeyValue& v) {
    if (std::holds_alternative<std::monostate>(v)) return std::nullopt;
    return FieldTraits<T>::from(v);
  }
};

template <class T> struct IsOptional : std::false_type {};
template <class T> struct IsOptional<std::optional<T>> : std::true_type {};

template <class E> std::vector<std::string> choice_labels() {
  std::vector<std::string> out;
  for (const auto& entry : EnumLabels<E>::table) out.emplace_back(entry.second);
  return out;
}
template <class T> std::vector<std::string> choices_of() {
  if constexpr (IsOptional<T>::value)
    return choices_of<typename T::value_type>();
  else if constexpr (std::is_enum_v<T>)
    return choice_labels<T>();
  else
    return {};
}

/// Fluent setters for the parts of a row a field's type does not give.
class KeyBuilder {
public:
  explicit KeyBuilder(SceneKey key) : m_key(std::move(key)) {}

  KeyBuilder& help(std::string text) { return m_key.help = std::move(text), *this; }
  KeyBuilder& range(NumberRange r) { return m_key.range = r, *this; }
  KeyBuilder& flag(std::string f) { return m_key.flag = std::move(f), *this; }
  KeyBuilder& type(KeyType t) { return m_key.type = t, *this; }
  KeyBuilder& exclusive(std::string group, int side) {
    m_key.exclusive_group = std::move(group);
    m_key.exclusive_side = side;
    return *this;
  }
  KeyBuilder& optional() { return m_key.optional = true, *this; }
  KeyBuilder& unless_default() { return m_key.write = WriteRule::unless_default, *this; }
  KeyBuilder& slider(double lo, double hi, bool logarithmic = false) {
    return m_key.slider = {lo, hi, logarithmic}, *this;
  }
  KeyBuilder& default_text(std::string text) { return m_key.default_text = std::move(text), *this; }
  KeyBuilder& type_text(std::string text) { return m_key.type_text = std::move(text), *this; }
  /// Replaces the field's getter: a key whose value depends on another (camera.view is set
  /// only while the camera is fitted).
  template <class F> KeyBuilder& get(F&& f) { return m_key.get = std::forward<F>(f), *this; }
  template <class F> KeyBuilder& set(F&& f) { return m_key.set = std::forward<F>(f), *this; }
  /// A further condition on the value (SceneKey::check).
  template <class F> KeyBuilder& check(F&& f) { return m_key.check = std::forward<F>(f), *this; }

  operator SceneKey() const { return m_key; } // NOLINT(google-explicit-constructor)

private:
  SceneKey m_key;
};

/// A row at `path` for the field of type T that `access` reaches in the scene (a function
/// object taking Root& or const Root&, returning a reference to the field).
template <class T, class Root, class Access> KeyBuilder accessed_field(std::string path, Access access) {
  SceneKey k;
  k.path = std::move(path);
  k.type = FieldTraits<T>::type;
  k.optional = IsOptional<T>::value;
  k.choices = choices_of<T>();
  k.get = [access](const Root& s) { return FieldTraits<T>::to(access(s)); };
  k.set = [access](Root& s, const KeyValue& v) { access(s) = FieldTraits<T>::from(v); };
  return KeyBuilder(std::move(k));
}

/// A row for `scene.*section.*member` at `path`.
template <class Root, class S, class T> KeyBuilder field(std::string path, S Root::*section, T S::*member) {
  return accessed_field<T, Root>(
      std::move(path), [ section, member ](auto& s) -> auto& { return s.*section.*member; });
}

/// A row for a member of the scene itself (`scene.*member`, e.g. camera.view's camera_fit).
template <class Root, class T> KeyBuilder field(std::string path, T Root::*member) {
  return accessed_field<T, Root>(
      std::move(path), [member](auto& s) -> auto& { return s.*member; });
}

/// A row the reader and writer handle by name (lists, point sets): `present` tells the
/// writer's exclusive rule whether it is set.
template <class F> KeyBuilder structured(std::string path, F&& present) {
  SceneKey k;
  k.path = std::move(path);
  k.type = KeyType::structured;
  k.optional = true;
  k.get = [present = std::forward<F>(present)](const auto& s) { return present(s) ? KeyValue{true} : KeyValue{}; };
  return KeyBuilder(std::move(k));
}

} // namespace focal::keys

#include <focal/scene/scene_keys.h>

#include <algorithm>

#include <fmt/format.h>

#include <focal/core/check.h>
#include <focal/core/error.h>
#include <focal/scene/scene.h>

namespace focal {

void SceneKeys::add(SceneKey key) {
  FOCAL_CHECK(key.path.find('.') != std::string::npos && !find(key.path)); // "section.name", new
  FOCAL_CHECK(key.type == KeyType::structured || (key.get && key.set));
  m_rows.push_back(std::move(key));
}

const SceneKey* SceneKeys::find(std::string_view path) const {
  const auto it = std::find_if(m_rows.begin(), m_rows.end(), [&](const SceneKey& k) { return k.path == path; });
  return it == m_rows.end() ? nullptr : &*it;
}

std::vector<const SceneKey*> SceneKeys::section(std::string_view name) const {
  std::vector<const SceneKey*> out;
  for (const SceneKey& k : m_rows)
    if (k.section() == name) out.push_back(&k);
  return out;
}

std::vector<std::string> SceneKeys::sections() const {
  std::vector<std::string> out;
  for (const SceneKey& k : m_rows)
    if (std::find(out.begin(), out.end(), k.section()) == out.end()) out.emplace_back(k.section());
  return out;
}

std::vector<const SceneKey*> SceneKeys::excluded_by(const SceneKey& key) const {
  std::vector<const SceneKey*> out;
  if (key.exclusive_group.empty()) return out;
  for (const SceneKey& k : m_rows)
    if (k.exclusive_group == key.exclusive_group && k.exclusive_side != key.exclusive_side) out.push_back(&k);
  return out;
}

void SceneKeys::validate(const Scene& scene, const std::string& source) const {
  for (const SceneKey& k : m_rows) {
    if (k.type == KeyType::structured) continue;
    if (const std::string why = check_key_value(k, k.get(scene)); !why.empty()) throw InputError(source, k.path, why);
  }
}

namespace {

std::string range_column(const SceneKey& k) {
  if (k.type == KeyType::choice) {
    std::vector<std::string> quoted;
    for (const auto& c : k.choices) quoted.push_back(fmt::format("`\"{}\"`", c));
    return fmt::format("{}", fmt::join(quoted, " \\| "));
  }
  if (k.numeric()) return k.range.describe();
  return {};
}

std::string escape_cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

} // namespace

std::string SceneKeys::markdown() const {
  const Scene defaults;
  std::string out;
  for (const std::string& section : sections()) {
    out += fmt::format("<!-- keys: {} -->\n", section);
    out += "| key | type | default | range or choices | flag | meaning |\n|---|---|---|---|---|---|\n";
    for (const SceneKey* k : this->section(section)) {
      const std::string def = !k->default_text.empty()
                                  ? k->default_text
                                  : fmt::format("`{}`", key_value_text(*k, k->get ? k->get(defaults) : KeyValue{}));
      const std::string flag = k->flag.empty() ? ""
                               : k->type == KeyType::boolean
                                   ? fmt::format("`{0}`, `--no-{1}`", k->flag, k->flag.substr(2))
                                   : fmt::format("`{}`", k->flag);
      out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k->name(), escape_cell(key_type_description(*k)),
                         escape_cell(def), range_column(*k), flag, escape_cell(k->help));
    }
    out += "<!-- end keys -->\n";
  }
  return out + exclusive_markdown();
}

std::string SceneKeys::exclusive_markdown() const {
  std::string out =
      "<!-- keys: exclusive -->\n| section | keys of one kind | … exclude keys of the other |\n|---|---|---|\n";
  std::vector<std::string> done;
  for (const SceneKey& k : m_rows) {
    if (k.exclusive_group.empty() || std::find(done.begin(), done.end(), k.exclusive_group) != done.end()) continue;
    done.push_back(k.exclusive_group);
    std::vector<std::string> sides[2];
    for (const SceneKey& o : m_rows)
      if (o.exclusive_group == k.exclusive_group) sides[o.exclusive_side - 1].push_back(fmt::format("`{}`", o.name()));
    out += fmt::format("| `{}` | {} | {} |\n", k.section(), fmt::join(sides[0], ", "), fmt::join(sides[1], ", "));
  }
  return out + "<!-- end keys -->\n";
}

} // namespace focal

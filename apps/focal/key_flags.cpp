#include "key_flags.h"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/render/renderer.h>

#include "scene_loading.h"

namespace focal::app {

namespace {

/// The rows that share each flag, in table order of their first row.
std::vector<std::vector<const SceneKey*>> flag_groups(const SceneKeys& keys) {
  std::vector<std::vector<const SceneKey*>> groups;
  for (const SceneKey& k : keys.rows()) {
    if (k.flag.empty()) continue;
    const auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.front()->flag == k.flag; });
    if (it == groups.end())
      groups.push_back({&k});
    else
      it->push_back(&k);
  }
  return groups;
}

std::string renderer_names() {
  std::string text;
  for (const RendererInfo& r : renderer_infos()) text += fmt::format("{}{} ({})", text.empty() ? "" : "; ", r.name, r.description);
  return text;
}

/// "<help> (dof.axial_ca, in [-0.5, 0.5])"; several rows: "X,Y: <help x>; <help y> (…, …)".
std::string flag_help(const std::vector<const SceneKey*>& rows) {
  std::vector<std::string> helps, paths;
  for (const SceneKey* k : rows) {
    helps.push_back(k->help);
    std::string path = k->path;
    if (k->type == KeyType::choice) path += ": " + fmt::format("{}", fmt::join(k->choices, "|"));
    if (k->path == "render.renderer") path += ": " + renderer_names();
    if (k->numeric() && !k->range.describe().empty()) path += ", " + k->range.describe();
    paths.push_back(path);
  }
  const std::string values = rows.size() > 1 ? fmt::format("{} comma-separated numbers: ", rows.size()) : "";
  return fmt::format("{}{} ({})", values, fmt::join(helps, "; "), fmt::join(paths, "; "));
}

/// The flag's text as the JSON value of an assignment.
std::string value_json(const SceneKey& key, const std::string& flag, const std::string& text) {
  switch (key.type) {
  case KeyType::choice:
  case KeyType::text:
  case KeyType::file: return nlohmann::json(text).dump();
  case KeyType::vec3: return numbers_json(flag, text, 3);
  default: return text; // a number; not one: the reader names the key ("expected a number")
  }
}

/// The long name of a flag ("-R,--rate" → "--rate"), for messages.
std::string long_name(const std::string& flag) {
  const auto comma = flag.rfind(',');
  return comma == std::string::npos ? flag : flag.substr(comma + 1);
}

} // namespace

std::string numbers_json(const std::string& option, const std::string& text, int count) {
  std::vector<double> values;
  std::string item;
  std::stringstream ss(text);
  const auto fail = [&] {
    throw InputError("command line", option, fmt::format("expected {} comma-separated numbers, got \"{}\"", count, text));
  };
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) fail();
    } catch (const std::logic_error&) {
      fail();
    }
  }
  if (static_cast<int>(values.size()) != count) fail();
  return fmt::format("[{}]", fmt::join(values, ","));
}

void add_key_flags(CLI::App& cmd, const SceneKeys& keys, std::vector<KeyFlag>& out) {
  for (const auto& rows : flag_groups(keys)) {
    const SceneKey& first = *rows.front();
    const std::string& flag = first.flag;
    if (rows.size() == 1 && first.type == KeyType::boolean) {
      const std::string name = long_name(flag).substr(2);
      cmd.add_flag_callback(flag, [&out, &first, flag] { out.push_back({flag, &first, "", first.path + "=true"}); },
                            flag_help(rows));
      cmd.add_flag_callback("--no-" + name,
                            [&out, &first, name] { out.push_back({"--no-" + name, &first, "", first.path + "=false"}); },
                            "The opposite of --" + name);
      continue;
    }
    cmd.add_option_function<std::string>(
        flag,
        [&out, rows, flag](const std::string& text) {
          const std::string name = long_name(flag);
          if (rows.size() == 1) {
            out.push_back({flag, rows.front(), text, rows.front()->path + "=" + value_json(*rows.front(), name, text)});
            return;
          }
          const auto values = nlohmann::json::parse(numbers_json(name, text, static_cast<int>(rows.size())));
          for (std::size_t i = 0; i < rows.size(); ++i) out.push_back({flag, rows[i], text, rows[i]->path + "=" + values[i].dump()});
        },
        flag_help(rows));
  }
}

void check_exclusive_flags(const std::vector<KeyFlag>& flags, const SceneKeys& keys) {
  for (std::size_t i = 0; i < flags.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const auto excluded = keys.excluded_by(*flags[i].key);
      if (std::find(excluded.begin(), excluded.end(), flags[j].key) != excluded.end())
        throw InputError("command line", long_name(flags[i].flag),
                         fmt::format("not allowed together with {} ({} and {} exclude each other)",
                                     long_name(flags[j].flag), flags[i].key->path, flags[j].key->path));
    }
}

} // namespace focal::app

#include "key_flags.h"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>

namespace focal::app {

namespace {

/// The rows that share each flag, in table order of their first row.
std::vector<std::vector<const SceneKey*>> flag_groups(const SceneKeys& keys) {
  std::vector<std::vector<const SceneKey*>> groups;
  for (const SceneKey& k : keys.rows()) {
    if (k.flag.empty()) continue;
    const auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.front()->flag == k.flag; });
    if (it == groups.end())
      groups.push_back({&k});
    else
      it->push_back(&k);
  }
  return groups;
}

/// "<help> (dof.axial_ca, in [-0.5, 0.5])"; several rows: "<help x>; <help y> (…; …)".
std::string flag_help(const std::vector<const SceneKey*>& rows) {
  std::vector<std::string> helps, paths;
  for (const SceneKey* k : rows) {
    helps.push_back(k->help);
    paths.push_back(k->numeric() && !k->range.describe().empty() ? k->path + ", " + k->range.describe() : k->path);
  }
  return fmt::format("{} ({})", fmt::join(helps, "; "), fmt::join(paths, "; "));
}

/// What --help shows for the value: NUMBER, INT, X,Y, X,Y,Z, paper|calibrated.
std::string value_name(const std::vector<const SceneKey*>& rows) {
  const SceneKey& k = *rows.front();
  if (rows.size() == 2) return "X,Y";
  if (rows.size() > 2) return fmt::format("{} NUMBERS", rows.size());
  switch (k.type) {
  case KeyType::integer: return "INT";
  case KeyType::choice: return fmt::format("{}", fmt::join(k.choices, "|"));
  case KeyType::vec3: return "X,Y,Z";
  case KeyType::text: return "NAME";
  case KeyType::file: return "PATH";
  default: return "NUMBER";
  }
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
    throw InputError("command line", option,
                     fmt::format("expected {} comma-separated numbers, got \"{}\"", count, text));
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
    const std::string& flag = rows.front()->flag;
    const std::string name = long_name(flag);
    if (rows.size() == 1 && rows.front()->type == KeyType::boolean) {
      cmd.add_flag_callback(
          flag,
          [&out, rows, name] {
            out.push_back({name, rows, "true"});
          },
          flag_help(rows));
      const std::string off = "--no-" + name.substr(2);
      cmd.add_flag_callback(
          off,
          [&out, rows, off] {
            out.push_back({off, rows, "false"});
          },
          fmt::format("The opposite of {} ({}=false)", name, rows.front()->path));
      continue;
    }
    cmd.add_option_function<std::string>(
           flag,
           [&out, rows, name](const std::string& text) {
             out.push_back({name, rows, text});
           },
           flag_help(rows))
        ->type_name(value_name(rows));
  }
}

std::vector<std::string> flag_assignments(const std::vector<KeyFlag>& flags) {
  std::vector<std::string> out;
  for (const KeyFlag& f : flags) {
    if (f.keys.size() == 1) {
      out.push_back(f.keys.front()->path + "=" + value_json(*f.keys.front(), f.flag, f.text));
      continue;
    }
    const auto values = nlohmann::json::parse(numbers_json(f.flag, f.text, static_cast<int>(f.keys.size())));
    for (std::size_t i = 0; i < f.keys.size(); ++i) out.push_back(f.keys[i]->path + "=" + values[i].dump());
  }
  return out;
}

void check_exclusive_flags(const std::vector<KeyFlag>& flags, const SceneKeys& keys) {
  for (std::size_t i = 0; i < flags.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      for (const SceneKey* a : flags[i].keys) {
        const auto excluded = keys.excluded_by(*a);
        for (const SceneKey* b : flags[j].keys)
          if (std::find(excluded.begin(), excluded.end(), b) != excluded.end())
            throw InputError("command line", flags[i].flag,
                             fmt::format("not allowed together with {} ({} and {} exclude each other)", flags[j].flag,
                                         a->path, b->path));
      }
}

} // namespace focal::app

// focal: depth of field for direct volume rendering. Exceptions become messages and exit
// codes here and nowhere else (CONVENTIONS "Errors").
#include <cstdio>
#include <exception>
#include <new>
#include <vector>

#include <focal/core/error.h>

#include "commands.h"

int main(int argc, char** argv) {
  using focal::ExitCode;
  CLI::App app{"focal: depth of field for direct volume rendering (Schott et al. 2010)", "focal"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "focal 0.1.0");
  std::vector<std::pair<CLI::App*, focal::app::Action>> commands;
  const auto add = [&](auto adder) {
    const auto before = app.get_subcommands({}).size();
    auto action = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(action));
  };
  add(focal::app::add_info_command);
  add(focal::app::add_render_command);
  add(focal::app::add_compare_command);
  add(focal::app::add_bench_command);
  add(focal::app::add_view_command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
    return static_cast<int>(ExitCode::bad_input);
  } catch (const focal::ResourceLimitError& e) {
    std::fprintf(stderr, "focal: error: %s\n", e.what());
    return static_cast<int>(ExitCode::resource_limit);
  } catch (const focal::InputError& e) {
    std::fprintf(stderr, "focal: error: %s\n", e.what());
    return static_cast<int>(ExitCode::bad_input);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "focal: error: out of memory\n");
    return static_cast<int>(ExitCode::resource_limit);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "focal: error: %s\n", e.what());
    return static_cast<int>(ExitCode::failure);
  }
}

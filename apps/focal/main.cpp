// focal: depth of field for direct volume rendering. Exceptions become messages and exit
// codes here and nowhere else (docs/conventions.md "Errors").
#include <cstdio>
#include <exception>
#include <new>
#include <string_view>
#include <vector>

#include <focal/core/error.h>
#include <focal/frame/renderer.h>

#include "commands.h"
#include "parallel_run.h"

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
  add(focal::app::add_animate_command);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // --backend cpu|gl, the older spelling, is gone: say what replaced it
    if (std::string_view(e.what()).find("--backend") != std::string_view::npos)
      std::fprintf(stderr, "focal: error: --backend is gone: name the renderer with --renderer (one of %s)\n",
                   focal::renderer_name_list().c_str());
    return code == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }
  // an error ends a parallel run on every rank (MPI_Abort), with the same exit code
  const auto fail = [](const char* message, ExitCode code) {
    std::fprintf(stderr, "focal: error: %s\n", message);
    focal::app::abort_parallel_run(static_cast<int>(code));
    return static_cast<int>(code);
  };
  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
    return static_cast<int>(ExitCode::bad_input);
  } catch (const focal::ResourceLimitError& e) {
    return fail(e.what(), ExitCode::resource_limit);
  } catch (const focal::InputError& e) {
    return fail(e.what(), ExitCode::bad_input);
  } catch (const std::bad_alloc&) {
    return fail("out of memory", ExitCode::resource_limit);
  } catch (const std::exception& e) {
    return fail(e.what(), ExitCode::failure);
  }
}

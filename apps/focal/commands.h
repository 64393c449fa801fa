#pragma once
// The subcommands of `focal`, one file each; main.cpp wires them up.
#include <CLI/CLI.hpp>
#include <functional>

namespace focal::app {

/// A subcommand's action, run after parsing; returns the exit code.
using Action = std::function<int()>;

Action add_info_command(CLI::App& app);
Action add_render_command(CLI::App& app);
Action add_compare_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_view_command(CLI::App& app);
Action add_animate_command(CLI::App& app);

} // namespace focal::app

#include "commands.h"

namespace focal::app {

Action add_bench_command(CLI::App& app) {
  app.add_subcommand("bench", "(not yet implemented)");
  return [] { return 1; };
}

} // namespace focal::app

#include "commands.h"

namespace focal::app {

Action add_compare_command(CLI::App& app) {
  app.add_subcommand("compare", "(not yet implemented)");
  return [] { return 1; };
}

} // namespace focal::app

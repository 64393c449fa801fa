#include "commands.h"

namespace focal::app {

Action add_view_command(CLI::App& app) {
  app.add_subcommand("view", "(not yet implemented)");
  return [] { return 1; };
}

} // namespace focal::app

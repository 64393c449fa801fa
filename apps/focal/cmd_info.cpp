#include "commands.h"

namespace focal::app {

Action add_info_command(CLI::App& app) {
  app.add_subcommand("info", "(not yet implemented)");
  return [] { return 1; };
}

} // namespace focal::app

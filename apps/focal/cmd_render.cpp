#include "commands.h"

namespace focal::app {

Action add_render_command(CLI::App& app) {
  app.add_subcommand("render", "(not yet implemented)");
  return [] { return 1; };
}

} // namespace focal::app

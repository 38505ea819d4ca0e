#include "app/commands.h"

namespace pathcast::app {

void register_commands(CLI::App& cli, std::vector<Command>& out) {
  (void)cli;
  (void)out;
}

}  // namespace pathcast::app

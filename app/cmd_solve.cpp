// Placeholder registration until the subcommand lands: it refuses to run, clearly.
#include "app/commands.h"
#include "core/error.h"

namespace hamilton::app {

void RegisterSolve(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("solve", "(not available yet in this build)");
  cmd->allow_extras();
  cmd->callback([] { throw InputError("", "", "hamilton solve is not available yet in this build"); });
}

}  // namespace hamilton::app

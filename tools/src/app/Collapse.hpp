// The collapse program on top of the command framework (cli/) and the
// commands: every command it knows, as tables for dispatch(), and its entry
// point.
#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

const std::vector<Command>& topLevelCommands();
const std::vector<Command>& closuresCommands();

// The entry point of the CLI: turns every error into one message on ctx.err
// and an exit code (see ExitCode).
int run(const Args& args, Context& ctx);

}  // namespace gc::cli

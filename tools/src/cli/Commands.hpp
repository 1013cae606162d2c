// Every command the CLI knows, as tables for dispatch().
#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

const std::vector<Command>& topLevelCommands();
const std::vector<Command>& closuresCommands();

}  // namespace gc::cli

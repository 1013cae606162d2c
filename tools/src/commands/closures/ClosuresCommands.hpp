// `collapse closures ...`: the paper's closures from the command line.
#pragma once

#include "cli/Command.hpp"

namespace gc::cli::closures {

int taup(const Args& args, Context& ctx);
int cr(const Args& args, Context& ctx);
int table(const Args& args, Context& ctx);
int plot(const Args& args, Context& ctx);

}  // namespace gc::cli::closures

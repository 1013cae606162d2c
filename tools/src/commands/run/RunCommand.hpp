#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse run CASE_DIR... [--jobs N] [--retry-failed] [--progress SECONDS]`
int runCommand(const Args& args, Context& ctx);

}  // namespace gc::cli

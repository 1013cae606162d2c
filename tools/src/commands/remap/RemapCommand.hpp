#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse remap RUN --time T --out DIR [--set key=value]...`
int remap(const Args& args, Context& ctx);

}  // namespace gc::cli

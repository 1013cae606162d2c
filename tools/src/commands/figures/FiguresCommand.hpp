#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse figures RUN_DIR --out DIR [--times T...] [--color F] [--packing P --experiments DIR]`
int figures(const Args& args, Context& ctx);

// `collapse animate RUN_DIR --out FILE.mp4 [--color F] [--fps N]`
int animate(const Args& args, Context& ctx);

}  // namespace gc::cli

#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse report RUN_DIR... --packing loose|dense... --experiments DIR --out DIR`
int report(const Args& args, Context& ctx);

}  // namespace gc::cli

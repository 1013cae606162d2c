#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse validate RUN_DIR --packing loose|dense --experiments DIR [--tolerance name=value]...`
int validate(const Args& args, Context& ctx);

}  // namespace gc::cli

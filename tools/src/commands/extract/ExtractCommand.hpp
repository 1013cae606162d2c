#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse extract CASE_DIR... [--out FILE]`
int extract(const Args& args, Context& ctx);

}  // namespace gc::cli

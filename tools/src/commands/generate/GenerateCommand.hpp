#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse generate SPEC --out DIR [--set key=value]...`
int generate(const Args& args, Context& ctx);

}  // namespace gc::cli

#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse bench [--spec FILE] [--cell-size M] [--time S] [--ranks 1,2] [--out DIR]`
int bench(const Args& args, Context& ctx);

}  // namespace gc::cli

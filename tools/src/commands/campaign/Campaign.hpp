#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse campaign validate --out DIR --experiments DIR [options]`
int campaign(const Args& args, Context& ctx);

}  // namespace gc::cli

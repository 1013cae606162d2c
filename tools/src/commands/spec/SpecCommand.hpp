#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse spec [--markdown]`: every key of a case spec with its type,
// default, allowed range and meaning; --markdown writes docs/spec-keys.md.
int spec(const Args& args, Context& ctx);

}  // namespace gc::cli

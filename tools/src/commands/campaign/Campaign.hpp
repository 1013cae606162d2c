#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// `collapse campaign validate|sensitivity ...`
int campaign(const Args& args, Context& ctx);

// `collapse campaign sensitivity --out DIR --packing loose|dense [options]`
int sensitivityCampaign(const Args& args, Context& ctx);

}  // namespace gc::cli

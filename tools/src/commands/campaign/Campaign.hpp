#pragma once

#include "cli/Command.hpp"
#include "cli/Options.hpp"
#include "cli/EngineOptions.hpp"

#include <string>

namespace gc::cli {

// `collapse campaign validate|sensitivity ...`
int campaign(const Args& args, Context& ctx);

// `collapse campaign sensitivity --out DIR --packing loose|dense [options]`
int sensitivityCampaign(const Args& args, Context& ctx);

// What every campaign takes besides its own options.
struct CampaignOptions {
    std::string cases = GC_CASES_DEFAULT;
    std::string referenceData = GC_REFERENCE_DATA_DEFAULT;
    EngineOptions engine;  // resolve() after parsing
};

// --cases, --reference-data and the engine options of `collapse run`
void addCampaignOptions(po::options_description& desc, CampaignOptions& options);

}  // namespace gc::cli

#pragma once

#include "cli/Command.hpp"
#include "cli/Options.hpp"
#include "cli/EngineOptions.hpp"

#include <filesystem>
#include <string>

namespace gc::cli {

// `collapse campaign validate|sensitivity|grid ...`
int campaign(const Args& args, Context& ctx);

// `collapse campaign sensitivity --out DIR --packing loose|dense [options]`
int sensitivityCampaign(const Args& args, Context& ctx);

// `collapse campaign grid --out DIR --packing loose|dense --cell-sizes M... [options]`
int gridCampaign(const Args& args, Context& ctx);

// What every campaign takes besides its own options.
struct CampaignOptions {
    std::string cases = GC_CASES_DEFAULT;
    std::string referenceData = GC_REFERENCE_DATA_DEFAULT;
    EngineOptions engine;  // resolve() after parsing
};

// --cases, --reference-data and the engine options of `collapse run`
void addCampaignOptions(po::options_description& desc, CampaignOptions& options);

// The paper's case of a packing and the time its Tables 3 and 4 report.
struct PackingCase {
    std::string spec;   // file in the cases folder
    std::string table;  // "table3" or "table4" in lee-huang-paper.csv
    double time;        // [s]
};

// Throws InputError naming --packing and the valid packings.
PackingCase packingCase(const std::string& packing);

// Writes <out>/<name>.md and .html, prints the page, and throws Failure
// when some of the `runs` runs failed (the page shows their rows as -).
void publishCampaignPage(const std::filesystem::path& out, const std::string& name,
                         const std::string& md, const RunSummary& summary, std::size_t runs,
                         Context& ctx);

// A column of a finished run's diagnostics at time t; NaN when the run is
// not done or ended before t.
double finishedRunValue(const std::filesystem::path& run, const std::string& column, double t);

}  // namespace gc::cli

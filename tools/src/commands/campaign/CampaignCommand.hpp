#pragma once

#include "cli/Command.hpp"
#include "cli/EngineOptions.hpp"
#include "cli/Options.hpp"
#include "run/CaseLock.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gc::cli {

// `collapse campaign validate|sensitivity|grid|timestep|morris|sobol|calibrate ...`
int campaign(const Args& args, Context& ctx);

// `collapse campaign sensitivity --out DIR --packing loose|dense [options]`
int sensitivityCampaign(const Args& args, Context& ctx);

// `collapse campaign grid --out DIR --packing loose|dense --cell-sizes M... [options]`
int gridCampaign(const Args& args, Context& ctx);

// `collapse campaign timestep --out DIR --packing loose|dense --steps S... [options]`
int timestepCampaign(const Args& args, Context& ctx);

// `collapse campaign morris --out DIR --packing loose|dense [--trajectories R] [options]`
int morrisCampaign(const Args& args, Context& ctx);

// `collapse campaign sobol --out DIR --packing loose|dense --parameters P... [--samples N] [options]`
int sobolCampaign(const Args& args, Context& ctx);

// `collapse campaign calibrate --out DIR --packing loose|dense --experiments DIR --parameters P... [options]`
int calibrateCampaign(const Args& args, Context& ctx);

// What every campaign takes besides its own options.
struct CampaignOptions {
    std::string cases = GC_CASES_DEFAULT;
    std::string referenceData = GC_REFERENCE_DATA_DEFAULT;
    EngineOptions engine;  // resolve() after parsing
};

// --cases, --reference-data and the engine options of `collapse run`
void addCampaignOptions(po::options_description& desc, CampaignOptions& options);

// The campaign folder's lock (run/CaseLock.hpp), held while the campaign
// runs: a second campaign on the same folder stops with a Busy error that
// names the holder, before it writes anything.
CaseLock lockCampaignFolder(const std::filesystem::path& out);

// Writes <out>/<name>.md and .html, `md` then fineCellsNote(runs)
// (report/FineCellsNote.hpp), prints the page, and throws Failure when some
// of the `runs` failed (the page shows their rows as -).
void publishCampaignPage(const std::filesystem::path& out, const std::string& name,
                         const std::string& md, const RunSummary& summary,
                         const std::vector<std::filesystem::path>& runs, Context& ctx);

// Columns of a finished run's diagnostics at time t, read once; NaN when
// the run is not done, ended before t, or predates the column.
std::vector<double> finishedRunValues(const std::filesystem::path& run,
                                      const std::vector<std::string>& columns, double t);

}  // namespace gc::cli

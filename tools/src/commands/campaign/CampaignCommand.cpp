// `collapse campaign validate`: the validation campaign in one command:
// generate the Table 2 submerged cases, run them, extract, validate, report.
#include "commands/campaign/CampaignCommand.hpp"

#include "casegen/CaseWriter.hpp"
#include "cli/Command.hpp"
#include "cli/Interrupt.hpp"
#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "common/Table.hpp"
#include "report/FieldFigures.hpp"
#include "report/FineCellsNote.hpp"
#include "report/Report.hpp"
#include "results/Extraction.hpp"
#include "results/RunResults.hpp"
#include "run/RunState.hpp"
#include "run/Runner.hpp"
#include "validation/Comparison.hpp"

#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>

namespace gc::cli {

namespace fs = std::filesystem;

namespace {

struct CampaignCase {
    std::string spec;     // file in the cases folder
    std::string packing;
    double cellSize;
    double endTime;       // 0: the spec's (1.32 s loose, 12 s dense)
};

// The user's --set first, so that the campaign's own grid and end times win.
std::vector<std::string> overridesOf(const CampaignCase& c, std::vector<std::string> sets) {
    sets.push_back(fmt::format("mesh.cell_size={:.17g}", c.cellSize));
    if (c.endTime != 0) sets.push_back(fmt::format("time.end={:.17g}", c.endTime));
    return sets;
}

std::string checksText(const std::vector<Check>& checks) {
    std::string text = fmt::format("{:<18} {:>10} {:>10} {:>10}  {}\n", "check", "run", "reference",
                                   "error", "status");
    for (const auto& c : checks) {
        text += fmt::format("{:<18} {:>10} {:>10} {:>10}  {}\n", c.name, formatValue(c, c.value),
                            formatValue(c, c.reference), formatError(c, c.error), statusOf(c));
    }
    return text;
}

int validateCampaign(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse campaign validate --out DIR --experiments DIR [--cell-size M] "
        "[--dense-cell-size M] [--loose-end S] [--dense-end S] [--set key=value]... [--jobs N] [--cases DIR] "
        "[--reference-data DIR]";
    std::string out, experiments;
    std::vector<std::string> sets;
    // The paper's grid: on 2 mm the dense runout is 20 % short of it (docs/numerics.md)
    double looseCell = 0.001, denseCell = 0.001, looseEnd = 0, denseEnd = 0;
    CampaignOptions common;
    po::options_description desc("options");
    desc.add_options()
        ("out", po::value(&out)->required(), "campaign folder (runs/, validation-*.txt, report/); a rerun resumes it")
        ("experiments", po::value(&experiments)->required(), "folder of the digitized Rondon et al. (2011) files")
        ("cell-size", po::value(&looseCell)->default_value(looseCell, "0.001, the paper's"),
         "grid of Case 2 [m]; 0.002 for a quick campaign")
        ("dense-cell-size", po::value(&denseCell)->default_value(denseCell, "0.001, the paper's"),
         "grid of Case 3 [m]; 0.002 for a quick campaign")
        ("loose-end", po::value(&looseEnd)->default_value(looseEnd, "the spec's, 1.32"),
         "end time of Case 2 [s]; past the experiment's rest (about 4 s) for the long-run checks")
        ("dense-end", po::value(&denseEnd)->default_value(denseEnd, "the spec's, 12"),
         "end time of Case 3 [s]; 20 for the long-run checks")
        ("set", po::value(&sets)->composing(),
         "override a spec value in both cases (repeatable), e.g. settled_contacts.active=1");
    addCampaignOptions(desc, common);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    const RunOptions runOptions = common.engine.resolve(*vm);

    // Everything that can be wrong in the input is checked before any run starts.
    const auto paper = loadPaperValues(fs::path(common.referenceData) / "lee-huang-paper.csv");
    const auto measured = loadExperiments(experiments, fs::path(common.referenceData) / "rondon2011.ini");
    const std::vector<CampaignCase> plan{{"case2-loose", "loose", looseCell, looseEnd},
                                         {"case3-dense", "dense", denseCell, denseEnd}};
    std::vector<CaseSpec> specs;
    for (const auto& c : plan) {
        specs.push_back(readCaseSpec(fs::path(common.cases) / (c.spec + ".ini"), overridesOf(c, sets)));
    }
    const CaseLock folder = lockCampaignFolder(out);
    std::vector<fs::path> runDirs;
    for (std::size_t i = 0; i < plan.size(); ++i) {
        runDirs.push_back(fs::path(out) / "runs" / plan[i].spec);
        fs::create_directories(runDirs.back().parent_path());
        writeCase(specs[i], runDirs.back());
    }

    InterruptGuard guard;
    const RunSummary summary = runCases(runDirs, runOptions, ctx.out, InterruptGuard::requested());
    if (summary.interrupted > 0 || InterruptGuard::requested()) return static_cast<int>(ExitCode::Interrupted);

    const fs::path reportDir = fs::path(out) / "report";
    std::vector<ReportedRun> reported;
    for (std::size_t i = 0; i < plan.size(); ++i) {
        if (readRunState(runDirs[i]).status != RunStatus::Done) continue;
        extractRun(runDirs[i], runDirs[i] / "results.h5");
        RunResults results = readRunResults(runDirs[i]);
        auto checks = buildChecks(results, measured, paper, plan[i].packing);
        const std::string text = checksText(checks);
        writeFileAtomically(fs::path(out) / ("validation-" + plan[i].spec + ".txt"), text);
        fmt::print(ctx.out, "\n{} ({} packing):\n{}", plan[i].spec, plan[i].packing, text);
        reported.push_back({plan[i].spec, plan[i].packing, describeRun(runDirs[i]), std::move(results),
                            std::move(checks),
                            reportFieldFigures(runDirs[i], plan[i].spec, profilesOf(measured, plan[i].packing),
                                               reportDir),
                            reportAnimation(runDirs[i], plan[i].spec, reportDir)});
    }
    if (!reported.empty()) {
        writeReport(reported, measured, reportDir);
        fmt::print(ctx.out, "\nreport: {}\n", (reportDir / "report.html").string());
    }
    if (summary.failed > 0) {
        throw Failure(fmt::format("{} of {} runs failed:\n  {}", summary.failed, plan.size(),
                                  fmt::join(summary.failures, "\n  ")));
    }
    return 0;
}

}  // namespace

std::vector<double> finishedRunValues(const fs::path& run, const std::vector<std::string>& columns,
                                      double t) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    if (readRunState(run).status != RunStatus::Done) return std::vector<double>(columns.size(), kNaN);
    const RunResults results = readRunResults(run);  // one read for every column
    std::vector<double> values;
    for (const auto& column : columns) {
        if (std::find(results.columns.begin(), results.columns.end(), column) == results.columns.end()) {
            values.push_back(kNaN);  // written by a solver before this column existed
            continue;
        }
        const auto s = results.series(column);
        values.push_back(t <= s.back().x + 1e-9 ? interpolate(s, std::min(t, s.back().x)) : kNaN);
    }
    return values;
}

void publishCampaignPage(const fs::path& out, const std::string& name, const std::string& md,
                         const RunSummary& summary, const std::vector<fs::path>& runs, Context& ctx) {
    const std::string page = md + fineCellsNote(runs);
    writeFileAtomically(out / (name + ".md"), page);
    writeFileAtomically(out / (name + ".html"), markdownToHtml(page));
    fmt::print(ctx.out, "{}\nwrote {}\n", page, (out / (name + ".md")).string());
    if (summary.failed > 0) {
        throw Failure(fmt::format("{} of {} runs failed (their rows show -)", summary.failed, runs.size()));
    }
}

CaseLock lockCampaignFolder(const fs::path& out) {
    fs::create_directories(out);
    if (auto lock = CaseLock::tryTake(out)) return std::move(*lock);
    throw Busy(fmt::format("the campaign folder {} is in use by {} ({}); wait for it, or give "
                           "another --out", out.string(), CaseLock::holder(out),
                           caseLockFile(out).string()));
}

void addCampaignOptions(po::options_description& desc, CampaignOptions& o) {
    desc.add_options()
        ("cases", po::value(&o.cases)->default_value(o.cases), "folder of the case specs")
        ("reference-data", po::value(&o.referenceData)->default_value(o.referenceData), "the project's reference-data folder");
    o.engine.addTo(desc);
}

int campaign(const Args& args, Context& ctx) {
    static const std::vector<Command> table = {
        {"validate", "generate, run, extract, validate and report the Table 2 submerged cases",
         validateCampaign},
        {"sensitivity", "the paper's Table 3 or 4: one run per varied value, table and tornado chart",
         sensitivityCampaign},
        {"grid", "one case on several grids: observed order, Richardson extrapolation, GCI",
         gridCampaign},
        {"timestep", "one case at several time steps: observed order, extrapolation to dt -> 0, GCI",
         timestepCampaign},
        {"morris", "every parameter of Table 3 or 4 varied together: Morris mu* and sigma of H and L",
         morrisCampaign},
        {"sobol", "chosen parameters varied together: first and total Sobol indices with intervals",
         sobolCampaign},
        {"calibrate", "chosen parameters fitted to one packing's experiment, then checked on the other",
         calibrateCampaign},
    };
    return dispatch(table, "collapse campaign", args, ctx);
}

}  // namespace gc::cli

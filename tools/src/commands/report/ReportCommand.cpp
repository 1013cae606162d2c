#include "commands/report/ReportCommand.hpp"

#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "report/FieldFigures.hpp"
#include "report/Report.hpp"

#include <fmt/ostream.h>

namespace gc::cli {

int report(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse report RUN_DIR... --packing P... --experiments DIR --out DIR [--reference-data DIR]";
    std::vector<std::string> runs, packings;
    std::string experiments, out, referenceData = GC_REFERENCE_DATA_DEFAULT;
    po::options_description desc("options");
    desc.add_options()
        ("run", po::value(&runs)->required()->multitoken(), "run directories")
        ("packing", po::value(&packings)->required()->multitoken(), "loose or dense, one per run (or one for all)")
        ("experiments", po::value(&experiments)->required(), "folder of the digitized Rondon et al. (2011) files")
        ("out", po::value(&out)->required(), "folder for report.md, report.html and the figures")
        ("reference-data", po::value(&referenceData)->default_value(referenceData), "the project's reference-data folder");
    po::positional_options_description positional;
    positional.add("run", -1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;
    if (packings.size() != 1 && packings.size() != runs.size()) {
        throw UsageError("give one --packing for all runs or one per run", "usage: " + usage);
    }

    const auto paper = loadPaperValues(std::filesystem::path(referenceData) / "lee-huang-paper.csv");
    const auto measured =
        loadExperiments(experiments, std::filesystem::path(referenceData) / "rondon2011.ini");
    std::vector<ReportedRun> reported;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string& packing = packings.size() == 1 ? packings[0] : packings[i];
        RunResults results = readRunResults(runs[i]);
        auto checks = buildChecks(results, measured, paper, packing);
        const std::string name = std::filesystem::path(runs[i]).filename().string();
        reported.push_back({name, packing, describeRun(runs[i]), std::move(results), std::move(checks),
                            reportFieldFigures(runs[i], name, profilesOf(measured, packing), out),
                            reportAnimation(runs[i], name, out)});
    }
    writeReport(reported, measured, out);
    fmt::print(ctx.out, "wrote {0}/report.md and {0}/report.html\n", out);
    return 0;
}

}  // namespace gc::cli

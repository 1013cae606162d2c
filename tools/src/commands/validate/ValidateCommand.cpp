#include "commands/validate/ValidateCommand.hpp"

#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "validation/Validation.hpp"

#include <fmt/ostream.h>

#include <cmath>

namespace gc::cli {

namespace {

std::map<std::string, double> parseTolerances(const std::vector<std::string>& items) {
    std::map<std::string, double> tolerances;
    for (const auto& item : items) {
        const auto eq = item.find('=');
        try {
            if (eq == std::string::npos) throw std::invalid_argument(item);
            tolerances[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
        } catch (const std::exception&) {
            throw InputError(fmt::format("--tolerance {}: expected name=number", item));
        }
    }
    return tolerances;
}

void printTable(const std::vector<Check>& checks, std::ostream& os) {
    fmt::print(os, "{:<18} {:>10} {:>10} {:>10} {:>10}  {}\n", "check", "run", "reference", "error",
               "tolerance", "status");
    for (const auto& c : checks) {
        fmt::print(os, "{:<18} {:>10} {:>10} {:>10} {:>10}  {}\n", c.name, formatValue(c, c.value),
                   formatValue(c, c.reference), formatError(c, c.error),
                   c.tolerance ? formatError(c, *c.tolerance) : "-", statusOf(c));
    }
}

}  // namespace

int validate(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse validate RUN_DIR --packing loose|dense --experiments DIR "
        "[--reference-data DIR] [--tolerance name=value]...";
    std::string run, packing, experiments, referenceData = GC_REFERENCE_DATA_DEFAULT;
    std::vector<std::string> tolerances;
    po::options_description desc("options");
    desc.add_options()
        ("run", po::value(&run)->required(), "a run directory (its postProcessing/collapse output)")
        ("packing", po::value(&packing)->required(), "loose (Case 2) or dense (Case 3)")
        ("experiments", po::value(&experiments)->required(), "folder of the digitized Rondon et al. (2011) files")
        ("reference-data", po::value(&referenceData)->default_value(referenceData), "the project's reference-data folder (paper values, manifest)")
        ("tolerance", po::value(&tolerances)->composing(), "bound a check's error: name=value, e.g. paper_L=0.1 (relative), front_rms=0.02 (m)");
    po::positional_options_description positional;
    positional.add("run", 1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;

    const auto paper = loadPaperValues(std::filesystem::path(referenceData) / "lee-huang-paper.csv");
    const auto measured =
        loadExperiments(experiments, std::filesystem::path(referenceData) / "rondon2011.ini");
    auto checks = buildChecks(readRunResults(run), measured, paper, packing);
    applyTolerances(checks, parseTolerances(tolerances));
    printTable(checks, ctx.out);

    int failed = 0;
    for (const auto& c : checks) failed += c.passed() ? 0 : 1;
    if (failed > 0) {
        throw Failure(fmt::format("validation failed: {} of {} checks over their tolerance", failed,
                                  checks.size()));
    }
    return 0;
}

}  // namespace gc::cli

// `collapse campaign calibrate`: chosen parameters of the paper's Table 3
// or 4 fitted to the digitized experiment of one packing (the misfit of
// studies/Calibration: the c = 0.1 front against the visible front plus
// the c = 0.5 surface against the measured ones), each evaluation a run
// through the engines; then the other packing run with the fitted values,
// to show how well the fit carries over.
#include "commands/campaign/CampaignCommand.hpp"

#include "casegen/CaseWriter.hpp"
#include "cli/Interrupt.hpp"
#include "common/Errors.hpp"
#include "common/Gnuplot.hpp"
#include "common/Table.hpp"
#include "results/RunResults.hpp"
#include "run/Runner.hpp"
#include "studies/Calibration.hpp"
#include "studies/GlobalFactors.hpp"
#include "validation/Experiments.hpp"
#include "validation/Validation.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace gc::cli {

namespace fs = std::filesystem;

namespace {

// A failed run's misfit: far above any run's, so the simplex turns away [m]
constexpr double kFailedMisfit = 10.0;

struct Setup {
    fs::path out;
    std::vector<std::string> overrides;  // --set, the grid and the end time
    std::vector<MeasuredSeries> measured;
    std::vector<PaperValue> paper;
    RunOptions run;
};

std::string otherPacking(const std::string& packing) { return packing == "loose" ? "dense" : "loose"; }

fs::path runFolder(const Setup& s, const std::string& name) { return s.out / "runs" / name; }

std::string evaluationName(int index) { return fmt::format("eval{:04d}", index); }

// Runs the packing's spec with `varied` in <out>/runs/<name>; its misfit, NaN
// when it failed, and nothing when interrupted.
std::optional<double> misfitOf(const Setup& s, const std::string& packing, const std::vector<std::string>& varied,
                               const std::string& name, double end, const std::string& cases, Context& ctx) {
    auto overrides = s.overrides;
    overrides.insert(overrides.end(), varied.begin(), varied.end());
    overrides.push_back(fmt::format("time.end={:g}", end));
    const fs::path dir = runFolder(s, name);
    fs::create_directories(dir.parent_path());
    writeCase(readCaseSpec(fs::path(cases) / packingCase(packing).spec, overrides), dir);
    const RunSummary summary = runCases({dir}, s.run, ctx.out, InterruptGuard::requested());
    if (summary.interrupted > 0 || InterruptGuard::requested()) return std::nullopt;
    if (summary.done == 0) return std::nan("");
    return calibrationMisfit(buildChecks(readRunResults(dir), s.measured, s.paper, packing));
}

std::string cm(double v) { return std::isfinite(v) ? fmt::format("{:.3f}", 100 * v) : "-"; }

void misfitFigure(const std::vector<Evaluation>& evaluations, const fs::path& out, const std::string& name) {
    Table t{{"evaluation", "misfit_cm", "best_cm"}, {}};
    double best = INFINITY;
    for (std::size_t i = 0; i < evaluations.size(); ++i) {
        best = std::min(best, evaluations[i].misfit);
        t.rows.push_back({static_cast<double>(i), 100 * evaluations[i].misfit, 100 * best});
    }
    writeCsvFile(t, out / (name + ".csv"));
    renderGnuplot(out, name,
                  gnuplotPreamble(name, "Misfit to the experiment") +
                      fmt::format("set xlabel 'evaluation'\nset ylabel 'misfit [cm]'\n"
                                  "plot '{0}.csv' every ::1 using 1:2 with points pt 7 title 'each run', \\\n"
                                  "     '{0}.csv' every ::1 using 1:3 with lines lw 2 title 'best so far'\n",
                                  name));
}

// What the calibration page reports besides the history of the runs.
struct CalibrationSummary {
    std::string packing, other;
    std::vector<std::string> parameters;
    std::vector<Factor> factors;
    std::vector<std::string> fitted;
    double fitEnd, checkEnd, cellSize;
    int evaluations;
    double otherBase, otherFitted;  // the other packing's misfit with the spec's and the fitted values
};

std::string calibrationPage(const CalibrationSummary& c, const std::vector<Evaluation>& history,
                            const Evaluation& best, const std::string& name) {
    std::string cols;
    for (std::size_t i = 0; i < c.parameters.size(); ++i) cols += "---|";
    std::string md = fmt::format(
        "# Calibration of {} against the {} experiment\n\n"
        "Misfit: RMS of the c = 0.1 front against the visible front, plus the mean RMS of the c = 0.5 "
        "surface against each measured free surface, in cm; runs to {:g} s on cells of {:g} m; Nelder-Mead "
        "(NLopt) from the spec's values, at most {} runs; a failed run shows -.\n\n| run | {} | misfit [cm] |\n|---|{}\n",
        fmt::join(c.parameters, ", "), c.packing, c.fitEnd, c.cellSize, c.evaluations, fmt::join(c.parameters, " | "),
        cols + "---|");
    for (std::size_t i = 0; i < history.size(); ++i) {
        std::vector<std::string> values;
        for (std::size_t f = 0; f < c.factors.size(); ++f) values.push_back(factorValue(c.factors[f], history[i].u[f]));
        md += fmt::format("| {}{} | {} | {} |\n", i, &history[i] == &best ? " (best)" : "", fmt::join(values, " | "),
                          cm(history[i].misfit < kFailedMisfit ? history[i].misfit : std::nan("")));
    }
    md += fmt::format("\nFitted: {} (calibrated-{}.ini). Misfit {} cm against {} cm with the spec's values.\n\n"
                      "The {} packing to {:g} s with the fitted values: misfit {} cm, against {} cm with the "
                      "spec's values.\n\n![misfit]({}.png)\n",
                      fmt::join(c.fitted, ", "), c.packing, cm(best.misfit), cm(history.front().misfit), c.other,
                      c.checkEnd, cm(c.otherFitted), cm(c.otherBase), name);
    return md;
}

}  // namespace

int calibrateCampaign(const Args& args, Context& ctx) {
    const std::string usage = "collapse campaign calibrate --out DIR --packing loose|dense --experiments DIR "
                              "--parameters b K ... [--evaluations N] [--end S] [--other-end S] [--cell-size M]";
    std::string out, packing, experiments;
    std::vector<std::string> parameters, overrides;
    int evaluations = 16;
    double cellSize = 0.002, end = 0, otherEnd = 0;
    CampaignOptions common;
    po::options_description desc("options");
    desc.add_options()
        ("out", po::value(&out)->required(), "campaign folder; a rerun replays the evaluations done and goes on")
        ("packing", po::value(&packing)->required(), "the packing fitted: loose (Case 2) or dense (Case 3)")
        ("experiments", po::value(&experiments)->required(), "folder of the digitized Rondon et al. (2011) files")
        ("parameters", po::value(&parameters)->multitoken()->required(), "the factors fitted, e.g. b K")
        ("evaluations", po::value(&evaluations)->default_value(evaluations), "runs of the fitted packing, at most")
        ("end", po::value(&end)->default_value(end, "the spec's"), "end time of the fitted runs [s]")
        ("other-end", po::value(&otherEnd)->default_value(otherEnd, "the spec's"), "end time of the other packing's runs [s]")
        ("cell-size", po::value(&cellSize)->default_value(cellSize, "0.002"), "grid [m]")
        ("set", po::value(&overrides)->composing(), "override a spec value in every run (repeatable)");
    addCampaignOptions(desc, common);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    if (evaluations < 2) throw InputError(fmt::format("--evaluations = {}: allowed >= 2", evaluations));

    Setup s{out, overrides, loadExperiments(experiments, fs::path(common.referenceData) / "rondon2011.ini"),
            loadPaperValues(fs::path(common.referenceData) / "lee-huang-paper.csv"), common.engine.resolve(*vm)};
    s.overrides.push_back(fmt::format("mesh.cell_size={:.17g}", cellSize));
    const auto factors = keepFactors(tableFactors(s.paper, packing), parameters);
    const fs::path specFile = fs::path(common.cases) / packingCase(packing).spec;
    const CaseSpec base = readCaseSpec(specFile, s.overrides);
    const UnitPoint start = unitPointOf(factors, base);
    const double fitEnd = end > 0 ? end : base.time.end;
    const std::string other = otherPacking(packing);
    const double checkEnd =
        otherEnd > 0 ? otherEnd : readCaseSpec(fs::path(common.cases) / packingCase(other).spec, {}).time.end;
    const CaseLock folder = lockCampaignFolder(out);
    InterruptGuard guard;

    // Each evaluation is a run in runs/eval<i>: the simplex asks for the
    // same points again on a rerun, which finds those runs done
    int index = 0;
    bool stopped = false;
    const auto objective = [&](const UnitPoint& u) {
        const std::string name = evaluationName(index++);
        if (stopped) return std::nan("");  // interrupted: nothing more is written
        const auto varied = factorOverrides(factors, u);
        const auto misfit = misfitOf(s, packing, varied, name, fitEnd, common.cases, ctx);
        if (!misfit) stopped = true;
        fmt::print(ctx.out, "[collapse calibrate] {}: {} -> misfit {} cm\n", name, fmt::join(varied, " "),
                   misfit ? cm(*misfit) : "-");
        return misfit.value_or(std::nan(""));
    };
    const auto history = minimise(objective, start, evaluations, 0.25, kFailedMisfit);
    if (stopped) return static_cast<int>(ExitCode::Interrupted);
    const auto best = std::min_element(history.begin(), history.end(),
                                       [](const Evaluation& a, const Evaluation& b) { return a.misfit < b.misfit; });
    const auto fitted = factorOverrides(factors, best->u);
    auto fittedOverrides = s.overrides;
    fittedOverrides.insert(fittedOverrides.end(), fitted.begin(), fitted.end());
    writeFileAtomically(fs::path(out) / fmt::format("calibrated-{}.ini", packing),
                        canonicalText(readCaseSpec(specFile, fittedOverrides)));

    // The other packing with the spec's values and with the fitted ones
    const std::string checkBase = "check-" + other + "-base", checkFitted = "check-" + other + "-fitted";
    const auto otherBase = misfitOf(s, other, {}, checkBase, checkEnd, common.cases, ctx);
    const auto otherFitted = misfitOf(s, other, fitted, checkFitted, checkEnd, common.cases, ctx);
    if (!otherBase || !otherFitted) return static_cast<int>(ExitCode::Interrupted);

    const std::string name = "calibration-" + packing;
    const std::string md = calibrationPage({packing, other, parameters, factors, fitted, fitEnd, checkEnd, cellSize,
                                            evaluations, *otherBase, *otherFitted},
                                           history, *best, name);
    misfitFigure(history, out, name);
    std::vector<fs::path> runs;
    for (int i = 0; i < index; ++i) runs.push_back(runFolder(s, evaluationName(i)));
    for (const auto& check : {checkBase, checkFitted}) runs.push_back(runFolder(s, check));
    publishCampaignPage(out, name, md, RunSummary{}, runs, ctx);
    return 0;
}

}  // namespace gc::cli

#include "studies/Benchmark.hpp"

#include "casegen/CaseWriter.hpp"
#include "casegen/TwoPhaseEulerFoamCase.hpp"
#include "common/Table.hpp"
#include "run/RunState.hpp"
#include "run/Runner.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fstream>
#include <limits>
#include <sstream>

namespace gc {

namespace fs = std::filesystem;

namespace {

const char* kReference = "twoPhaseEulerFoam";

const char* kOurs = "granularTwoPhaseFoam";

// Runs one solver (ours, or the reference) on a fresh case of the plan.
BenchResult benchOne(const BenchPlan& plan, bool reference, int ranks, std::ostream& progress,
                     const std::atomic<bool>& stop) {
    const fs::path dir = plan.workDir / fmt::format("{}-{}rank{}", reference ? "reference" : "ours",
                                                    ranks, ranks == 1 ? "" : "s");
    fs::remove_all(dir);
    writeCaseFiles(reference ? twoPhaseEulerCaseFiles(plan.spec) : caseFiles(plan.spec), dir);
    RunOptions options;
    options.jobs = 1;
    options.ranks = ranks;
    options.solver = reference ? std::string(kReference) : plan.solver;
    options.progressSeconds = 30;
    const RunSummary summary = runCases({dir}, options, progress, stop);
    BenchResult r;
    r.solver = reference ? kReference : kOurs;
    r.ranks = ranks;
    r.cells = static_cast<long>(plan.spec.cellsX()) * plan.spec.cellsY();
    r.log = readSolverLog(dir / kSolverLog);
    r.wallSeconds = readRunState(dir).wallSeconds;
    if (summary.done != 1) r.failure = summary.failures.empty() ? "interrupted" : summary.failures.front();
    return r;
}

std::string figure(double value, const char* format, bool ok) {
    return ok ? fmt::format(fmt::runtime(format), value) : "-";
}

}  // namespace

LogStatistics readSolverLog(const fs::path& log) {
    std::ifstream is(log);
    LogStatistics s;
    double minDt = std::numeric_limits<double>::infinity();
    // The solver's own lines only: after its "End" the log holds
    // reconstructPar's "Time = " lines, until a resumed solver starts again
    bool solver = true;
    for (std::string line; std::getline(is, line);) {
        if (line == "End") solver = false;
        if (line == "Starting time loop") solver = true;
        if (!solver) continue;
        if (line.rfind("Time = ", 0) == 0) {
            ++s.steps;
            s.lastTime = std::stod(line.substr(7));
        } else if (line.rfind("deltaT = ", 0) == 0) {
            minDt = std::min(minDt, std::stod(line.substr(9)));
            s.maxDeltaT = std::max(s.maxDeltaT, std::stod(line.substr(9)));
        }
    }
    s.minDeltaT = std::isfinite(minDt) ? minDt : 0;
    return s;
}

double BenchResult::cellStepsPerCoreSecond() const {
    return wallSeconds > 0 ? static_cast<double>(cells) * log.steps / (wallSeconds * ranks) : 0;
}

std::vector<BenchResult> runBenchmark(const BenchPlan& plan, std::ostream& progress,
                                      const std::atomic<bool>& stop) {
    std::vector<BenchResult> results;
    for (int ranks : plan.ranks) {
        for (const bool reference : {false, true}) {
            if (stop) return results;
            fmt::print(progress, "[collapse bench] {} on {} rank{}, {} cells, to t = {:g} s\n",
                       reference ? kReference : kOurs, ranks, ranks == 1 ? "" : "s",
                       plan.spec.cellsX() * plan.spec.cellsY(), plan.spec.time.end);
            results.push_back(benchOne(plan, reference, ranks, progress, stop));
        }
    }
    return results;
}

std::string benchTable(const std::vector<BenchResult>& results) {
    std::string text = fmt::format("{:<22} {:>5} {:>6} {:>7} {:>10} {:>10} {:>9} {:>12} {:>16}\n",
                                   "solver", "ranks", "cells", "steps", "mean dt", "min dt",
                                   "wall [s]", "wall/sim [s]", "cell-steps/s/core");
    for (const auto& r : results) {
        const bool ok = r.failure.empty();
        text += fmt::format("{:<22} {:>5} {:>6} {:>7} {:>10} {:>10} {:>9} {:>12} {:>16}{}\n", r.solver,
                            r.ranks, r.cells, r.log.steps, figure(r.meanDeltaT(), "{:.3g}", ok),
                            figure(r.log.minDeltaT, "{:.3g}", ok), figure(r.wallSeconds, "{:.1f}", ok),
                            figure(r.wallPerSimulatedSecond(), "{:.1f}", ok),
                            figure(r.cellStepsPerCoreSecond(), "{:.0f}", ok),
                            ok ? "" : "  FAILED: " + r.failure);
    }
    for (std::size_t i = 0; i + 1 < results.size(); i += 2) {
        const auto& ours = results[i];
        const auto& reference = results[i + 1];
        if (!ours.failure.empty() || !reference.failure.empty()) continue;
        text += fmt::format(
            "ratio ours / {} on {} rank{}: cell-steps/s/core {:.2f}, wall per simulated second {:.2f}\n",
            reference.solver, ours.ranks, ours.ranks == 1 ? "" : "s",
            ours.cellStepsPerCoreSecond() / reference.cellStepsPerCoreSecond(),
            ours.wallPerSimulatedSecond() / reference.wallPerSimulatedSecond());
    }
    return text;
}

}  // namespace gc

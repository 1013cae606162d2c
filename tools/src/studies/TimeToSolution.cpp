#include "studies/TimeToSolution.hpp"

#include "casegen/CaseWriter.hpp"
#include "results/RunResults.hpp"
#include "run/RunState.hpp"
#include "run/Runner.hpp"
#include "studies/Benchmark.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <limits>

namespace gc {

namespace fs = std::filesystem;

namespace {

SolutionResult resultOf(const SolutionRun& run, const fs::path& dir, int ranks) {
    SolutionResult r;
    r.name = run.name;
    r.cells = static_cast<long>(run.spec.cellsX()) * run.spec.cellsY();
    r.ranks = ranks;
    const LogStatistics log = readSolverLog(dir / kSolverLog);
    r.steps = log.steps;
    r.minDeltaT = log.minDeltaT;
    r.maxDeltaT = log.maxDeltaT;
    r.endTime = log.lastTime;
    r.wallSeconds = readRunState(dir).wallSeconds;
    const RunResults results = readRunResults(dir);
    const auto last = [&](const char* column) {
        const auto series = results.series(column);
        return series.empty() ? std::numeric_limits<double>::quiet_NaN() : series.back().y;
    };
    r.H = last("H(c=0.5)");
    r.L = last("L(c=0.5)");
    r.L01 = last("L(c=0.1)");
    return r;
}

}  // namespace

std::vector<SolutionResult> runTimeToSolution(const SolutionPlan& plan, std::ostream& progress,
                                              const std::atomic<bool>& stop) {
    std::vector<fs::path> dirs;
    for (const auto& run : plan.runs) {
        dirs.push_back(plan.workDir / fmt::format("{}-{}rank{}", run.name, plan.ranks, plan.ranks == 1 ? "" : "s"));
        fs::remove_all(dirs.back());
        writeCaseFiles(caseFiles(run.spec), dirs.back());
    }
    RunOptions options;
    options.ranks = plan.ranks;
    options.solver = plan.solver;
    options.progressSeconds = 60;
    // Each run's outcome is read back from its run state below
    if (plan.sideBySide) {
        options.jobs = static_cast<int>(dirs.size());
        runCases(dirs, options, progress, stop);
    } else {
        options.jobs = 1;
        for (const auto& dir : dirs) {
            if (stop) break;
            runCases({dir}, options, progress, stop);
        }
    }
    std::vector<SolutionResult> results;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        const bool done = readRunState(dirs[i]).status == RunStatus::Done;
        SolutionResult r = done ? resultOf(plan.runs[i], dirs[i], plan.ranks) : SolutionResult{};
        r.name = plan.runs[i].name;
        if (!done) r.failure = stop ? "interrupted" : fmt::format("did not finish (see {})", (dirs[i] / kSolverLog).string());
        results.push_back(r);
    }
    return results;
}

std::string timeToSolutionTable(const std::vector<SolutionResult>& results, bool sideBySide) {
    std::string text = fmt::format("{:<14} {:>7} {:>5} {:>6} {:>7} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8}\n",
                                   "case", "cells", "ranks", "t [s]", "steps", "min dt", "max dt",
                                   "wall [s]", "H [cm]", "L [cm]", "L01 [cm]");
    for (const auto& r : results) {
        if (!r.failure.empty()) {
            text += fmt::format("{:<14} FAILED: {}\n", r.name, r.failure);
            continue;
        }
        text += fmt::format("{:<14} {:>7} {:>5} {:>6.3g} {:>7} {:>9.3g} {:>9.3g} {:>9.1f} {:>8.2f} {:>8.2f} {:>8.2f}\n",
                            r.name, r.cells, r.ranks, r.endTime, r.steps, r.minDeltaT, r.maxDeltaT,
                            r.wallSeconds, 100 * r.H, 100 * r.L, 100 * r.L01);
    }
    text += sideBySide ? "(the runs side by side, at the same time)\n" : "(the runs one after the other)\n";
    return text;
}

}  // namespace gc

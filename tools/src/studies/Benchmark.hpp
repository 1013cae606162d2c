// `collapse bench`: the cost of this solver against OpenFOAM's own
// twoPhaseEulerFoam on the same mesh, initial column and physical time
// (casegen/TwoPhaseEulerFoamCase.hpp), serially and on MPI ranks. Figures come from the
// runs themselves: steps and time steps from the solver log, wall time
// around the solver (meshing excluded).
#pragma once

#include "spec/CaseSpec.hpp"

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace gc {

// What a solver log tells about the time stepping.
struct LogStatistics {
    int steps = 0;           // "Time = " lines
    double minDeltaT = 0;    // smallest "deltaT = ", 0 when none is printed
    double maxDeltaT = 0;    // largest "deltaT = ", 0 when none is printed
    double lastTime = 0;     // simulated time reached
};
LogStatistics readSolverLog(const std::filesystem::path& log);

struct BenchResult {
    std::string solver;
    int ranks = 1;
    long cells = 0;
    LogStatistics log;
    double wallSeconds = 0;
    std::string failure;  // empty when the run finished

    double meanDeltaT() const { return log.steps ? log.lastTime / log.steps : 0; }
    double wallPerSimulatedSecond() const { return log.lastTime > 0 ? wallSeconds / log.lastTime : 0; }
    double cellStepsPerCoreSecond() const;
};

struct BenchPlan {
    CaseSpec spec;               // grid, end time and time-step limits included
    std::vector<int> ranks{1, 2};
    std::filesystem::path workDir;
    std::string solver;          // granularTwoPhaseFoam to use
};

// Runs both solvers at every rank count, fresh cases each time.
std::vector<BenchResult> runBenchmark(const BenchPlan& plan, std::ostream& progress,
                                      const std::atomic<bool>& stop);

// The table of results, and per rank count the ratio ours / twoPhaseEulerFoam.
std::string benchTable(const std::vector<BenchResult>& results);

}  // namespace gc

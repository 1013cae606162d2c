// `collapse bench --to-solution`: what the long runs of the paper's cases
// cost on the grid given (by default the paper's 1 mm): Case 2 (loose) to
// 4 s and Case 3 (dense) to 12 s, each on the ranks given, one after the
// other or side by side on one core each. Prints wall time, steps, the
// range of the time step and the H and L reached; run on purpose, never
// timed by a test.
#pragma once

#include "spec/CaseSpec.hpp"

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace gc {

struct SolutionRun {
    std::string name;          // the spec's case name
    CaseSpec spec;             // grid and end time set
};

struct SolutionPlan {
    std::vector<SolutionRun> runs;
    int ranks = 1;
    bool sideBySide = false;   // every run at once, each on `ranks` ranks
    std::filesystem::path workDir;
    std::string solver;
};

struct SolutionResult {
    std::string name;
    long cells = 0;
    int ranks = 1;
    int steps = 0;
    double minDeltaT = 0, maxDeltaT = 0;
    double endTime = 0;          // reached [s]
    double wallSeconds = 0;
    double H = 0, L = 0, L01 = 0;  // at the end [m]
    std::string failure;         // empty when the run finished
};

// Runs every run of the plan on fresh cases.
std::vector<SolutionResult> runTimeToSolution(const SolutionPlan& plan, std::ostream& progress,
                                              const std::atomic<bool>& stop);

// One row per run: what it cost and what it reached.
std::string timeToSolutionTable(const std::vector<SolutionResult>& results, bool sideBySide);

}  // namespace gc

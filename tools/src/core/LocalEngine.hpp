// The local engine of `collapse run`: a pool of worker threads, each
// meshing and running one case at a time with granularTwoPhaseFoam, with
// each run's state in <case>/run-state (RunState.hpp) and progress lines
// (simulated time against end time, time step, ETA) at a fixed interval.
#pragma once

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace gc {

struct RunOptions {
    int jobs = defaultJobs();  // one run per core
    int ranks = 1;  // MPI ranks per run (decomposePar, mpirun -np ranks ... -parallel)
    bool retryFailed = false;
    double progressSeconds = 10;
    std::string solver = defaultSolver();

    // The solver built with this tool, else granularTwoPhaseFoam from PATH.
    static std::string defaultSolver();
    static int defaultJobs();
};

struct RunSummary {
    int done = 0;         // finished now or before
    int failed = 0;       // failed now or before (not retried)
    int interrupted = 0;  // stopped by Ctrl-C; pending again
    std::vector<std::string> failures;  // "case: reason" with the tail of the log
};

// Runs every case not done yet. Sets `stop` from a signal handler to stop
// cleanly: running solvers get SIGINT and their runs go back to pending.
RunSummary runCases(const std::vector<std::filesystem::path>& cases, const RunOptions& options,
                    std::ostream& out, const std::atomic<bool>& stop);

// "t = 0.41 / 1.32 s, deltaT = 0.0008 s, ETA 60 s" from a run's log and controlDict
std::string progressLine(const std::filesystem::path& caseDir);

}  // namespace gc

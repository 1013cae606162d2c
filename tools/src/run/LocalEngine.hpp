// The local engine of `collapse run`: a pool of worker threads, each
// meshing and running one case at a time with granularTwoPhaseFoam, with
// each run's state in <case>/run-state (RunState.hpp) and progress lines
// (simulated time against end time, time step, ETA) at a fixed interval.
#pragma once

#include "run/Engine.hpp"

namespace gc {

// Runs every case not done yet, `options.jobs` at a time. Setting `stop`
// stops cleanly: running solvers get SIGINT and their runs go back to pending.
RunSummary runCasesLocally(const std::vector<std::filesystem::path>& cases,
                           const RunOptions& options, std::ostream& out,
                           const std::atomic<bool>& stop);

}  // namespace gc

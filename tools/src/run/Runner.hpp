// The engine selector: `collapse run`, the campaigns and the benchmark hand
// their cases here, and the engine of the options (local pool or SLURM)
// runs them.
#pragma once

#include "run/Engine.hpp"

namespace gc {

// Runs (or submits) every case not done yet, with the engine of `options`,
// holding each case's lock (CaseLock.hpp) while it does; a case whose lock
// another process holds is left alone and counted as busy. `stop` is set
// from a signal handler to stop cleanly.
RunSummary runCases(const std::vector<std::filesystem::path>& cases, const RunOptions& options,
                    std::ostream& out, const std::atomic<bool>& stop);

}  // namespace gc

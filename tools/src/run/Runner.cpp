#include "run/Runner.hpp"

#include "common/Errors.hpp"
#include "run/CaseLock.hpp"
#include "run/LocalEngine.hpp"
#include "run/SlurmEngine.hpp"

#include <fmt/ostream.h>

#include <cstdlib>

namespace gc {

namespace fs = std::filesystem;

namespace {

// Throws InputError unless every path is a case directory.
void requireCaseDirectories(const std::vector<fs::path>& cases) {
    for (const auto& c : cases) {
        if (!fs::exists(c / "system/controlDict")) {
            throw InputError(fmt::format("{} is not a case directory (no system/controlDict); "
                                         "make one with collapse generate",
                                         c.string()));
        }
    }
}

}  // namespace

RunSummary runCases(const std::vector<fs::path>& cases, const RunOptions& options,
                    std::ostream& out, const std::atomic<bool>& stop) {
    requireCaseDirectories(cases);
    // Debian's OpenFOAM needs this one variable (docs/openfoam-on-debian.md);
    // sbatch passes it on to the jobs with the rest of the environment.
    ::setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
    // Every case is locked for as long as this call drives it; a case that
    // another driver holds is left to it
    std::vector<CaseLock> locks;
    std::vector<fs::path> ours;
    std::vector<std::string> busy;
    for (const auto& c : cases) {
        if (auto lock = CaseLock::tryTake(c)) {
            locks.push_back(std::move(*lock));
            ours.push_back(c);
        } else {
            busy.push_back(fmt::format("{}: in use by {} ({}); left alone", c.filename().string(),
                                       CaseLock::holder(c), caseLockFile(c).string()));
            fmt::print(out, "[collapse run] {}\n", busy.back());
        }
    }
    RunSummary summary;
    if (!ours.empty()) {
        summary = options.engine == EngineKind::Slurm ? runCasesOnSlurm(ours, options, out, stop)
                                                       : runCasesLocally(ours, options, out, stop);
    }
    summary.busy = static_cast<int>(busy.size());
    summary.busyCases = std::move(busy);
    return summary;
}

}  // namespace gc

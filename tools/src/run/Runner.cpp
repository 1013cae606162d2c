#include "run/Runner.hpp"

#include "common/Errors.hpp"
#include "run/LocalEngine.hpp"
#include "run/SlurmEngine.hpp"

#include <fmt/format.h>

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
    return options.engine == EngineKind::Slurm ? runCasesOnSlurm(cases, options, out, stop)
                                               : runCasesLocally(cases, options, out, stop);
}

}  // namespace gc

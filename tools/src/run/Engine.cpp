#include "run/Engine.hpp"

#include "common/Errors.hpp"
#include "common/Process.hpp"
#include "common/Table.hpp"

#include <fmt/format.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

namespace gc {

namespace fs = std::filesystem;

namespace {

std::string lastValueAfter(const std::string& text, const std::string& key) {
    const auto at = text.rfind(key);
    if (at == std::string::npos) return "?";
    std::istringstream is(text.substr(at + key.size()));
    std::string value;
    is >> value;
    if (!value.empty() && value.back() == ';') value.pop_back();
    return value;
}

std::string readTail(const fs::path& p, std::size_t bytes) {
    std::ifstream is(p, std::ios::binary);
    if (!is) return {};
    is.seekg(0, std::ios::end);
    const auto size = static_cast<std::size_t>(is.tellg());
    is.seekg(static_cast<std::streamoff>(size > bytes ? size - bytes : 0));
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

}  // namespace

int RunOptions::defaultJobs() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string RunOptions::defaultSolver() {
#ifdef GC_SOLVER_DEFAULT
    if (fs::exists(GC_SOLVER_DEFAULT)) return GC_SOLVER_DEFAULT;
#endif
    return "granularTwoPhaseFoam";
}

RunProgress readProgress(const fs::path& caseDir) {
    // A step's log grows with its solves (many pressure correctors write tens
    // of kilobytes a step): widen the tail until it holds the step's start.
    const fs::path logFile = caseDir / kSolverLog;
    std::error_code ec;
    const auto logSize = fs::file_size(logFile, ec);
    std::string log;
    for (std::size_t bytes = 8192;; bytes *= 8) {
        log = readTail(logFile, bytes);
        if (ec || bytes >= logSize || log.rfind("\nTime = ") != std::string::npos) break;
    }
    const std::string control = readTail(caseDir / "system/controlDict", 1 << 16);
    return {lastValueAfter(log, "\nTime = "), lastValueAfter(control, "\nendTime"),
            lastValueAfter(log, "\ndeltaT = "), lastValueAfter(log, "ETA = ")};
}

double RunProgress::fraction() const {
    try {
        return std::stod(time) / std::stod(endTime);
    } catch (const std::exception&) {
        return std::numeric_limits<double>::quiet_NaN();
    }
}

std::string progressLine(const RunProgress& p) {
    return fmt::format("t = {} / {} s, deltaT = {} s, ETA {} s", p.time, p.endTime, p.deltaT, p.eta);
}

std::string progressLine(const fs::path& caseDir) { return progressLine(readProgress(caseDir)); }

void writeDecomposeParDict(const fs::path& caseDir, int ranks) {
    writeFileAtomically(caseDir / "system/decomposeParDict",
                        fmt::format("FoamFile {{ version 2.0; format ascii; class dictionary; "
                                    "object decomposeParDict; }}\nnumberOfSubdomains {0};\n"
                                    "method simple;\ncoeffs {{ n ({0} 1 1); }}\n",
                                    ranks));
}

std::vector<std::string> reconstructCommand() { return {"reconstructPar", "-newTimes"}; }

std::optional<std::string> settledBefore(const fs::path& caseDir, const RunState& state,
                                         bool retryFailed, RunSummary& summary) {
    const std::string name = caseDir.filename().string();
    if (state.status == RunStatus::Done) {
        ++summary.done;
        return name + ": done already";
    }
    if (state.status == RunStatus::Failed && !retryFailed) {
        ++summary.failed;
        summary.failures.push_back(fmt::format("{}: {}", caseDir.string(), state.message));
        return fmt::format("{}: failed before ({}); --retry-failed runs it again", name, state.message);
    }
    return std::nullopt;
}

std::string recordFailure(const fs::path& caseDir, RunState state, const std::string& reason,
                          RunSummary& summary) {
    state.status = RunStatus::Failed;
    state.pid = 0;
    state.message = reason;
    writeRunState(caseDir, state);
    ++summary.failed;
    summary.failures.push_back(fmt::format("{}: {}", caseDir.string(), reason));
    const fs::path log = caseDir / kSolverLog;
    return fmt::format("{}: FAILED{}: {}\n--- tail of {} ---\n{}---", caseDir.filename().string(),
                       state.job.empty() ? "" : " (" + state.job + ")", reason, log.string(),
                       tailOfFile(log, 15));
}

}  // namespace gc

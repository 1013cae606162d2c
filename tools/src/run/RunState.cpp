#include "run/RunState.hpp"

#include "common/Errors.hpp"
#include "common/Table.hpp"

#include <fmt/format.h>

#include <signal.h>

#include <cerrno>
#include <fstream>
#include <map>

namespace gc {

namespace {

const char* kFile = "run-state";

RunStatus parseStatus(const std::string& s, const std::filesystem::path& file) {
    for (auto st : {RunStatus::Pending, RunStatus::Running, RunStatus::Done, RunStatus::Failed}) {
        if (toString(st) == s) return st;
    }
    throw InputError(fmt::format("{}: unknown status '{}'", file.string(), s));
}

}  // namespace

std::string toString(RunStatus status) {
    switch (status) {
        case RunStatus::Pending: return "pending";
        case RunStatus::Running: return "running";
        case RunStatus::Done: return "done";
        case RunStatus::Failed: return "failed";
    }
    throw std::logic_error("unnamed RunStatus");
}

RunState readRunState(const std::filesystem::path& caseDir) {
    const auto file = caseDir / kFile;
    RunState state;
    if (!std::filesystem::exists(file)) return state;  // never started
    auto values = readKeyValueFile(file);
    state.status = parseStatus(values["status"], file);
    state.pid = values.count("pid") ? std::stoi(values["pid"]) : 0;
    state.exitCode = values.count("exit_code") ? std::stoi(values["exit_code"]) : 0;
    state.wallSeconds = values.count("wall_seconds") ? std::stod(values["wall_seconds"]) : 0;
    state.message = values["message"];
    state.job = values["job"];
    return state;
}

void writeRunState(const std::filesystem::path& caseDir, const RunState& state) {
    std::string message = state.message;
    for (char& ch : message) {
        if (ch == '\n') ch = ' ';
    }
    writeFileAtomically(caseDir / kFile,
                        fmt::format("status={}\npid={}\nexit_code={}\nwall_seconds={:.3f}\nmessage={}\njob={}\n",
                                    toString(state.status), state.pid, state.exitCode,
                                    state.wallSeconds, message, state.job));
}

bool isStale(const RunState& state) {
    if (state.status != RunStatus::Running || !state.job.empty()) return false;
    if (state.pid <= 0 || (::kill(state.pid, 0) != 0 && errno == ESRCH)) return true;
    // A killed campaign's solver can linger as a zombie that nobody reaps:
    // the third field of /proc/<pid>/stat is its state, Z for a zombie.
    std::ifstream stat(fmt::format("/proc/{}/stat", state.pid));
    std::string pid, command, processState;
    stat >> pid >> command >> processState;
    return processState == "Z" || processState == "X";
}

}  // namespace gc

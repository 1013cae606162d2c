// The state of one run, kept in <case>/run-state and written atomically, so
// that it survives a crash and a rerun knows what to do: pending runs start,
// done runs are never redone, failed runs wait for --retry-failed, and a
// "running" run whose process is gone (killed, machine rebooted) resumes.
#pragma once

#include <filesystem>
#include <string>

namespace gc {

enum class RunStatus { Pending, Running, Done, Failed };

std::string toString(RunStatus status);

struct RunState {
    RunStatus status = RunStatus::Pending;
    int pid = 0;            // of the solver, while running
    int exitCode = 0;       // of the solver, once finished
    double wallSeconds = 0; // of the last attempt
    std::string message;    // why it failed
    std::string job;        // SLURM array task ("<job>_<index>") that runs it, if any
};

RunState readRunState(const std::filesystem::path& caseDir);
void writeRunState(const std::filesystem::path& caseDir, const RunState& state);

// Running locally, but its process no longer exists (or is a zombie).
bool isStale(const RunState& state);

}  // namespace gc

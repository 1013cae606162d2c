// The parts of the SLURM engine that need no cluster, unit-tested on their
// own: the batch script of a campaign's job array, the reading of sbatch's
// and squeue's answers, and the result file each array task leaves in its
// case directory.
#pragma once

#include "run/Engine.hpp"
#include "run/RunState.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gc {

// One submission: array task i runs cases[i].
struct BatchPlan {
    std::vector<std::filesystem::path> cases;  // absolute paths
    int ranks = 1;                             // SLURM tasks (MPI ranks) per run
    int throttle = 0;                          // array tasks at a time; 0: as SLURM schedules
    std::string solver;
    SlurmSettings settings;
    std::filesystem::path logDir;              // where the tasks' own output goes
};

// The bash batch script: #SBATCH lines, the user's set-up lines, then per
// task: blockMesh and setFields once; when ranks > 1 decomposePar once per
// rank count and again after a serial stint, and before a serial run or a
// new decomposition reconstructPar of the times only the processor
// directories hold (as the local engine); the solver (through srun when
// ranks > 1), and the task's result file.
std::string batchScript(const BatchPlan& plan);

// The job id in `sbatch --parsable` output ("1234" or "1234;cluster").
// Throws Failure with the output when there is none.
std::string parseJobId(const std::string& sbatchOutput);

// "<job>_<index>|<STATE>" lines of `squeue -h -r -o %i|%T`: task -> state.
std::map<std::string, std::string> parseSqueue(const std::string& text);

// A job state squeue lists, as a run state: PENDING and the like are pending,
// RUNNING, COMPLETING, SUSPENDED and the like are running.
RunStatus queuedRunStatus(const std::string& slurmState);

// What an array task wrote when it ended (file kTaskResult in its case).
struct TaskResult {
    int exitCode = 0;
    double wallSeconds = 0;
    std::string step;  // the program that failed, when one did
};
inline const char* const kTaskResult = "slurm-result";
std::optional<TaskResult> readTaskResult(const std::filesystem::path& caseDir);

// Why a task failed, in the words of the local engine where they apply.
std::string failureReason(const TaskResult& result);

// Quotes a string for bash ('...' with embedded quotes escaped).
std::string shellQuote(const std::string& s);

}  // namespace gc

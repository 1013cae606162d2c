// What `collapse run` and the campaigns hand to an engine, and what they get
// back (the selector that picks an engine is run/Runner.hpp). Two engines share the run states of RunState.hpp, so resume and
// retry behave the same whichever ran a case: the local engine
// (LocalEngine.hpp, a pool of processes on this machine) and the SLURM
// engine (SlurmEngine.hpp, one job array on a cluster).
#pragma once

#include "run/RunState.hpp"

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace gc {

enum class EngineKind { Local, Slurm };

// Where and how the SLURM engine submits; empty strings leave the site's default.
struct SlurmSettings {
    std::string partition;
    std::string account;
    std::string timeLimit;                 // sbatch --time, e.g. 04:00:00
    std::vector<std::string> setup;        // shell lines run before each run (module load ...)
    std::vector<std::string> sbatchArgs;   // further sbatch options, passed as they are
    std::filesystem::path scriptDir;       // batch scripts and task logs; default <first case>/../slurm
    bool wait = true;                      // follow the job until it ends; false: submit and return
    double pollSeconds = 5;
};

struct RunOptions {
    EngineKind engine = EngineKind::Local;
    int jobs = defaultJobs();  // runs at a time (local: one per core; SLURM: array throttle, 0 = none)
    int ranks = 1;  // MPI ranks (SLURM tasks) per run: decomposePar, then mpirun or srun -parallel
    bool retryFailed = false;
    double progressSeconds = 10;
    std::string solver = defaultSolver();
    SlurmSettings slurm;

    // The solver built with this tool, else granularTwoPhaseFoam from PATH.
    static std::string defaultSolver();
    static int defaultJobs();
};

struct RunSummary {
    int done = 0;         // finished now or before
    int failed = 0;       // failed now or before (not retried)
    int interrupted = 0;  // stopped by Ctrl-C (local: pending again; SLURM: still queued)
    int submitted = 0;    // SLURM, without waiting: queued or running when we returned
    int busy = 0;         // driven by another process (its lock held): left alone
    std::vector<std::string> busyCases;  // "case: in use by <holder> (<lock file>); left alone"
    std::vector<std::string> failures;  // "case: reason" with the tail of the log
};

// The solver's log in a case directory.
inline const char* const kSolverLog = "log.solver";

// Writes system/decomposeParDict for `ranks` subdomains: a simple split along
// x (the packaged scotch and metis are dummies, docs/openfoam-on-debian.md).
void writeDecomposeParDict(const std::filesystem::path& caseDir, int ranks);

// The command run in a case after a multi-rank run has finished: it
// reconstructs the written times that are not reconstructed yet.
std::vector<std::string> reconstructCommand();

// What every engine does first with a case that ended before: a done run is
// counted as done, a failed one as failed unless it is to be retried. The
// line to print when the run is settled so; nullopt when it still has to run.
std::optional<std::string> settledBefore(const std::filesystem::path& caseDir, const RunState& state,
                                         bool retryFailed, RunSummary& summary);

// Marks a run failed in its run-state file (`state` as last read), counts it,
// and returns the report to print: the reason and the tail of the solver log.
std::string recordFailure(const std::filesystem::path& caseDir, RunState state,
                          const std::string& reason, RunSummary& summary);

// Where a run is, from the tail of its log and its controlDict ("?" where not written yet).
struct RunProgress {
    std::string time, endTime, deltaT, eta;  // as the solver wrote them
    double fraction() const;                 // time / endTime, NaN when either is unknown
};
RunProgress readProgress(const std::filesystem::path& caseDir);

// "t = 0.41 / 1.32 s, deltaT = 0.0008 s, ETA 60 s"
std::string progressLine(const RunProgress& progress);
std::string progressLine(const std::filesystem::path& caseDir);

}  // namespace gc
